#!/bin/sh
# End-to-end checks of build/peel and the POV-Ray pipeline. Prints one
# "ok N - what" or "not ok N - what" line per check (read by tests/run.sh).
# Golden files and the reference image: tests/golden/, tests/ref/;
# refresh them with `make refresh-references` after a deliberate change.
B=${B:-build}
PEEL="$B/peel"
top=$(pwd)
T=$(mktemp -d /tmp/peel-e2e.XXXXXX)
trap 'rm -rf "$T"' EXIT
n=0
check() { # check "what" command...
  what=$1
  shift
  n=$((n + 1))
  touch "$T/.start"
  if "$@" >"$T/out.$n" 2>&1; then
    echo "ok $n - $what"
  else
    echo "not ok $n - $what"
    sed 's/^/    /' "$T/out.$n" | tail -15
    # the reason is often in a log the check wrote (POV-Ray's): its tail
    find "$T" -name '*.log' -newer "$T/.start" 2>/dev/null | while read -r log; do
      echo "    -- $log:"
      tail -8 "$log" | sed 's/^/    /'
    done
  fi
}

# ---- the command line ----
check "--help exits 0 and shows usage" sh -c "'$PEEL' --help | grep -q 'usage: peel SCENE'"
check "--help names every option" sh -c "
  '$PEEL' --help > '$T/help.txt' && for o in --out --seed --set --prefix --export --print-scene --check --debug \
    --frames --max-memory --max-output --threads --quiet --help --version; do grep -q -- \"\$o\" '$T/help.txt' || { echo \"\$o\"; exit 1; }; done"
check "--version names the version" sh -c "'$PEEL' --version | grep -q '^peel [0-9]'"
check "no scene is bad usage (exit 2)" sh -c "'$PEEL' >/dev/null 2>&1; test \$? -eq 2"
check "an unknown option is bad usage (exit 2)" sh -c "'$PEEL' tests/scenes/tiny.scene --frobnicate 2>/dev/null; test \$? -eq 2"
check "--print-scene output reads back and prints the same" sh -c "
  '$PEEL' tests/scenes/tiny.scene --print-scene > '$T/p1.scene' &&
  '$PEEL' '$T/p1.scene' --print-scene | sed 's/^name = .*//' > '$T/p2' &&
  sed 's/^name = .*//' '$T/p1.scene' | cmp - '$T/p2'"

# ---- bad input: one message, exit 1, nothing written ----
printf 'surfaces = ({\n  width = 1.0;\n  colour = 2; });\n' > "$T/bad.scene"
check "a bad scene: exit 1, one line naming file and line" sh -c "
  '$PEEL' '$T/bad.scene' --out '$T/badout' 2>'$T/err'; test \$? -eq 1 &&
  test \$(wc -l < '$T/err') -eq 1 && grep -q '^peel: $T/bad.scene:3: unknown key .colour.' '$T/err' &&
  test ! -e '$T/badout'"
check "a missing scene file is named" sh -c "'$PEEL' '$T/none.scene' 2>&1 | grep -q 'none.scene: cannot open'"

# ---- strict input: numbers, keys, folders, files that never end, full disks ----
for v in nan inf -inf infinity 0x10 1e400; do
  check "--set sim.max_cracks=$v is refused (a number is decimal and finite)" sh -c "
    '$PEEL' tests/scenes/tiny.scene --set 'sim.max_cracks=$v' --check 2>'$T/err'; test \$? -eq 1 &&
    grep -q 'must be a number' '$T/err' && test \$(wc -l < '$T/err') -eq 1"
done
long_value=$(head -c 1100 /dev/zero | tr '\000' 1)
check "a --set over 1023 characters is refused, not cut" sh -c "
  '$PEEL' tests/scenes/tiny.scene --set 'paint.adhesion=$long_value' --check 2>'$T/err';
  test \$? -eq 1 && grep -q 'longer than 1023' '$T/err'"
check "--set with an empty surface or key part is refused" sh -c "
  for a in 'a:=5' '.=5' ':paint.adhesion=1' 'paint..adhesion=1'; do
    '$PEEL' tests/scenes/tiny.scene --set \"\$a\" --check 2>/dev/null; test \$? -eq 1 || exit 1; done"
printf 'surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; }, { width = 0.3; height = 0.2; cell_size = 0.01; });\n' > "$T/unnamed.scene"
check "--set s2:KEY reaches the second unnamed surface (named s2)" sh -c "
  '$PEEL' '$T/unnamed.scene' --set s2:sim.max_cracks=7 --print-scene > '$T/un.txt' &&
  test \$(grep -c 'max_cracks = 7;' '$T/un.txt') -eq 1 && test \$(grep -c 'max_cracks = 60;' '$T/un.txt') -eq 1"
check "--out '' and an --out over 4000 characters are bad usage, nothing written" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '' 2>'$T/err'; test \$? -eq 2 && grep -q 'folder name' '$T/err' &&
  '$PEEL' tests/scenes/tiny.scene --out '$(head -c 4001 /dev/zero | tr '\000' a)' 2>/dev/null; test \$? -eq 2"
if [ -c /dev/full ]; then
check "--version, --help and --print-scene into a full disk exit 1" sh -c "
  '$PEEL' --version > /dev/full 2>/dev/null; test \$? -eq 1 &&
  '$PEEL' --help > /dev/full 2>/dev/null; test \$? -eq 1 &&
  '$PEEL' tests/scenes/tiny.scene --print-scene > /dev/full 2>/dev/null; test \$? -eq 1"
else
  echo "# skipped: the full-disk check (no /dev/full here)"
fi
mkfifo "$T/fifo.scene" "$T/fifo.png" 2>/dev/null
printf 'surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; paint = { strength_break = { texture = { file = "%s"; }; }; }; });\n' "$T/fifo.png" > "$T/fifotex.scene"
check "a scene or texture that is /dev/zero or a FIFO is refused at once, not read forever" sh -c "
  timeout 10 '$PEEL' /dev/zero 2>'$T/err'; test \$? -eq 1 && grep -q 'not a regular file' '$T/err' &&
  timeout 10 '$PEEL' '$T/fifo.scene' 2>/dev/null; test \$? -eq 1 &&
  timeout 10 '$PEEL' '$T/fifotex.scene' --out '$T/fifoout' 2>'$T/err'; test \$? -eq 1 && grep -q 'not a regular file' '$T/err'"

# ---- outputs that are really all-or-nothing ----
mkdir -p "$T/sym" && echo "precious" > "$T/victim"
check "a symbolic link planted at a temporary name is not followed" sh -c "
  cd '$T/sym' && sh -c 'ln -s $T/victim .tmp-\$\$-cracks.svg; ln -s $T/victim .tmp-\$\$-tiny_a_mask.png; exec \"\$0\" \"\$@\"' \
    '$top/$PEEL' '$top/tests/scenes/tiny.scene' --out . --quiet 2>/dev/null; grep -qx precious '$T/victim'"
"$PEEL" tests/scenes/tiny.scene --out "$T/aon" --quiet 2>/dev/null
cp -r "$T/aon" "$T/aon.before" 2>/dev/null
rm -f "$T/aon/stats.json" && mkdir -p "$T/aon/stats.json"
check "all outputs or none: a folder in one output's place fails the run and the others stay the old ones" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/aon' --quiet --seed 5 2>'$T/err'; test \$? -eq 1 &&
  grep -q 'a folder is in the way' '$T/err' &&
  for f in tiny.inc tiny_curls.inc cracks.json cracks.svg tiny_a_mask.png tiny_b_mask.png; do cmp '$T/aon/'\$f '$T/aon.before/'\$f || exit 1; done &&
  test -z \"\$(ls -A '$T/aon' | grep '^.tmp-')\""
check "a write that fails names the output, never its temporary" sh -c "
  sh -c \"trap '' XFSZ; ulimit -f 1; exec '$PEEL' tests/scenes/tiny.scene --out '$T/fsz' --quiet\" 2>'$T/err';
  test \$? -eq 1 && grep -q '^peel: $T/fsz/tiny_a_mask.png: cannot write image' '$T/err' && ! grep -q '\\.tmp-' '$T/err'"
check "a run that fails removes the output folders it made (and only those)" sh -c "
  mkdir -p '$T/mkd' && sh -c \"trap '' XFSZ; ulimit -f 1; exec '$PEEL' tests/scenes/tiny.scene --out '$T/mkd/new/deep' --quiet\" 2>/dev/null;
  test \$? -eq 1 && test -d '$T/mkd' && test ! -e '$T/mkd/new'"
check "names with control characters are shown escaped, on one line" sh -c "
  printf 'surfaces = ({ name = \"a\\\\nb\"; });\\n' > '$T/nl.scene' &&
  '$PEEL' '$T/nl.scene' --check 2>'$T/err'; test \$? -eq 1 && test \$(wc -l < '$T/err') -eq 1 &&
  grep -qF \"name 'a\\\\nb'\" '$T/err' &&
  '$PEEL' tests/scenes/tiny.scene --seed \"\$(printf '1\\n2')\" 2>'$T/err2'; test \$(wc -l < '$T/err2') -eq 1"
mkdir -p "$T/locked"
check "two runs into one folder: the second is refused while the first holds it" sh -c "
  flock '$T/locked' sleep 3 & sleep 0.5;
  '$PEEL' tests/scenes/tiny.scene --out '$T/locked' --quiet 2>'$T/err'; rc=\$?; wait;
  test \$rc -eq 1 && grep -q 'another run is writing into this folder' '$T/err' &&
  '$PEEL' tests/scenes/tiny.scene --out '$T/locked' --quiet"
mkdir -p "$T/stale" && : > "$T/stale/.tmp-999999999-tiny.inc" && : > "$T/stale/.tmp-999999998-scratch-abc"
check "temporary files that killed runs left are removed by the next run" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/stale' --quiet && test -z \"\$(ls -A '$T/stale' | grep '^.tmp-')\""

# ---- aging: --frames and the age setting ----
check "--frames 3: three frame folders, frames.inc, the last frame is the normal output" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/fr' --quiet --frames 3 &&
  '$PEEL' tests/scenes/tiny.scene --out '$T/fr1' --quiet &&
  for f in tiny.inc tiny_curls.inc cracks.json cracks.svg tiny_a_mask.png tiny_b_mask.png; do
    cmp '$T/fr/frames/0003/'\$f '$T/fr1/'\$f && cmp '$T/fr/'\$f '$T/fr1/'\$f || exit 1; done &&
  test -s '$T/fr/frames.inc' && test -s '$T/fr/frames/0001/tiny_f0001_a_mask.png' &&
  test ! -e '$T/fr/frames/0004'"
check "--frames: earlier frames have identifiers of their own, none of the last frame's" sh -c "
  grep -q '^#declare tiny_f0001_Names' '$T/fr/frames/0001/tiny.inc' &&
  ! grep -q '^#declare tiny_[a-zA-Z]* ' '$T/fr/frames/0001/tiny.inc' &&
  grep -q '^#declare tiny_f0001_a_Curls = mesh2' '$T/fr/frames/0001/tiny_f0001_curls.inc' &&
  ! grep -q '^#declare tiny_[a-zA-Z]* ' '$T/fr/frames/0001/tiny_f0001_curls.inc' &&
  ! grep -q 'tiny_f0001' '$T/fr/frames/0002/tiny.inc'"
check "--frames: the frames grow (more cracks, the last with all of them)" sh -c "
  c1=\$(grep -o '\"cracks\": [0-9]*' '$T/fr/frames/0001/stats.json' | awk '{s+=\$2} END {print s}') &&
  c3=\$(grep -o '\"cracks\": [0-9]*' '$T/fr/frames/0003/stats.json' | awk '{s+=\$2} END {print s}') &&
  test \$c1 -lt \$c3"
check "--frames wants 1 to 9999 (exit 2)" sh -c "
  '$PEEL' tests/scenes/tiny.scene --frames 0 2>/dev/null; test \$? -eq 2 &&
  '$PEEL' tests/scenes/tiny.scene --frames x 2>/dev/null; test \$? -eq 2 &&
  '$PEEL' tests/scenes/tiny.scene --frames 10000 2>/dev/null; test \$? -eq 2"
check "--set age=0 is fresh paint: no crack, a mask of paint only" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/age0' --quiet --set age=0 &&
  ! grep -q '\"cracks\": [1-9]' '$T/age0/stats.json' && grep -q '\"age\": 0' '$T/age0/stats.json'"

# ---- @include: beside the scene, regular files only, errors where they are ----
mkdir -p "$T/inc/elsewhere"
printf 'surfaces = ({ width = 0.2; height = 0.2; cell_size = 0.02; });\n' > "$T/inc/body.cfg"
printf '@include "body.cfg"\n' > "$T/inc/a.scene"
printf 'surfaces = ({ width = ; });\n' > "$T/inc/broken.cfg"
printf '# one\n@include "broken.cfg"\n' > "$T/inc/b.scene"
mkfifo "$T/inc/fifo.cfg" 2>/dev/null
printf '@include "fifo.cfg"\n' > "$T/inc/c.scene"
check "@include is found beside the scene, whatever the current folder" sh -c "
  cd '$T/inc/elsewhere' && '$top/$PEEL' ../a.scene --check"
check "an error inside an included file names that file and its line" sh -c "
  '$PEEL' '$T/inc/b.scene' --check 2>&1 | grep -q '^peel: $T/inc/broken.cfg:1: syntax error'"
check "@include of a FIFO is refused at once, not read forever" sh -c "
  timeout 10 '$PEEL' '$T/inc/c.scene' --check 2>&1 | grep -q 'fifo.cfg.*not a regular file'"

# ---- memory: --max-memory bounds the whole run (plus 120 MB: the curls' and
# reports' text budget of 64 MB, the program and its libraries, 2 KB a surface) ----
mkdir -p "$T/mem"
# many_surfaces FILE N DEFAULTS: a scene of N surfaces s0 ... that differ in their seed
many_surfaces() {
  {
    echo "defaults = { $3 };"
    echo 'surfaces = ('
    i=0; while [ $i -lt "$2" ]; do [ $i -gt 0 ] && echo ','; echo "{ name = \"s$i\"; seed = $i; }"; i=$((i + 1)); done
    echo ');'
  } > "$1"
}
# within_100 SCENE OUT: a run with --max-memory 100 whose peak stays below
# 100 MB plus the documented 120 (not measured under AddressSanitizer,
# whose shadow memory and quarantine multiply the peak)
case "$B" in *san*) sanitized=1 ;; *) sanitized= ;; esac
within_100() {
  "$PEEL" "$1" --out "$2" --quiet --max-memory 100 &&
    { [ -n "$sanitized" ] ||
      awk -F'"peak_rss_mb": ' 'NF > 1 { split($2, a, "}"); exit !(a[1] + 0 < 100 + 120) }' "$2/stats.json"; }
}
if command -v oiiotool > /dev/null 2>&1 && oiiotool --pattern noise:type=uniform 2048x2048 1 -d uint16 -o "$T/mem/big.png" 2>/dev/null; then
  many_surfaces "$T/mem/shared.scene" 50 'width = 0.3; height = 0.3; cell_size = 0.01; mask = { width = 64; };
    paint = { strength_break = { value = 0.8; texture = { file = "big.png"; min = 0.6; max = 1.2; }; }; };'
  check "50 surfaces sharing one 2048 x 2048 texture load it once: within --max-memory 100" \
    within_100 "$T/mem/shared.scene" "$T/mem/o1"
  check "--max-memory below the run's textures is refused before the run" sh -c "
    '$PEEL' '$T/mem/shared.scene' --out '$T/mem/o2' --quiet --max-memory 10 2>'$T/err'; test \$? -eq 1 &&
    grep -q 'the run would need 16 MB (textures 16 MB' '$T/err' && test ! -e '$T/mem/o2'"
else
  n=$((n + 1)); echo "ok $n - # skip the shared-texture memory checks: no oiiotool"
fi
many_surfaces "$T/mem/many.scene" 3000 'width = 0.1; height = 0.1; cell_size = 0.01; mask = { width = 16; };
  paint = { adhesion = 0.6; strength_break = { value = 0.8; noise = { scale = 0.05; }; }; };'
many_within_100() { within_100 "$T/mem/many.scene" "$T/mem/o3" && test "$(stat -c %s "$T/mem/o3/many_curls.inc")" -gt 100000000; }
check "3000 small surfaces (170 MB of curl text) stay within --max-memory 100" many_within_100
rm -rf "$T/mem"

# ---- heavy curls: Ctrl-C is heard while they are built, and their text has a bound ----
printf 'surfaces = ({ name = "big"; width = 1.0; height = 1.0; cell_size = 0.005;\n  paint = { adhesion = 0.3; }; curl = { max_poly = 0.0002; }; mask = { width = 64; }; });\n' > "$T/heavy.scene"
check "--max-output: curls that would need more disk stop the run first, leaving nothing" sh -c "
  '$PEEL' '$T/heavy.scene' --out '$T/hv1' --quiet --max-output 1 2>'$T/err'; test \$? -eq 1 &&
  grep -q 'the curls need more than 1 MB of disk (--max-output)' '$T/err' && test ! -e '$T/hv1' &&
  '$PEEL' '$T/heavy.scene' --max-output 0 2>/dev/null; test \$? -eq 2"
# the simulation of this scene takes well under a second; its curls, a minute
"$PEEL" "$T/heavy.scene" --out "$T/hv2" --quiet 2>"$T/hv2.err" &
hpid=$!
sleep 2
t0=$(date +%s%N)
kill -INT $hpid 2>/dev/null
wait $hpid
hrc=$?
t1=$(date +%s%N)
# (AddressSanitizer slows the curls several times over: five seconds there)
ctrlc_ms=2000
[ -n "$sanitized" ] && ctrlc_ms=5000
check "Ctrl-C while a heavy surface's curls are built: exit 1 within two seconds, nothing left" sh -c "
  test $hrc -eq 1 && grep -q 'interrupted' '$T/hv2.err' && test $(( (t1 - t0) / 1000000 )) -lt $ctrlc_ms &&
  test ! -e '$T/hv2'"

# ---- the catalogue of bad input (tests/bad/expect.txt: file|line|message) ----
while IFS='|' read -r file line msg; do
  [ -n "$file" ] || continue
  scene="tests/bad/$file"
  out="$T/bad-${file%.scene}"
  check "bad input $file: exit 1, one line, named, nothing written" sh -c "
    '$PEEL' '$scene' --out '$out' 2>'$T/err'; status=\$?
    test \$status -eq 1 || { echo \"exit \$status\"; cat '$T/err'; exit 1; }
    test \$(wc -l < '$T/err') -eq 1 || { echo 'not one line:'; cat '$T/err'; exit 1; }
    grep -q '^peel: ' '$T/err' || { cat '$T/err'; exit 1; }
    case '$msg' in *.png|*.webp:*) ;; *) grep -qF '$scene' '$T/err' || { echo 'file not named:'; cat '$T/err'; exit 1; } ;; esac
    if [ '$line' -gt 0 ]; then grep -qF '$scene:$line:' '$T/err' || { echo 'line $line not named:'; cat '$T/err'; exit 1; }; fi
    grep -qF \"$msg\" '$T/err' || { echo 'message lacks: $msg'; cat '$T/err'; exit 1; }
    test ! -e '$out' || { echo 'output written'; exit 1; }
    ! grep -q 'Sanitizer\|runtime error' '$T/err'"
done < tests/bad/expect.txt
# bad --set values (tests/bad/sets.txt: scene|KEY=VALUE|message)
while IFS='|' read -r scene arg msg; do
  [ -n "$scene" ] || continue
  check "bad --set $arg: exit 1, one line naming --set" sh -c "
    '$PEEL' '$scene' --set '$arg' --check 2>'$T/err'; test \$? -eq 1 || exit 1
    test \$(wc -l < '$T/err') -eq 1 && grep -qF -- \"$msg\" '$T/err' || { cat '$T/err'; exit 1; }"
done < tests/bad/sets.txt
# not an error but a warning: the outputs are written, and the user told why
check "a scene that makes no crack: exit 0, its outputs, and a warning saying why (tests/bad/no_crack.scene)" sh -c "
  '$PEEL' tests/bad/no_crack.scene --out '$T/nocrack' --quiet 2>'$T/err' && test -s '$T/nocrack/no_crack.inc' &&
  test \$(wc -l < '$T/err') -eq 1 &&
  grep -q \"^peel: warning: surface 'weak' made no crack: its largest stress / break strength ratio is 0.625\" '$T/err' &&
  '$PEEL' tests/bad/no_crack.scene --out '$T/nocrack' --quiet --set age=0 2>'$T/err' && test ! -s '$T/err' &&
  '$PEEL' tests/scenes/tiny.scene --out '$T/nocrack2' --quiet 2>'$T/err' && test ! -s '$T/err'"
# --set: a number for a field given as a group sets its value and keeps its
# noise and texture (also when the field comes from the defaults), and a
# list is [a, b, ...]
check "--set paint.adhesion=0.5 keeps the field's noise (the surface's own, and the defaults')" sh -c "
  '$PEEL' scenes/door.scene --set paint.adhesion=0.5 --print-scene > '$T/set1.txt' &&
  test \$(grep -c 'adhesion = { value = 0.5;' '$T/set1.txt') -eq 6 &&
  test \$(grep -A1 'adhesion = { value = 0.5;' '$T/set1.txt' | grep -c 'noise = {') -eq 6 &&
  grep -A1 'adhesion = { value = 0.5;' '$T/set1.txt' | grep -q 'noise = { scale = 0.25; octaves = 2; amplitude = 0.12; seed = 3; }' &&
  '$PEEL' scenes/door.scene --set p2:paint.adhesion=0.5 --print-scene > '$T/set2.txt' &&
  test \$(grep -c 'adhesion = { value = 0.5;' '$T/set2.txt') -eq 1 && test \$(grep -c 'adhesion = { value = 0.845;' '$T/set2.txt') -eq 4"
check "--set takes a list: paint.strength_break.dir=[0.8, 0.9, 1.1, 0.9]; a bad list is refused" sh -c "
  '$PEEL' tests/scenes/tiny.scene --set 'paint.strength_break.dir=[0.8, 0.9, 1.1, 0.9]' --print-scene |
    grep -q 'strength_break = { value = [0-9.]*; dir = \[0.8, 0.9, 1.1, 0.9\]' &&
  ! '$PEEL' tests/scenes/tiny.scene --set 'paint.strength_break.dir=[0.8, x]' --check 2>'$T/err' &&
  grep -q 'a list is \[n, n, ...\] of numbers' '$T/err' &&
  ! '$PEEL' tests/scenes/tiny.scene --set 'paint.strength_break.dir=[1, 2]' --check 2>'$T/err' &&
  grep -q \"'paint.strength_break.dir' must be a list of 4 numbers\" '$T/err'"
check "--print-scene gives a texture's whole-surface scale as the surface's size" sh -c "
  '$PEEL' scenes/wall.scene --print-scene > '$T/wall.txt' && grep -q 'scale = \[2.0, 1.5\]' '$T/wall.txt' &&
  ! grep -q 'scale = \[0.0, 0.0\]' '$T/wall.txt'"

# ---- units: the sign in metres and in millimetres ----
"$PEEL" tests/scenes/sign.scene --out "$T/sign_m" --quiet 2>/dev/null
"$PEEL" tests/scenes/sign_mm.scene --out "$T/sign_mm" --quiet 2>/dev/null
# the digits of every number, without the decimal point and leading zeros
# (0.123456 m and 123.456 mm are both 123456), comments and "units" left out
digits() { sed -E '/^"units"/d; /^\/\//d; s/\.//g; s/(^|[^0-9])0+([0-9])/\1\2/g' "$1"; }
check "units = \"mm\": the sign's cracks.json and curls are the metres' ones in millimetres, its mask the same" sh -c "
  grep -q '^\"units\": \"mm\",' '$T/sign_mm/cracks.json' && grep -q '\"width\": 600.000, \"height\": 400.000, \"cell_size\": 4.000' '$T/sign_mm/cracks.json' &&
  grep -q '\"width\": 0.600000, \"height\": 0.400000, \"cell_size\": 0.004000' '$T/sign_m/cracks.json' &&
  ! grep -q '\"units\"' '$T/sign_m/cracks.json' &&
  cmp '$T/sign_m/sign_board_mask.png' '$T/sign_mm/sign_board_mask.png'"
digits "$T/sign_m/cracks.json" > "$T/dm.txt"; digits "$T/sign_mm/cracks.json" > "$T/dmm.txt"
check "units = \"mm\": every number of cracks.json has the metres' digits (the point moved by 3)" cmp "$T/dm.txt" "$T/dmm.txt"
digits "$T/sign_m/sign_curls.inc" > "$T/cm.txt"; digits "$T/sign_mm/sign_curls.inc" > "$T/cmm.txt"
check "units = \"mm\": every number of the curls' mesh2 has the metres' digits" cmp "$T/cm.txt" "$T/cmm.txt"
check "a scene in millimetres without units (relax_dist left at 0.05) is warned about" sh -c "
  printf 'surfaces = ({ name = \"a\"; width = 600.0; height = 400.0; });\n' > '$T/mm.scene' &&
  '$PEEL' '$T/mm.scene' --check 2>'$T/err' &&
  grep -q \"warning: .*mm.scene: surface 'a': paint.relax_dist (0.05 m) is smaller than a cell (3 m).*see 'units'\" '$T/err' &&
  '$PEEL' tests/scenes/sign_mm.scene --check 2>'$T/err' && test ! -s '$T/err'"

# ---- defaults: a scene of a name and a size is lightly cracked paint ----
for size in "0.6 0.4" "1.0 0.75" "2.0 1.5" "0.2 0.3"; do
  set -- $size
  printf 'surfaces = ({ name = "a"; width = %s; height = %s; });\n' "$1" "$2" > "$T/plain.scene"
  "$PEEL" "$T/plain.scene" --out "$T/plain" --quiet 2>/dev/null
  check "defaults: a $1 x $2 surface of nothing but its size cracks lightly (cracks, <= 10 % detached, <= 100 k triangles)" awk '
    /"surfaces"/ { s = 1 } s && /"name": "a"/ {
      match($0, /"cracks": [0-9]+/); c = substr($0, RSTART + 10, RLENGTH - 10) + 0
      match($0, /"grid_cells": [0-9]+/); g = substr($0, RSTART + 14, RLENGTH - 14) + 0
      match($0, /"polygons": [0-9]+/); p = substr($0, RSTART + 12, RLENGTH - 12) + 0
      match($0, /"detached_share": [0-9.]+/); d = substr($0, RSTART + 18, RLENGTH - 18) + 0
      ok = c >= 20 && g > 0 && d <= 0.10 && d > 0 && p <= 100000
      printf "cracks %d, detached %.1f %%, triangles %d\n", c, 100 * d, p }
    END { exit !ok }' "$T/plain/stats.json"
done
check "defaults: --print-scene shows the default strength's noise and the lighter adhesion" sh -c "
  '$PEEL' scenes/plain.scene --print-scene > '$T/plain.txt' &&
  grep -A1 'strength_break = { value = 0.8;' '$T/plain.txt' | grep -q 'noise = { scale = 0.15; octaves = 4; amplitude = 0.2;' &&
  grep -q 'adhesion = { value = 0.92;' '$T/plain.txt' && grep -q 'max_cracks = 60;' '$T/plain.txt'"

# ---- the paper's Table 2: the figures within x 2 of its counts ----
table2() { # table2 SCENE CRACKS SEGMENTS AFTER_MERGE POLYGONS (the paper's)
  "$PEEL" "scenes/$1.scene" --out "$T/t2_$1" --quiet &&
  awk -v c="$2" -v s="$3" -v m="$4" -v p="$5" '
    function near(ours, paper) { return ours >= paper / 2 && ours <= paper * 2 }
    function num(key) { match(t, "\"" key "\": [0-9]+"); return substr(t, RSTART + length(key) + 4, RLENGTH - length(key) - 4) + 0 }
    /"totals"/ { t = $0 }
    END { printf "cracks %d, segments %d, after merge %d, polygons %d\n", num("cracks"), num("segments"), num("segments_after_merge"), num("polygons")
          exit !(near(num("cracks"), c) && near(num("segments"), s) && near(num("segments_after_merge"), m) && near(num("polygons"), p)) }' \
    "$T/t2_$1/stats.json"
}
check "Table 2: the door within x 2 of the paper's cracks, segments, segments after merge and polygons" table2 door 200 2900 1200 400000
check "Table 2: the shutters within x 2 of the paper's" table2 shutters 200 1500 850 150000
check "Table 2: the wall within x 2 of the paper's" table2 wall 30 700 250 130000

# ---- tiling: tile = true ----
check "tile = true: no crack ends at a border, some run on past an edge, the maps are written" sh -c "
  '$PEEL' tests/scenes/sign.scene --out '$T/tile' --quiet --set tile=true --export height,state &&
  ! grep -q '\"kind\": \"boundary\"' '$T/tile/cracks.json' && grep -q '\"kind\": \"junction\"' '$T/tile/cracks.json' &&
  grep -q '\[-0\.[0-9]*,\|\[0\.6[0-9]*[1-9][0-9]*,' '$T/tile/cracks.json' &&
  test -s '$T/tile/sign_board_height.png' &&
  '$PEEL' tests/scenes/sign.scene --out '$T/tile0' --quiet && grep -q '\"kind\": \"boundary\"' '$T/tile0/cracks.json'"

# ---- shapes: a cylinder ----
check "a cylinder: cracks.json says so, u in [0, 2 pi r), a crack across the seam is one crack; --print-scene reads back" sh -c "
  '$PEEL' scenes/pipe.scene --out '$T/pipe' --quiet --export obj &&
  grep -q '\"shape\": \"cylinder\", \"radius\": 0.050000' '$T/pipe/cracks.json' &&
  grep -o '\"points\": \[\[[^]]*\]' '$T/pipe/cracks.json' > /dev/null &&
  awk -v W=0.314159 '/\"points\"/ { n = split(\$0, a, /\],\[|\[\[|\]\]/); px = -1
      for (i = 2; i < n; i++) { split(a[i], q, \",\"); x = q[1] + 0; if (x < 0 || x >= W) bad = 1
        if (px >= 0 && (x - px > W / 2 || px - x > W / 2)) jumps++; px = x } }
    END { exit bad || !jumps }' '$T/pipe/cracks.json' &&
  grep -q '^#declare pipe_pipe_Radius = 0.050000;' '$T/pipe/pipe.inc' && grep -q 'Peel_Cylinder(pipe_pipe_Radius' '$T/pipe/pipe.inc' &&
  '$PEEL' scenes/pipe.scene --print-scene > '$T/pipe.txt' && grep -q 'shape = { type = \"cylinder\"; radius = 0.05; height = 0.8; };' '$T/pipe.txt' &&
  cp '$T/pipe.txt' '$T/readback.scene' && '$PEEL' '$T/readback.scene' --print-scene > '$T/pipe2.txt' &&
  cmp '$T/pipe.txt' '$T/pipe2.txt'"

# ---- shapes: a mesh ----
check "a mesh: the vase closes round (cracks.json says mesh, wraps, u in [0, W), a crack across the seam), its body and Peel_Mesh in vase.inc; --print-scene reads back" sh -c "
  '$PEEL' scenes/vase.scene --out '$T/vase' --quiet --export obj &&
  grep -q '\"shape\": \"mesh\", \"file\": \"vase.obj\", \"wraps\": true, \"scale\": \[0\.[0-9]*, 1\.[0-9]*\]' '$T/vase/cracks.json' &&
  W=\$(grep -o '\"width\": [0-9.]*' '$T/vase/cracks.json' | head -1 | cut -d' ' -f2) &&
  awk -v W=\$W '/\"points\"/ { n = split(\$0, a, /\],\[|\[\[|\]\]/); px = -1
      for (i = 2; i < n; i++) { split(a[i], q, \",\"); x = q[1] + 0; if (x < 0 || x >= W) bad = 1
        if (px >= 0 && (x - px > W / 2 || px - x > W / 2)) jumps++; px = x } }
    END { exit bad || !jumps }' '$T/vase/cracks.json' &&
  grep -q '^#declare vase_vase_Body = mesh2 {' '$T/vase/vase.inc' && grep -q '  Peel_Mesh(vase_vase_Body, vase_vase_Width' '$T/vase/vase.inc' &&
  test -s '$T/vase/vase_vase_curls.obj' &&
  '$PEEL' scenes/vase.scene --print-scene > '$T/vase.txt' && grep -q 'shape = { type = \"mesh\"; file = \"vase.obj\"; };' '$T/vase.txt' &&
  mkdir -p '$T/vrb' && cp scenes/vase.obj '$T/vrb/' && cp '$T/vase.txt' '$T/vrb/vase.scene' &&
  '$PEEL' '$T/vrb/vase.scene' --print-scene > '$T/vase2.txt' && cmp '$T/vase.txt' '$T/vase2.txt'"
check "a box and a sphere: cracks.json says so, with their size; --print-scene reads back" sh -c "
  '$PEEL' scenes/crate.scene --out '$T/crate' --quiet && '$PEEL' scenes/ball.scene --out '$T/ball' --quiet &&
  grep -q '\"shape\": \"box\", \"size\": \[0.500000, 0.350000, 0.400000\], \"wraps\": true, \"scale\": \[1.000000, 1.000000\]' '$T/crate/cracks.json' &&
  grep -q '\"shape\": \"sphere\", \"radius\": 0.150000, \"wraps\": true' '$T/ball/cracks.json' &&
  grep -q '  Peel_Mesh(crate_crate_Body,' '$T/crate/crate.inc' && grep -q '  Peel_Mesh(ball_ball_Body,' '$T/ball/ball.inc' &&
  for n in crate ball; do '$PEEL' scenes/\$n.scene --print-scene > '$T/'\$n.txt && '$PEEL' '$T/'\$n.txt --print-scene > '$T/'\$n.2.txt &&
    cmp '$T/'\$n.txt '$T/'\$n.2.txt || exit 1; done &&
  grep -q 'shape = { type = \"box\"; size = \[0.5, 0.35, 0.4\]; };' '$T/crate.txt' && grep -q 'shape = { type = \"sphere\"; radius = 0.15; };' '$T/ball.txt'"
check "a box's corners show no board: unbroken paint renders in the paint's colour only, edges and corners too" sh -c "
  '$PEEL' scenes/crate.scene --out '$T/crate0' --quiet --set sim.max_cracks=0 &&
  printf '#version 3.7;\n#include \"peel.inc\"\n#include \"crate.inc\"\nglobal_settings { assumed_gamma 1.0 }\ncamera { location <-0.5, 0.6, -0.6> look_at <0.25, 0.17, 0.2> angle 45 }\nbackground { rgb <0, 0, 1> }\nobject { crate_crate_Object(texture { pigment { rgb <1, 1, 1> } finish { ambient 1 diffuse 0 } }, texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }, texture { pigment { rgb <0, 1, 0> } finish { ambient 1 diffuse 0 } }) }\n' > '$T/crate0.pov' &&
  povray -D +I'$T/crate0.pov' +O'$T/crate0.png' +W160 +H120 -A +WT2 +Lpovray +L'$T/crate0' > '$T/crate0.log' 2>&1 &&
  oiiotool '$T/crate0.png' --printstats | grep -q 'Stats Max: 255 255 255 (of 255)' &&
  oiiotool '$T/crate0.png' --chsum:weight=1,-1,0 --printstats | grep -q 'Stats Max: 0.000000'"
check "scenes/vase.obj is what tools/lathe.c writes (make meshes)" sh -c "
  cc -O2 -o '$T/lathe' tools/lathe.c -lm && '$T/lathe' \$(sed -n 's/^LATHE_ARGS = //p' Makefile) '$T/vase.obj' &&
  cmp '$T/vase.obj' scenes/vase.obj && ! '$T/lathe' 2 2 '$T/x.obj' 2>/dev/null"
check "a mesh: a flat board as a mesh simulates and renders as the plane of its size (the same mask, the same pixels)" sh -c "
  '$PEEL' tests/scenes/board.scene --out '$T/board' --quiet &&
  cmp '$T/board/board_plane_mask.png' '$T/board/board_mesh_mask.png' &&
  for m in 0 1; do povray -D +Itests/scenes/board.pov +O'$T/board'\$m.png +W160 +H120 -A +WT2 Declare=Board_Mesh=\$m \
    +Lpovray +L'$T/board' > '$T/board'\$m.log 2>&1 || exit 1; ! grep -E 'Warning:|Possible' '$T/board'\$m.log || exit 1; done &&
  idiff -fail 0 -warn 0 '$T/board0.png' '$T/board1.png' > /dev/null"
check "a cylinder of paint layers: its Layered with the layer below in the base's colour is its Object pixel for pixel, in another colour it shows" sh -c "
  '$PEEL' tests/scenes/tube_layers.scene --out '$T/tubel' --quiet &&
  grep -q '  Peel_Cylinder_Layered(tubel_t_Radius, tubel_t_Height, tubel_t_Masks' '$T/tubel/tubel.inc' &&
  for m in 0 1 2; do povray -D +Itests/scenes/tube_layers.pov +O'$T/tubel'\$m.png +W120 +H120 -A +WT2 Declare=Tube_Mode=\$m \
    +Lpovray +L'$T/tubel' > '$T/tubel'\$m.log 2>&1 || exit 1; ! grep -E 'Warning:|Possible' '$T/tubel'\$m.log || exit 1; done &&
  idiff -fail 0 -warn 0 '$T/tubel0.png' '$T/tubel1.png' > /dev/null &&
  ! idiff -fail 0 -warn 0 '$T/tubel0.png' '$T/tubel2.png' > /dev/null"
check "a mesh of paint layers: the flat board's NAME_SURFACE_Layered renders as the plane's" sh -c "
  '$PEEL' tests/scenes/board_layers.scene --prefix board --out '$T/boardl' --quiet &&
  cmp '$T/boardl/board_plane_mask_2.png' '$T/boardl/board_mesh_mask_2.png' &&
  grep -q '  Peel_Mesh_Layered(board_mesh_Body, board_mesh_Width' '$T/boardl/board.inc' &&
  for m in 0 1; do povray -D +Itests/scenes/board.pov +O'$T/boardl'\$m.png +W160 +H120 -A +WT2 Declare=Board_Mesh=\$m \
    Declare=Board_Layered=1 +Lpovray +L'$T/boardl' > '$T/boardl'\$m.log 2>&1 || exit 1; ! grep -E 'Warning:|Possible' '$T/boardl'\$m.log || exit 1; done &&
  idiff -fail 0 -warn 0 '$T/boardl0.png' '$T/boardl1.png' > /dev/null &&
  ! idiff -fail 0.1 -failpercent 1 -warn 0.1 -warnpercent 1 '$T/boardl0.png' '$T/board0.png' > /dev/null"

# ---- exports: --export obj,height,normal,distance,state ----
check "--export all: OBJ curls and height, normal, distance and state maps of every surface, the other outputs unchanged" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/ex' --quiet --export all &&
  '$PEEL' tests/scenes/tiny.scene --out '$T/ex0' --quiet &&
  for f in tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png; do cmp '$T/ex/'\$f '$T/ex0/'\$f || exit 1; done &&
  for s in a b; do test -s '$T/ex/tiny_'\$s'_curls.obj' || exit 1;
    for k in height normal distance state; do test -s '$T/ex/tiny_'\$s'_'\$k.png || exit 1; done; done &&
  ! '$PEEL' tests/scenes/tiny.scene --out '$T/ex1' --quiet --export obj,heigth 2>'$T/err' &&
  grep -q \"'heigth' is none of obj, height, normal, distance, state, all\" '$T/err' && test ! -e '$T/ex1'"
if command -v oiiotool >/dev/null 2>&1; then
  check "--export: height, distance and state are 16-bit grey, the normal map 8-bit RGB, all of the mask's size" sh -c "
    m=\$(oiiotool --info '$T/ex/tiny_a_mask.png' | sed 's/^[^:]*://') && echo \"\$m\" | grep -q '1 channel, uint16 png' &&
    for k in height distance state; do test \"\$(oiiotool --info '$T/ex/tiny_a_'\$k.png | sed 's/^[^:]*://')\" = \"\$m\" || exit 1; done &&
    test \"\$(oiiotool --info '$T/ex/tiny_a_normal.png' | sed 's/^[^:]*://')\" = \"\$(echo \"\$m\" | sed 's/1 channel, uint16/3 channel, uint8/')\""
fi
if command -v assimp >/dev/null 2>&1; then
  # the OBJ through a standard reader: its triangles are the mesh2's
  for s in a b; do
    sed -n "/^#declare tiny_${s}_Curls = mesh2/,/^}/p" "$T/ex/tiny_curls.inc" |
      sed -n 's/.*face_indices { \([0-9]*\).*/\1/p' > "$T/faces_$s"
    assimp info "$T/ex/tiny_${s}_curls.obj" 2>/dev/null | sed -n 's/^Faces: *//p' > "$T/objfaces_$s"
  done
  check "--export obj: assimp reads each surface's OBJ, with the mesh2's number of triangles" sh -c "
    for s in a b; do test \$(cat '$T/faces_'\$s) -gt 0 && cmp '$T/faces_'\$s '$T/objfaces_'\$s || exit 1; done"
else
  n=$((n + 1)); echo "ok $n - # skip the OBJ reader check: no assimp (tools/deps.sh installs assimp-utils)"
fi
check "--export with --frames: the maps of the final state, in the output folder only" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/exf' --quiet --frames 2 --export height,obj &&
  test -s '$T/exf/tiny_a_height.png' && test -s '$T/exf/tiny_a_curls.obj' &&
  test -z \"\$(ls '$T/exf/frames/0001' '$T/exf/frames/0002' | grep -e height -e obj)\" &&
  cmp '$T/exf/tiny_a_height.png' '$T/ex/tiny_a_height.png'"

# ---- flakes (paint.brittleness) ----
check "paint.brittleness 0 (the default) changes nothing: the same bytes as without the key" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/fl0' --quiet --set paint.brittleness=0 &&
  '$PEEL' tests/scenes/tiny.scene --out '$T/fl00' --quiet &&
  for f in tiny.inc tiny_curls.inc cracks.json cracks.svg tiny_a_mask.png tiny_b_mask.png; do cmp '$T/fl0/'\$f '$T/fl00/'\$f || exit 1; done &&
  ! grep -q flakes '$T/fl0/cracks.json'"
check "brittle loose paint breaks off: cracks.json lists the flakes, the state map marks them, the mask shows more base" sh -c "
  '$PEEL' tests/scenes/flat.scene --out '$T/fl1' --quiet --set paint.adhesion.value=0.9 --set paint.brittleness=1 --export state &&
  '$PEEL' tests/scenes/flat.scene --out '$T/fl2' --quiet --set paint.adhesion.value=0.9 --export state &&
  grep -q '^ \"flakes\": \[' '$T/fl1/cracks.json' && grep -q '^  {\"outline\": \[\[' '$T/fl1/cracks.json' &&
  grep -q '^   \"area\": 0.0[0-9]*, \"cracks\": \[[0-9]' '$T/fl1/cracks.json' && ! grep -q flakes '$T/fl2/cracks.json' &&
  oiiotool '$T/fl1/flat_p1_state.png' --printstats | grep -q 'Max: 65535 ' &&
  ! oiiotool '$T/fl2/flat_p1_state.png' --printstats | grep -q 'Max: 65535 ' &&
  m1=\$(oiiotool '$T/fl1/flat_p1_mask.png' --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p') &&
  m2=\$(oiiotool '$T/fl2/flat_p1_mask.png' --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p') &&
  awk -v a=\"\$m1\" -v b=\"\$m2\" 'BEGIN { exit !(a + 0 < b + 0) }'"

# ---- layers (scene `layers`) ----
check "layers: a mask a layer, cracks.json says each crack's layer, NAME.inc the layered macro" sh -c "
  '$PEEL' tests/scenes/layers.scene --out '$T/ly' --quiet &&
  m=\$(oiiotool --info '$T/ly/layers_board_mask.png' | sed 's/^[^:]*://') && echo \"\$m\" | grep -q '1 channel, uint16 png' &&
  for k in _2 _3; do test \"\$(oiiotool --info '$T/ly/layers_board_mask'\$k.png | sed 's/^[^:]*://')\" = \"\$m\" || exit 1; done &&
  grep -q '\"layer\": 2, \"points\"' '$T/ly/cracks.json' && grep -q '\"layer\": 3, \"points\"' '$T/ly/cracks.json' &&
  grep -q '^#declare layers_board_Masks = array\[3\] {\"layers_board_mask.png\", \"layers_board_mask_2.png\", \"layers_board_mask_3.png\"}' '$T/ly/layers.inc' &&
  grep -q '^#macro layers_board_Layered(Textures, UnderT)' '$T/ly/layers.inc'"
check "layers: a stack of one is the paint, byte for byte" sh -c "
  printf 'name = \"o\"; surfaces = ( { name = \"b\"; width = 0.3; height = 0.2; paint = { adhesion = 0.9; }; } );\\n' > '$T/one_p.scene' &&
  printf 'name = \"o\"; surfaces = ( { name = \"b\"; width = 0.3; height = 0.2; layers = ( { adhesion = 0.9; } ); } );\\n' > '$T/one_l.scene' &&
  '$PEEL' '$T/one_p.scene' --out '$T/one_p' --quiet && '$PEEL' '$T/one_l.scene' --out '$T/one_l' --quiet &&
  for f in o.inc o_curls.inc cracks.json cracks.svg o_b_mask.png; do cmp '$T/one_p/'\$f '$T/one_l/'\$f || exit 1; done"
check "layers with --frames: every frame has its layers' masks, frames.inc points the layered macro at them" sh -c "
  '$PEEL' tests/scenes/layers.scene --out '$T/lyf' --quiet --frames 2 &&
  test -s '$T/lyf/frames/0001/layers_f0001_board_mask_3.png' && test -s '$T/lyf/frames/0002/layers_board_mask_2.png' &&
  test -s '$T/lyf/layers_board_mask_3.png' &&
  grep -q 'macro layers_Layered(I, Textures, UnderT) layers_f0001_Layered(I, Textures, UnderT)' '$T/lyf/frames.inc' &&
  grep -q 'declare layers_f0001_board_Masks\[2\] = \"frames/0001/layers_f0001_board_mask_3.png\"' '$T/lyf/frames.inc'"
if command -v povray >/dev/null 2>&1 && [ -f "$T/ly/layers.inc" ]; then
  # a mask's open area: (m - 0.5) x -1000, clamped, is 1 where it shows
  # what is under its layer; dilated 3x3 for a pixel of grace
  check "layers: rendered, each layer shows only inside the openings of the layers above (to a pixel), and each shows" sh -c "
    cd '$T/ly' && povray -D +I'$top/tests/scenes/layers.pov' +W1024 +H683 -A +WT2 +L'$top/povray' +L. +Oflat.png > pov.log 2>&1 &&
    g=\$(oiiotool layers_board_mask.png --subc 0.5 --mulc -1000 --clamp:min=0:max=1 --dilate 3x3 \
      flat.png --ch G --subc 0.5 --mulc 1000 --clamp:min=0:max=1 --swap --mulc -1 --addc 1 --mul --printstats | sed -n 's/.*Max: *\\([0-9.]*\\).*/\\1/p') &&
    b=\$(oiiotool layers_board_mask.png --subc 0.5 --mulc -1000 --clamp:min=0:max=1 \
      layers_board_mask_2.png --subc 0.5 --mulc -1000 --clamp:min=0:max=1 --mul --dilate 3x3 \
      flat.png --ch B --subc 0.5 --mulc 1000 --clamp:min=0:max=1 --swap --mulc -1 --addc 1 --mul --printstats | sed -n 's/.*Max: *\\([0-9.]*\\).*/\\1/p') &&
    sg=\$(oiiotool flat.png --ch G --printstats | sed -n 's/.*Max: *\\([0-9.]*\\).*/\\1/p') &&
    sb=\$(oiiotool flat.png --ch B --printstats | sed -n 's/.*Max: *\\([0-9.]*\\).*/\\1/p') &&
    echo \"outside: layer 2 \$g, layer 3 \$b; shown: \$sg \$sb\" &&
    awk -v g=\"\$g\" -v b=\"\$b\" -v sg=\"\$sg\" -v sb=\"\$sb\" 'BEGIN { exit !(g == 0 && b == 0 && sg > 0.5 && sb > 0.5) }'"
  check "layers: the layered surface renders with its curls" sh -c "
    cd '$T/ly' && povray -D +I'$top/tests/scenes/layers.pov' +W160 +H107 -A +WT2 Declare=Layers_Curls=1 +L'$top/povray' +L. +Ocurls.png > pov2.log 2>&1 && test -s curls.png"
else
  n=$((n + 1)); echo "ok $n - # skip the layer renders: no povray"
  n=$((n + 1)); echo "ok $n - # skip the layer renders: no povray"
fi

# ---- determinism and golden files ----
check "the tiny scene runs" "$PEEL" tests/scenes/tiny.scene --out "$T/t1" --quiet
"$PEEL" tests/scenes/tiny.scene --out "$T/t2" --quiet 2>/dev/null
check "same scene and seed: byte-identical outputs" sh -c "
  for f in tiny.inc tiny_curls.inc cracks.json cracks.svg tiny_a_mask.png tiny_b_mask.png; do cmp '$T/t1/'\$f '$T/t2/'\$f || exit 1; done"
check "another seed: another network" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/t3' --quiet --seed 9 && ! cmp -s '$T/t1/cracks.json' '$T/t3/cracks.json'"
check "the hash of the tiny scene's outputs is the recorded one" sh -c "
  cd '$T/t1' && cat tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png tiny_b_mask.png | sha256sum | cut -c1-64 > '$T/hash' &&
  cmp '$T/hash' '$top/tests/golden/tiny.sha256'"
check "golden tiny.inc" cmp "$T/t1/tiny.inc" tests/golden/tiny.inc
check "golden tiny_curls.inc" cmp "$T/t1/tiny_curls.inc" tests/golden/tiny_curls.inc
check "golden cracks.json" cmp "$T/t1/cracks.json" tests/golden/tiny_cracks.json
check "stats.json has the fields of interfaces.md" sh -c "
  for k in '\"scene\"' '\"surfaces\"' '\"totals\"' '\"cracks\"' '\"segments\"' '\"segments_after_merge\"' \
           '\"grid_cells\"' '\"polygons\"' '\"sim_seconds\"' '\"peak_rss_mb\"'; do grep -q \"\$k\" '$T/t1/stats.json' || exit 1; done"
check "masks are 16-bit grey of the scene's size" sh -c "
  oiiotool --info -v '$T/t1/tiny_a_mask.png' | grep -Eq '96 x +64, 1 channel, uint16'"

# ---- textures: PNG read by peel itself, other formats through the plugin ----
check "build/peel links no OpenImageIO (loaded only for a texture that is not PNG)" sh -c "
  ldd '$PEEL' | grep -q libpng && ! ldd '$PEEL' | grep -q OpenImageIO"
mkdir -p "$T/tex"
cp textures/door_strength.png "$T/tex/s.png"
oiiotool textures/door_strength.png -d uint16 -o "$T/tex/s.tif" 2>/dev/null
cat > "$T/tex/png.scene" <<'EOF2'
name = "tex";
surfaces = ({ name = "a"; width = 0.4; height = 0.3; cell_size = 0.01; seed = 3;
  paint = { strength_break = { value = 0.8; texture = { file = "s.png"; min = 0.5; max = 1.6; }; }; }; });
EOF2
sed 's/s\.png/s.tif/' "$T/tex/png.scene" > "$T/tex/tif.scene"
check "a TIFF texture (through the plugin beside peel) simulates as the PNG it was made from" sh -c "
  '$PEEL' '$T/tex/png.scene' --out '$T/tex/p' --quiet &&
  env -u PEEL_OIIO_PLUGIN '$PEEL' '$T/tex/tif.scene' --out '$T/tex/t' --quiet &&
  cmp '$T/tex/p/cracks.json' '$T/tex/t/cracks.json' &&
  grep -q '\"cracks\": [1-9]' '$T/tex/p/stats.json'"
check "a TIFF texture without the plugin: one message naming it, exit 1" sh -c "
  PEEL_OIIO_PLUGIN=/nonexistent.so '$PEEL' '$T/tex/tif.scene' --out '$T/tex/n' --quiet 2>'$T/tex/err'; test \$? -eq 1 &&
  grep -q 's.tif' '$T/tex/err' && grep -q 'not a PNG' '$T/tex/err' && test \$(wc -l < '$T/tex/err') -eq 1"

# ---- many surfaces with large curls: one scratch file a run, whatever the open-file limit ----
{
  echo 'name = "many"; surfaces = ('
  for i in 1 2 3 4 5 6 7 8 9 10 11 12; do
    [ $i -gt 1 ] && echo ','
    echo "{ name = \"s$i\"; width = 1.5; height = 1.5; cell_size = 0.01; seed = $i;
      paint = { strength_break = { value = 0.8; noise = { scale = 0.2; amplitude = 0.2; }; };
                relax_dist = 0.05; adhesion = 0.78; }; sim = { max_cracks = 100; }; mask = { width = 64; }; }"
  done
  echo ');'
} > "$T/many.scene"
check "12 surfaces whose curls spill past the memory budget run under a soft limit of 30 open files" sh -c "
  ulimit -Sn 30 && '$PEEL' '$T/many.scene' --out '$T/many' --quiet &&
  test \$(grep -c 'mesh2 {' '$T/many/many_curls.inc') -eq 12 && test \$(ls -A '$T/many' | grep -c tmp) -eq 0"

# ---- a failed run leaves earlier outputs as they were ----
cp -r "$T/t1" "$T/keep"
check "a failing run (--set out of range) exits 1 and changes nothing" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/t1' --set paint.relax_dist=-1 2>/dev/null; test \$? -eq 1 &&
  diff -r '$T/t1' '$T/keep' && test -z \"\$(ls -a '$T/t1' | grep tmp)\""
check "--set on one surface changes only that surface" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/t4' --quiet --set b:sim.max_cracks=1 &&
  grep -q '\"name\": \"a\", \"cracks\": 6' '$T/t4/stats.json' && grep -q '\"name\": \"b\", \"cracks\": 1' '$T/t4/stats.json'"
check "--debug writes the field pictures" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/t5' --quiet --debug &&
  for k in ratio deformation shear detached; do test -s '$T/t5/tiny_a_'\$k.png || exit 1; done"

# ---- interrupted and concurrent runs ----
cat > "$T/slow.scene" <<'EOS'
name = "slow";
surfaces = ({ name = "s"; width = 12.0; height = 12.0; cell_size = 0.01; seed = 1;
  paint = { adhesion = 2.0; }; sim = { max_cracks = 100000; }; mask = { width = 64; }; });
EOS
for sig in INT TERM; do
  mkdir -p "$T/int-$sig" && echo "earlier output" > "$T/int-$sig/slow.inc" && cp "$T/int-$sig/slow.inc" "$T/int-$sig.keep"
  "$PEEL" "$T/slow.scene" --out "$T/int-$sig" --quiet 2>"$T/int-$sig.err" &
  pid=$!
  sleep 1
  kill -$sig $pid
  wait $pid
  echo $? > "$T/int-$sig.status"
  check "SIG$sig: exit 1, 'interrupted', earlier output intact, no temporary file" sh -c "
    test \$(cat '$T/int-$sig.status') -eq 1 && grep -q 'interrupted' '$T/int-$sig.err' &&
    cmp '$T/int-$sig/slow.inc' '$T/int-$sig.keep' && test \$(ls -A '$T/int-$sig' | wc -l) -eq 1"
done
"$PEEL" tests/scenes/tiny.scene --out "$T/seq-tiny" --quiet
"$PEEL" tests/scenes/alloc.scene --out "$T/seq-alloc" --quiet
"$PEEL" tests/scenes/tiny.scene --out "$T/par-tiny" --quiet & p1=$!
"$PEEL" tests/scenes/alloc.scene --out "$T/par-alloc" --quiet & p2=$!
wait $p1; wait $p2
check "two simulations at once into two folders do not interfere" sh -c "
  for f in tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png; do cmp '$T/seq-tiny/'\$f '$T/par-tiny/'\$f || exit 1; done &&
  for f in alloc.inc cracks.json alloc_b_mask.png; do cmp '$T/seq-alloc/'\$f '$T/par-alloc/'\$f || exit 1; done"
check "one thread or two: the same outputs" sh -c "
  '$PEEL' tests/scenes/tiny.scene --out '$T/one' --quiet --threads 1 &&
  for f in tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png tiny_b_mask.png; do cmp '$T/one/'\$f '$T/seq-tiny/'\$f || exit 1; done"
if ! command -v valgrind >/dev/null 2>&1; then
  echo "# skipped: the valgrind check (valgrind is not installed; tools/deps.sh installs it)"
elif [ "$B" = build ]; then
  check "valgrind memcheck: no errors, no leaks of peel's own" sh -c "
    valgrind --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite \
      '$PEEL' tests/scenes/alloc.scene --out '$T/vg' --quiet --threads 1 > '$T/vg.log' 2>&1 ||
      { tail -30 '$T/vg.log'; exit 1; }
    grep -q 'ERROR SUMMARY: 0 errors' '$T/vg.log'"
fi

# ---- POV-Ray, for real ----
# the reference renders' options, as make refresh-references uses them
ref_pov() { sed -n "s/^$1 = //p" tests/ref/povray.mk; }
REF_TINY_POV=$(ref_pov REF_TINY_POV)
REF_FIGURE_POV=$(ref_pov REF_FIGURE_POV)
if command -v povray >/dev/null 2>&1; then
  check "the reference renders' options are read" test -n "$REF_TINY_POV" -a -n "$REF_FIGURE_POV"
  (cd "$T/t1" && povray -D +I"$top/tests/scenes/tiny.pov" +O"$T/tiny_raw.png" $REF_TINY_POV \
     +L"$top/povray" +L"$T/t1" >"$T/pov.log" 2>&1)
  echo $? > "$T/pov.status"
  check "the generated .inc renders in POV-Ray" sh -c "test \$(cat '$T/pov.status') -eq 0"
  check "POV-Ray parses it with no warning" sh -c "! grep -E 'Warning:|Possible' '$T/pov.log'"
  check "striped paint on the curls (uv_mapping of the curls' uvs) renders without warnings" sh -c "
    cd '$T/t1' && povray -D +WT2 +I'$top/tests/scenes/stripes.pov' +O'$T/stripes.png' +W120 +H80 -A \
      +L'$top/povray' +L. > '$T/stripes.log' 2>&1 && ! grep -E 'Warning:|Possible' '$T/stripes.log'"
  # the curls in their own include: a render that declares Peel_No_Curls
  # never opens it (it renders without the file), one that does not needs it
  cp -r "$T/t1" "$T/nocurls" && rm "$T/nocurls/tiny_curls.inc"
  check "Peel_No_Curls: the render does not read NAME_curls.inc; without it, it does" sh -c "
    cd '$T/nocurls' && povray -D +I'$top/tests/scenes/tiny.pov' +O'$T/nocurls.png' +W60 +H40 -A \
      Declare=Peel_No_Curls=1 +L'$top/povray' +L. > '$T/nocurls.log' 2>&1 &&
    ! povray -D +I'$top/tests/scenes/tiny.pov' +O'$T/nocurls2.png' +W60 +H40 -A \
      +L'$top/povray' +L. > '$T/nocurls2.log' 2>&1 && grep -q 'tiny_curls.inc' '$T/nocurls2.log'"
  # --prefix: two simulations of one scene in one .pov
  "$PEEL" tests/scenes/tiny.scene --prefix tinyA --out "$T/twoA" --quiet 2>/dev/null
  "$PEEL" tests/scenes/tiny.scene --prefix tinyB --seed 5 --out "$T/twoB" --quiet 2>/dev/null
  cat > "$T/two.pov" <<'POV'
#version 3.7;
#include "peel.inc"
#include "materials/primer.inc"
#include "materials/wood.inc"
#include "tinyA.inc"
#include "tinyB.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 0.1, -0.6> look_at <0.3, 0.1, 0> }
light_source { <-1, 2, -3> color rgb 1.3 }
object { tinyA_Object(0, Peel_Paint, Peel_Base, Peel_Underside) }
object { tinyB_Object(0, Peel_Paint, Peel_Base, Peel_Underside) translate x * 0.32 }
POV
  check "--prefix: two simulations of one scene (another seed) render in one .pov, each under its own names" sh -c "
    test -s '$T/twoA/tinyA.inc' && test -s '$T/twoB/tinyB_curls.inc' && test -s '$T/twoB/tinyB_a_mask.png' &&
    ! cmp -s '$T/twoA/tinyA_a_mask.png' '$T/twoB/tinyB_a_mask.png' &&
    povray -D +I'$T/two.pov' +O'$T/two.png' +W80 +H40 -A +Lpovray +L'$T/twoA' +L'$T/twoB' > '$T/two.log' 2>&1 &&
    ! grep -E 'Warning:|Possible' '$T/two.log' &&
    '$PEEL' tests/scenes/tiny.scene --prefix 'a-b' --check 2>'$T/err'; test \$? -eq 1 && grep -q 'must be an identifier' '$T/err'"
  # tools/render.sh: two bands in two processes are the pixels of one render
  check "render.sh: a still in two bands of rows equals one whole render, pixel for pixel, wherever the split (-s moves it)" sh -c "
    cd '$T/t1' && sh '$top/tools/render.sh' -W 120 -H 81 -L '$top/povray' -L . '$top/tests/scenes/tiny.pov' '$T/bands.png' >/dev/null &&
    povray -D +I'$top/tests/scenes/tiny.pov' +O'$T/whole.png' +W120 +H81 +FN16 +Q9 +A0.05 +AM2 +R3 +WT1 \
      +L'$top/povray' +L. > '$T/whole.log' 2>&1 &&
    oiiotool '$T/whole.png' -d uint8 -o '$T/whole8.png' && idiff -fail 0 -warn 0 '$T/bands.png' '$T/whole8.png' >/dev/null &&
    echo '120 81 9' > '$T/split' && sh '$top/tools/render.sh' -W 120 -H 81 -s '$T/split' -L '$top/povray' -L . \
      '$top/tests/scenes/tiny.pov' '$T/bands2.png' >/dev/null && cmp '$T/bands.png' '$T/bands2.png' &&
    awk '\$1 == 120 && \$2 == 81 && \$3 > 9 && \$3 < 81 {ok = 1} END {exit !ok}' '$T/split'"
  check "render.sh refuses a -D that is not NAME=NUMBER, and a bad size" sh -c "
    ! sh tools/render.sh -D 'A=\\\"x\\\"' tests/scenes/tiny.pov '$T/no.png' 2>'$T/err' && grep -q 'NAME=NUMBER' '$T/err' &&
    ! sh tools/render.sh -W 0 tests/scenes/tiny.pov '$T/no.png' 2>'$T/err' && grep -q 'from 1 to 16384' '$T/err' && test ! -e '$T/no.png'"
  oiiotool "$T/tiny_raw.png" --eraseattrib ".*" --nosoftwareattrib -o "$T/tiny.png" 2>/dev/null
  check "the render matches the reference image (idiff)" \
    idiff -fail 0.02 -failpercent 0.5 -warn 0.02 -warnpercent 0.5 "$T/tiny.png" tests/ref/tiny.png
  # the comparison must be able to fail: darken a band of the render
  oiiotool "$T/tiny.png" --fill:color=0,0,0 200x20+20+70 -o "$T/altered.png" 2>/dev/null
  check "an altered render fails the same comparison" sh -c "
    idiff -fail 0.02 -failpercent 0.5 -warn 0.02 -warnpercent 0.5 '$T/altered.png' tests/ref/tiny.png; test \$? -ge 1"
  # small, fast versions of the three figures against their references
  printf '#version 3.7;\n' > "$T/none.inc"
  for fig in door shutters wall; do
    "$PEEL" scenes/$fig.scene --out "$T/fig-$fig" --quiet 2>/dev/null
    povray -D +Ipovray/$fig.pov +O"$T/${fig}_raw.png" $REF_FIGURE_POV +Lpovray +L"$T/fig-$fig" \
      +HI"$T/none.inc" > "$T/$fig.log" 2>&1
    oiiotool "$T/${fig}_raw.png" --eraseattrib ".*" --nosoftwareattrib -o "$T/${fig}_small.png" 2>/dev/null
    check "$fig, small: the render matches tests/ref/${fig}_small.png (idiff)" \
      idiff -fail 0.05 -failpercent 1 -warn 0.05 -warnpercent 1 "$T/${fig}_small.png" "tests/ref/${fig}_small.png"
    # a real change must fail: the same scene with another seed
    "$PEEL" scenes/$fig.scene --out "$T/fig2-$fig" --quiet --seed 1 2>/dev/null
    povray -D +Ipovray/$fig.pov +O"$T/${fig}_alt.png" $REF_FIGURE_POV +Lpovray +L"$T/fig2-$fig" \
      +HI"$T/none.inc" > "$T/$fig.log" 2>&1
    check "$fig, small: another seed fails the same comparison" sh -c "
      idiff -fail 0.05 -failpercent 1 -warn 0.05 -warnpercent 1 '$T/${fig}_alt.png' 'tests/ref/${fig}_small.png'; test \$? -ge 1"
  done
  # daylight (povray/daylight.inc): radiosity through tools/render.sh, the
  # samples of the whole picture shared by both bands
  check "daylight: render.sh renders a radiosity scene (door.pov) to the same bytes twice, with no seam between its bands" sh -c "
    for k in 1 2; do sh tools/render.sh -W 160 -H 120 -L povray -L '$T/fig-door' -I '$T/none.inc' -l '$T/rad'\$k.log povray/door.pov '$T/rad'\$k.png >/dev/null || exit 1; done &&
    cmp '$T/rad1.png' '$T/rad2.png' && grep -q 'Radiosity samples' '$T/rad1.log' &&
    oiiotool '$T/rad1.png' --cut 160x119+0+0 '$T/rad1.png' --cut 160x119+0+1 --absdiff -d uint8 -o '$T/radrows.png' && oiiotool --dumpdata '$T/radrows.png' |
    awk -F'[(): ,]+' '/Pixel/ { r = \$4; d[r] += \$5 + \$6 + \$7 } END {
      # row r: rows r and r + 1; the bands meet between rows 59 and 60
      n = 0; k = 0; for (r in d) if (r != 59) { n++; if (d[r] >= d[59]) k++ }
      printf \"seam %.3f; %d of %d other pairs of rows differ as much or more\\n\", d[59], k, n; exit !(k >= n * 0.1) }'"
  check "daylight: the picture without radiosity (Peel_Radiosity = 0) also renders, and differs" sh -c "
    sh tools/render.sh -W 80 -H 60 -D Peel_Radiosity=0 -L povray -L '$T/fig-door' -I '$T/none.inc' povray/door.pov '$T/norad.png' >/dev/null &&
    sh tools/render.sh -W 80 -H 60 -L povray -L '$T/fig-door' -I '$T/none.inc' povray/door.pov '$T/rad80.png' >/dev/null &&
    ! cmp -s '$T/norad.png' '$T/rad80.png'"
  # crevices (peel.inc's Peel_Crevice, Peel_Lips): only cracks and lips darken
  check "Peel_Crevice and Peel_Lips darken the cracks and their lips: the render darker, no pixel lighter, most of the paint as it was" sh -c "
    cd '$T/t1' && for c in 0 1; do povray -D +I'$top/tests/scenes/tiny.pov' +O\"cr\$c.png\" +W240 +H160 -A +WT2 \
      Declare=Peel_Crevice=\$c Declare=Peel_Lips=\$c +L'$top/povray' +L. > \"cr\$c.log\" 2>&1 || exit 1;
      ! grep -E 'Warning:|Possible' \"cr\$c.log\" || exit 1; done &&
    lo=\$(oiiotool cr0.png cr1.png --sub --chsum --printstats | sed -n 's/.*Min: *\\([-0-9.e]*\\).*/\\1/p') &&
    avg=\$(oiiotool cr0.png cr1.png --sub --chsum --printstats | sed -n 's/.*Avg: *\\([-0-9.e]*\\).*/\\1/p') &&
    same=\$(idiff -fail 0 cr0.png cr1.png | sed -n 's/.*(\\([0-9.]*\\)%).*/\\1/p' | head -1) &&
    echo \"darker by \$avg on average, at least \$lo; \$same % of pixels changed\" &&
    awk -v lo=\"\$lo\" -v avg=\"\$avg\" -v same=\"\$same\" 'BEGIN { exit !(lo > -0.02 && avg > 0.002 && same < 50) }'"
  check "the cracks render darker than the bare base far from them (the door up close, in daylight)" sh -c "
    povray -D +Ipovray/door_close.pov +O'$T/dc.png' +W160 +H120 -A +WT1 +Lpovray +L'$T/fig-door' +HI'$T/none.inc' Declare=Peel_Crevice=0 > '$T/dc0.log' 2>&1 &&
    povray -D +Ipovray/door_close.pov +O'$T/dc1.png' +W160 +H120 -A +WT1 +Lpovray +L'$T/fig-door' +HI'$T/none.inc' > '$T/dc1.log' 2>&1 &&
    a=\$(oiiotool '$T/dc.png' '$T/dc1.png' --sub --chsum --printstats | sed -n 's/.*Avg: *\\([-0-9.e]*\\).*/\\1/p') &&
    echo \"darker by \$a on average\" && awk -v a=\"\$a\" 'BEGIN { exit !(a > 0.001) }'"
  # every material of povray/materials/ parses and renders (the new ones and
  # the old names kept), and declares what its kind must
  check "every material of povray/materials/ renders without warnings and declares its Peel_Paint/Peel_Underside or Peel_Base" sh -c "
    for f in povray/materials/*.inc; do m=\$(basename \$f .inc); k=0; grep -q 'declare Peel_Base =' \$f && k=1;
      printf '#version 3.7;\\n#declare Peel_Material_File = \"materials/%s.inc\";\\n#declare Peel_Kind = %s;\\n' \$m \$k > '$T/mat.inc' &&
      povray -D +Itests/scenes/material.pov +O'$T/mat_'\$m.png +W64 +H48 -A +WT2 +Lpovray +HI'$T/mat.inc' > '$T/mat_'\$m.log 2>&1 &&
      ! grep -E 'Warning:|Possible' '$T/mat_'\$m.log || { echo \"material \$m\"; exit 1; }; done &&
    for m in gloss weathered primer wood plaster metal wallpaper oldwood limeplaster chalkgreen chalkblue rollerpaint; do test -s '$T/mat_'\$m.png || exit 1; done"
  # units: the sign in millimetres renders as in metres, with Peel_Unit
  check "units = \"mm\" with Peel_Unit = 0.001 renders the sign as in metres (board depth, materials); without it, a warning" sh -c "
    povray -D +Itests/scenes/sign.pov +O'$T/sign_m.png' +W160 +H120 -A +WT2 +Lpovray +L'$T/sign_m' > '$T/sm.log' 2>&1 &&
    povray -D +Itests/scenes/sign.pov +O'$T/sign_mm.png' +W160 +H120 -A +WT2 Declare=Peel_Unit=0.001 +Lpovray +L'$T/sign_mm' > '$T/smm.log' 2>&1 &&
    idiff -fail 0.02 -failpercent 0.5 -warn 0.02 -warnpercent 0.5 '$T/sign_m.png' '$T/sign_mm.png' > /dev/null &&
    ! grep -q 'Parse Warning' '$T/smm.log' &&
    povray -D +Itests/scenes/sign.pov +O'$T/sign_bad.png' +W16 +H12 -A +Lpovray +L'$T/sign_mm' 2>&1 | tr -s '\n ' '  ' | grep -q 'sign is in mm: declare'"
  check "a cylinder renders round the y axis with its curls (pipe.pov), no warning" sh -c "
    povray -D +Ipovray/pipe.pov +O'$T/pipe.png' +W64 +H64 -A +WT2 +Lpovray +L'$T/pipe' > '$T/pipe.log' 2>&1 &&
    ! grep -E 'Warning:|Possible' '$T/pipe.log'"
  check "a mesh, a box and a sphere render with their masks and curls (vase.pov, crate.pov, ball.pov), no warning" sh -c "
    for n in vase crate ball; do povray -D +Ipovray/\$n.pov +O'$T/'\$n.png +W64 +H64 -A +WT2 +Lpovray +L'$T/'\$n > '$T/'\$n.log 2>&1 &&
      ! grep -E 'Warning:|Possible' '$T/'\$n.log || exit 1; done"
  check "a cylinder's frames render through frames.inc (each surface through its own macro)" sh -c "
    '$PEEL' scenes/pipe.scene --out '$T/pipef' --quiet --frames 2 &&
    printf '#version 3.7;\\n#include \"peel.inc\"\\n#declare pipe_Frame = 1;\\n#include \"frames.inc\"\\nglobal_settings { assumed_gamma 1.0 }\\ncamera { location <0, 0.4, -1.4> look_at <0, 0.4, 0> }\\nlight_source { <-1, 2, -2> color rgb 1 }\\nobject { pipe_Object(0, texture { pigment { rgb 1 } }, texture { pigment { rgb 0 } }, texture { pigment { rgb 0.5 } }) }\\n' > '$T/pipef.pov' &&
    povray -D +I'$T/pipef.pov' +O'$T/pipef.png' +W48 +H48 -A +Lpovray +L'$T/pipef' > '$T/pipef.log' 2>&1 &&
    ! grep -E 'Warning:|Possible' '$T/pipef.log'"
  # grime from the distance map (peel.inc's Peel_Grime)
  check "Peel_Grime darkens the paint near the cracks where a distance map is beside the mask, and nothing without one" sh -c "
    '$PEEL' tests/scenes/tiny.scene --out '$T/grime' --quiet --export distance &&
    cd '$T/grime' && for g in 0 0.6; do povray -D +I'$top/tests/scenes/tiny.pov' +O\"g\$g.png\" +W120 +H80 -A +WT2 \
      Declare=Peel_Grime=\$g +L'$top/povray' +L. > \"g\$g.log\" 2>&1 || exit 1; done &&
    ! idiff -fail 0.004 -failpercent 0.5 -warn 0.004 -warnpercent 0.5 g0.png g0.6.png > /dev/null &&
    oiiotool g0.6.png --printstats | grep -q . &&
    cd '$T/t1' && povray -D +I'$top/tests/scenes/tiny.pov' +O'$T/ng.png' +W120 +H80 -A +WT2 Declare=Peel_Grime=0.6 \
      +L'$top/povray' +L. > '$T/ng.log' 2>&1 &&
    povray -D +I'$top/tests/scenes/tiny.pov' +O'$T/ng0.png' +W120 +H80 -A +WT2 +L'$top/povray' +L. > '$T/ng0.log' 2>&1 &&
    idiff -fail 0 -warn 0 '$T/ng.png' '$T/ng0.png' > /dev/null"
  # Peel_Texture: the mask on an object of one's own, through its uvs
  cat > "$T/uvquad.pov" <<'POV'
#version 3.7;
#include "peel.inc"
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0.5, 0.5, -2> look_at <0.5, 0.5, 0> right x up y }
#declare T_P = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#declare T_B = texture { pigment { rgb 0 } finish { ambient 1 diffuse 0 } }
mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
  uv_vectors { 4, <0,0>, <1,0>, <1,1>, <0,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  uv_mapping Peel_Texture("door_p1_mask.png", T_P, T_B)
}
POV
  povray -D +I"$T/uvquad.pov" +O"$T/uvquad.png" +W128 +H128 -A +WT2 +Lpovray +L"$T/fig-door" > "$T/uvquad.log" 2>&1
  oiiotool "$T/fig-door/door_p1_mask.png" --ch Y,Y,Y --resize 128x128 -d uint8 -o "$T/uvmask.png" 2>/dev/null
  oiiotool "$T/uvquad.png" -d uint8 -o "$T/uvquad8.png" 2>/dev/null
  oiiotool "$T/uvmask.png" --flip -o "$T/uvflip.png" 2>/dev/null
  check "Peel_Texture puts the mask on a uv-mapped object of one's own, the right way up" sh -c "
    idiff -fail 0.5 -failpercent 3 -warn 0.5 -warnpercent 3 '$T/uvquad8.png' '$T/uvmask.png' &&
    { idiff -fail 0.5 -failpercent 3 -warn 0.5 -warnpercent 3 '$T/uvquad8.png' '$T/uvflip.png'; test \$? -ge 1; }"
  # the whole pipeline in a scratch copy: make door.png, twice, and PAINT=
  mkdir -p "$T/proj"
  cp -r Makefile LICENSE app src include povray scenes textures tests tools "$T/proj/" 2>/dev/null
  mkdir -p "$T/proj/build" && cp "$B/peel" "$T/proj/build/peel" && touch "$T/proj/build/.deps-ok"
  check "reading the Makefile writes nothing (make -n door.png leaves no file)" sh -c "
    make -n -C '$T/proj' door.png >/dev/null 2>&1; test ! -e '$T/proj/build/render' && test ! -e '$T/proj/build/door'"
  check "make refuses PAINT, BASE, WIDTH, HEIGHT and QUALITY that would reach a shell or POV-Ray raw" sh -c "
    cd '$T/proj' &&
    ! make -s door.png 'PAINT=\`touch $T/pwned\`gloss' >/dev/null 2>&1 && test ! -e '$T/pwned' &&
    ! make -s door.png 'PAINT=gloss\"; #declare Peel_Depth=1; //' >/dev/null 2>&1 &&
    ! make -s door.png 'BASE=wood \$\$(touch $T/pwned)' >/dev/null 2>&1 && test ! -e '$T/pwned' &&
    ! make -s door.png 'WIDTH=80 +O$T/elsewhere.png' >/dev/null 2>&1 && test ! -e '$T/elsewhere.png' &&
    timeout 20 make -s door.png HEIGHT=-5 2>&1 | grep -q 'HEIGHT must be' &&
    make -s door.png QUALITY=bogus 2>&1 | grep -q 'QUALITY must be draft or final'"
  check "PAINT= from the environment is not read (only the command line)" sh -c "
    cd '$T/proj' && PAINT=primer make -n door.png 2>/dev/null | grep -q 'chalkgreen on oldwood'"
  check "make door.png renders the door" make -s -j2 -C "$T/proj" door.png WIDTH=96 HEIGHT=72 QUALITY=draft
  # installed, and used from a folder of one's own: a scene with a TIFF
  # texture (the plugin found from bin/) and a .pov that includes peel.inc
  # by name, from share/peel/povray
  mkdir -p "$T/user"
  oiiotool textures/wall_strength.png -o "$T/user/weak.tif" 2>/dev/null
  printf 'name = "sign";\nsurfaces = ({ name = "board"; width = 0.6; height = 0.3; cell_size = 0.006;\n  paint = { adhesion = 0.9; strength_break = { value = 0.9; texture = { file = "weak.tif"; min = 0.6; max = 1.3; }; }; }; });\n' > "$T/user/sign.scene"
  cat > "$T/user/sign.pov" <<'POV'
#version 3.7;
#include "peel.inc"
#include "materials/primer.inc"
#include "materials/wood.inc"
#include "sign.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 0.15, -0.8> look_at <0.3, 0.15, 0> }
light_source { <-1, 2, -3> color rgb 1.3 }
object { sign_Object(Peel_Index(sign_Names, "board"), Peel_Paint, Peel_Base, Peel_Underside) }
POV
  # two paints and two simulations in one scene of one's own
  cat > "$T/user/two.pov" <<'POV'
#version 3.7;
#include "peel.inc"
#include "materials/gloss.inc"
#include "materials/primer.inc"
#include "materials/wood.inc"
#include "sign.inc"
#include "tiny.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 0.15, -1.0> look_at <0.4, 0.15, 0> }
light_source { <-1, 2, -3> color rgb 1.3 }
object { sign_Object(0, Peel_Gloss_Paint, Peel_Wood_Base, Peel_Gloss_Underside) }
object { tiny_Object(0, Peel_Primer_Paint, Peel_Wood_Base, Peel_Primer_Underside) translate x * 0.65 }
POV
  check "make install PREFIX=: a user's scenes and .pov, outside the checkout, render with the installed peel (two paints, two simulations)" sh -c "
    make -s -C '$T/proj' install PREFIX='$T/pfx' > /dev/null &&
    test -x '$T/pfx/bin/peel' && test -f '$T/pfx/lib/peel/peel_oiio.so' && test -f '$T/pfx/share/peel/povray/peel.inc' &&
    cd '$T/user' && env -u PEEL_OIIO_PLUGIN '$T/pfx/bin/peel' sign.scene --out out --quiet && test -s out/sign_board_mask.png &&
    povray -D +Isign.pov +Osign.png +W64 +H32 -A +L'$T/pfx/share/peel/povray' +Lout > pov.log 2>&1 && test -s sign.png &&
    '$T/pfx/bin/peel' '$top/tests/scenes/tiny.scene' --out tinyout --quiet &&
    povray -D +Itwo.pov +Otwo.png +W64 +H32 -A +L'$T/pfx/share/peel/povray' +Lout +Ltinyout > two.log 2>&1 && test -s two.png &&
    '$T/pfx/bin/peel-render' -W 64 -H 32 -L out -L tinyout two.pov two2.png > render.log && test -s two2.png &&
    grep -q 'two2.png in' render.log && test -z \"\$(ls -A | grep '^.render')\""
  cp "$T/proj/door.png" "$T/door1.png" 2>/dev/null
  rm -f "$T/proj/door.png"
  check "two renders give the same bytes" sh -c "
    make -s -C '$T/proj' door.png WIDTH=96 HEIGHT=72 QUALITY=draft && cmp '$T/door1.png' '$T/proj/door.png'"
  check "two anti-aliased renders give the same bytes" sh -c "
    make -s -C '$T/proj' door_close.png WIDTH=96 HEIGHT=72 && cp '$T/proj/door_close.png' '$T/dc1.png' &&
    rm '$T/proj/door_close.png' && make -s -C '$T/proj' door_close.png WIDTH=96 HEIGHT=72 &&
    cmp '$T/dc1.png' '$T/proj/door_close.png'"
  check "PAINT= re-renders without re-simulating" sh -c "
    before=\$(stat -c %Y '$T/proj/build/door/stats.json') && sleep 1 &&
    make -s -C '$T/proj' door.png WIDTH=96 HEIGHT=72 QUALITY=draft PAINT=primer &&
    test \$(stat -c %Y '$T/proj/build/door/stats.json') = \"\$before\" && ! cmp -s '$T/door1.png' '$T/proj/door.png'"
  check "make NAME.png keeps a .pov's own materials unless PAINT=/BASE= are given (plain.pov: its own; door: the figure's)" sh -c "
    make -s -C '$T/proj' build/render/plain.settings.inc && ! grep -q 'Peel_Paint_File\|Peel_Base_File' '$T/proj/build/render/plain.settings.inc' &&
    make -s -C '$T/proj' build/render/plain.settings.inc PAINT=primer && grep -q 'Peel_Paint_File = \"materials/primer.inc\"' '$T/proj/build/render/plain.settings.inc' &&
    ! grep -q 'Peel_Base_File' '$T/proj/build/render/plain.settings.inc' &&
    make -s -C '$T/proj' build/render/door.settings.inc && grep -q 'Peel_Base_File = \"materials/oldwood.inc\"' '$T/proj/build/render/door.settings.inc' &&
    make -s -C '$T/proj' plain.png WIDTH=64 HEIGHT=48 QUALITY=draft && test -s '$T/proj/plain.png' && rm '$T/proj/plain.png'"
  # an interrupted render leaves no picture, and the next make finishes it
  rm -f "$T/proj/wall.png"
  # (a script's background jobs ignore SIGINT, so the terminal's Ctrl-C is
  # played by SIGTERM to the whole process group, make and POV-Ray)
  setsid make -s -C "$T/proj" wall.png WIDTH=800 HEIGHT=600 > /dev/null 2>&1 &
  mpid=$!
  sleep 3
  /bin/kill -s TERM -- -$mpid 2>/dev/null
  wait $mpid
  check "an interrupted render leaves no wall.png, the next make renders it" sh -c "
    test ! -e '$T/proj/wall.png' && make -s -C '$T/proj' wall.png WIDTH=96 HEIGHT=72 QUALITY=draft && test -s '$T/proj/wall.png'"
  check "AGE= simulates its own folder; a bad AGE is refused" sh -c "
    cd '$T/proj' && make -s door.png WIDTH=64 HEIGHT=48 QUALITY=draft AGE=0.3 &&
    grep -q '\"age\": 0.3' build/door_age0.3/stats.json &&
    make -s door.png AGE=1.5 2>&1 | grep -q 'AGE must be a number from 0 to 1' &&
    make -s door.png 'AGE=0.3 +O/tmp/x' 2>&1 | grep -q 'AGE must be'"
  check "make door_aging.png: a strip of five frames" sh -c "
    make -s -C '$T/proj' door_aging.png WIDTH=48 HEIGHT=36 QUALITY=draft > /dev/null &&
    oiiotool --info '$T/proj/door_aging.png' | grep -q '256 x  *36' && rm '$T/proj/door_aging.png'"
  if command -v ffmpeg > /dev/null 2>&1; then
    check "make door.mp4 FRAMES=3: a video, the same bytes twice" sh -c "
      make -s -C '$T/proj' door.mp4 FRAMES=3 WIDTH=48 HEIGHT=36 QUALITY=draft > /dev/null &&
      cp '$T/proj/door.mp4' '$T/v1.mp4' && rm '$T/proj/door.mp4' &&
      make -s -C '$T/proj' door.mp4 FRAMES=3 WIDTH=48 HEIGHT=36 QUALITY=draft > /dev/null &&
      cmp '$T/v1.mp4' '$T/proj/door.mp4' && test \$(stat -c %s '$T/v1.mp4') -gt 1000"
    rm -f "$T/proj/door.mp4"
    setsid make -s -C "$T/proj" door.mp4 FRAMES=8 WIDTH=320 HEIGHT=240 > /dev/null 2>&1 &
    mpid=$!
    sleep 4
    /bin/kill -s TERM -- -$mpid 2>/dev/null
    wait $mpid
    # (make returns first; the script removes its frames once POV-Ray is gone)
    check "an interrupted make door.mp4 leaves no video and no frames behind" sh -c "
      for i in 1 2 3 4 5 6 7 8 9 10; do ls -d '$T/proj/build/render/anim.'* >/dev/null 2>&1 || break; sleep 1; done
      test ! -e '$T/proj/door.mp4' && ! ls -d '$T/proj/build/render/anim.'* 2>/dev/null"
  else
    n=$((n + 1)); echo "ok $n - # skip make door.mp4: ffmpeg is not installed"
  fi
  check "make -j2 figures twice: the same pictures" sh -c "
    make -s -j2 -C '$T/proj' figures WIDTH=64 HEIGHT=48 QUALITY=draft > /dev/null 2>&1 && mkdir '$T/figs1' &&
    cp '$T/proj/'*.png '$T/figs1/' && rm -f '$T/proj/'*.png &&
    make -s -j2 -C '$T/proj' figures WIDTH=64 HEIGHT=48 QUALITY=draft > /dev/null 2>&1 &&
    for f in '$T/figs1/'*.png; do cmp \"\$f\" '$T/proj/'\$(basename \"\$f\") || exit 1; done"
else
  n=$((n + 1)); echo "not ok $n - povray is not installed (make deps)"
fi
