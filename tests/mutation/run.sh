#!/usr/bin/env bash
# Mutation check: one-line mutations of central rules (ski, XC, IGC, render, output), each applied
# in a scratch copy of the tree, the affected tests rebuilt and run; every mutation must make a
# test fail ("killed"). The copy is configured without ../shared (OPTILINE_SHARED_DIR points
# nowhere), so the kills come from the default suite alone.
#
# Usage: bash tests/mutation/run.sh [ID...]      (no ID: all; MUTATION_DIR=... for the scratch)
# Exit status: 0 when every mutation was applied and killed, 1 otherwise.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
root=$(pwd)
scratch="${MUTATION_DIR:-${TMPDIR:-/tmp}/optiline-mutation}"
jobs="${MUTATION_JOBS:-2}"

# id # file # perl substitution (applied to the first match only; it must match) # ctest -R
# regex of the tests that guard the rule # build targets # what the mutation breaks ('#'
# separates the fields: the regexes use '|')
mutations=(
  "xc-closing-limit-x2#src/xc/candidate.cpp#s/return (leg_round\(rules, std::max\(type\.closing\.fixed_km)/return 2 * \$1/#^(XcIndependent|All/XcIndependentRules|XcRuleBoundary)\.#xc_independent_test xc_rule_boundary_test#closing limit twice the rule's"
  "xc-fai-bound-lower-legs#src/xc/node_bounds.cpp#s/const double umin = std::min\(\{a0, a1, a2\}\);/const double umin = std::min({m0, m1, m2});/#^(All/XcIndependentRules|XcRuleBoundary)\.#xc_independent_test xc_rule_boundary_test#FAI 28% bound from lower-bound legs (not admissible)"
  "xc-oar-mid-pad-1m#src/xc/node_bounds.cpp#s/std::max\(kMinMidPadKm, mid_offset_per_gap2_ \* gap \* gap\)/kMinMidPadKm/#^(OarMidpointSearch|Latitudes\/OarMidpointBound)\.#xc_node_bounds_test#FAI out-and-return midpoint allowance fixed at 1 m (short at high latitude)"
  "ski-dp-tie-le#src/ski/dp.cpp#s/if \(cand\[k\] < b\.t\)/if (cand[k] <= b.t)/#^(Dp|BruteForce|Optimizer)\.#ski_unit_test#DP predecessor ties to the highest index"
  "igc-rollover-gap-4h#src/xc/igc_parser.cpp#s/gap_s <= 3600/gap_s <= 4 * 3600/#^(IgcBoundary|IgcParser)\.#xc_input_test#midnight-rollover gap 4 h instead of 1 h"
  "igc-spike-110mps#src/xc/igc_parser.hpp#s/kSpikeSpeedMps = 100\.0/kSpikeSpeedMps = 110.0/#^(IgcBoundary|IgcParser)\.#xc_input_test#spike speed 110 m/s instead of 100"
  "xc-no-gap-deduction#src/xc/candidate.cpp#s/gap_km > type\.closing\.free_km \?/false ?/#^(All/XcIndependentRules|XcRuleBoundary)\.#xc_independent_test xc_rule_boundary_test#closing gap never deducted"
  "xc-fai-share-25pct#src/xc/candidate.cpp#s/leg < type\.min_leg_fraction \*/leg < 0.9 * type.min_leg_fraction */#^(All/XcIndependentRules|XcRuleBoundary)\.#xc_independent_test xc_rule_boundary_test#FAI minimum leg share 25.2% instead of 28%"
  "xc-no-leg-rounding#src/xc/candidate.cpp#s/return round_to\(km, r\.leg_decimals\);/(void)r; return km;/#^(All/XcIndependentRules|XcRuleBoundary)\.#xc_independent_test xc_rule_boundary_test#legs not rounded to 0.01 km"
  "geo-sphere-radius#src/geo/earth.hpp#s/kFaiEarthRadiusKm = 6371\.0/kFaiEarthRadiusKm = 6378.0/#^(All/XcIndependentRules|XcRuleBoundary)\.#xc_independent_test xc_rule_boundary_test#FAI sphere radius 6378 km"
  "ski-gravity#src/ski/skier_physics.hpp#s/p\.g_sin_alpha = skier\.g_mps2 \* std::sin\(alpha\);/p.g_sin_alpha = skier.g_mps2 * std::sin(alpha) * 1.001;/#^(Dp|Segment|SegmentModel|BruteForce)\.#ski_unit_test#slope acceleration 0.1% high"
  "core-atomic-keeps-temporary#src/core/atomic_file.cpp#s/(::close\(fd\);\s*)::unlink\(tmp\.c_str\(\)\);/\$1/#^AtomicFile\.#core_test#failed write leaves its temporary"
  "xc-landing-45s#src/xc/flight_detect.cpp#s/kLandingSustainS = 30;/kLandingSustainS = 45;/#^(DetectBoundary|FlightDetect)\.#xc_input_test#landing needs 45 s still instead of 30"
  "xc-moving-3mps#src/xc/flight_detect.cpp#s/kMovingSpeedMps = 4\.0;/kMovingSpeedMps = 3.0;/#^(DetectBoundary|FlightDetect)\.#xc_input_test#moving from 3 m/s ground speed instead of 4"
  "ski-exact-label-limit-ge#src/ski/dp.cpp#s/if \(sol\.labels > opt\.max_labels\)/if (sol.labels >= opt.max_labels)/#^Dp\.#ski_unit_test#exact mode stops at the label limit instead of past it"
  "xc-claim-tolerance-100m#src/xc/claim.hpp#s/kDefaultClaimToleranceM = 50;/kDefaultClaimToleranceM = 100;/#^ClaimTest\.#xc_claim_test#claim on-track tolerance 100 m by default instead of 50"
  "xc-claim-match-2x#src/xc/claim.cpp#s/if \(d <= claim\.tolerance_m\) near/if (d <= 2 * claim.tolerance_m) near/#^ClaimTest\.#xc_claim_test#a claimed point without a time matched to fixes within twice the tolerance"
  "xc-claim-offset-2x#src/xc/claim.cpp#s/if \(offset_m\(c, at\) > claim\.tolerance_m\)/if (offset_m(c, at) > 2 * claim.tolerance_m)/#^ClaimTest\.#xc_claim_test#a timed claimed point accepted up to twice the tolerance from its fix"
  "report-closing-swapped#src/report/html_report.cpp#s/num\(sol\.closing_km, 2\) \+ \" \/ \" \+ num\(sol\.closing_limit_km, 2\)/num(sol.closing_limit_km, 2) + \" \/ \" + num(sol.closing_km, 2)/#^ReportValues\.#report_values_test optiline#closing gap and closing limit swapped in the report's flight types table"
  "cl-eq29-upper-strict#kernels/ski_dp.cl#s/MASK\(c >= upper\)/MASK(c > upper)/#^DpParity\.#cl_dp_test#eq. 29's free-turn threshold strict in the OpenCL kernel only"
  "cl-radius-carve-strict#kernels/ski_dp.cl#s/MASK\(s \* s \* q <= chord2\)/MASK(s * s * q < chord2)/#^DpParity\.#cl_dp_test#the radius rule's carving limit strict in the OpenCL kernel only (a turn exactly at R_min stops the skier)"
  "ski-gate-tolerance-le#src/coach/run_analysis.cpp#s/if \(pole_distance\(g, x_m\) < -kGateToleranceM\)/if (pole_distance(g, x_m) <= -kGateToleranceM)/#^Runs\.#coach_unit_test#a crossing exactly at the gate tolerance missed"
  "render-best-colour#render/cairo/draw.hpp#s/kBest\{0\.80,/kBest{0.60,/#Golden\.#render_golden_test#colour of the best answer on every plate"
)

want=("$@")
selected() {
  [ ${#want[@]} -eq 0 ] && return 0
  local w
  for w in "${want[@]}"; do [ "$w" = "$1" ] && return 0; done
  return 1
}

# The scratch copy keeps its build folder between runs (with ccache, later runs rebuild quickly).
# Every file is written with the current time (tar --touch): copying the tree's own modification
# times let objects built from another version of a file, later than that time, count as up to
# date (a stale scorer.cpp.o once left claim.cpp's references to it undefined).
echo "mutation: copying the tree to $scratch" >&2
mkdir -p "$scratch"
find "$scratch" -mindepth 1 -maxdepth 1 ! -name build -exec rm -rf {} +
git ls-files -co --exclude-standard -z | tar --null -T - -cf - | tar -xf - -C "$scratch" --touch
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S "$scratch" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DOPTILINE_SHARED_DIR="$scratch/no-shared" "${launcher[@]}" >/dev/null || exit 1

all_targets=()
for m in "${mutations[@]}"; do
  IFS='#' read -r id _ _ _ targets _ <<<"$m"
  selected "$id" && all_targets+=($targets)
done
echo "mutation: building ${all_targets[*]}" >&2
cmake --build "$scratch/build" -j"$jobs" --target $(printf '%s\n' "${all_targets[@]}" | sort -u) \
  >"$scratch/build-baseline.log" 2>&1 || { echo "baseline build failed: $scratch/build-baseline.log" >&2; exit 1; }

start_all=$(date +%s)
rows=()
status=0
for m in "${mutations[@]}"; do
  IFS='#' read -r id file sub tests targets what <<<"$m"
  selected "$id" || continue
  t0=$(date +%s)
  f="$scratch/$file"
  cp "$f" "$f.orig"
  # the substitution must match: perl reports how many times it applied
  n=$(MUT="$sub" perl -0777 -i -pe 'BEGIN { $c = 0 } $c += eval "\$_ =~ $ENV{MUT}"; END { print STDERR $c }' "$f" 2>&1 >/dev/null)
  if [ "$n" != "1" ] || cmp -s "$f" "$f.orig"; then
    result="NOT APPLIED (pattern not found)"
    status=1
  elif ! cmake --build "$scratch/build" -j"$jobs" --target $targets >"$scratch/$id.build.log" 2>&1; then
    result="ERROR (does not build: $id.build.log)"
    status=1
  else
    # the guarding tests must pass unmutated (checked in the baseline run below) and fail here
    if ctest --test-dir "$scratch/build" -R "$tests" -j"$jobs" --timeout 600 >"$scratch/$id.test.log" 2>&1; then
      result="SURVIVED"
      status=1
    else
      # ctest's closing list names each failed test once: "  18 - NAME [# GetParam() ...] (Failed)"
      list=$(grep -E '^\s+[0-9]+ - .+ \([A-Za-z ]+\)$' "$scratch/$id.test.log")
      failed=$(grep -c . <<<"$list")
      first=$(head -1 <<<"$list" | sed -E 's/^\s*[0-9]+ - //; s/ .*//')
      result="killed ($failed failing, e.g. $first)"
    fi
  fi
  mv "$f.orig" "$f"
  touch "$f"
  rows+=("| $id | \`$file\` | $what | $result | $(( $(date +%s) - t0 )) s |")
  echo "mutation: $id: $result" >&2
done

# The guarding tests pass on the unmutated tree (else a "kill" would mean nothing).
regex=$(for m in "${mutations[@]}"; do IFS='#' read -r id _ _ tests _ _ <<<"$m"; selected "$id" && echo "$tests"; done | paste -sd'|')
cmake --build "$scratch/build" -j"$jobs" --target $(printf '%s\n' "${all_targets[@]}" | sort -u) >/dev/null 2>&1
if ctest --test-dir "$scratch/build" -R "$regex" -j"$jobs" --timeout 600 >"$scratch/baseline.test.log" 2>&1; then
  baseline="baseline: the guarding tests pass unmutated"
else
  baseline="BASELINE FAILS: see $scratch/baseline.test.log"
  status=1
fi

echo
echo "| mutation | file | what it breaks | result | time |"
echo "|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
echo "$baseline; $(( $(date +%s) - start_all )) s for the mutations and the baseline run (scratch $scratch)"
exit $status
