#!/bin/sh
# Renders the film of a simulation made with `peel SCENE --frames N`: every
# frame of a .pov of one's own that includes frames.inc (directly, or as
# Peel_Inc("NAME") with Peel_Animate, which this declares), two frames at a
# time on both cores, the same bytes every run, joined into a video, a GIF
# or a strip of the frames side by side. Installed as `peel-film` (see the
# guide, "Aging"); `make NAME.mp4` does the same in the checkout.
#
#   peel-film [options] SCENE.pov SIM OUT
#     SIM            the simulation's output folder (peel SCENE --frames N
#                    --out SIM): it holds frames.inc and frames/, and goes on
#                    POV-Ray's library path; the film has its N frames
#     OUT            FILM.mp4 or FILM.gif (needs ffmpeg), or FILM.png (the
#                    frames side by side)
#     -W N, -H N     a frame's size in pixels (default 800 x 600)
#     -q draft       no anti-aliasing, two threads a frame
#     -q final       anti-aliased (the default)
#     -r FPS         frames a second of the video (1 to 120, default 12)
#     -L DIR         a folder for POV-Ray's library path (repeatable: your
#                    own includes); peel.inc and its materials are found
#     -I FILE        a header POV-Ray reads first (+HI)
#     -D NAME=VALUE  a number declared for the scene (repeatable)
#     -S HOSTS       a render farm: the frames rendered one a job on the
#                    hosts of HOSTS, GNU parallel's --sshloginfile, the same
#                    bytes (docs/make.md, "A render farm"; needs parallel and
#                    rsync here, povray and rsync on every host)
#     -h, --help     this text
#
# Nothing is left at OUT unless every frame rendered: an interrupted or
# failed film leaves no partial video. POV-Ray's logs are shown on failure.
set -eu
me=$(basename "$0")
usage() { echo "usage: $me [-W N] [-H N] [-q draft|final] [-r FPS] [-L DIR]... [-I FILE] [-D NAME=VALUE]... [-S HOSTS] SCENE.pov SIM OUT.mp4|OUT.gif|OUT.png" >&2; exit 2; }
help() { sed -n '2,/^set -eu/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0; }
# the POV-Ray side and the frames' renderer (animate.sh): installed in
# share/peel beside bin/, or in the checkout beside this script
here=$(cd "$(dirname "$0")" && pwd)
if [ -f "$here/../share/peel/animate.sh" ]; then
  anim=$here/../share/peel/animate.sh povdir=$here/../share/peel/povray
else
  anim=$here/animate.sh povdir=$here/../povray
fi
[ "${1:-}" = --help ] && help
W=800 H=600 Q=final FPS=12 HI= FARM=
set_libs=
defs=
while getopts W:H:q:r:L:I:D:S:h opt; do
  case $opt in
    W) W=$OPTARG ;; H) H=$OPTARG ;; q) Q=$OPTARG ;; r) FPS=$OPTARG ;;
    L) set_libs="$set_libs
$OPTARG" ;;
    I) HI=$OPTARG ;; D) defs="$defs
$OPTARG" ;;
    S) FARM=$OPTARG ;;
    h) help ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 3 ] || usage
POV=$1 SIM=$2 OUT=$3
is_size() { case $1 in ''|*[!0-9]*|0*) return 1 ;; esac; [ "$1" -le "$2" ]; }
is_size "$W" 16384 && is_size "$H" 16384 || { echo "$me: -W and -H are whole numbers of pixels from 1 to 16384" >&2; exit 2; }
is_size "$FPS" 120 || { echo "$me: -r is a whole number of frames a second from 1 to 120, not '$FPS'" >&2; exit 2; }
case $Q in
  draft) POVQ="+Q9 -A +WT2" ;;
  final) POVQ="+Q9 +A0.2 +AM2 +R2 +WT1" ;; # as a still (tools/render.sh)
  *) echo "$me: -q is draft or final, not '$Q'" >&2; exit 2 ;;
esac
for d in $defs; do
  case ${d%%=*} in ''|[!A-Za-z_]*|*[!A-Za-z0-9_]*) echo "$me: -D takes NAME=NUMBER, not '$d'" >&2; exit 2 ;; esac
  v=${d#*=}
  case $v in ''|*[!0-9.eE+-]*) echo "$me: -D takes NAME=NUMBER (POV-Ray declares numbers only), not '$d'" >&2; exit 2 ;; esac
done
case $OUT in
  *.mp4|*.gif) need="povray oiiotool ffmpeg" ;;
  *.png) need="povray oiiotool" ;;
  *) echo "$me: OUT is a .mp4, a .gif or a .png (the frames side by side), not '$OUT'" >&2; exit 2 ;;
esac
[ -f "$POV" ] || { echo "$me: no scene '$POV'" >&2; exit 1; }
[ -f "$HI" ] || [ -z "$HI" ] || { echo "$me: no header '$HI'" >&2; exit 1; }
[ -f "$FARM" ] || [ -z "$FARM" ] || { echo "$me: no hosts file '$FARM' (-S: GNU parallel's --sshloginfile, one host a line)" >&2; exit 1; }
[ -f "$SIM/frames.inc" ] ||
  { echo "$me: no '$SIM/frames.inc': simulate the frames first (peel SCENE --frames N --out $SIM)" >&2; exit 1; }
[ -f "$anim" ] && [ -f "$povdir/peel.inc" ] || { echo "$me: cannot find peel's POV-Ray side (peel.inc) beside $here" >&2; exit 1; }
for c in $need; do
  command -v "$c" > /dev/null 2>&1 ||
    { echo "$me: needs $need (Debian: povray povray-includes openimageio-tools ffmpeg)" >&2; exit 1; }
done
# the film's frames: frames.inc's NAME_Frames
FRAMES=$(sed -n 's/^#declare [A-Za-z_][A-Za-z0-9_]*_Frames = \([0-9][0-9]*\);$/\1/p' "$SIM/frames.inc" | head -1)
is_size "${FRAMES:-0}" 9999 || { echo "$me: '$SIM/frames.inc' is not one peel wrote (no NAME_Frames)" >&2; exit 1; }

# the renders' scratch beside OUT (removed however this ends; animate.sh
# stops its renders first)
work=$(mktemp -d "$(dirname "$OUT")/.film.XXXXXX")
cleanup() {
  for p in $(jobs -p); do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP
if [ -z "$HI" ]; then
  HI=$work/settings.inc
  printf '#version 3.7;\n' > "$HI"
fi
# POV-Ray's further arguments, one a positional parameter (folder names
# may hold spaces; the lists above are one item a line)
nl='
'
set --
IFS=$nl
for d in $set_libs; do set -- "$@" "+L$d"; done
for d in $defs; do set -- "$@" "Declare=$d"; done
unset IFS
POV=$POV SIM=$SIM FRAMES=$FRAMES OUT=$OUT FPS=$FPS WIDTH=$W HEIGHT=$H POVQ=$POVQ SETTINGS=$HI \
  WORK=$work POVRAY=$povdir HOSTS=$FARM LOG= sh "$anim" "$@" &
wait $! || exit $?
