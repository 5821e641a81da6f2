# ---- the catalogue of bad input (tests/bad/expect.txt: file|line|message) ----

# bad_input FILE LINE MESSAGE: exit 1, one line starting "peel: " that names
# the scene (not for a texture's message) and its line (when LINE > 0) and
# says MESSAGE; no output written, no sanitizer report
bad_input() {
  scene=tests/bad/$1
  out=$T/bad-${1%.scene}
  exits 1 "$PEEL" "$scene" --out "$out" 2>"$T/err"
  one_line "$T/err"
  has "$T/err" '^peel: '
  case $3 in
  *.png | *.webp:*) ;;
  *) has -F "$T/err" "$scene" ;;
  esac
  [ "$2" -eq 0 ] || has -F "$T/err" "$scene:$2:"
  has -F "$T/err" "$3"
  absent "$out"
  lacks "$T/err" 'Sanitizer\|runtime error'
}
while IFS='|' read -r file line msg; do
  [ -n "$file" ] || continue
  check "bad input $file: exit 1, one line, named, nothing written" bad_input "$file" "$line" "$msg"
done <tests/bad/expect.txt

# every error of a scene in one run, one a line, in the file's order
bad_every_error() {
  scene=tests/bad/three_errors.scene
  exits 1 "$PEEL" "$scene" --out "$T/three" 2>"$T/err"
  lines_are 3 "$T/err"
  sed -n 1p "$T/err" | has - "^peel: $scene:4: unknown key 'colour'"
  sed -n 2p "$T/err" | has - "^peel: $scene:5: 'paint.stress' = -2 is out of range: it must be at least 0$"
  sed -n 3p "$T/err" | has - "^peel: $scene:6: 'width' must be a number$"
  absent "$T/three"
  # twelve: the first ten, then their count
  { echo 'surfaces = ('
    for k in 1 2 3 4 5 6 7 8 9 10 11; do echo "  { name = \"s$k\"; width = -$k.0; height = 0.2; },"; done
    echo '  { name = "s12"; width = 0.2; height = 0.2; paint = { adhesion = -1.0; }; }'
    echo ');'; } >"$T/twelve.scene"
  exits 1 "$PEEL" "$T/twelve.scene" --check 2>"$T/err12"
  lines_are 11 "$T/err12"
  count_is 10 "$T/err12" "^peel: $T/twelve.scene:[0-9]*: 'width' = -[0-9]* is out of range"
  sed -n 11p "$T/err12" | has - '^peel: 12 errors in all: the first 10 are above$'
  # a bad --set after the scene's own error: both, the --set's last
  printf 'colour = 1;\nsurfaces = ({ width = 0.2; height = 0.2; });\n' >"$T/topset.scene"
  exits 1 "$PEEL" "$T/topset.scene" --set sim.max_crack=3 --check 2>"$T/errset"
  lines_are 2 "$T/errset"
  sed -n 1p "$T/errset" | has - "^peel: $T/topset.scene:1: unknown key 'colour' in the scene"
  sed -n 2p "$T/errset" | has - "^peel: --set: unknown key 'sim.max_crack'"
}
check "a scene with three errors: all three told in one run, one a line (file:line: message); past ten, a count" bad_every_error

# bad --set values (tests/bad/sets.txt: scene|KEY=VALUE|message)
bad_set() {
  exits 1 "$PEEL" "$1" --set "$2" --check 2>"$T/err"
  one_line "$T/err"
  has -F "$T/err" "$3"
}
while IFS='|' read -r scene arg msg; do
  [ -n "$scene" ] || continue
  check "bad --set $arg: exit 1, one line naming --set" bad_set "$scene" "$arg" "$msg"
done <tests/bad/sets.txt

# not an error but a warning: the outputs are written, and the user told why
bad_no_crack_warned() {
  simulate "$T/nocrack" tests/bad/no_crack.scene 2>"$T/err"
  nonempty "$T/nocrack/no_crack.inc"
  one_line "$T/err"
  has "$T/err" "^peel: warning: surface 'weak' made no crack: its largest stress / break strength ratio is 0.625"
  simulate "$T/nocrack" tests/bad/no_crack.scene --set age=0 2>"$T/err"
  empty "$T/err"
  simulate "$T/nocrack2" tests/scenes/tiny.scene 2>"$T/err"
  empty "$T/err"
}
check "a scene that makes no crack: exit 0, its outputs, and a warning saying why (tests/bad/no_crack.scene)" bad_no_crack_warned

# a mesh whose sizes do not fit a number: --check says so too, as the run
bad_mesh_size_checked() {
  for n in huge_coords huge_uvs far; do
    exits 1 "$PEEL" "tests/bad/shape_mesh_$n.scene" --check 2>"$T/err"
    one_line "$T/err"
    has "$T/err" "tests/bad/shape_mesh_$n.scene:2: 'shape.file' (surface 's'): "
    has "$T/err" 'does not fit a number\|outside a surface'
  done
}
check "a mesh of huge finite coordinates or uvs: --check refuses it too, with the reason" bad_mesh_size_checked

# the small ones: a surface with no cell where a crack may start is warned
# about as that (no "ratio is -1"); an OBJ name over 1023 characters is
# "path too long"; a bad --prefix is bad usage (exit 2), as other options
bad_small_ones() {
  # (a count of its own: crack_density's for 4 cm2 is none)
  printf 'surfaces = ({ width = 0.02; height = 0.02; cell_size = 0.01; sim = { max_cracks = 60; }; });\n' >"$T/small.scene"
  simulate "$T/small" "$T/small.scene" 2>"$T/err"
  one_line "$T/err"
  has "$T/err" "surface 's1' made no crack: it has no cell where a crack may start"
  lacks "$T/err" 'ratio'
  long=$(printf '%01100d' 0)
  printf 'surfaces = ({ cells = 40; shape = { type = "mesh"; file = "%s.obj"; }; });\n' "$long" >"$T/long.scene"
  exits 1 "$PEEL" "$T/long.scene" --check 2>"$T/err"
  has "$T/err" "long.scene:1: 'shape.file': path too long (1104 characters, at most 1023)"
  exits 2 "$PEEL" tests/scenes/tiny.scene --prefix '9lives' --check 2>"$T/err"
  one_line "$T/err"
  has "$T/err" "^peel: --prefix '9lives' must be an identifier"
}
check "no crack for want of a cell: said so (no ratio -1); an OBJ path over 1023 characters: path too long; a bad --prefix exits 2" bad_small_ones
