#!/bin/sh
# End-to-end checks of build/peel and the POV-Ray pipeline, in TAP: one
# "ok N - what", "not ok N - what" (and why) or "ok N - what # SKIP why"
# line per check, read by tests/run.sh.
#
#   sh tests/e2e.sh                  every topic, in order
#   sh tests/e2e.sh layers golden    only those topics (tests/e2e/TOPIC.sh)
#   CHECKS='layers_one' sh tests/e2e.sh layers    only those checks (by function name)
#   B=build/san sh tests/e2e.sh      against another build (relative to the checkout)
#   E2E_KEEP=1 sh tests/e2e.sh ...   keep the scratch folder (its name is printed)
#
# Every check runs from the checkout's top folder (this script cd's there,
# wherever it is started from); the library is tests/e2e/lib.sh, a file a
# topic. Golden files and the reference images: tests/golden/, tests/ref/;
# refresh them with `make refresh-references` after a deliberate change.
top=$(cd "$(dirname "$0")/.." && pwd) || exit 1
cd "$top" || exit 1
B=${B:-build}
CHECKS=${CHECKS:-}
T=$(mktemp -d /tmp/peel-e2e.XXXXXX) || exit 1
if [ -n "${E2E_KEEP:-}" ]; then
  echo "# scratch folder: $T"
else
  trap 'rm -rf "$T"' EXIT
fi
trap 'exit 1' INT TERM
. tests/e2e/lib.sh
topics="cli input outputs frames frames_run memory bad units defaults table2 tiling shapes exports flakes layers golden textures runs povray look make install farm"
[ $# -gt 0 ] && topics=$*
for topic in $topics; do
  if [ ! -f "tests/e2e/$topic.sh" ]; then
    echo "not ok $((n + 1)) - no topic '$topic' (tests/e2e/*.sh: $(cd tests/e2e && ls | sed -n 's/\.sh$//p' | grep -vx lib | tr '\n' ' '))"
    n=$((n + 1))
    continue
  fi
  echo "# ---- $topic ----"
  . "tests/e2e/$topic.sh"
done
echo "1..$n"
[ "$skipped" -eq 0 ] || echo "# $skipped skipped"
exit 0
