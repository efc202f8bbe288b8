#!/usr/bin/env bash
# Wraps `optiline xc` for the peer harness (../shared/peers/igc-xc-score/run-all.sh), which runs
# `$OURS FLIGHT RULES` and wants one JSON line {best:{type,score,distance_km},ms,optimal}.
#   OURS="tests/bench/xc_peer.sh" RULES="XContest FAI" REUSE=1 MAXTIME=20000 \
#     ../shared/peers/igc-xc-score/run-all.sh
# env: OPTILINE (default: build/optiline beside this script's repository), XC_ARGS (extra flags,
# e.g. "--all-types" or "--max-time 60").
# shellcheck source=bench_common.sh source-path=SCRIPTDIR
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"
[ $# -eq 2 ] || { echo "usage: xc_peer.sh FLIGHT.igc RULES" >&2; exit 2; }
case "$2" in  # the peer's rule-set names -> ours (ours are case-insensitive anyway)
  FAI-Cylinders) rules=fai-cylinders ;;
  *) rules="$2" ;;
esac
exec "$bin" xc "$1" --rules "$rules" --compact ${XC_ARGS:-}
