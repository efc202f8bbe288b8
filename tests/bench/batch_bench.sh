#!/usr/bin/env bash
# Batch figures (README "Batch work and clusters: figures"), all measured in one run so that
# ratios hold on a shared machine: flights per second of `optiline batch xc --jobs 1|2`, of one
# `optiline xc` process per file (serially and with GNU parallel -j2), and of igc-xc-score with
# GNU parallel on both cores (every optiline run proves only the best score, as batch does
# without --reports or --all-types and as the peer reports it); the peak memory of a batch
# worker; `optiline --version` start-up (hyperfine, LD_DEBUG=statistics) of this build and of
# OPTILINE_BEFORE; a 100-variant sweep.
#   tests/bench/batch_bench.sh [COPIES]      (default 6: the peer's 33 flights x 6 = 198 files)
# env: OPTILINE (default build/optiline), OPTILINE_BEFORE (an executable to compare start-up
# with), RULES (default xcontest), PEER=0 skips the peer (installed by its install.sh).
# shellcheck source=bench_common.sh source-path=SCRIPTDIR
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"
peer_dir="$here/../shared/peers/igc-xc-score"
copies="${1:-6}"
rules="${RULES:-xcontest}"
[ -d "$peer_dir/flights" ] || { echo "needs $peer_dir/flights" >&2; exit 2; }
new_work
mkdir -p "$work/season" "$work/loop" "$work/ploop"
for c in $(seq "$copies"); do
  for f in "$peer_dir"/flights/*.igc; do cp "$f" "$work/season/$(basename "$f" .igc)-$c.igc"; done
done
n=$(ls "$work/season" | wc -l)
now() { date +%s.%N; }
rate() { awk -v n="$1" -v s="$2" -v e="$3" 'BEGIN { printf "%.2f", n / (e - s) }'; }
secs() { awk -v s="$1" -v e="$2" 'BEGIN { printf "%.1f", e - s }'; }
machine_line
echo "files: $n (the peer's $(ls "$peer_dir"/flights/*.igc | wc -l) flights x $copies), rules $rules"
echo
echo "| what | files | wall s | flights/s |"
echo "|---|---|---|---|"
for jobs in 1 2; do
  s=$(now)
  line=$("$bin" batch xc "$work/season" -o "$work/batch$jobs" --rules "$rules" --jobs "$jobs" --force)
  e=$(now)
  echo "| optiline batch xc --jobs $jobs | $n | $(secs "$s" "$e") | $(rate "$n" "$s" "$e") |"
  mem[$jobs]=$(sed -n 's/.*peak worker memory \([0-9.]*\) MiB.*/\1/p' <<<"$line")
done
s=$(now)
for f in "$work"/season/*.igc; do
  "$bin" xc "$f" --rules "$rules" --best-only -o "$work/loop/$(basename "$f").json"
done
e=$(now)
echo "| one optiline xc per file, serial loop | $n | $(secs "$s" "$e") | $(rate "$n" "$s" "$e") |"
s=$(now)
ls "$work"/season/*.igc | parallel --will-cite -j2 "$bin" xc {} --rules "$rules" --best-only -o "$work/ploop/{/}.json"
e=$(now)
echo "| one optiline xc per file, GNU parallel -j2 | $n | $(secs "$s" "$e") | $(rate "$n" "$s" "$e") |"
if [ "${PEER:-1}" != 0 ]; then
  bash "$peer_dir/install.sh" >/dev/null
  peer_rules=XContest
  case "$rules" in ffvl) peer_rules=FFVL ;; fai) peer_rules=FAI ;; xcleague) peer_rules=XCLeague ;; esac
  # One copy of each flight: the peer takes seconds per flight; the mix is the same.
  s=$(now)
  ls "$peer_dir"/flights/*.igc | parallel --will-cite -j2 node "$peer_dir/score.js" {} "$peer_rules" \
    >"$work/peer.jsonl"
  e=$(now)
  m=$(ls "$peer_dir"/flights/*.igc | wc -l)
  echo "| igc-xc-score 1.8.0, GNU parallel -j2 | $m | $(secs "$s" "$e") | $(rate "$m" "$s" "$e") |"
fi
echo
echo "peak memory of a batch worker: ${mem[1]} MiB (--jobs 1), ${mem[2]} MiB (--jobs 2)"
echo
echo "start-up, optiline --version (hyperfine -N, 100 runs):"
for b in "$bin" ${OPTILINE_BEFORE:+"$OPTILINE_BEFORE"}; do
  hyperfine -N --warmup 5 --runs 100 --export-json "$work/h.json" "$b --version" >/dev/null 2>&1
  mean=$(python3 -c "import json; r=json.load(open('$work/h.json'))['results'][0]; print('%.1f ms +- %.1f (min %.1f)' % (r['mean']*1e3, r['stddev']*1e3, r['min']*1e3))")
  libs=$(ldd "$b" | wc -l)
  stats=$(LD_DEBUG=statistics "$b" --version 2>&1 >/dev/null | sed -n 's/.*total startup time in dynamic loader: *\(.*\)/\1/p' | head -1)
  relocs=$(LD_DEBUG=statistics "$b" --version 2>&1 >/dev/null | sed -n 's/.*number of relocations: *\([0-9]*\).*/\1/p' | head -1)
  echo "  $b: $mean; $libs shared libraries; dynamic loader $stats, $relocs relocations"
done
echo
s=$(now)
"$bin" ski embedded:gs-symmetric --backend serial --sweep 'gates/3/x=-7.4:2.5:0.1' \
  -o "$work/sweep.json" --sweep-plate "$work/sweep.png" >"$work/sweep.txt"
e=$(now)
variants=$(($(wc -l <"$work/sweep.txt") - 1))
echo "sweep of $variants variants (gs-symmetric, gates/3/x, serial backend, $(nproc) workers): $(secs "$s" "$e") s"
echo "load at end: $(load_now)"
