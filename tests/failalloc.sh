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
# the run, and the run with frames (rounds, frame folders, frames.inc)
bad=0
for args in "" "--frames 2"; do
total=$(PEEL_FAIL_ALLOC=0 "$PEEL" tests/scenes/alloc.scene --out "$T/count" --quiet --threads 1 $args 2>&1 |
        sed -n 's/^allocations: //p')
[ -n "$total" ] || { echo "not ok - the FAILALLOC build does not count allocations"; exit 1; }
n=1
tolerated=0
while [ $n -le "$total" ]; do
  PEEL_FAIL_ALLOC=$n "$PEEL" tests/scenes/alloc.scene --out "$T/out" --quiet --threads 1 $args 2>"$T/err"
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
  echo "ok - each of the $total allocations of a run${args:+ with $args} failed in turn: exit 1, one message, no leak, no output ($tolerated done without)"
else
  echo "not ok - $bad failing allocations handled badly${args:+ (with $args)}"
fi
done
[ $bad -eq 0 ]
