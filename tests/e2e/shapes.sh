# ---- shapes: a cylinder, a mesh, a box, a sphere ----

# seam_crossed CRACKS_JSON W: every point's u is in [0, W), and some crack
# crosses the seam (a step of more than W / 2 from one point to the next)
seam_crossed() {
  awk -v W="$2" '/"points"/ { n = split($0, a, /\],\[|\[\[|\]\]/); px = -1
      for (i = 2; i < n; i++) { split(a[i], q, ","); x = q[1] + 0; if (x < 0 || x >= W) bad = 1
        if (px >= 0 && (x - px > W / 2 || px - x > W / 2)) jumps++; px = x } }
    END { printf "u outside [0, %s): %s; steps across the seam: %d\n", W, bad ? "some" : "none", jumps
          exit bad || !jumps }' "$1"
}
# reads_back SCENE_TXT: --print-scene of a printed scene prints the same
reads_back() {
  "$PEEL" "$1" --print-scene >"$1.2"
  same "$1" "$1.2"
}
shapes_cylinder() {
  pipe=$(fixture_pipe)
  has "$pipe/cracks.json" '"shape": "cylinder", "radius": 0.050000'
  has "$pipe/cracks.json" '"points": \[\[[^]]*\]'
  seam_crossed "$pipe/cracks.json" 0.314159
  has "$pipe/pipe.inc" '^#declare pipe_pipe_Radius = 0.050000;'
  has "$pipe/pipe.inc" 'Peel_Cylinder(pipe_pipe_Radius'
  "$PEEL" scenes/pipe.scene --print-scene >"$T/pipe.txt"
  has "$T/pipe.txt" 'shape = { type = "cylinder"; radius = 0.05; height = 0.8; };'
  cp "$T/pipe.txt" "$T/readback.scene"
  reads_back "$T/readback.scene"
  same "$T/pipe.txt" "$T/readback.scene.2"
}
shapes_mesh() {
  vase=$(fixture_vase)
  has "$vase/cracks.json" '"shape": "mesh", "file": "vase.obj", "wraps": true, "scale": \[0\.[0-9]*, 1\.[0-9]*\]'
  W=$(grep -o '"width": [0-9.]*' "$vase/cracks.json" | head -1 | cut -d' ' -f2)
  seam_crossed "$vase/cracks.json" "$W"
  has "$vase/vase.inc" '^#declare vase_vase_Body = mesh2 {'
  has "$vase/vase.inc" '  Peel_Mesh(vase_vase_Body, vase_vase_Width'
  nonempty "$vase/vase_vase_curls.obj"
  "$PEEL" scenes/vase.scene --print-scene >"$T/vase.txt"
  has "$T/vase.txt" 'shape = { type = "mesh"; file = "vase.obj"; };'
  mkdir -p "$T/vrb"
  cp scenes/vase.obj "$T/vrb/"
  cp "$T/vase.txt" "$T/vrb/vase.scene"
  reads_back "$T/vrb/vase.scene"
  same "$T/vase.txt" "$T/vrb/vase.scene.2"
}
shapes_box_and_sphere() {
  crate=$(fixture_crate)
  ball=$(fixture_ball)
  has "$crate/cracks.json" '"shape": "box", "size": \[0.500000, 0.350000, 0.400000\], "wraps": true, "scale": \[1.000000, 1.000000\]'
  has "$ball/cracks.json" '"shape": "sphere", "radius": 0.150000, "wraps": true'
  has "$crate/crate.inc" '  Peel_Mesh(crate_crate_Body,'
  has "$ball/ball.inc" '  Peel_Mesh(ball_ball_Body,'
  for s in crate ball; do
    "$PEEL" "scenes/$s.scene" --print-scene >"$T/$s.txt"
    reads_back "$T/$s.txt"
  done
  has "$T/crate.txt" 'shape = { type = "box"; size = \[0.5, 0.35, 0.4\]; };'
  has "$T/ball.txt" 'shape = { type = "sphere"; radius = 0.15; };'
}
shapes_box_corners() {
  require povray
  simulate "$T/crate0" scenes/crate.scene --set sim.max_cracks=0 --set sim.crack_density=0
  cat >"$T/crate0.pov" <<'POV'
#version 3.7;
#include "peel.inc"
#include "crate.inc"
global_settings { assumed_gamma 1.0 }
camera { location <-0.5, 0.6, -0.6> look_at <0.25, 0.17, 0.2> angle 45 }
background { rgb <0, 0, 1> }
object { crate_crate_Object(texture { pigment { rgb <1, 1, 1> } finish { ambient 1 diffuse 0 } }, texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }, texture { pigment { rgb <0, 1, 0> } finish { ambient 1 diffuse 0 } }) }
POV
  pov "$T/crate0.log" +I"$T/crate0.pov" +O"$T/crate0.png" +W160 +H120 -A +WT2 +Lpovray +L"$T/crate0"
  oiiotool "$T/crate0.png" --printstats >"$T/crate0.stats"
  has "$T/crate0.stats" 'Stats Max: 255 255 255 (of 255)'
  oiiotool "$T/crate0.png" --chsum:weight=1,-1,0 --printstats >"$T/crate0.red"
  has "$T/crate0.red" 'Stats Max: 0.000000'
}
shapes_lathe() {
  cc -O2 -o "$T/lathe" tools/lathe.c -lm
  "$T/lathe" $(sed -n 's/^LATHE_ARGS = //p' Makefile) "$T/vase.obj"
  same "$T/vase.obj" scenes/vase.obj
  not "$T/lathe" 2 2 "$T/x.obj" 2>/dev/null
}
# a closed urn of its own (the vase with a cap on its foot and lip, no vn):
# wound clockwise seen from outside, it is painted on its outside as the
# urn wound counter-clockwise is (the same curls to the byte), with one
# warning that says so; the cn urn's winding is outward by the rule the
# exports check (OBJ's right-hand rule, as scenes/vase.obj's)
shapes_closed_mesh_outside() {
  cc -O2 -o "$T/lathe" tools/lathe.c -lm
  "$T/lathe" -closed -nonormals 48 40 "$T/cn.obj"
  "$T/lathe" -closed -nonormals -inward 48 40 "$T/cn_in.obj"
  "$T/lathe" -closed 48 40 "$T/c.obj"
  winding_agrees "$T/c.obj"
  for m in cn cn_in; do
    sed "s/vase\.obj/$m.obj/" scenes/vase.scene >"$T/$m.scene"
    "$PEEL" "$T/$m.scene" --out "$T/$m" --quiet --export obj 2>"$T/$m.err"
  done
  empty "$T/cn.err"
  one_line "$T/cn_in.err"
  has "$T/cn_in.err" "surface 'vase': 'cn_in.obj' is closed and faces inwards .*: its outside is painted"
  same_files "$T/cn" "$T/cn_in" vase_curls.inc vase_vase_curls.obj vase_vase_mask.png
}
# twins_one_normal INC BODY: in the mesh2 BODY of INC, the vertices at one
# place (the same vertex_vectors entry) have one normal (normal_vectors)
twins_one_normal() {
  sed -n "/^#declare $2 = mesh2 {/,/^}/p" "$1" | awk '
    /vertex_vectors/ { part = 1; next } /normal_vectors/ { part = 2; next } /uv_vectors|face_indices/ { part = 0 }
    part { while (match($0, /<[^>]*>/)) { t = substr($0, RSTART, RLENGTH); $0 = substr($0, RSTART + RLENGTH)
             if (part == 1) p[np++] = t; else nrm[nn++] = t } }
    END { for (i = 0; i < np; i++) { if (p[i] in first) { twins++; if (nrm[first[p[i]]] != nrm[i]) { bad++
              if (bad <= 3) printf "at %s: %s and %s\n", p[i], nrm[first[p[i]]], nrm[i] } } else first[p[i]] = i }
          printf "%d vertices, %d twins, %d with a normal of their own\n", np, twins, bad
          exit !np || np != nn || !twins || bad }' >&3 || fail "$2: twins with normals of their own (above)"
}
# the vase without vn: the twins along its chart's closing seam (u = 0 and
# u = 1) shade as one vertex (one normal), and the capped urn's along its
# caps' seams too
shapes_mesh_seam_normals() {
  cc -O2 -o "$T/lathe" tools/lathe.c -lm
  "$T/lathe" -nonormals 48 40 "$T/open.obj"
  "$T/lathe" -closed -nonormals 48 40 "$T/urn.obj"
  for m in open urn; do
    sed "s/vase\.obj/$m.obj/" scenes/vase.scene >"$T/$m.scene"
    simulate "$T/$m" "$T/$m.scene" --set sim.max_cracks=1
    twins_one_normal "$T/$m/vase.inc" vase_vase_Body
  done
}
# the flat board (tests/scenes/board.scene) rendered as the plane (board0.png) and as the mesh (board1.png)
board_render() {
  simulate "$1/out" tests/scenes/board.scene
  for m in 0 1; do
    pov "$1/board$m.log" +Itests/scenes/board.pov +O"$1/board$m.png" +W160 +H120 -A +WT2 Declare=Board_Mesh=$m \
      +Lpovray +L"$1/out"
  done
}
fixture_board_render() { fixture board-render board_render; }
shapes_flat_mesh() {
  require povray
  board=$(fixture_board_render)
  same "$board/out/board_plane_mask.png" "$board/out/board_mesh_mask.png"
  no_warnings "$board/board0.log"
  no_warnings "$board/board1.log"
  # to a level (1/255) in any pixel: the mesh's uvs are interpolated, the
  # plane's coordinates exact, and the hairlines' steep ramp (peel.inc,
  # "Hairlines") turns the last bits of that into a level at a pixel or two
  idiff -fail 0.0045 -warn 0.0045 "$board/board0.png" "$board/board1.png" >&3 ||
    fail "the mesh's pixels are not the plane's"
}
shapes_cylinder_layers() {
  require povray
  simulate "$T/tubel" tests/scenes/tube_layers.scene
  has "$T/tubel/tubel.inc" '  Peel_Cylinder_Layered(tubel_t_Radius, tubel_t_Height, tubel_t_Masks'
  for m in 0 1 2; do
    pov "$T/tubel$m.log" +Itests/scenes/tube_layers.pov +O"$T/tubel$m.png" +W120 +H120 -A +WT2 Declare=Tube_Mode=$m \
      +Lpovray +L"$T/tubel"
    no_warnings "$T/tubel$m.log"
  done
  same_pixels "$T/tubel0.png" "$T/tubel1.png"
  not idiff -fail 0 -warn 0 "$T/tubel0.png" "$T/tubel2.png" >/dev/null
}
shapes_mesh_layers() {
  require povray
  board=$(fixture_board_render)
  simulate "$T/boardl" tests/scenes/board_layers.scene --prefix board
  same "$T/boardl/board_plane_mask_2.png" "$T/boardl/board_mesh_mask_2.png"
  has "$T/boardl/board.inc" '  Peel_Mesh_Layered(board_mesh_Body, board_mesh_Width'
  for m in 0 1; do
    pov "$T/boardl$m.log" +Itests/scenes/board.pov +O"$T/boardl$m.png" +W160 +H120 -A +WT2 Declare=Board_Mesh=$m \
      Declare=Board_Layered=1 +Lpovray +L"$T/boardl"
    no_warnings "$T/boardl$m.log"
  done
  same_pixels "$T/boardl0.png" "$T/boardl1.png"
  # the layers show: not the single paint's render
  not idiff -fail 0.1 -failpercent 1 -warn 0.1 -warnpercent 1 "$T/boardl0.png" "$board/board0.png" >/dev/null
}
check "a cylinder: cracks.json says so, u in [0, 2 pi r), a crack across the seam is one crack; --print-scene reads back" shapes_cylinder
check "a mesh: the vase closes round (cracks.json says mesh, wraps, u in [0, W), a crack across the seam), its body and Peel_Mesh in vase.inc; --print-scene reads back" shapes_mesh
check "a box and a sphere: cracks.json says so, with their size; --print-scene reads back" shapes_box_and_sphere
check "a box's corners show no board: unbroken paint renders in the paint's colour only, edges and corners too" shapes_box_corners
check "scenes/vase.obj is what tools/lathe.c writes (make meshes)" shapes_lathe
check "a closed mesh wound inwards (a capped lathe, faces clockwise seen from outside, no vn) is painted outside: the curls of the one wound outwards, and one warning" shapes_closed_mesh_outside
check "a mesh without vn: the twins along its seams (a lathe's u = 0 and u = 1, a capped urn's caps) get one normal, so its shading has no seam" shapes_mesh_seam_normals
check "a mesh: a flat board as a mesh simulates and renders as the plane of its size (the same mask, the same pixels)" shapes_flat_mesh
check "a cylinder of paint layers: its Layered with the layer below in the base's colour is its Object pixel for pixel, in another colour it shows" shapes_cylinder_layers
check "a mesh of paint layers: the flat board's NAME_SURFACE_Layered renders as the plane's" shapes_mesh_layers
