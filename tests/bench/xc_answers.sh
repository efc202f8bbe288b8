#!/usr/bin/env bash
# The answers of `optiline xc` on the peer's 33 flights under the 7 built-in rule sets, written
# to OUTDIR so that two builds can be compared byte for byte (a speed change must not change a
# score, a solution or a status). For each flight and rule set, two runs: the default (every
# type proven) and --best-only; each score JSON is kept without its solver_ms line (the only
# field that may differ), as FLAGS write it.
#   tests/bench/xc_answers.sh OUTDIR [FLAGS...]     e.g. FLAGS=--track on a build that has it
#   diff -r before/ after/                          (nothing printed: identical)
# env: OPTILINE (default build/optiline), FLIGHTS (default: the peer's flights folder).
# shellcheck source=bench_common.sh source-path=SCRIPTDIR
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"
[ $# -ge 1 ] || { echo "usage: xc_answers.sh OUTDIR [FLAGS...]" >&2; exit 2; }
out="$1"
shift
flights="${FLIGHTS:-$here/../shared/peers/igc-xc-score/flights}"
mkdir -p "$out"
for rules in xcontest ffvl fai fai-cylinders fai-oar fai-oar2 xcleague; do
  for mode in all best; do
    mkdir -p "$out/$rules-$mode"
    for f in "$flights"/*.igc; do
      b=$(basename "$f" .igc)
      extra=()
      [ "$mode" = best ] && extra=(--best-only)
      "$bin" xc "$f" --rules "$rules" "${extra[@]}" "$@" -o "$out/$rules-$mode/$b.json.tmp"
      grep -v '^ "solver_ms": ' "$out/$rules-$mode/$b.json.tmp" >"$out/$rules-$mode/$b.json"
      rm "$out/$rules-$mode/$b.json.tmp"
    done
  done
done
echo "wrote $(find "$out" -name '*.json' | wc -l) score JSONs to $out"
