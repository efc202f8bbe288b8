#!/usr/bin/env bash
# Coaching figure (README "Coaching"): how long a report of ten athletes' runs takes. Ten seeded
# simulated runs on the realistic example course (optiline simulate-run), then one
# `optiline report` of the course with all ten: wall and CPU time and peak memory, measured by
# GNU time, with the machine's load at the start (the build machine is shared).
#   tests/bench/run_report_bench.sh [RUNS]      (default 10)
# env: OPTILINE (default build/optiline)
# shellcheck source=bench_common.sh source-path=SCRIPTDIR
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"
course="$here/examples/gs-unsymmetric-realistic.json"
runs="${1:-10}"
new_work
args=()
for s in $(seq "$runs"); do
  "$bin" simulate-run "$course" --seed "$s" --error 0.8 --athlete "Athlete $s" -o "$work/r$s.gpx"
  args+=(--run "$work/r$s.gpx")
done
machine_line
/usr/bin/time -f "%e %U %S %M" -o "$work/time" \
  "$bin" report "$course" "${args[@]}" -o "$work/report" --no-timings >/dev/null
read -r wall user sys rss <"$work/time"
plates=$(ls "$work/report/plates" | grep -c '\.png$')
echo "| runs | wall s | user s | sys s | peak MB | PNG plates |"
echo "|---|---|---|---|---|---|"
echo "| $runs | $wall | $user | $sys | $((rss / 1024)) | $plates |"
