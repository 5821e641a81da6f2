#!/bin/sh
# The pictures of `make figures HOSTS=FILE` (and `make farm-pictures`)
# rendered on a render farm, one a job (tools/farm.sh): each host runs
# tools/render.sh on a picture as `make NAME.png` runs it here, with the
# same options, and its PNG comes back to NAME.png.
#
#   HOSTS=FILE WIDTH=N HEIGHT=N QUALITY=draft|final sh tools/figures.sh QUEUE
#     QUEUE/jobs   one picture a line, "NAME SIMDIR" (the sub-make of
#                  farm-pictures writes it): povray/NAME.pov,
#                  build/render/NAME.settings.inc, the simulation in SIMDIR
#
# Every host needs povray and oiiotool (render.sh's) and rsync. Nothing is
# left at NAME.png unless that picture rendered; a picture that failed is
# told as make tells it (the first error, a hint, the logs).
set -eu
: "${HOSTS:?}" "${WIDTH:?}" "${HEIGHT:?}" "${QUALITY:?}"
queue=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/povlog.sh"
. "$here/farm.sh"
[ -s "$queue/jobs" ] || { rm -rf "$queue"; echo "peel: every picture is up to date"; exit 0; }
farm_need
mkdir -p "$queue/stage/common" "$queue/stage/pics"
stage=$(cd "$queue/stage" && pwd)
cleanup() { rm -rf "$queue"; }
trap cleanup EXIT
trap 'exit 130' INT TERM HUP
# what every job needs (the checkout's POV-Ray side and the renderer), and
# each picture's own: its simulation and settings header
cp -R povray "$stage/common/povray" && cp "$here/render.sh" "$here/povlog.sh" "$stage/common/" || exit 1
: > "$stage/jobs"
while read -r name sim; do
  mkdir -p "$stage/pics/$name"
  cp "build/render/$name.settings.inc" "$stage/pics/$name/settings.inc" &&
    farm_link "$sim" "$stage/pics/$name/sim" || exit 1
  echo "$name" >> "$stage/jobs"
done < "$queue/jobs"
# the command the %.png rule runs, for one picture, in common/
{
  echo '# one picture (tools/figures.sh), run in common/: sh job.sh NAME'
  echo 'o=../out/$1; p=../pics/$1; mkdir -p "$o"'
  echo "sh render.sh -W $WIDTH -H $HEIGHT -q $QUALITY -L povray -L \"\$p/sim\" -I \"\$p/settings.inc\"" \
    '-l "$o/log" "povray/$1.pov" "$o/image.png" > /dev/null'
} > "$stage/common/job.sh"
n=$(wc -l < "$stage/jobs")
echo "povray: rendering $n pictures ($WIDTH x $HEIGHT, $QUALITY) on the hosts of $HOSTS"
# a picture's logs where make keeps them
kept_log() { echo "build/render/$name.log"; }
farm_run 'pics/{}' || true # (what failed: the pictures that did not come back)
failed=
for name in $(cat "$stage/jobs"); do
  if farm_check "povray/$name.pov" "$name"; then
    mv -f "$stage/out/$name/image.png" "$name.png"
    cp "$stage/out/$name/log" "build/render/$name.log"
    echo "povray: $name.png (on the farm)"
  else
    failed=1
  fi
done
povlog_warn peel "$stage/out/"*/log
[ -z "$failed" ] || exit 1
