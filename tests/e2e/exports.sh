# ---- exports: --export obj,height,normal,distance,state,cover,crevice,layer,lines ----

fixture_export_all() { sim export-all tests/scenes/tiny.scene --export all; }
exports_all() {
  ex=$(fixture_export_all)
  ex0=$(fixture_tiny)
  same_files "$ex" "$ex0" tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png
  for s in a b; do
    nonempty "$ex/tiny_${s}_curls.obj"
    for k in height normal distance state cover crevice layer lines; do
      nonempty "$ex/tiny_${s}_$k.png"
    done
  done
  exits 2 "$PEEL" tests/scenes/tiny.scene --out "$T/ex1" --quiet --export obj,heigth 2>"$T/err"
  has "$T/err" "'heigth' is none of obj, height, normal, distance, state, cover, crevice, layer, lines, all"
  absent "$T/ex1"
}
# each export alone is the same file as in --export all: it gets what it
# is made from (--export layer alone read a curls' raster never made: on
# the wall a crash, on the tiny scene another picture)
exports_alone_as_in_all() {
  ex=$(fixture_export_all)
  for k in obj height normal distance state cover crevice layer lines; do
    "$PEEL" tests/scenes/tiny.scene --out "$T/alone-$k" --quiet --export $k || fail "--export $k alone failed"
    f=$k.png; [ $k = obj ] && f=curls.obj
    for s in a b; do
      cmp -s "$T/alone-$k/tiny_${s}_$f" "$ex/tiny_${s}_$f" || fail "--export $k alone: tiny_${s}_$f is not the one --export all writes"
    done
  done
}
exports_image_kinds() {
  need oiiotool
  ex=$(fixture_export_all)
  m=$(image_info "$ex/tiny_a_mask.png")
  echo "$m" | has - '1 channel, uint16 png'
  for k in height distance state cover crevice layer lines; do
    [ "$(image_info "$ex/tiny_a_$k.png")" = "$m" ] || fail "tiny_a_$k.png: $(image_info "$ex/tiny_a_$k.png"), not$m"
  done
  want=$(echo "$m" | sed 's/1 channel, uint16/3 channel, uint8/')
  got=$(image_info "$ex/tiny_a_normal.png")
  [ "$got" = "$want" ] || fail "tiny_a_normal.png:$got, not$want"
}
# the OBJ through a standard reader: its triangles are the mesh2's
exports_obj_read_by_assimp() {
  need assimp "tools/deps.sh installs assimp-utils"
  ex=$(fixture_export_all)
  for s in a b; do
    faces=$(sed -n "/^#declare tiny_${s}_Curls = mesh2/,/^}/p" "$ex/tiny_curls.inc" |
      sed -n 's/.*face_indices { \([0-9]*\).*/\1/p')
    objfaces=$(assimp info "$ex/tiny_${s}_curls.obj" 2>/dev/null | sed -n 's/^Faces: *//p')
    say "surface $s: mesh2 $faces triangles, OBJ $objfaces"
    num "$faces" '>' 0
    [ "$faces" = "$objfaces" ] || fail "surface $s: the OBJ has $objfaces faces, the mesh2 $faces"
  done
}
exports_with_frames() {
  ex=$(fixture_export_all)
  simulate "$T/exf" tests/scenes/tiny.scene --frames 2 --export height,obj
  nonempty "$T/exf/tiny_a_height.png" "$T/exf/tiny_a_curls.obj"
  if ls "$T/exf/frames/0001" "$T/exf/frames/0002" | grep -e height -e obj >&3; then
    fail "maps in the frame folders (above)"
  fi
  same "$T/exf/tiny_a_height.png" "$ex/tiny_a_height.png"
}
fixture_wall_obj() { sim wall-obj scenes/wall.scene --export obj,normal; }
fixture_board_obj() { sim board-obj tests/scenes/board.scene --export obj; }
exports_obj_winding() {
  wall=$(fixture_wall_obj)
  vase=$(fixture_vase)
  pipe=$(fixture_pipe)
  board=$(fixture_board_obj)
  for f in "$wall/wall_wall_curls.obj" "$vase/vase_vase_curls.obj" "$pipe/pipe_pipe_curls.obj" \
    "$board/board_plane_curls.obj" "$board/board_mesh_curls.obj"; do
    winding_agrees "$f"
  done
  # the mesh's own OBJ is wound as the curls are: the same rule for both
  winding_agrees scenes/vase.obj
}
# the curls of a shape peel makes in OBJ's axes (z negated: a plane's paint
# faces +z); a mesh's in its own OBJ's (the board's paint faces -z, its
# vn): the board as a plane and as a mesh give the same curls, mirrored
exports_obj_axes() {
  board=$(fixture_board_obj)
  has "$board/board_plane_curls.obj" "POV-Ray's axes with z negated"
  has "$board/board_mesh_curls.obj" "in the mesh's own axes"
  awk '/^v / { if ($4 < 0) below++; else if ($4 > 0) above++ }
    END { printf "plane: %d vertices above z = 0, %d below\n", above, below; exit below || !above }' \
    "$board/board_plane_curls.obj" >&3 || fail "the plane's curls are not all on +z"
  awk '/^v / { if ($4 < 0) below++; else if ($4 > 0) above++ }
    END { printf "mesh: %d vertices above z = 0, %d below\n", above, below; exit above || !below }' \
    "$board/board_mesh_curls.obj" >&3 || fail "the mesh's curls are not all on its vn side (-z)"
  grep '^v ' "$board/board_plane_curls.obj" | awk '{ print $2, $3, -$4 }' >"$T/plane.v"
  grep '^v ' "$board/board_mesh_curls.obj" | awk '{ print $2 + 0, $3 + 0, $4 + 0 }' >"$T/mesh.v"
  paste -d' ' "$T/plane.v" "$T/mesh.v" | awk '{ for (k = 1; k <= 3; k++) { d = $k - $(k + 3); if (d < 0) d = -d; if (d > m) m = d } }
    END { printf "the mesh curls against the plane'"'"'s with z negated: %d vertices, most apart %g m\n", NR, m; exit !NR || m > 1e-6 }' >&3 ||
    fail "the board's curls as a mesh are not the plane's mirrored"
}
# a real right-handed client: Blender (headless, Cycles) imports the curls
# OBJ of the wall (a plane, z negated) and of the vase (a mesh, its own
# axes) and renders them lit from their vn's side: faces wound against
# their vn render black there (every one before the OBJ was right-handed)
exports_obj_in_blender() {
  need blender "Debian's blender 3.4: apt-get install blender"
  wall=$(fixture_wall_obj)
  vase=$(fixture_vase)
  for f in "$wall/wall_wall_curls.obj" "$vase/vase_vase_curls.obj"; do
    b=$(basename "$f" .obj)
    blender -b --factory-startup --python tests/blender/curls.py -- "$f" "$T/$b.png" >"$T/$b.blender.log" 2>&1
    got=$(sed -n 's/^curls: \([0-9]*\) pixels, \([0-9]*\) black$/\1 \2/p' "$T/$b.blender.log")
    [ -n "$got" ] || fail "$b: Blender printed no count (its log above)"
    say "$b in Blender: $got (pixels of curls, black ones)"
    set -- $got
    num "$1" '>' 100
    num "$2" '<=' "$(($1 / 50))"
  done
}
# the Blender recipe of docs/simulator.md, step by step (tests/blender/recipe.py):
# the wall's curls on a plane of its size stand in front of it, over the
# mask's base where the paint came loose (not over the mirrored mask)
exports_blender_recipe() {
  need blender "Debian's blender 3.4: apt-get install blender"
  wall=$(fixture_wall_obj)
  blender -b --factory-startup --python tests/blender/recipe.py -- "$wall/wall_wall" 2 1.5 "$T/recipe.png" \
    >"$T/recipe.blender.log" 2>&1
  got=$(sed -n 's/^curls over the base: \([0-9]*\) of \([0-9]*\) vertices, mirrored \([0-9]*\), in front \([0-9]*\)$/\1 \2 \3 \4/p' \
    "$T/recipe.blender.log")
  [ -n "$got" ] || fail "Blender printed no count (its log above)"
  nonempty "$T/recipe.png"
  say "the wall's curls in Blender: $got (over the base, of, mirrored, in front)"
  set -- $got
  num "$1" '>=' "$(($2 * 8 / 10))"
  num "$3" '<' "$(($2 / 2))"
  num "$4" '==' "$2"
}
check "--export all: OBJ curls and height, normal, distance, state and cover maps of every surface, the other outputs unchanged" exports_all
check "--export: each export alone writes the same file as --export all" exports_alone_as_in_all
check "--export: height, distance, state and cover are 16-bit grey, the normal map 8-bit RGB, all of the mask's size" exports_image_kinds
check "--export obj: assimp reads each surface's OBJ, with the mesh2's number of triangles" exports_obj_read_by_assimp
check "--export with --frames: the maps of the final state, in the output folder only" exports_with_frames
check "--export obj: every face of the wall's, the vase's, the pipe's and the board's curls runs counter-clockwise seen from its vn (OBJ's right-handed rule), as scenes/vase.obj does" exports_obj_winding
check "--export obj: a plane's curls in OBJ's axes (z negated, paint towards +z), a mesh's in its own OBJ's axes (the board's, paint towards -z)" exports_obj_axes
check "--export obj: Blender (headless, Cycles) imports the wall's and the vase's curls and renders them lit, not black" exports_obj_in_blender
check "--export obj,normal: the docs' Blender recipe, step by step: the wall's curls stand in front of its plane, over the mask's base, not mirrored" exports_blender_recipe
