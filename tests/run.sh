#!/bin/sh
# Runs every test: the Criterion unit and behaviour tests, then the
# end-to-end checks of tests/e2e.sh (simulator, golden files, POV-Ray,
# image comparisons) and tests/e2e_frames.sh (--frames: the run's bound,
# stale frames, frames.inc's names). Ends with "N passed, N failed".
B=${B:-build}
# leaks that are the libraries', not peel's (see the file), for SANITIZE=1 builds
# the unit tests read a non-PNG texture through the OpenImageIO plugin
export PEEL_OIIO_PLUGIN="$(pwd)/$B/peel_oiio.so"
export LSAN_OPTIONS=suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0
passed=0
failed=0
out=$(mktemp)
"$B/tests/unit" -j2 >"$out" 2>&1
status=$?
grep -E "^\[(----|FAIL)\]" "$out" | head -80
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

# each end-to-end file prints "ok N - ..." / "not ok N - ..." lines
for script in tests/e2e.sh tests/e2e_frames.sh; do
  e2e=$(mktemp)
  B="$B" sh "$script" >"$e2e" 2>&1
  echo "# $script"
  cat "$e2e"
  ep=$(grep -c "^ok " "$e2e")
  ef=$(grep -c "^not ok " "$e2e")
  passed=$((passed + ep))
  failed=$((failed + ef))
  rm -f "$e2e"
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
