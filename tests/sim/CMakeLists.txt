# The data generators of src/sim: simulated paraglider flights (checked through the IGC parser
# and the flight detector they feed).
optiline_test(sim_test LABELS unit SOURCES flight_simulator_test.cpp DEPS optiline_sim optiline_xc)
