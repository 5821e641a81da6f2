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
  printf 'surfaces = ({ width = 0.02; height = 0.02; cell_size = 0.01; });\n' >"$T/small.scene"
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
