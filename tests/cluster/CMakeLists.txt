# The cluster recipes of README "Batch work and clusters", run for real: the Slurm job array
# (examples/cluster/score-season.sbatch) on a single-node Slurm started in the test's folder, and
# GNU parallel; both merged and compared with a one-process batch. Skips (77) with the reason
# when Slurm or munge is not installed or does not start.
add_test(NAME cluster.SlurmAndParallelRecipes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/slurm_recipe_test.sh" "$<TARGET_FILE:optiline>"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/recipes-out")
set_tests_properties(cluster.SlurmAndParallelRecipes PROPERTIES
  LABELS "regression;cluster" SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK slurm)
