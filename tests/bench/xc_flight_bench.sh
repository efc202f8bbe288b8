#!/usr/bin/env bash
# One flight per process, as a user runs it: the wall time of `optiline xc F --best-only -o
# F.json` on each of the peer's flights (hyperfine -N, median of RUNS), and of OPTILINE_BEFORE
# beside it on the same flight, one after the other; igc-xc-score 1.8's own solve time for the
# same flight in the same run (its `ms`, XContest rules, --maxtime PEER_MAXTIME ms); then the
# time split (--timings) of the median and the slowest flight, for --best-only and for the
# default (every type proven). Ratios hold within one run; the machine is shared.
#   tests/bench/xc_flight_bench.sh            (env: RUNS=7, MODE_ARGS, PEER=0 skips the peer)
# env: OPTILINE, OPTILINE_BEFORE (an older build to time beside it), FLIGHTS, PEER_MAXTIME.
# shellcheck source=bench_common.sh source-path=SCRIPTDIR
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"
peer_dir="$here/../shared/peers/igc-xc-score"
flights="${FLIGHTS:-$peer_dir/flights}"
runs="${RUNS:-7}"
before="${OPTILINE_BEFORE:-}"
new_work
[ "${PEER:-1}" != 0 ] && bash "$peer_dir/install.sh" >/dev/null

# median wall ms of a command line over $runs runs (hyperfine -N, one warm-up); cpu_ms: the
# mean user + system CPU time of the same runs (what a loaded machine does not inflate)
median_ms() {
  hyperfine -N --warmup 1 --runs "$runs" --export-json "$work/h.json" "$1" >/dev/null 2>&1
  python3 -c "import json; print('%.1f' % (json.load(open('$work/h.json'))['results'][0]['median'] * 1e3))"
}
cpu_ms() {
  python3 -c "import json; r = json.load(open('$work/h.json'))['results'][0]; print('%.1f' % ((r['user'] + r['system']) * 1e3))"
}

machine_line
echo "runs per flight: $runs (median), optiline: $bin${before:+, before: $before}"
echo
echo "| flight | fixes | ours ms | ours CPU ms | ${before:+before ms | before CPU ms | }peer solve ms |"
echo "|---|---|---|---|${before:+---|---|}---|"
: >"$work/rows.tsv"
for f in "$flights"/*.igc; do
  b=$(basename "$f" .igc)
  ours=$(median_ms "$bin xc $f --best-only -o $work/$b.json")
  ours_cpu=$(cpu_ms)
  fixes=$(python3 -c "import json; print(json.load(open('$work/$b.json'))['stats']['fixes'])")
  old=""
  old_cpu=""
  if [ -n "$before" ]; then
    old=$(median_ms "$before xc $f --best-only -o $work/$b.before.json")
    old_cpu=$(cpu_ms)
  fi
  peer=0
  if [ "${PEER:-1}" != 0 ]; then
    peer=$(node "$peer_dir/score.js" "$f" XContest --maxtime="${PEER_MAXTIME:-60000}" 2>/dev/null |
      tail -1 | python3 -c "import json,sys; print(json.load(sys.stdin)['ms'])")
  fi
  echo "| $b | $fixes | $ours | $ours_cpu | ${before:+$old | $old_cpu | }$peer |"
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$b" "$ours" "${old:-0}" "$peer" "$ours_cpu" "${old_cpu:-0}" \
    >>"$work/rows.tsv"
done
echo
python3 - "$work/rows.tsv" "${before:+1}" <<'EOF'
import statistics, sys
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1])]
ours = [float(r[1]) for r in rows]; old = [float(r[2]) for r in rows]; peer = [float(r[3]) for r in rows]
ours_cpu = [float(r[4]) for r in rows]; old_cpu = [float(r[5]) for r in rows]
def line(name, v):
    print(f"{name}: total {sum(v):.0f} ms, median {statistics.median(v):.1f} ms, max {max(v):.1f} ms ({rows[v.index(max(v))][0]})")
line("ours", ours)
line("ours CPU", ours_cpu)
if sys.argv[2:] and sys.argv[2] == '1':
    line("before", old)
    line("before CPU", old_cpu)
if sum(peer) > 0:
    line("peer solve", peer)
    print(f"peer solve total / ours process total: {sum(peer) / sum(ours):.1f}x (CPU: {sum(peer) / sum(ours_cpu):.1f}x)")
EOF
# The median and the slowest flight (by our wall time), split.
read -r med slow < <(python3 -c "
import sys
rows = sorted((float(l.split('\t')[1]), l.split('\t')[0]) for l in open('$work/rows.tsv'))
print(rows[len(rows) // 2][1], rows[-1][1])")
startup=$(median_ms "$bin --version")
echo
echo "start-up and exit, \`optiline --version\`: $startup ms (median of $runs)"
for mode in "--best-only" ""; do
  for b in "$med" "$slow"; do
    echo
    echo "split, $b ${mode:-(default: every type proven)}, median of $runs runs of --timings:"
    for _ in $(seq "$runs"); do
      "$bin" xc "$flights/$b.igc" $mode --timings -o "$work/t.json" 2>&1 >/dev/null | grep '^timings'
    done | python3 -c "
import re, statistics, sys
runs = [dict((k.strip(), float(v)) for k, v in re.findall(r'([a-z ]+) ([0-9.]+)', l.split(':', 1)[1])) for l in sys.stdin]
print('  ' + ', '.join('%s %.2f' % (k, statistics.median(r[k] for r in runs)) for k in runs[0]))"
    echo "  process wall: $(median_ms "$bin xc $flights/$b.igc $mode -o $work/t.json") ms"
  done
done
echo "load at end: $(load_now)"
