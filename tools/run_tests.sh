#!/usr/bin/env bash
# Run every test suite of the package (gtest, pytest, rostest) through catkin and gate
# on catkin_test_results: `catkin_make run_tests` itself exits 0 even when tests fail.
# Ends with one line "N passed, N failed" over all suites.
set -uo pipefail
cd "$(dirname "$0")/.."
WS="$(pwd)/.ws"
set +u; source "$WS/devel/setup.bash"; set -u
RESULTS="$WS/build/test_results"
exec 9>"$WS/.build.lock"
flock 9
rm -rf "$RESULTS"
( cd "$WS" && catkin_make -j1 run_tests ) > "$WS/test.log" 2>&1
make_rc=$?
grep -E '^\s*(\[ *(RUN|OK|FAILED|PASSED) *\]|FAILED|PASSED|ERROR|[0-9]+ (passed|failed))' "$WS/test.log" | tail -n 80 || true
catkin_test_results --verbose "$RESULTS" > "$WS/test_results.txt" 2>&1
results_rc=$?
if [ $results_rc -ne 0 ]; then
  cat "$WS/test_results.txt"
fi
"$(dirname "$0")/test_summary.py" "$RESULTS"
summary_rc=$?
if [ $make_rc -ne 0 ]; then
  tail -n 40 "$WS/test.log"
  echo "error: catkin_make run_tests failed (log: $WS/test.log)" >&2
fi
[ $make_rc -eq 0 ] && [ $results_rc -eq 0 ] && [ $summary_rc -eq 0 ]
