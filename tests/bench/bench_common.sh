# shellcheck shell=bash disable=SC2034  # (the variables are for the scripts that source this)
# Sourced by the benchmark scripts in tests/bench (not run on its own): strict mode, the
# repository root ($here), the optiline under test ($bin; env OPTILINE, default build/optiline),
# a scratch folder ($work, made by new_work and removed on exit) and the machine line that
# heads every figure table (the build machine is shared, so the load goes with the figures).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="${OPTILINE:-$here/build/optiline}"

# Makes the scratch folder $work, removed when the script exits.
new_work() {
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
}

# The 1, 5 and 15 minute load averages now.
load_now() { cut -d' ' -f1-3 /proc/loadavg; }

# The line that heads the figures: the cores and the load at the start.
machine_line() { echo "machine: $(nproc) cores, load at start: $(load_now)"; }
