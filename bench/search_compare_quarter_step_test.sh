#!/bin/bash
# CTest SearchCompare.QuarterStepJudgesAtThreeStepsAsTheRunsCertificate (bench/CMakeLists.txt):
#   search_compare_quarter_step_test.sh PDW SEARCH_COMPARE SOURCE_DIR
# Two runs of one body each in Table I's world (25 degrees, a resting start), every gene fixed at a
# genome file's values, judged with --half-step and with --quarter-step:
# - the paper setting's walker (configs/genomes/paper_walker.json), certified at 1, 0.5 and 0.25 ms:
#   the first walker either way;
# - body 7372 of the Froude-floor run's seed 3 (tests/refine/data), certified at 1 and 0.5 ms, its
#   life at 0.25 ms on no cycle: the first walker with --half-step only.
# What it catches: --quarter-step ignored, taken for --half-step, judged at the wrong step, or
# refusing every body (the same cases as evolution.certify_quarter_step's test in tests/refine).
set -eu
pdw=$1 judge=$2 src=$(cd "$3" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# paper_body NAME GENOME R_INI P_INI THETA_INI: the GA over four copies of the body in the paper's
# world (configs/experiments/search_ga-staged_paper.yaml's), no certificate in the run.
paper_body() {
  cat > "$tmp/$1.yaml" <<YAML
world: {slope_deg: 25}
simulation: {max_time: 20}
fitness: {function: staged}
evolution: {algorithm: ga, population: 4, generations: 1, seed: 1, base_genome: "$2"}
genes:
  r_ini: {fixed: $3}
  p_ini: {fixed: $4}
  theta_ini: {fixed: $5}
  v_ini: {fixed: 0}
  omega_ini: {fixed: 0}
  slope: {fixed: 25}
YAML
  "$pdw" evolve --config "$tmp/$1.yaml" --out "$tmp/$1_1" --workers 1 > /dev/null
}
paper_body walker "$src/configs/genomes/paper_walker.json" -0.6612575921771522 -11.21657048664359 7.096617230169695
paper_body body7372 "$src/tests/refine/data/paper_froude_seed3_body7372.json" -2.0526180614049716 -16.0 5.753570523190259

"$judge" --budget 4 --trace "$tmp/trace1.csv" --half-step --gait walk "$tmp/walker_1" "$tmp/body7372_1" > "$tmp/two.csv"
"$judge" --budget 4 --trace "$tmp/trace2.csv" --quarter-step --gait walk "$tmp/walker_1" "$tmp/body7372_1" > "$tmp/three.csv"

# Column 6 is first_walker: body 0 of the run, or -1.
first_walker() { grep "^$tmp/$2_1," "$tmp/$1.csv" | cut -d, -f6; }
[ "$(first_walker two walker)" = 0 ] || fail "the paper walker is not certified at 1 and 0.5 ms"
[ "$(first_walker two body7372)" = 0 ] || fail "body 7372 is not certified at 1 and 0.5 ms"
[ "$(first_walker three walker)" = 0 ] || fail "the paper walker is not certified at 1, 0.5 and 0.25 ms"
[ "$(first_walker three body7372)" = -1 ] || fail "body 7372 is certified at 0.25 ms"
echo "search_compare --quarter-step: judged as expected"
