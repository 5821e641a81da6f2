# The small library of the end-to-end checks (sourced by tests/e2e.sh, not
# run by itself).
#
# A check is a shell function. `check WHAT FUNCTION [ARGS...]` runs it in a
# subshell of its own, from the checkout's top folder, with `set -e`, its
# output into $T/out/N, and prints one TAP line: `ok N - WHAT`, or
# `not ok N - WHAT` followed by the tail of the check's output and of every
# *.log it wrote, or `ok N - WHAT # SKIP REASON` when it called `need` or
# `skip_here`.
#
# Under `set -e` a failing command ends the check, except in a condition
# (`if`, `while`, `||`, `&&` but the last) and after `!`: so a check writes
# `not CMD`, never `! CMD`, for a command that must fail, and `exits CODE
# CMD` for one that must end with CODE. The assertions below say what they
# found when they fail (on descriptor 3, the check's output, whatever the
# command's own redirections).
#
# Checks never read what another check wrote: outputs that several checks
# read are fixtures (`fixture NAME FUNCTION`), made by the first check that
# asks for one, under $T/fixtures/NAME, and never written to afterwards.
#
# Set by tests/e2e.sh: top (the checkout, the current folder of every
# check), B (the build folder, relative to top or absolute), T (the scratch
# folder, removed at the end).

case "$B" in
/*) PEEL=$B/peel ;;
*) PEEL=$top/$B/peel ;;
esac
# AddressSanitizer builds (build/san): peaks and times are not measured alike
case "$B" in *san*) sanitized=1 ;; *) sanitized= ;; esac
n=0
skipped=0
exec 3>&1

# check WHAT FUNCTION [ARGS...]: runs one check, prints its TAP line
check() {
  _what=$1
  shift
  case " $CHECKS " in
  "  ") ;;
  *" $1 "*) ;;
  *) return 0 ;;
  esac
  n=$((n + 1))
  mkdir -p "$T/out"
  : >"$T/empty" # (standard input: nothing, so that no command reads the driver's)
  _out=$T/out/$n
  SKIPFILE=$T/out/$n.skip
  touch "$T/out/$n.start"
  [ -z "${E2E_TIME:-}" ] || _t0=$(date +%s%N)
  (
    cd "$top" || exit 1
    set -e
    "$@"
  ) <"$T/empty" >"$_out" 2>&1 3>&1
  _rc=$?
  [ -z "${E2E_TIME:-}" ] || echo "# $1: $((($(date +%s%N) - _t0) / 1000000)) ms"
  if [ -f "$SKIPFILE" ]; then
    echo "ok $n - $_what # SKIP $(cat "$SKIPFILE")"
    skipped=$((skipped + 1))
  elif [ "$_rc" -eq 0 ]; then
    echo "ok $n - $_what"
  else
    echo "not ok $n - $_what"
    echo "    ($1 ended with status $_rc)"
    if [ -f "$_out" ]; then
      tail -15 "$_out" | sed 's/^/    /'
    else
      echo "    (its output file $_out is gone: something removed files of $T while it ran)"
    fi
    # the reason is often in a log the check wrote (POV-Ray's, make's): its tail
    find "$T" -name '*.log' -newer "$T/out/$n.start" 2>/dev/null | sort | while read -r _log; do
      echo "    -- $_log:"
      tail -8 "$_log" | sed 's/^/    /'
    done
  fi
}

# skip WHAT REASON: a check that cannot run here, reported as skipped
skip() {
  case " $CHECKS " in "  ") ;; *) return 0 ;; esac
  n=$((n + 1))
  skipped=$((skipped + 1))
  echo "ok $n - $1 # SKIP $2"
}

# ---- inside a check ----

say() { printf '%s\n' "$*" >&3; }
fail() {
  say "$@"
  exit 1
}
# skip_here REASON: the check cannot run here: it ends, reported as skipped
skip_here() {
  echo "$*" >"$SKIPFILE"
  exit 0
}
# need COMMAND [WHY]: skips the check (it ends here) when COMMAND is missing
need() {
  command -v "$1" >/dev/null 2>&1 || skip_here "no $1${2:+ ($2)}"
}
# require COMMAND: fails the check when COMMAND, a dependency, is missing
require() {
  command -v "$1" >/dev/null 2>&1 || fail "$1 is not installed (make deps)"
}
# not COMMAND...: COMMAND must fail (unlike `! COMMAND`, ends the check under set -e)
not() {
  if "$@"; then
    fail "succeeded, should have failed: $*"
  fi
}
# exits CODE COMMAND...: COMMAND ends with status CODE
exits() {
  _want=$1
  shift
  _rc=0
  "$@" || _rc=$?
  [ "$_rc" -eq "$_want" ] || fail "exit status $_rc, not $_want: $*"
}
# has [-E|-F|-x...] FILE PATTERN: a line of FILE (- for standard input) matches
has() {
  _g=
  case $1 in -*) [ "$1" = - ] || { _g=$1 && shift; } ;; esac
  grep -q $_g -e "$2" -- "$1" || fail "${1#-} has no line matching '$2'"
}
# lacks [-E|-F...] FILE PATTERN: no line of FILE matches
lacks() {
  _g=
  case $1 in -*) [ "$1" = - ] || { _g=$1 && shift; } ;; esac
  [ "$1" = - ] || [ -e "$1" ] || fail "no $1"
  if grep $_g -e "$2" -- "$1" >&3; then
    fail "${1#-} has the lines above, matching '$2'"
  fi
}
# count_is N [-F...] FILE PATTERN: N lines of FILE match
count_is() {
  _want=$1
  shift
  _g=
  case $1 in -*) _g=$1 && shift ;; esac
  _got=$(grep -c $_g -e "$2" -- "$1") || true
  [ "$_got" -eq "$_want" ] || fail "$1: $_got lines match '$2', not $_want"
}
# lines_are N FILE: FILE has N lines
lines_are() {
  _got=$(wc -l <"$2")
  [ "$_got" -eq "$1" ] || {
    sed 's/^/  | /' "$2" >&3
    fail "$2: $_got lines, not $1"
  }
}
# one_line FILE: a message of one line
one_line() { lines_are 1 "$1"; }
# empty FILE: FILE is there, with nothing in it
empty() {
  [ -e "$1" ] || fail "no $1"
  [ ! -s "$1" ] || {
    sed 's/^/  | /' "$1" >&3
    fail "$1 is not empty"
  }
}
# nonempty FILE...: each FILE is there and not empty
nonempty() {
  for _f in "$@"; do
    [ -s "$_f" ] || fail "$_f is missing or empty"
  done
}
# absent PATH...: nothing is at PATH
absent() {
  for _f in "$@"; do
    [ ! -e "$_f" ] && [ ! -L "$_f" ] || fail "$_f exists"
  done
}
# same A B: the files have the same bytes
same() { cmp -- "$1" "$2" >&3 2>&3 || fail "$1 and $2 differ"; }
# differ A B: the files differ
differ() {
  if cmp -s -- "$1" "$2"; then
    fail "$1 and $2 are the same"
  fi
}
# same_files DIR1 DIR2 FILE...: each FILE is the same in both folders
same_files() {
  _d1=$1
  _d2=$2
  shift 2
  for _f in "$@"; do
    same "$_d1/$_f" "$_d2/$_f"
  done
}
# num A OP B: compares two numbers (OP one of < <= == != >= >)
num() {
  awk -v a="$1" -v op="$2" -v b="$3" 'BEGIN {
    if (a !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ || b !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) exit 2
    a += 0; b += 0
    if (op == "<") r = a < b; else if (op == "<=") r = a <= b; else if (op == "==") r = a == b
    else if (op == "!=") r = a != b; else if (op == ">=") r = a >= b; else if (op == ">") r = a > b
    else exit 2
    exit !r }' || fail "not true: '$1' $2 '$3'"
}
# winding_agrees OBJ: every face runs counter-clockwise, by OBJ's
# right-handed rule, seen from the side its corners' vn point to (its
# corners' cross product points along their normals' sum): how a
# right-handed tool (Blender, a game engine) reads a face's front
winding_agrees() {
  awk '/^v / { nv++; X[nv] = $2; Y[nv] = $3; Z[nv] = $4 }
    /^vn / { nn++; NX[nn] = $2; NY[nn] = $3; NZ[nn] = $4 }
    /^f / { for (k = 1; k <= 3; k++) { split($(k + 1), c, "/"); v[k] = c[1]; m[k] = c[3] }
      ax = X[v[2]] - X[v[1]]; ay = Y[v[2]] - Y[v[1]]; az = Z[v[2]] - Z[v[1]]
      bx = X[v[3]] - X[v[1]]; by = Y[v[3]] - Y[v[1]]; bz = Z[v[3]] - Z[v[1]]
      d = (ay * bz - az * by) * (NX[m[1]] + NX[m[2]] + NX[m[3]]) + (az * bx - ax * bz) * (NY[m[1]] + NY[m[2]] + NY[m[3]])
      d += (ax * by - ay * bx) * (NZ[m[1]] + NZ[m[2]] + NZ[m[3]])
      faces++; if (d < 0) against++ }
    END { printf "%s: %d faces, %d wound against their normals\n", FILENAME, faces, against
          exit !faces || against }' "$1" >&3 || fail "$1: faces wound against their vn (above)"
}
# no_temporaries DIR: no .tmp-* file is left in DIR
no_temporaries() {
  if ls -A "$1" | grep '^\.tmp-' >&3; then
    fail "temporaries left in $1 (above)"
  fi
}
# no_warnings LOG: POV-Ray's log has no warning
no_warnings() { lacks -E "$1" 'Warning:|Possible'; }

# stat_of NAME OIIOTOOL_ARGS...: the first number of oiiotool's --printstats
# line NAME (Min, Max, Avg, ...) for the image OIIOTOOL_ARGS make
stat_of() {
  _s=$1
  shift
  _v=$(oiiotool "$@" --printstats | sed -n "s/.*$_s: *\([0-9.]*\).*/\1/p")
  [ -n "$_v" ] || fail "no '$_s' in oiiotool $* --printstats"
  echo "$_v"
}
# image_info FILE: oiiotool's one-line description, without the file's name
image_info() { oiiotool --info "$1" | sed 's/^[^:]*://'; }
# same_pixels A B: the images are the same to the pixel (idiff)
same_pixels() { idiff -fail 0 -warn 0 "$1" "$2" >&3 || fail "$1 and $2 are not the same pixels"; }
# pov LOG POVRAY_ARGS...: renders (-D) with POV-Ray, its log into LOG
pov() {
  _log=$1
  shift
  povray -D "$@" >"$_log" 2>&1 || fail "povray failed (log $_log)"
}
# stats_total FILE KEY: the sum of KEY's numbers in stats.json
stats_total() { grep -o "\"$2\": [0-9]*" "$1" | awk '{ s += $2 } END { print s + 0 }'; }

# ---- fixtures: outputs several checks read, made once, by whichever asks first ----

# fixture NAME FUNCTION [ARGS...]: prints $T/fixtures/NAME, first made by
# FUNCTION DIR ARGS... from the top folder (DIR a new, empty folder; its
# output into NAME.out). Call it alone, `d=$(fixture_x)`, not inside another
# command's arguments (where its failure would not end the check)
fixture() {
  _name=$1
  _fn=$2
  shift 2
  _dir=$T/fixtures/$_name
  if [ ! -d "$_dir" ]; then
    mkdir -p "$T/fixtures"
    rm -rf "$_dir.part"
    mkdir "$_dir.part"
    # (with set -e inside, however the caller is called: set +e around)
    _e=$-
    set +e
    (
      cd "$top"
      set -e
      "$_fn" "$_dir.part" "$@"
    ) >"$T/fixtures/$_name.out" 2>&1 3>&1
    _rc=$?
    case $_e in *e*) set -e ;; esac
    if [ "$_rc" -ne 0 ]; then
      tail -15 "$T/fixtures/$_name.out" | sed 's/^/  | /' >&3
      fail "the fixture $_name ($_fn $*) failed"
    fi
    mv "$_dir.part" "$_dir"
  fi
  echo "$_dir"
}
# simulate DIR SCENE [PEEL_ARGS...]: peel SCENE into DIR, quietly
simulate() {
  _d=$1
  shift
  "$PEEL" "$@" --out "$_d" --quiet
}
# sim NAME SCENE [PEEL_ARGS...]: the fixture of one run of peel
sim() {
  _n=$1
  shift
  fixture "$_n" simulate "$@"
}
# the fixtures that checks of several topics read
fixture_tiny() { sim tiny tests/scenes/tiny.scene; }
# fixture_scene door: scenes/door.scene, with the maps make's simulations
# export (the Makefile's SIM_EXPORTS), so the figures render as make's do
fixture_scene() { sim "scene-$1" "scenes/$1.scene" --export distance,cover,crevice,layer,lines; }
fixture_sign_m() { sim sign_m tests/scenes/sign.scene; }
fixture_sign_mm() { sim sign_mm tests/scenes/sign_mm.scene; }
fixture_pipe() { sim pipe scenes/pipe.scene --export obj; }
fixture_vase() { sim vase scenes/vase.scene --export obj; }
fixture_crate() { sim crate scenes/crate.scene; }
fixture_ball() { sim ball scenes/ball.scene; }
# make_project DIR: a copy of the checkout's sources with the build under
# test ($B's objects, program and plugin, made up to date there)
make_project() {
  cp -a Makefile LICENSE app src include povray scenes textures tests tools "$1/"
  mkdir -p "$1/build"
  cp -a "$B/obj" "$B/libpeel.a" "$B/peel" "$B/peel_oiio.so" "$1/build/"
  touch "$1/build/.deps-ok"
  make -s -C "$1" build/peel build/peel_oiio.so
}
# project NAME: a scratch copy of the project of its own, $T/NAME (prints it)
project() {
  _p=$(fixture project make_project)
  cp -a "$_p" "$T/$1"
  echo "$T/$1"
}
# the reference renders' options, as make refresh-references uses them
ref_pov() { sed -n "s/^$1 = //p" tests/ref/povray.mk; }
