#!/bin/sh
# Renders the frames of a simulation made with `build/peel --frames N` and
# joins them: `make NAME.mp4`, `make NAME.gif` and `make NAME_aging.png` run
# it (the variables below come from the Makefile, checked there).
#
#   POV      the scene to render (povray/NAME.pov); it includes
#            Peel_Inc("NAME"), which is frames.inc when Peel_Animate is set
#   SIM      the simulation folder holding frames.inc and frames/
#   FRAMES   how many frames (the simulation's)
#   OUT      what to make: a .mp4, a .gif or a .png (the frames side by side)
#   FPS      frames a second of the video
#   WIDTH, HEIGHT, POVQ, SETTINGS   the picture's size, quality options and
#            settings header, as for NAME.png
#   WORK, POVRAY   where the frames are rendered (default build/render) and
#            peel.inc's folder (default povray), for peel-film (tools/film.sh)
#   LOG      where POV-Ray's whole logs are kept when it fails (default: a
#            new file under $TMPDIR or /tmp, named then)
#   HOSTS    a render farm: GNU parallel's --sshloginfile, one frame a job
#            on the hosts it names (tools/farm.sh); unset, the local cores
# Its arguments, if any, go to POV-Ray (peel-film's -L and -D).
#
# Two POV-Ray processes render half the frames each, one thread each, so
# that both cores work and every frame's bytes are the same from run to run
# (POV-Ray stamps no date once the attributes are stripped). Nothing is left
# at OUT unless everything worked: an interrupted run leaves no partial
# video. POV-Ray's warnings are shown once; when it fails, its first error
# with its file and line, a hint, and where the whole logs are
# (tools/povlog.sh).
set -eu
: "${POV:?}" "${SIM:?}" "${FRAMES:?}" "${OUT:?}" "${FPS:=12}" "${WIDTH:?}" "${HEIGHT:?}" "${SETTINGS:?}"
POVQ=${POVQ:-}
name=$(basename "$OUT")
work=${WORK:-build/render}/anim.$$
mkdir -p "$work"
# on any exit: stop the renders, wait until they are gone, then remove
# their frames (a POV-Ray still writing would leave the folder behind)
cleanup() {
  for p in $(jobs -p); do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

here=$(cd "$(dirname "$0")" && pwd)
. "$here/povlog.sh"
# where the whole logs are kept when POV-Ray fails
kept_log() { if [ -n "${LOG:-}" ]; then echo "$LOG"; else mktemp "${TMPDIR:-/tmp}/peel-film.XXXXXX.log" 2>/dev/null || true; fi; }

render() { # first last [POV-Ray's arguments] (exec: the background job is
           # POV-Ray itself, so that cleanup's wait outlasts it)
  f=$1 l=$2
  shift 2
  exec povray -D +I"$POV" +O"$work/f.png" +W"$WIDTH" +H"$HEIGHT" $POVQ +WT1 +FN16 \
    +L"${POVRAY:-povray}" +L"$SIM" +HI"$SETTINGS" Declare=Peel_Animate=1 \
    +KFI1 +KFF"$FRAMES" +KI0 +KF1 +SF"$f" +EF"$l" "$@" >"$work/log.$f" 2>&1
}
# the frames here: two POV-Ray processes, half the frames each, with a
# progress line on a terminal
render_here() {
  half=$(( (FRAMES + 1) / 2 ))
  echo "povray: rendering $FRAMES frames of $POV ($WIDTH x $HEIGHT) for $name, two at a time"
  (render 1 "$half" "$@") & a=$!
  if [ "$half" -lt "$FRAMES" ]; then (render $((half + 1)) "$FRAMES" "$@") & b=$!; else b=; fi
  tty=; [ -t 1 ] && tty=1
  while kill -0 $a 2>/dev/null || { [ -n "$b" ] && kill -0 $b 2>/dev/null; }; do
    done_n=$(ls "$work" | grep -c '^f.*\.png$' || true)
    if [ -n "$tty" ]; then printf '\rpovray: %s/%s frames   ' "$done_n" "$FRAMES"; fi
    sleep 1
  done
  [ -n "$tty" ] && printf '\r\033[K'
  ok=1
  wait $a || ok=
  if [ -n "$b" ]; then wait $b || ok=; fi
  if [ -z "$ok" ]; then
    povlog_fail peel "$POV" "$(kept_log)" "$work"/log.*
    exit 1
  fi
  povlog_warn peel "$work"/log.*
}
if [ -n "${HOSTS:-}" ]; then
  # a render farm: every frame a job on the hosts, its PNG brought back as
  # $work/fNNNN.png (tools/farm.sh)
  echo "povray: rendering $FRAMES frames of $POV ($WIDTH x $HEIGHT) for $name on the hosts of $HOSTS"
  . "$here/farm.sh"
  farm_film "$@" || exit 1
else
  render_here "$@"
fi
# frames in order, their attributes (the render date) stripped
k=0
for f in $(ls "$work" | grep '^f.*\.png$' | sort); do
  k=$((k + 1))
  oiiotool "$work/$f" --eraseattrib ".*" --nosoftwareattrib -d uint8 -o "$(printf '%s/%04d.png' "$work" $k)"
done
[ "$k" -eq "$FRAMES" ] || { echo "peel: POV-Ray wrote $k frames, not $FRAMES" >&2; exit 1; }
tmp="$work/out.${OUT##*.}"
case "$OUT" in
  *.mp4)
    ffmpeg -v error -y -framerate "$FPS" -i "$work/%04d.png" -c:v libx264 -pix_fmt yuv420p -threads 1 \
      -fflags +bitexact -flags:v +bitexact -map_metadata -1 "$tmp" ;;
  *.gif)
    ffmpeg -v error -y -framerate "$FPS" -i "$work/%04d.png" -threads 1 \
      -vf "split[a][b];[a]palettegen[p];[b][p]paletteuse" -fflags +bitexact -map_metadata -1 "$tmp" ;;
  *.png)
    set --
    for f in "$work"/[0-9][0-9][0-9][0-9].png; do set -- "$@" "$f"; done
    oiiotool "$@" --mosaic:pad=4 "${FRAMES}x1" -d uint8 --eraseattrib ".*" --nosoftwareattrib -o "$tmp" ;;
  *) echo "peel: animate.sh makes .mp4, .gif or .png, not $OUT" >&2; exit 2 ;;
esac
mv -f "$tmp" "$OUT"
echo "peel: wrote $OUT ($FRAMES frames)"
