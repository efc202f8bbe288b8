#!/usr/bin/env bash
# A season in batch: COUNT generated flights of realistic lengths scored by one `optiline batch
# xc --jobs JOBS` run; prints flights per second, flights per core-second (flights / (user + sys
# CPU time of the batch and its workers)), the peak memory of a worker and the output size. The
# README sizes a whole season on a cluster from these figures.
#   tests/bench/season_bench.sh [COUNT]      (default 10000; env JOBS=2, DISTINCT=500, KEEP=DIR)
# The flights: DISTINCT tracks from `optiline simulate-flight` (1 s fixes; seeded, the same every
# run), course fai / flat / out-and-return / free in 35 / 25 / 15 / 25 %, size log-normal around
# 45 km (10-300 km), as a league's flights spread: most are short local flights, a few long
# cross-countries. Each track is written COUNT / DISTINCT times under another pilot's name, so
# every file differs (its own SHA-256, key and row) and costs what its track costs. KEEP=DIR
# keeps the generated files there for the next run (generation is not what is measured).
# shellcheck source=bench_common.sh source-path=SCRIPTDIR
source "$(dirname "${BASH_SOURCE[0]}")/bench_common.sh"
count="${1:-10000}"
jobs="${JOBS:-2}"
distinct="${DISTINCT:-500}"
if [ -n "${KEEP:-}" ]; then
  work="$KEEP"
  mkdir -p "$work"
else
  new_work
fi
mkdir -p "$work/tracks" "$work/season"
machine_line
python3 - "$distinct" >"$work/plan.txt" <<'PLAN'
import math, random, sys
rng = random.Random(20261223)
for i in range(int(sys.argv[1])):
    kind = rng.choices(["fai", "flat", "oar", "free"], [35, 25, 15, 25])[0]
    size = min(300.0, max(10.0, math.exp(rng.gauss(math.log(45), 0.7))))
    if kind == "oar":
        size /= 2  # the out distance
    print(f"{i:05d} {kind} {size:.1f} {i + 1}")
PLAN
s=$(date +%s.%N)
parallel --will-cite -j"$jobs" --colsep ' ' \
  "[ -s $work/tracks/t{1}.igc ] || $bin simulate-flight --course {2} --size-km {3} --seed {4} -q -o $work/tracks/t{1}.igc" \
  :::: "$work/plan.txt"
python3 - "$work/tracks" "$work/season" "$count" <<'COPIES'
import os, sys
src, dst, count = sys.argv[1], sys.argv[2], int(sys.argv[3])
texts = [open(os.path.join(src, t), 'rb').read() for t in sorted(os.listdir(src))]
for i in range(count):
    path = os.path.join(dst, f"f{i:05d}.igc")
    if os.path.exists(path):
        continue
    head, sep, rest = texts[i % len(texts)].partition(b"\n")
    open(path, 'wb').write(head + sep + b"HFPLTPILOTINCHARGE:Pilot %05d\r\n" % i + rest)
COPIES
e=$(date +%s.%N)
echo "generated $count flights from $distinct simulated tracks in $(awk -v s="$s" -v e="$e" 'BEGIN { printf "%.0f", e - s }') s"
du -sb "$work/season" | awk '{ printf "IGC input: %.1f MB\n", $1 / 1e6 }'
grep -c '^B' "$work"/tracks/*.igc | cut -d: -f2 | sort -n | awk '{ v[NR] = $1; n += $1 } END {
  printf "fixes per track: mean %.0f, median %d, 90th percentile %d, max %d\n", n / NR, v[int(NR / 2) + 1], v[int(NR * 0.9)], v[NR] }'
rm -rf "$work/out"
/usr/bin/time -f "%e %U %S %M" -o "$work/time.txt" \
  "$bin" batch xc "$work/season" -o "$work/out" --jobs "$jobs" --no-timings >"$work/batch.txt" || true
cat "$work/batch.txt"
read -r wall user sys _ <"$work/time.txt"
mem=$(sed -n 's/.*peak worker memory \([0-9.]*\) MiB.*/\1/p' "$work/batch.txt")
echo
echo "| flights | jobs | wall s | CPU s (user+sys) | flights/s | flights per core-second | peak worker MiB |"
echo "|---|---|---|---|---|---|---|"
awk -v n="$count" -v w="$wall" -v u="$user" -v s="$sys" -v j="$jobs" -v m="$mem" 'BEGIN {
  printf "| %d | %d | %.1f | %.1f | %.1f | %.1f | %s |\n", n, j, w, u + s, n / w, n / (u + s), m }'
du -sb "$work/out/flights" | awk -v n="$count" '{ printf "score JSONs and rows: %.1f MB (%.1f KB per flight)\n", $1 / 1e6, $1 / n / 1e3 }'
du -sb "$work/out" | awk '{ printf "whole output folder: %.1f MB\n", $1 / 1e6 }'
echo "load at end: $(load_now)"
