#!/bin/sh
# Renders one picture with POV-Ray on both cores, the same bytes every run:
# `make NAME.png` runs it, and it is installed as `peel-render` for a .pov
# of one's own (see docs/guide.md, "Using peel in your own POV-Ray scene").
#
#   render.sh [options] SCENE.pov OUT.png
#     -W N, -H N     the size in pixels (default 800 x 600)
#     -q draft       no anti-aliasing, both threads in one process, the
#                    simulation's lighter curls (Peel_Draft = 1 declared:
#                    peel.inc's Peel_Inc reads NAME_draft.inc), 8 bits
#     -q final       anti-aliased (the default: +A0.2 +AM2 +R2)
#     -L DIR         a folder for POV-Ray's library path (repeatable: the
#                    simulation's output folder, your own includes)
#     -I FILE        a header POV-Ray reads first (+HI)
#     -D NAME=VALUE  a number declared for the scene (repeatable)
#     -l LOG         keep POV-Ray's logs there (default: kept only when it
#                    fails, in a file under $TMPDIR or /tmp, named then)
#     -s FILE        remember where to split the rows: halfway to the split
#                    that would have given both bands the same trace time
#                    (rows costing alike within a band), read by the
#                    next render of the same picture (make passes one a
#                    picture); the pixels do not depend on it
#
# The final picture is rendered as two bands of rows, one POV-Ray process of
# one thread each (with two threads POV-Ray's adaptive sampling can differ by
# a pixel between runs), and the bands are joined: both cores work and the
# pixels are those of one whole render. Rows cost unequally (sky is cheap,
# curls dear): with -s the split moves to where the last render's bands
# would have taken the same time. The render date is stripped, so the
# file's bytes repeat. Nothing is left at OUT unless everything worked.
#
# POV-Ray's warnings are shown on standard error, each once (every band
# parses the scene and warns alike). When it fails, its first error is
# shown, with its file and line, a hint when the cause is a common one (an
# include not on the library path, a simulation not run yet), and where
# the whole logs were kept (tools/povlog.sh).
#
# A scene with radiosity (a `radiosity {` block in the .pov or in a file it
# includes by a literal name found beside it or on the -L folders, as
# povray/daylight.inc has) is rendered in three processes: first one of one
# thread over the whole picture, without anti-aliasing, that saves its
# radiosity samples (Radiosity_To_File; Peel_Rad_Pass = 1 is declared; at
# a quarter of the size each way: the samples' spacings are fractions of
# the picture, so they are laid alike, and the pass costs little), and
# the two bands, which load them (Radiosity_From_File; Peel_Rad_Load = 1):
# both bands start from the same samples of the whole picture, so there is
# no seam between them and the bytes repeat. The bands parse the scene
# while the pass runs and read its samples through pipes (mkfifo) once it
# has saved them all. A band still adds the few
# samples its anti-aliasing needs, which depend on its rows: such a picture
# is always split at half its rows (-s is kept but not used for it). A
# draft of it (-q draft) is one process of one thread: two threads'
# radiosity differs from run to run; but a draft of a scene whose
# radiosity is povray/daylight.inc's is rendered without it
# (Peel_Radiosity = 0 is declared: the sky a shadowless fill) and with the
# sun one light (Peel_Sun_Samples = 1), on both threads, for a quick look.
# A draft of one band is written by POV-Ray in 8 bits and its dated
# chunks cut out here (png_undated), without oiiotool's start-up.
set -eu
me=$(basename "$0")
usage() { echo "usage: $me [-W N] [-H N] [-q draft|final] [-L DIR]... [-I FILE] [-D NAME=VALUE]... [-l LOG] [-s FILE] SCENE.pov OUT.png" >&2; exit 2; }
W=800 H=600 Q=final HI= LOG= SPLIT=
here=$(cd "$(dirname "$0")" && pwd)
share=$here/../share/peel/povray
# the log reader: installed in share/peel beside bin/, or beside this script
if [ -f "$here/../share/peel/povlog.sh" ]; then . "$here/../share/peel/povlog.sh"; else . "$here/povlog.sh"; fi
set_libs=
defs=
while getopts W:H:q:L:I:D:l:s:h opt; do
  case $opt in
    W) W=$OPTARG ;; H) H=$OPTARG ;; q) Q=$OPTARG ;;
    L) set_libs="$set_libs
$OPTARG" ;;
    I) HI=$OPTARG ;; D) defs="$defs
$OPTARG" ;;
    l) LOG=$OPTARG ;; s) SPLIT=$OPTARG ;;
    h) sed -n '2,/^set -eu/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 2 ] || usage
POV=$1 OUT=$2
is_size() { case $1 in ''|*[!0-9]*|0*) return 1 ;; esac; [ "$1" -le 16384 ]; }
is_size "$W" && is_size "$H" || { echo "$me: -W and -H are whole numbers of pixels from 1 to 16384" >&2; exit 2; }
case $Q in draft|final) ;; *) echo "$me: -q is draft or final, not '$Q'" >&2; exit 2 ;; esac
nl='
'
for d in $defs; do
  case ${d%%=*} in ''|[!A-Za-z_]*|*[!A-Za-z0-9_]*) echo "$me: -D takes NAME=NUMBER, not '$d'" >&2; exit 2 ;; esac
  v=${d#*=}
  case $v in ''|*[!0-9.eE+-]*) echo "$me: -D takes NAME=NUMBER (POV-Ray declares numbers only), not '$d'" >&2; exit 2 ;; esac
done
[ -f "$POV" ] || { echo "$me: no scene '$POV'" >&2; exit 1; }
command -v povray >/dev/null 2>&1 && command -v oiiotool >/dev/null 2>&1 ||
  { echo "$me: needs povray and oiiotool (Debian: povray povray-includes openimageio-tools)" >&2; exit 1; }

work=$(mktemp -d "$(dirname "$OUT")/.render.XXXXXX")
cleanup() {
  for p in $(jobs -p); do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP
# POV-Ray's arguments as the positional parameters (folder names may hold
# spaces; the lists above are one item a line)
set -- "+I$POV" "+W$W" "+H$H"
[ "$Q" = draft ] || set -- "$@" +FN16
# final: adaptive anti-aliasing at threshold 0.2 to depth 2 (at most 5 x 5
# samples a pixel where its corners differ); depth 3 took the door's trace
# 1.6 x as long (2.1 samples a pixel against 0.9) for edges that do not
# look smoother, and at 0.1 the paints' grain, finer than a pixel, asked
# for samples over every panel (the door 1.3 a pixel, 0.5 at 0.2) with
# edges and cracks that look the same (docs/performance.md). The films (the Makefile's POVQ,
# tools/film.sh) use the same, so a frame looks like the still.
# draft: 8 bits straight from POV-Ray (its date chunks cut out below,
# without a converter's start-up), and NAME.inc's lighter curls
# (Peel_Draft: NAME_draft.inc, docs/simulator.md)
if [ "$Q" = draft ]; then set -- "$@" +Q9 -A +WT2 +FN8 Declare=Peel_Draft=1; else set -- "$@" +Q9 +A0.2 +AM2 +R2 +WT1; fi
# the installed peel.inc and materials, when this is the installed copy
[ -f "$share/peel.inc" ] && set -- "$@" "+L$share"
IFS=$nl
for d in $set_libs; do set -- "$@" "+L$d"; done
for d in $defs; do set -- "$@" "Declare=$d"; done
unset IFS
[ -n "$HI" ] && set -- "$@" "+HI$HI"

# radiosity: a `radiosity {` block in the scene or a file it includes
rad_scan() { # file depth: 0 when it, or a file it names in #include "...", has one
  [ "$2" -le 8 ] || return 1
  grep -q 'radiosity[[:space:]]*{' "$1" 2>/dev/null && { RAD_FILE=$1; return 0; }
  for inc in $(sed -n 's/^[[:space:]]*#include[[:space:]]*"\([^" ]*\)".*/\1/p' "$1"); do
    IFS=$nl
    for d in "$(dirname "$POV")" $set_libs; do
      unset IFS
      [ -f "$d/$inc" ] && { rad_scan "$d/$inc" $(($2 + 1)) && return 0; break; }
    done
    unset IFS
  done
  return 1
}
RAD= RAD_FILE= fa= fb=
rad_scan "$POV" 0 && RAD=1
# a draft of a daylight.inc scene: without its radiosity (Peel_Radiosity =
# 0: the sky a shadowless fill), so both threads work and runs repeat
if [ "$Q" = draft ] && [ -n "$RAD" ] && [ "$(basename "$RAD_FILE")" = daylight.inc ]; then
  RAD=
  # and the sun one light, not an area light's four to nine shadow rays
  set -- "$@" Declare=Peel_Radiosity=0 Declare=Peel_Sun_Samples=1
fi
case $work in *'"'*|*\\*) RAD= ;; esac   # (a name POV-Ray could not read)

band() { # first last out log ARGS... (exec: the job is POV-Ray itself, so
         # that cleanup's wait outlasts it)
  f=$1 l=$2 o=$3 g=$4
  shift 4
  exec povray -D +SR"$f" +ER"$(end_row "$l")" +O"$o" "$@" > "$g" 2>&1
}
# +ER's value as POV-Ray reads it: a number up to 1.0 is a fraction of the
# picture's height (+ER1 is every row), above it a row. Row 1 of a picture
# of several rows (the first band of one 2 or 3 rows high) is the fraction
# halfway into it, 1.5 / H, which POV-Ray rounds down to row 1.
end_row() { # row
  if [ "$1" -eq 1 ] && [ "$H" -gt 1 ]; then awk -v h="$H" 'BEGIN { printf "%.6f", 1.5 / h }'; else echo "$1"; fi
}
# A PNG of POV-Ray's without its dated chunks (tIME, its tEXt "Render
# Date", and the others it writes before its pixels), as the final's
# rewrite leaves it: the signature and IHDR, then the rest from the first
# IDAT on. 1 when the file is not laid out so (oiiotool then).
png_undated() { # in out
  at=$(od -A n -t u1 -N 4096 "$1" | awk '
    { for (i = 1; i <= NF; i++) b[n++] = $i }
    END {
      # the signature, then chunks: a 4-byte length, a 4-byte type
      if (n < 33 || b[12] != 73 || b[13] != 72 || b[14] != 68 || b[15] != 82) exit 1
      for (p = 8; p + 8 <= n; p += 12 + len) {
        len = ((b[p] * 256 + b[p + 1]) * 256 + b[p + 2]) * 256 + b[p + 3]
        if (b[p + 4] == 73 && b[p + 5] == 68 && b[p + 6] == 65 && b[p + 7] == 84) { print p; exit 0 }
      }
      exit 1 }') || return 1
  { head -c 33 "$1" && tail -c +$((at + 1)) "$1"; } > "$2"
}
# where the whole logs are kept when POV-Ray fails: -l's file, else a new one
kept_log() { if [ -n "$LOG" ]; then echo "$LOG"; else mktemp "${TMPDIR:-/tmp}/peel-render.XXXXXX.log" 2>/dev/null || true; fi; }
start=$(date +%s.%N)
if [ "$Q" = draft ] && [ -n "$RAD" ]; then
  # radiosity with two threads differs from run to run: one thread, the
  # same bytes every time (and no bands to join)
  (band 1 "$H" "$work/a.png" "$work/log.a" "$@" +WT1) & a=$! b=
elif [ "$Q" = draft ] || [ "$H" -lt 2 ]; then
  (band 1 "$H" "$work/a.png" "$work/log.a" "$@") & a=$! b=
elif [ -n "$RAD" ]; then
  # the radiosity samples of the whole picture, once, then both bands from
  # them. The bands start at once and parse the scene while the pass runs:
  # each reads the samples from a pipe of its own (POV-Ray opens the file
  # after its parse, and the open waits for a writer), written only when
  # the pass has saved every sample, so a band always loads all of them.
  half=$((H / 2))
  mkfifo "$work/rad.a" "$work/rad.b"
  (band 1 "$half" "$work/a.png" "$work/log.a" "$@" Declare=Peel_Rad_Load=1 Radiosity_From_File=on "Radiosity_File_Name=$work/rad.a") & a=$!
  (band $((half + 1)) "$H" "$work/b.png" "$work/log.b" "$@" Declare=Peel_Rad_Load=1 Radiosity_From_File=on "Radiosity_File_Name=$work/rad.b") & b=$!
  # at a quarter of the size (each way): radiosity's spacings are
  # fractions of the picture, so its pretrace lays the same samples over
  # the scene, and the pass's own trace costs a sixteenth
  pw=$(( (W + 3) / 4 )) ph=$(( (H + 3) / 4 ))
  if ! povray -D +SR1 +ER"$ph" +O"$work/pre.png" "$@" +W"$pw" +H"$ph" -A Declare=Peel_Rad_Pass=1 \
      Radiosity_To_File=on "Radiosity_File_Name=$work/rad.cache" > "$work/log.pre" 2>&1; then
    povlog_fail "$me" "$POV (the radiosity pass)" "$(kept_log)" "$work/log.pre"
    exit 1
  fi
  # (a band that failed before it opened its pipe leaves its writer
  # waiting: killed once the bands are done)
  (exec cat "$work/rad.cache" > "$work/rad.a") & fa=$!
  (exec cat "$work/rad.cache" > "$work/rad.b") & fb=$!
else
  # the split: a fraction of the rows the file holds (of this size), else half
  half=$((H / 2))
  if [ -n "$SPLIT" ] && [ -f "$SPLIT" ]; then
    half=$(awk -v h="$H" -v w="$W" '$1 == w && $2 == h && $3 > 0 && $3 < h {print int($3); found = 1}
      END {if (!found) print int(h / 2)}' "$SPLIT" 2>/dev/null || echo $((H / 2)))
  fi
  (band 1 "$half" "$work/a.png" "$work/log.a" "$@") & a=$!
  (band $((half + 1)) "$H" "$work/b.png" "$work/log.b" "$@") & b=$!
fi
ok=1
wait $a || ok=
if [ -n "$b" ]; then wait $b || ok=; fi
# (KILL: a TERM sent while the writer is still the shell's fork is taken
# by the trap it has not yet dropped, and the writer would wait on)
for p in $fa $fb; do kill -9 "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done
if [ -z "$ok" ]; then
  povlog_fail "$me" "$POV" "$(kept_log)" "$work"/log.*
  exit 1
fi
povlog_warn "$me" "$work"/log.*
# the first band's rows pasted over the second's (rows POV-Ray did not
# render are black, or hold its radiosity pretrace's mosaic)
if [ "$Q" = draft ] && [ -z "$b" ] && png_undated "$work/a.png" "$work/out.png"; then
  :
elif [ -n "$b" ]; then
  oiiotool "$work/a.png" --cut "${W}x${half}+0+0" "$work/b.png" --paste +0+0 --eraseattrib ".*" --nosoftwareattrib -d uint8 -o "$work/out.png"
else
  oiiotool "$work/a.png" --eraseattrib ".*" --nosoftwareattrib -d uint8 -o "$work/out.png"
fi
if [ -n "$LOG" ]; then cat "$work"/log.* > "$LOG"; fi
# where the bands would have taken the same time: rows cost ta/half above
# the split and tb/(H-half) below it
if [ -n "$SPLIT" ] && [ -n "$b" ] && [ -z "$RAD" ]; then
  ta=$(sed -n 's/.*Trace Time: .*(\([0-9.]*\) seconds).*/\1/p' "$work/log.a")
  tb=$(sed -n 's/.*Trace Time: .*(\([0-9.]*\) seconds).*/\1/p' "$work/log.b")
  awk -v w="$W" -v h="$H" -v s="$half" -v ta="${ta:-0}" -v tb="${tb:-0}" 'BEGIN {
    if (ta <= 0 || tb <= 0) exit 1
    # halfway there: rows do not cost alike within a band, and trace
    # times vary from run to run, so a full step would swing to and fro
    ra = ta / s; rb = tb / (h - s); n = int((s + h * rb / (ra + rb)) / 2 + 0.5)
    if (n < 1) n = 1; if (n > h - 1) n = h - 1
    print w, h, n }' > "$SPLIT.new" 2>/dev/null && mv -f "$SPLIT.new" "$SPLIT" || rm -f "$SPLIT.new"
fi
mv -f "$work/out.png" "$OUT"
echo "$(date +%s.%N) $start" | awk '{printf "'"$me"': %s in %.2f s\n", "'"$(basename "$OUT")"'", $1 - $2}'
