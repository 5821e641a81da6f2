#!/bin/sh
# Runs every test: the Criterion unit and behaviour tests, then the
# end-to-end checks of tests/e2e.sh (simulator, golden files, POV-Ray,
# image comparisons; TAP, one topic a file under tests/e2e/). Runs from the
# checkout's top folder, wherever it is started; B (the build folder) is
# relative to it. Ends with "N passed, N failed", after "N skipped" when
# some end-to-end checks could not run here (a skip is not a pass).
cd "$(dirname "$0")/.." || exit 1
B=${B:-build}
case "$B" in /*) build=$B ;; *) build=$(pwd)/$B ;; esac
# leaks that are the libraries', not peel's (see the file), for SANITIZE=1 builds
# the unit tests read a non-PNG texture through the OpenImageIO plugin
export PEEL_OIIO_PLUGIN="$build/peel_oiio.so"
export LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0"
passed=0
failed=0
out=$(mktemp)
failures=$(mktemp)
"$B/tests/unit" -j2 >"$out" 2>&1
status=$?
grep -E "^\[(----|FAIL)\]" "$out" | head -80
grep -E "^\[FAIL\]" "$out" | head -20 >>"$failures"
line=$(grep "Synthesis:" "$out" | tail -1)
echo "unit: ${line:-no summary (status $status)}"
p=$(echo "$line" | sed -n 's/.*Passing: \([0-9]*\).*/\1/p')
f=$(echo "$line" | sed -n 's/.*Failing: \([0-9]*\).*/\1/p')
c=$(echo "$line" | sed -n 's/.*Crashing: \([0-9]*\).*/\1/p')
passed=$((passed + ${p:-0}))
failed=$((failed + ${f:-0} + ${c:-0}))
if [ -z "$line" ]; then
  cat "$out" | tail -20
  failed=$((failed + 1))
fi
rm -f "$out"

e2e=$(mktemp)
B="$B" sh tests/e2e.sh >"$e2e" 2>&1
status=$?
cat "$e2e"
es=$(grep -c "^ok .*# SKIP" "$e2e")
ep=$(($(grep -c "^ok " "$e2e") - es))
ef=$(grep -c "^not ok " "$e2e")
# the plan (1..N, the last line but the skip count) says the driver got to
# its end, and that every check printed its line
plan=$(sed -n 's/^1\.\.\([0-9]*\)$/\1/p' "$e2e")
if [ "$status" -ne 0 ] || [ -z "$plan" ] || [ "$plan" -ne $((ep + es + ef)) ]; then
  echo "e2e: tests/e2e.sh stopped early (status $status, plan ${plan:-none}, $((ep + es + ef)) checks)"
  ef=$((ef + 1))
fi
grep "^not ok " "$e2e" >>"$failures"
passed=$((passed + ep))
failed=$((failed + ef))
rm -f "$e2e"
# the failures again at the end, where a log's tail shows them
if [ -s "$failures" ]; then
  echo "failed:"
  sed 's/^/  /' "$failures"
fi
rm -f "$failures"
[ "$es" -eq 0 ] || echo "$es skipped"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
