#!/bin/bash
# CTest SearchCompare.GroupsBySeedlessNameAndCarriesACertifiedStopToTheBudget (bench/CMakeLists.txt):
#   search_compare_test.sh PDW SEARCH_COMPARE SOURCE_DIR
# One GA generation (128 bodies) in the quick-free setting, then a copy of it whose checkpoint says
# it stopped on a certified gait, judged with a budget of 512. What it catches: a page that does not
# put runs "x_1" and "x_s2" in one group "x", a certified stop not carried on to the budget, or an
# ordinary stop carried on (a run is compared only on the bodies it evaluated).
set -eu
pdw=$1 judge=$2 src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$pdw" evolve --config "$src/configs/experiments/search_ga_quick-free.yaml" --out "$tmp/x_1" --workers 1 --seed 1 \
  --max-evaluations 128 > /dev/null
grep -q '"stop_reason":"max_evaluations"' "$tmp/x_1/checkpoint.json" || fail "the run did not stop on its budget"
cp -r "$tmp/x_1" "$tmp/x_s2"
sed -i 's/"stop_reason":"max_evaluations"/"stop_reason":"certified"/' "$tmp/x_s2/checkpoint.json"

"$judge" --budget 512 --trace "$tmp/trace.csv" --page "$tmp/page" "$tmp/x_1" "$tmp/x_s2" > "$tmp/runs.csv"

# A trace point every 512 / 64 = 8 bodies: the budget's run to its 128 bodies, the certified one to 512.
[ "$(grep -c "^$tmp/x_1," "$tmp/trace.csv")" = 16 ] || fail "x_1's trace is not its 16 points to 128 bodies"
[ "$(grep -c "^$tmp/x_s2," "$tmp/trace.csv")" = 64 ] || fail "x_s2's trace is not carried on to 512 bodies"
tail -n 1 "$tmp/trace.csv" | grep -q "^$tmp/x_s2,512," || fail "x_s2's trace does not end at the budget"
# The two judged alike (same bodies), in one group of two runs.
[ "$(cut -d, -f2- "$tmp/runs.csv" | sed -n 2,3p | sort -u | wc -l)" = 1 ] || fail "the two rows differ"
grep -q '<td>x (ga, slope evolved)</td><td class="num">2</td>' "$tmp/page/index.html" || fail "no group x of 2 runs"
echo "search_compare: groups and certified stops as expected"
