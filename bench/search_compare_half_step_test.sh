#!/bin/bash
# CTest SearchCompare.HalfStepJudgesAtBothStepsAsTheRunsCertificate (bench/CMakeLists.txt):
#   search_compare_half_step_test.sh PDW SEARCH_COMPARE SOURCE_DIR
# Two runs of one body each (every gene fixed at a genome file's values, so a run's first walker is
# that body or nobody), judged with and without --half-step:
# - the reference walker (configs/genomes/reference.json), certified at 1 and 0.5 ms: the first
#   walker either way;
# - the quick job's seed-4 body 17403 (tests/refine/data), certified at 1 ms, a life of 11 class
#   steps at 0.5 ms: the first walker only without --half-step.
# What it catches: --half-step ignored, judged at the run's own step, or refusing every body; and
# --gait ignored, judging the other gait, or taking an unknown one. Then --workers: a run whose
# first candidates are 17403, the reference walker and 17403 again, judged with --half-step on one
# thread and on three (all three analysed at once): the same bytes, first walker the reference at id
# 1 and two bodies analysed; catches a chunk's candidates taken out of id order, or counted whole,
# and a bad --workers accepted.
set -eu
pdw=$1 judge=$2 src=$(cd "$3" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# one_body_config NAME GENOME MAX_TIME R_INI P_INI THETA_INI V_INI OMEGA_INI: the body's own world
# (configs/reference.yaml's and configs/quick.yaml's are alike but for the timer), the GA over four
# copies of it, no certificate in the run.
one_body_config() {
  cat > "$tmp/$1.yaml" <<YAML
world: {slope_deg: 5, feet: true}
simulation: {max_time: $3}
body: {arm_length_fraction: 0.5}
fitness: {function: staged}
evolution: {algorithm: ga, population: 4, generations: 1, seed: 1, base_genome: "$2"}
genes:
  r_ini: {fixed: $4}
  p_ini: {fixed: $5}
  theta_ini: {fixed: $6}
  v_ini: {fixed: $7}
  omega_ini: {fixed: $8}
  slope: {fixed: 5}
YAML
  "$pdw" evolve --config "$tmp/$1.yaml" --out "$tmp/$1_1" --workers 1 > /dev/null
}
one_body_config reference "$src/configs/genomes/reference.json" 30 \
  4.0 5.061797813153447 8.111561927764775 0.15426963809986527 -65.53700690621952
one_body_config body17403 "$src/tests/refine/data/quick_seed4_body17403.json" 20 \
  -1.3090342717674615 -20.0 20.078970791224528 0.7059707136467896 -120.0

"$judge" --budget 4 --trace "$tmp/trace1.csv" "$tmp/reference_1" "$tmp/body17403_1" > "$tmp/one_step.csv"
"$judge" --budget 4 --trace "$tmp/trace2.csv" --half-step "$tmp/reference_1" "$tmp/body17403_1" > "$tmp/both.csv"

# Column 6 is first_walker: body 0 of the run, or -1.
first_walker() { grep "^$tmp/$2_1," "$tmp/$1.csv" | cut -d, -f6; }
[ "$(first_walker one_step reference)" = 0 ] || fail "the reference walker is not certified at 1 ms"
[ "$(first_walker one_step body17403)" = 0 ] || fail "body 17403 is not certified at 1 ms"
[ "$(first_walker both reference)" = 0 ] || fail "the reference walker is not certified at both steps"
[ "$(first_walker both body17403)" = -1 ] || fail "body 17403 is certified at both steps"

# --gait: only that gait is judged; the other's columns stay -1 and nothing of it is analysed
# (column 14, analysed). An unknown gait is bad usage.
"$judge" --budget 4 --trace "$tmp/trace3.csv" --gait run "$tmp/reference_1" > "$tmp/runners.csv"
[ "$(first_walker runners reference)" = -1 ] || fail "--gait run judged a walker"
[ "$(grep "^$tmp/reference_1," "$tmp/runners.csv" | cut -d, -f14)" = 0 ] || fail "--gait run analysed a walker"
"$judge" --budget 4 --trace "$tmp/trace4.csv" --gait walk "$tmp/reference_1" > "$tmp/walkers.csv"
[ "$(first_walker walkers reference)" = 0 ] || fail "--gait walk did not judge the walker"
rc=0; "$judge" --budget 4 --trace "$tmp/trace5.csv" --gait hop "$tmp/reference_1" > /dev/null 2>&1 || rc=$?
[ "$rc" = 2 ] || fail "--gait hop is not refused with exit code 2 (got $rc)"

# The merged run: body 17403's run's config (20 s) with every gene but the slope (5 degrees in both)
# free, so that each row's own genes are simulated; its rows 0 of body 17403, 1 of the reference
# walker and 2 of body 17403 again, none marked reused.
merged="$tmp/merged_1"
mkdir "$merged"
cp "$tmp/body17403_1/generations.csv" "$merged/"
sed -e '/^  slope:/!s/fixed: [^}]*}/evolve: true}/' "$tmp/body17403_1/config.yaml" > "$merged/config.yaml"
awk -F, -v OFS=, -v ref="$tmp/reference_1/individuals.csv" '
  NR == 1 { for (c = 1; c <= NF; ++c) { if ($c == "id") id = c; if ($c == "reused") re = c }
            print; getline r < ref; getline r < ref; next }
  NR == 2 { row = $0 }
  END { n = split(row, a, ","); split(r, b, ",")
        a[re] = 0; b[re] = 0
        for (k = 0; k < 3; ++k) {
          for (c = 1; c <= n; ++c) f[c] = (k == 1 ? b[c] : a[c])
          f[id] = k; out = f[1]; for (c = 2; c <= n; ++c) out = out OFS f[c]; print out } }
' "$tmp/body17403_1/individuals.csv" > "$merged/individuals.csv"
"$judge" --budget 3 --trace "$tmp/trace6.csv" --half-step --workers 1 "$merged" > "$tmp/w1.csv"
"$judge" --budget 3 --trace "$tmp/trace7.csv" --half-step --workers 3 "$merged" > "$tmp/w3.csv"
cmp -s "$tmp/w1.csv" "$tmp/w3.csv" || fail "--workers 3 wrote another runs.csv than --workers 1"
cmp -s "$tmp/trace6.csv" "$tmp/trace7.csv" || fail "--workers 3 wrote another trace than --workers 1"
row=$(grep "^$merged," "$tmp/w3.csv")
[ "$(echo "$row" | cut -d, -f6)" = 1 ] || fail "the merged run's first walker is not the reference walker at id 1: $row"
[ "$(echo "$row" | cut -d, -f14)" = 2 ] || fail "the merged run did not analyse exactly two bodies: $row"
rc=0; "$judge" --budget 3 --trace "$tmp/trace8.csv" --workers 0 "$merged" > /dev/null 2>&1 || rc=$?
[ "$rc" = 2 ] || fail "--workers 0 is not refused with exit code 2 (got $rc)"
echo "search_compare --half-step, --gait and --workers: judged as expected"
