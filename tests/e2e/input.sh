# ---- bad input: one message, exit 1, nothing written ----

input_bad_scene() {
  printf 'surfaces = ({\n  width = 1.0;\n  colour = 2; });\n' >"$T/bad.scene"
  exits 1 "$PEEL" "$T/bad.scene" --out "$T/badout" 2>"$T/err"
  one_line "$T/err"
  has "$T/err" "^peel: $T/bad.scene:3: unknown key .colour."
  absent "$T/badout"
}
input_missing_scene() {
  exits 1 "$PEEL" "$T/none.scene" 2>"$T/err"
  has "$T/err" 'none.scene: cannot open'
}
check "a bad scene: exit 1, one line naming file and line" input_bad_scene
check "a missing scene file is named" input_missing_scene

# ---- strict input: numbers, keys, folders, files that never end, full disks ----

# input_number_refused VALUE
input_number_refused() {
  exits 1 "$PEEL" tests/scenes/tiny.scene --set "sim.max_cracks=$1" --check 2>"$T/err"
  has "$T/err" 'must be a number'
  one_line "$T/err"
}
input_long_set() {
  long_value=$(head -c 1100 /dev/zero | tr '\000' 1)
  exits 1 "$PEEL" tests/scenes/tiny.scene --set "paint.adhesion=$long_value" --check 2>"$T/err"
  has "$T/err" 'longer than 1023'
}
input_empty_set_parts() {
  for a in 'a:=5' '.=5' ':paint.adhesion=1' 'paint..adhesion=1'; do
    exits 1 "$PEEL" tests/scenes/tiny.scene --set "$a" --check 2>/dev/null
  done
}
input_unnamed_surface() {
  printf 'surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; }, { width = 0.3; height = 0.2; cell_size = 0.01; });\n' >"$T/unnamed.scene"
  "$PEEL" "$T/unnamed.scene" --set s2:sim.max_cracks=7 --print-scene >"$T/un.txt"
  count_is 1 "$T/un.txt" 'max_cracks = 7;'
  count_is 1 "$T/un.txt" 'max_cracks = 0;'
}
input_bad_out() {
  exits 2 "$PEEL" tests/scenes/tiny.scene --out '' 2>"$T/err"
  has "$T/err" 'folder name'
  long=$T/$(head -c 4001 /dev/zero | tr '\000' a)
  exits 2 "$PEEL" tests/scenes/tiny.scene --out "$long" 2>/dev/null
  absent "$long"
}
input_full_disk() {
  [ -c /dev/full ] || skip_here "no /dev/full here"
  exits 1 "$PEEL" --version >/dev/full 2>/dev/null
  exits 1 "$PEEL" --help >/dev/full 2>/dev/null
  exits 1 "$PEEL" tests/scenes/tiny.scene --print-scene >/dev/full 2>/dev/null
}
input_not_regular() {
  mkfifo "$T/fifo.scene" "$T/fifo.png"
  printf 'surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; paint = { strength_break = { texture = { file = "%s"; }; }; }; });\n' "$T/fifo.png" >"$T/fifotex.scene"
  exits 1 timeout 10 "$PEEL" /dev/zero 2>"$T/err"
  has "$T/err" 'not a regular file'
  exits 1 timeout 10 "$PEEL" "$T/fifo.scene" 2>/dev/null
  exits 1 timeout 10 "$PEEL" "$T/fifotex.scene" --out "$T/fifoout" 2>"$T/err"
  has "$T/err" 'not a regular file'
}
for v in nan inf -inf infinity 0x10 1e400; do
  check "--set sim.max_cracks=$v is refused (a number is decimal and finite)" input_number_refused "$v"
done
check "a --set over 1023 characters is refused, not cut" input_long_set
check "--set with an empty surface or key part is refused" input_empty_set_parts
check "--set s2:KEY reaches the second unnamed surface (named s2)" input_unnamed_surface
check "--out '' and an --out over 4000 characters are bad usage, nothing written" input_bad_out
check "--version, --help and --print-scene into a full disk exit 1" input_full_disk
check "a scene or texture that is /dev/zero or a FIFO is refused at once, not read forever" input_not_regular

# every file peel opens goes through one check (io/infile.h): an OBJ that
# is a FIFO, a link to one or /dev/zero, and a PEEL_OIIO_PLUGIN that is a
# FIFO, refused at once with the reason, --check too
input_every_file_regular() {
  mkdir -p "$T/reg"
  [ -p "$T/reg/fifo.obj" ] || mkfifo "$T/reg/fifo.obj" "$T/reg/plugin.so"
  ln -sf fifo.obj "$T/reg/link.obj"
  for obj in fifo.obj link.obj /dev/zero; do
    printf 'surfaces = ({ cells = 40; shape = { type = "mesh"; file = "%s"; }; });\n' "$obj" >"$T/reg/m.scene"
    exits 1 timeout 10 "$PEEL" "$T/reg/m.scene" --check 2>"$T/err"
    one_line "$T/err"
    has "$T/err" "m.scene:1: 'shape.file' (surface 's1'): .*$obj: not a regular file"
    exits 1 timeout 10 "$PEEL" "$T/reg/m.scene" --out "$T/reg/out" 2>/dev/null
    absent "$T/reg/out"
  done
  printf 'surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; paint = { stress = { texture = { file = "%s"; }; }; }; });\n' \
    "$top/tests/bad/huge_header.webp" >"$T/reg/t.scene"
  PEEL_OIIO_PLUGIN=$T/reg/plugin.so exits 1 timeout 10 "$PEEL" "$T/reg/t.scene" --check 2>"$T/err"
  has "$T/err" 'plugin.so: not a regular file'
}
check "every file peel opens (OBJ, a link to a FIFO, /dev/zero, PEEL_OIIO_PLUGIN) is refused at once when not a regular file" input_every_file_regular

# peel - reads the scene from standard input, its paths from the current
# folder, named stdin; bounded like a scene file
input_stdin_scene() {
  mkdir -p "$T/stdin"
  cp tests/bad/grey.png "$T/stdin/"
  cd "$T/stdin"
  printf 'surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; paint = { stress = { texture = { file = "grey.png"; }; }; }; });\n' |
    "$PEEL" - --check
  printf 'surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; });\n' | "$PEEL" - --quiet --out o
  nonempty o/stdin.inc
  printf 'surfaces = ({ width = 0.3;\n colour = 1; });\n' >bad.cfg
  exits 1 "$PEEL" - --check <bad.cfg 2>"$T/err"
  has "$T/err" "^peel: stdin:2: unknown key 'colour'"
  head -c 70000000 /dev/zero | tr '\0' ' ' >big.cfg
  exits 1 "$PEEL" - --check <big.cfg 2>"$T/err"
  has "$T/err" 'larger than 64 MB'
}
check "peel - reads the scene from standard input (paths from the current folder, errors as stdin:LINE, at most 64 MB)" input_stdin_scene

# ---- @include: beside the scene, regular files only, errors where they are ----

# input_includes: the scenes of the @include checks, in $T/inc
input_includes() {
  mkdir -p "$T/inc/elsewhere"
  printf 'surfaces = ({ width = 0.2; height = 0.2; cell_size = 0.02; });\n' >"$T/inc/body.cfg"
  printf '@include "body.cfg"\n' >"$T/inc/a.scene"
  printf 'surfaces = ({ width = ; });\n' >"$T/inc/broken.cfg"
  printf '# one\n@include "broken.cfg"\n' >"$T/inc/b.scene"
  [ -p "$T/inc/fifo.cfg" ] || mkfifo "$T/inc/fifo.cfg"
  printf '@include "fifo.cfg"\n' >"$T/inc/c.scene"
}
input_include_beside() {
  input_includes
  cd "$T/inc/elsewhere"
  "$PEEL" ../a.scene --check
}
input_include_error_named() {
  input_includes
  exits 1 "$PEEL" "$T/inc/b.scene" --check 2>"$T/err"
  has "$T/err" "^peel: $T/inc/broken.cfg:1: syntax error"
}
input_include_fifo() {
  input_includes
  exits 1 timeout 10 "$PEEL" "$T/inc/c.scene" --check 2>"$T/err"
  has "$T/err" 'fifo.cfg.*not a regular file'
}
check "@include is found beside the scene, whatever the current folder" input_include_beside
check "an error inside an included file names that file and its line" input_include_error_named
# every kind of error in an @include'd file names it: the schema's, a
# texture's, the grid's limits, a strength's
input_include_errors_named() {
  mkdir -p "$T/inc2"
  printf '# top\n\n\n@include "part.cfg"\n' >"$T/inc2/top.scene"
  wh='width = 0.3; height = 0.2;'
  for body in "$wh colour = 1;|unknown key" "$wh paint = { stress = { texture = { file = \"none.png\"; }; }; };|none.png: cannot read image" \
    'width = 300.0; height = 300.0;|would need' "$wh paint = { strength_crack = 9.0; };|above strength_break"; do
    printf 'surfaces = ({\n cell_size = 0.01;\n\n %s });\n' "${body%%|*}" >"$T/inc2/part.cfg"
    exits 1 "$PEEL" "$T/inc2/top.scene" --check 2>"$T/err"
    one_line "$T/err"
    has -F "$T/err" "peel: $T/inc2/part.cfg:4: "
    has -F "$T/err" "${body#*|}"
  done
}
check "every error inside an included file (a key, a texture, a limit, a strength) names that file and its line" input_include_errors_named
check "@include of a FIFO is refused at once, not read forever" input_include_fifo

# ---- --set: a number for a field given as a group sets its value and keeps
# its noise and texture (also when the field comes from the defaults), and a
# list is [a, b, ...] ----

input_set_keeps_noise() {
  "$PEEL" scenes/door.scene --set paint.adhesion=0.5 --print-scene >"$T/set1.txt"
  count_is 6 "$T/set1.txt" 'adhesion = { value = 0.5;'
  grep -A1 'adhesion = { value = 0.5;' "$T/set1.txt" >"$T/set1.next"
  count_is 6 "$T/set1.next" 'noise = {'
  has "$T/set1.next" 'noise = { scale = 0.25; octaves = 2; amplitude = 0.12; seed = 3; }'
  "$PEEL" scenes/door.scene --set p2:paint.adhesion=0.5 --print-scene >"$T/set2.txt"
  count_is 1 "$T/set2.txt" 'adhesion = { value = 0.5;'
  count_is 4 "$T/set2.txt" 'adhesion = { value = 0.845;'
}
input_set_list() {
  "$PEEL" tests/scenes/tiny.scene --set 'paint.strength_break.dir=[0.8, 0.9, 1.1, 0.9]' --print-scene >"$T/list.txt"
  has "$T/list.txt" 'strength_break = { value = [0-9.]*; dir = \[0.8, 0.9, 1.1, 0.9\]'
  exits 1 "$PEEL" tests/scenes/tiny.scene --set 'paint.strength_break.dir=[0.8, x]' --check 2>"$T/err"
  has "$T/err" 'a list is \[n, n, ...\] of numbers'
  exits 1 "$PEEL" tests/scenes/tiny.scene --set 'paint.strength_break.dir=[1, 2]' --check 2>"$T/err"
  has "$T/err" "'paint.strength_break.dir' must be a list of 4 numbers"
}
input_texture_scale_printed() {
  "$PEEL" scenes/wall.scene --print-scene >"$T/wall.txt"
  has "$T/wall.txt" 'scale = \[2.0, 1.5\]'
  lacks "$T/wall.txt" 'scale = \[0.0, 0.0\]'
}
check "--set paint.adhesion=0.5 keeps the field's noise (the surface's own, and the defaults')" input_set_keeps_noise
check "--set takes a list: paint.strength_break.dir=[0.8, 0.9, 1.1, 0.9]; a bad list is refused" input_set_list
check "--print-scene gives a texture's whole-surface scale as the surface's size" input_texture_scale_printed
