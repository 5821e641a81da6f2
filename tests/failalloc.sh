#!/bin/sh
# The allocation-failure test, in the spirit of SQLite's: run a small scene
# with the n-th allocation of peel's own code failing, for n = 1, 2, ...
# until a run succeeds. Each failing run must exit 1 with one message, leak
# nothing (AddressSanitizer's leak check) and leave no output behind.
# Needs the build of `make FAILALLOC=1` (build/failalloc/peel).
PEEL=${PEEL:-build/failalloc/peel}
T=$(mktemp -d /tmp/peel-failalloc.XXXXXX)
trap 'rm -rf "$T"' EXIT
export LSAN_OPTIONS=suppressions=tests/lsan.supp:print_suppressions=0
export ASAN_OPTIONS=detect_leaks=1
# the run, the run with frames (rounds, frame folders, frames.inc), the
# run with every export (OBJ, the raster, the maps), and a scene of flakes
# and layers (with its frames: each frame simulates the layer below again),
# and the shapes laid out as charts (a mesh from its OBJ, a box, a sphere),
# and rough paths with the jag (the stations cut and moved onto them)
bad=0
for run in "alloc|" "alloc|--frames 2" "alloc|--export all" "alloc_layers|--export state" "alloc_layers|--frames 2" "alloc_shapes|--export obj" \
           "alloc|--set rough.amplitude=0.002 --set rough.jag=0.002"; do
scene=tests/scenes/${run%%|*}.scene
args=${run#*|}
total=$(PEEL_FAIL_ALLOC=0 "$PEEL" "$scene" --out "$T/count" --quiet --threads 1 $args 2>&1 |
        sed -n 's/^allocations: //p')
[ -n "$total" ] || { echo "not ok - the FAILALLOC build does not count allocations"; exit 1; }
n=1
tolerated=0
while [ $n -le "$total" ]; do
  PEEL_FAIL_ALLOC=$n "$PEEL" "$scene" --out "$T/out" --quiet --threads 1 $args 2>"$T/err"
  status=$?
  if [ $status -eq 0 ]; then
    # a failure peel can do without (an optional smoothing): still no leak
    if grep -q "Sanitizer" "$T/err"; then
      echo "not ok - allocation $n: success, but"
      head -20 "$T/err" | sed 's/^/    /'
      bad=$((bad + 1))
    fi
    tolerated=$((tolerated + 1))
    rm -rf "$T/out"
    n=$((n + 1))
    continue
  fi
  lines=$(wc -l < "$T/err")
  if [ $status -ne 1 ] || [ "$lines" -ne 1 ] || grep -q "Sanitizer" "$T/err" || ! grep -q "^peel: " "$T/err"; then
    echo "not ok - allocation $n: exit $status"
    head -20 "$T/err" | sed 's/^/    /'
    bad=$((bad + 1))
    [ $bad -ge 5 ] && break
  elif [ -d "$T/out" ] && [ -n "$(ls -A "$T/out")" ]; then
    echo "not ok - allocation $n: left $(ls -A "$T/out" | tr '\n' ' ')"
    bad=$((bad + 1))
  fi
  rm -rf "$T/out"
  n=$((n + 1))
done
if [ $bad -eq 0 ]; then
  echo "ok - each of the $total allocations of a run of $(basename "$scene")${args:+ with $args} failed in turn: exit 1, one message, no leak, no output ($tolerated done without)"
else
  echo "not ok - $bad failing allocations handled badly ($(basename "$scene")${args:+ with $args})"
fi
done
# every rename of the commit failing in turn (as the system refuses one:
# a file of another user in a sticky folder): exit 1, naming the output,
# and the earlier outputs as they were, byte for byte, nothing left over
"$PEEL" tests/scenes/alloc.scene --out "$T/rn" --quiet --threads 1 2>/dev/null
cp -r "$T/rn" "$T/rn.before"
outputs=$(ls "$T/rn.before" | wc -l)
rbad=0
n=1
while [ $n -le "$outputs" ]; do
  PEEL_FAIL_RENAME=$n "$PEEL" tests/scenes/alloc.scene --out "$T/rn" --quiet --threads 1 --seed 5 2>"$T/err"
  status=$?
  if [ $status -ne 1 ] || ! grep -q 'cannot rename into place' "$T/err" || grep -q "Sanitizer" "$T/err"; then
    echo "not ok - rename $n: exit $status"; head -5 "$T/err" | sed 's/^/    /'; rbad=$((rbad + 1))
  elif ! diff -r "$T/rn" "$T/rn.before" > /dev/null || [ -n "$(ls -A "$T/rn" | grep '^\.')" ]; then
    echo "not ok - rename $n: the earlier outputs changed or something was left:"
    diff -r "$T/rn" "$T/rn.before" | head -5 | sed 's/^/    /'; ls -A "$T/rn" | grep '^\.' | sed 's/^/    /'
    rbad=$((rbad + 1))
  fi
  n=$((n + 1))
done
if PEEL_FAIL_RENAME=$((outputs + 1)) "$PEEL" tests/scenes/alloc.scene --out "$T/rn" --quiet --threads 1 --seed 5 2>/dev/null &&
   ! diff -r "$T/rn" "$T/rn.before" > /dev/null && [ $rbad -eq 0 ]; then
  echo "ok - each of the $outputs renames of a commit failed in turn: exit 1, the earlier outputs kept byte for byte"
else
  echo "not ok - $rbad failing renames handled badly (or the last run did not replace the outputs)"
  rbad=$((rbad + 1))
fi
# the same for a commit that also removes an earlier run's frames (stale:
# the run has none): each rename failing in turn, the stale frames' moves
# aside first, leaves the folder as it was, frames and all
"$PEEL" tests/scenes/alloc.scene --out "$T/rs" --quiet --threads 1 --frames 2 2>/dev/null
cp -r "$T/rs" "$T/rs.before"
sbad=0
n=1
status=1
while [ $n -le 200 ]; do
  PEEL_FAIL_RENAME=$n "$PEEL" tests/scenes/alloc.scene --out "$T/rs" --quiet --threads 1 --seed 5 2>"$T/err"
  status=$?
  [ $status -eq 0 ] && break
  if [ $status -ne 1 ] || ! grep -q -e 'cannot rename into place' -e 'cannot remove' "$T/err" || grep -q "Sanitizer" "$T/err"; then
    echo "not ok - rename $n with stale frames: exit $status"; head -5 "$T/err" | sed 's/^/    /'; sbad=$((sbad + 1))
  elif ! diff -r "$T/rs" "$T/rs.before" > /dev/null || [ -n "$(find "$T/rs" -name '.tmp-*')" ]; then
    echo "not ok - rename $n with stale frames: the folder changed or something was left:"
    diff -r "$T/rs" "$T/rs.before" | head -5 | sed 's/^/    /'; find "$T/rs" -name '.tmp-*' | sed 's/^/    /'
    sbad=$((sbad + 1))
  fi
  [ $sbad -ge 5 ] && break
  n=$((n + 1))
done
if [ $status -eq 0 ] && [ $sbad -eq 0 ] && [ $n -gt 8 ] && [ ! -e "$T/rs/frames" ] && [ ! -e "$T/rs/frames.inc" ]; then
  echo "ok - each of the $((n - 1)) renames of a commit removing stale frames failed in turn: exit 1, the folder kept, frames and all"
else
  echo "not ok - $sbad failing renames with stale frames handled badly (or the last run did not remove them: exit $status, $n)"
  sbad=$((sbad + 1))
fi
# and every allocation of that run failing in turn (the stale files'
# list among them): exit 1, one message, no leak, the folder as it was
total=$(cp -r "$T/rs.before" "$T/ra" && PEEL_FAIL_ALLOC=0 "$PEEL" tests/scenes/alloc.scene --out "$T/ra" --quiet --threads 1 2>&1 |
        sed -n 's/^allocations: //p')
abad=0
n=1
while [ $n -le "${total:-0}" ]; do
  rm -rf "$T/ra" && cp -r "$T/rs.before" "$T/ra"
  PEEL_FAIL_ALLOC=$n "$PEEL" tests/scenes/alloc.scene --out "$T/ra" --quiet --threads 1 2>"$T/err"
  status=$?
  if grep -q "Sanitizer" "$T/err" || { [ $status -ne 0 ] && { [ $status -ne 1 ] || [ "$(wc -l < "$T/err")" -ne 1 ]; }; }; then
    echo "not ok - allocation $n with stale frames: exit $status"; head -10 "$T/err" | sed 's/^/    /'; abad=$((abad + 1))
  elif [ $status -ne 0 ] && ! diff -r "$T/ra" "$T/rs.before" > /dev/null; then
    echo "not ok - allocation $n with stale frames: the folder changed"; diff -r "$T/ra" "$T/rs.before" | head -5 | sed 's/^/    /'
    abad=$((abad + 1))
  fi
  [ $abad -ge 5 ] && break
  n=$((n + 1))
done
if [ -n "$total" ] && [ $abad -eq 0 ]; then
  echo "ok - each of the $total allocations of a run removing stale frames failed in turn: exit 1, one message, no leak, the folder kept"
else
  echo "not ok - $abad failing allocations with stale frames handled badly"
  abad=$((abad + 1))
fi
[ $bad -eq 0 ] && [ $rbad -eq 0 ] && [ $sbad -eq 0 ] && [ $abad -eq 0 ]
