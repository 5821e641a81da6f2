# ---- POV-Ray, for real ----

# the reference renders' options, as make refresh-references uses them
# (several options each: split into words on purpose where they are used)
REF_TINY_POV=$(ref_pov REF_TINY_POV)
REF_FIGURE_POV=$(ref_pov REF_FIGURE_POV)

# the tiny scene rendered as its reference is (tiny_raw.png, pov.log), and
# without its attributes (tiny.png)
tiny_render() {
  t1=$(fixture_tiny)
  cd "$t1"
  pov "$1/pov.log" +I"$top/tests/scenes/tiny.pov" +O"$1/tiny_raw.png" $REF_TINY_POV +L"$top/povray" +L"$t1"
  oiiotool "$1/tiny_raw.png" --eraseattrib ".*" --nosoftwareattrib -o "$1/tiny.png"
}
fixture_tiny_render() { fixture tiny-render tiny_render; }
# the figure FIG (door, shutters, wall) of the simulation in DIR, small, as
# its reference is rendered: OUT.png
render_figure() { # render_figure FIG DIR OUT
  pov "$3.log" +Ipovray/$1.pov +O"$3_raw.png" $REF_FIGURE_POV +Lpovray +L"$2" +HI"$T/none.inc"
  oiiotool "$3_raw.png" --eraseattrib ".*" --nosoftwareattrib -o "$3.png"
}

povray_ref_options() {
  [ -n "$REF_TINY_POV" ] || fail "no REF_TINY_POV in tests/ref/povray.mk"
  [ -n "$REF_FIGURE_POV" ] || fail "no REF_FIGURE_POV in tests/ref/povray.mk"
}
povray_tiny_renders() {
  require povray
  r=$(fixture_tiny_render)
  nonempty "$r/tiny_raw.png"
}
povray_tiny_no_warning() {
  require povray
  r=$(fixture_tiny_render)
  no_warnings "$r/pov.log"
}
povray_stripes() {
  require povray
  t1=$(fixture_tiny)
  cd "$t1"
  pov "$T/stripes.log" +WT2 +I"$top/tests/scenes/stripes.pov" +O"$T/stripes.png" +W120 +H80 -A +L"$top/povray" +L.
  no_warnings "$T/stripes.log"
}
# the curls in their own include: a render that declares Peel_No_Curls
# never opens it (it renders without the file), one that does not needs it
povray_no_curls() {
  require povray
  t1=$(fixture_tiny)
  cp -r "$t1" "$T/nocurls"
  rm "$T/nocurls/tiny_curls.inc"
  cd "$T/nocurls"
  pov "$T/nocurls.log" +I"$top/tests/scenes/tiny.pov" +O"$T/nocurls.png" +W60 +H40 -A \
    Declare=Peel_No_Curls=1 +L"$top/povray" +L.
  not povray -D +I"$top/tests/scenes/tiny.pov" +O"$T/nocurls2.png" +W60 +H40 -A \
    +L"$top/povray" +L. >"$T/nocurls2.log" 2>&1
  has "$T/nocurls2.log" 'tiny_curls.inc'
}
# --prefix: two simulations of one scene in one .pov
povray_prefix() {
  require povray
  simulate "$T/twoA" tests/scenes/tiny.scene --prefix tinyA
  simulate "$T/twoB" tests/scenes/tiny.scene --prefix tinyB --seed 5
  cat >"$T/two.pov" <<'POV'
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
  nonempty "$T/twoA/tinyA.inc" "$T/twoB/tinyB_curls.inc" "$T/twoB/tinyB_a_mask.png"
  differ "$T/twoA/tinyA_a_mask.png" "$T/twoB/tinyB_a_mask.png"
  pov "$T/two.log" +I"$T/two.pov" +O"$T/two.png" +W80 +H40 -A +Lpovray +L"$T/twoA" +L"$T/twoB"
  no_warnings "$T/two.log"
  exits 2 "$PEEL" tests/scenes/tiny.scene --prefix 'a-b' --check 2>"$T/err"
  has "$T/err" 'must be an identifier'
}
# tools/render.sh: two bands in two processes are the pixels of one render
povray_render_sh_bands() {
  require povray
  t1=$(fixture_tiny)
  cd "$t1"
  sh "$top/tools/render.sh" -W 120 -H 81 -L "$top/povray" -L . "$top/tests/scenes/tiny.pov" "$T/bands.png" >/dev/null
  pov "$T/whole.log" +I"$top/tests/scenes/tiny.pov" +O"$T/whole.png" +W120 +H81 +FN16 +Q9 +A0.2 +AM2 +R2 +WT1 \
    +L"$top/povray" +L.
  oiiotool "$T/whole.png" -d uint8 -o "$T/whole8.png"
  same_pixels "$T/bands.png" "$T/whole8.png"
  echo '120 81 9' >"$T/split"
  sh "$top/tools/render.sh" -W 120 -H 81 -s "$T/split" -L "$top/povray" -L . \
    "$top/tests/scenes/tiny.pov" "$T/bands2.png" >/dev/null
  same "$T/bands.png" "$T/bands2.png"
  say "the split: $(cat "$T/split")"
  awk '$1 == 120 && $2 == 81 && $3 > 9 && $3 < 81 { ok = 1 } END { exit !ok }' "$T/split"
}
# a film's frame is anti-aliased as a still is: the final options of
# render.sh with 2 or 3 rows: the first band is row 1 alone (+ER1 would be
# the fraction 1.0, every row: the right picture, rendered twice over), and
# the bands are still the pixels of one whole render
povray_render_sh_short_bands() {
  require povray
  t1=$(fixture_tiny)
  cd "$t1"
  for h in 2 3; do
    sh "$top/tools/render.sh" -W 60 -H $h -l "$T/short$h.log" -L "$top/povray" -L . \
      "$top/tests/scenes/tiny.pov" "$T/short$h.png" >/dev/null
    has -F "$T/short$h.log" "rows 1 to 1,"
    not grep -q "rows 1 to $h," "$T/short$h.log"
    pov "$T/whole$h.log" +I"$top/tests/scenes/tiny.pov" +O"$T/whole$h.png" +W60 +H$h +FN16 +Q9 +A0.2 +AM2 +R2 +WT1 \
      +L"$top/povray" +L.
    oiiotool "$T/whole$h.png" -d uint8 -o "$T/whole$h-8.png"
    same_pixels "$T/short$h.png" "$T/whole$h-8.png"
  done
}
# render.sh, the Makefile's POVQ (make NAME.mp4) and film.sh the same
povray_film_quality_is_the_stills() {
  still=$(sed -n 's/.*else set -- "$@" \(+Q9 +A[^;]*\); fi$/\1/p' tools/render.sh)
  make_q=$(sed -n 's/^POVQ = \(+Q9 +A.*\)$/\1/p' Makefile)
  film_q=$(sed -n 's/^ *final) POVQ="\([^"]*\)".*/\1/p' tools/film.sh)
  say "still: $still; make: $make_q; film.sh: $film_q"
  [ -n "$still" ] && [ "$still" = "$make_q" ] && [ "$still" = "$film_q" ] ||
    fail "the final options differ: render.sh '$still', Makefile '$make_q', film.sh '$film_q'"
}
povray_render_sh_refuses() {
  not sh tools/render.sh -D 'A="x"' tests/scenes/tiny.pov "$T/no.png" 2>"$T/err"
  has "$T/err" 'NAME=NUMBER'
  not sh tools/render.sh -W 0 tests/scenes/tiny.pov "$T/no.png" 2>"$T/err"
  has "$T/err" 'from 1 to 16384'
  absent "$T/no.png"
}
# render.sh's messages (tools/povlog.sh): POV-Ray's first error with its
# file and line, one hint, where the whole logs are, and nothing more; its
# warnings once, not once a band
povray_render_sh_parse_error() {
  require povray
  t1=$(fixture_tiny)
  sed 's/tiny_a_Object/tiny_q_Object/' tests/scenes/tiny.pov >"$T/typo.pov"
  exits 1 env TMPDIR="$T" sh tools/render.sh -W 40 -H 30 -L povray -L "$t1" "$T/typo.pov" "$T/typo.png" 2>"$T/typo.err"
  has -F "$T/typo.err" "render.sh: POV-Ray failed on $T/typo.pov: File '$T/typo.pov' line 12: Parse Error: Expected 'object', undeclared identifier 'tiny_q_Object' found instead"
  count_is 1 "$T/typo.err" 'hint: '
  has "$T/typo.err" "hint: the simulation's NAME.inc declares NAME_Object"
  lines_are 3 "$T/typo.err"
  # the whole logs of both bands, kept where it says
  kept=$(sed -n "s/^render.sh: POV-Ray's whole logs: //p" "$T/typo.err")
  case $kept in "$T"/peel-render.*.log) ;; *) fail "the logs are not kept under TMPDIR: '$kept'" ;; esac
  count_is 2 "$kept" "undeclared identifier 'tiny_q_Object'"
  absent "$T/typo.png"
  # with -l, there
  exits 1 sh tools/render.sh -W 40 -H 30 -L povray -L "$t1" -l "$T/typo.log" "$T/typo.pov" "$T/typo.png" 2>"$T/typo2.err"
  has -F "$T/typo2.err" "render.sh: POV-Ray's whole logs: $T/typo.log"
  has "$T/typo.log" 'tiny_q_Object'
}
povray_render_sh_missing_include() {
  require povray
  # the simulation's folder not on the library path: its NAME.inc
  exits 1 env TMPDIR="$T" sh tools/render.sh -W 40 -H 30 -L povray tests/scenes/tiny.pov "$T/noinc.png" 2>"$T/noinc.err"
  has -F "$T/noinc.err" "File 'tests/scenes/tiny.pov' line 6: Parse Error: Cannot open include file tiny.inc."
  has -F "$T/noinc.err" "hint: 'tiny.inc' is not on POV-Ray's library path: if it is a simulation's NAME.inc or frames.inc, run peel first (peel SCENE --out DIR) and pass -L DIR"
  lines_are 3 "$T/noinc.err"
  # peel.inc itself
  t1=$(fixture_tiny)
  exits 1 env TMPDIR="$T" sh tools/render.sh -W 40 -H 30 -L "$t1" tests/scenes/tiny.pov "$T/noinc.png" 2>"$T/nopeel.err"
  has -F "$T/nopeel.err" "line 3: Parse Error: Cannot open include file peel.inc."
  has -F "$T/nopeel.err" "hint: 'peel.inc' is one of peel's POV-Ray files: pass -L with their folder"
  absent "$T/noinc.png"
  # a mask not found: POV-Ray stops on a "Possible" error, which is told
  printf '#version 3.7;\ncamera { location -z look_at 0 }\nplane { z, 0 pigment { image_map { png "x_mask.png" } } }\n' >"$T/nomask.pov"
  exits 1 env TMPDIR="$T" sh tools/render.sh -W 20 -H 20 "$T/nomask.pov" "$T/nomask.png" 2>"$T/nomask.err"
  has -F "$T/nomask.err" "line 3: Possible Parse Error: Cannot find file 'x_mask.png'"
  has -F "$T/nomask.err" "hint: 'x_mask.png' is not on POV-Ray's library path: a simulation's masks are found as its NAME.inc is"
  lines_are 3 "$T/nomask.err"
}
povray_render_sh_warning_once() {
  require povray
  mm=$(fixture_sign_mm)
  # a simulation in millimetres without Peel_Unit: its NAME.inc warns
  sh tools/render.sh -W 40 -H 30 -L povray -L "$mm" tests/scenes/sign.pov "$T/unit.png" >/dev/null 2>"$T/unit.err"
  nonempty "$T/unit.png"
  has -F "$T/unit.err" "render.sh: POV-Ray: File '$mm/sign.inc' line"
  count_is 1 "$T/unit.err" 'Parse Warning: sign is in mm: declare Peel_Unit = 0.001 before peel.inc'
  lines_are 1 "$T/unit.err"
  # with it, nothing
  sh tools/render.sh -W 40 -H 30 -D Peel_Unit=0.001 -L povray -L "$mm" tests/scenes/sign.pov "$T/unit2.png" >/dev/null 2>"$T/unit2.err"
  empty "$T/unit2.err"
}
povray_tiny_reference() {
  require povray
  r=$(fixture_tiny_render)
  idiff -fail 0.02 -failpercent 0.5 -warn 0.02 -warnpercent 0.5 "$r/tiny.png" tests/ref/tiny.png
}
# the comparison must be able to fail: darken a band of the render
povray_tiny_altered() {
  require povray
  r=$(fixture_tiny_render)
  oiiotool "$r/tiny.png" --fill:color=0,0,0 200x20+20+70 -o "$T/altered.png"
  not idiff -fail 0.02 -failpercent 0.5 -warn 0.02 -warnpercent 0.5 "$T/altered.png" tests/ref/tiny.png
}
# small, fast versions of the three figures against their references
povray_figure() { # povray_figure FIG
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  sim=$(fixture_scene "$1")
  render_figure "$1" "$sim" "$T/$1_small"
  idiff -fail 0.05 -failpercent 1 -warn 0.05 -warnpercent 1 "$T/$1_small.png" "tests/ref/$1_small.png"
}
# a real change must fail: the same scene with another seed
povray_figure_other_seed() { # povray_figure_other_seed FIG
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  simulate "$T/fig2-$1" "scenes/$1.scene" --seed 1 --export distance,cover,crevice,layer,lines
  render_figure "$1" "$T/fig2-$1" "$T/$1_alt"
  not idiff -fail 0.05 -failpercent 1 -warn 0.05 -warnpercent 1 "$T/$1_alt.png" "tests/ref/$1_small.png"
}
# units: the sign in millimetres renders as in metres, with Peel_Unit
povray_units_mm() {
  require povray
  m=$(fixture_sign_m)
  mm=$(fixture_sign_mm)
  pov "$T/sm.log" +Itests/scenes/sign.pov +O"$T/sign_m.png" +W160 +H120 -A +WT2 +Lpovray +L"$m"
  pov "$T/smm.log" +Itests/scenes/sign.pov +O"$T/sign_mm.png" +W160 +H120 -A +WT2 Declare=Peel_Unit=0.001 +Lpovray +L"$mm"
  idiff -fail 0.02 -failpercent 0.5 -warn 0.02 -warnpercent 0.5 "$T/sign_m.png" "$T/sign_mm.png" >&3
  lacks "$T/smm.log" 'Parse Warning'
  povray -D +Itests/scenes/sign.pov +O"$T/sign_bad.png" +W16 +H12 -A +Lpovray +L"$mm" >"$T/sbad.log" 2>&1 || true
  tr -s '\n ' '  ' <"$T/sbad.log" | has - 'sign is in mm: declare'
}
povray_cylinder() {
  require povray
  pipe=$(fixture_pipe)
  pov "$T/pipe.log" +Ipovray/pipe.pov +O"$T/pipe.png" +W64 +H64 -A +WT2 +Lpovray +L"$pipe"
  no_warnings "$T/pipe.log"
}
povray_mesh_box_sphere() {
  require povray
  for s in vase crate ball; do
    sim=$(fixture_$s)
    pov "$T/$s.log" +Ipovray/$s.pov +O"$T/$s.png" +W64 +H64 -A +WT2 +Lpovray +L"$sim"
    no_warnings "$T/$s.log"
  done
}
povray_cylinder_frames() {
  require povray
  simulate "$T/pipef" scenes/pipe.scene --frames 2
  cat >"$T/pipef.pov" <<'POV'
#version 3.7;
#include "peel.inc"
#declare pipe_Frame = 1;
#include "frames.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.4, -1.4> look_at <0, 0.4, 0> }
light_source { <-1, 2, -2> color rgb 1 }
object { pipe_Object(0, texture { pigment { rgb 1 } }, texture { pigment { rgb 0 } }, texture { pigment { rgb 0.5 } }) }
POV
  pov "$T/pipef.log" +I"$T/pipef.pov" +O"$T/pipef.png" +W48 +H48 -A +Lpovray +L"$T/pipef"
  no_warnings "$T/pipef.log"
}
# grime from the distance map (peel.inc's Peel_Grime)
povray_grime() {
  require povray
  t1=$(fixture_tiny)
  simulate "$T/grime" tests/scenes/tiny.scene --export distance
  cd "$T/grime"
  for g in 0 0.6; do
    pov "g$g.log" +I"$top/tests/scenes/tiny.pov" +O"g$g.png" +W120 +H80 -A +WT2 \
      Declare=Peel_Grime=$g +L"$top/povray" +L.
  done
  not idiff -fail 0.004 -failpercent 0.5 -warn 0.004 -warnpercent 0.5 g0.png g0.6.png >/dev/null
  oiiotool g0.6.png --printstats | has - .
  # no distance map beside the mask: no grime
  cd "$t1"
  pov "$T/ng.log" +I"$top/tests/scenes/tiny.pov" +O"$T/ng.png" +W120 +H80 -A +WT2 Declare=Peel_Grime=0.6 \
    +L"$top/povray" +L.
  pov "$T/ng0.log" +I"$top/tests/scenes/tiny.pov" +O"$T/ng0.png" +W120 +H80 -A +WT2 +L"$top/povray" +L.
  same_pixels "$T/ng.png" "$T/ng0.png"
}
# Peel_Texture: the mask on an object of one's own, through its uvs
povray_peel_texture() {
  require povray
  door=$(fixture_scene door)
  cat >"$T/uvquad.pov" <<'POV'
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
  uv_mapping Peel_Texture("door_p2_mask.png", T_P, T_B)
}
POV
  pov "$T/uvquad.log" +I"$T/uvquad.pov" +O"$T/uvquad.png" +W128 +H128 -A +WT2 +Lpovray +L"$door"
  # p2: a panel whose damage lies low (exposure), so that its mask upside
  # down differs from it (p1's, 2 % bare, no longer differs by 3 %)
  oiiotool "$door/door_p2_mask.png" --ch Y,Y,Y --resize 128x128 -d uint8 -o "$T/uvmask.png"
  oiiotool "$T/uvquad.png" -d uint8 -o "$T/uvquad8.png"
  oiiotool "$T/uvmask.png" --flip -o "$T/uvflip.png"
  idiff -fail 0.5 -failpercent 3 -warn 0.5 -warnpercent 3 "$T/uvquad8.png" "$T/uvmask.png"
  not idiff -fail 0.5 -failpercent 3 -warn 0.5 -warnpercent 3 "$T/uvquad8.png" "$T/uvflip.png"
}

check "the reference renders' options are read" povray_ref_options
check "the generated .inc renders in POV-Ray" povray_tiny_renders
check "POV-Ray parses it with no warning" povray_tiny_no_warning
check "striped paint on the curls (uv_mapping of the curls' uvs) renders without warnings" povray_stripes
check "Peel_No_Curls: the render does not read NAME_curls.inc; without it, it does" povray_no_curls
check "--prefix: two simulations of one scene (another seed) render in one .pov, each under its own names" povray_prefix
check "render.sh: a still in two bands of rows equals one whole render, pixel for pixel, wherever the split (-s moves it)" povray_render_sh_bands
check "render.sh: a picture 2 or 3 rows high renders its first band as row 1 alone, the pixels of one render" povray_render_sh_short_bands
check "render.sh refuses a -D that is not NAME=NUMBER, and a bad size" povray_render_sh_refuses
check "a film frame's anti-aliasing is a still's (render.sh, the Makefile's POVQ, film.sh)" povray_film_quality_is_the_stills
check "render.sh: a parse error is its first error with file and line, one hint, where the whole logs are (3 lines)" povray_render_sh_parse_error
check "render.sh: a missing include (NAME.inc, peel.inc) is told with the -L to pass" povray_render_sh_missing_include
check "render.sh: POV-Ray's warnings are shown, once (not once a band)" povray_render_sh_warning_once
check "the render matches the reference image (idiff)" povray_tiny_reference
check "an altered render fails the same comparison" povray_tiny_altered
for fig in door shutters wall; do
  check "$fig, small: the render matches tests/ref/${fig}_small.png (idiff)" povray_figure "$fig"
  check "$fig, small: another seed fails the same comparison" povray_figure_other_seed "$fig"
done
check "units = \"mm\" with Peel_Unit = 0.001 renders the sign as in metres (board depth, materials); without it, a warning" povray_units_mm
check "a cylinder renders round the y axis with its curls (pipe.pov), no warning" povray_cylinder
check "a mesh, a box and a sphere render with their masks and curls (vase.pov, crate.pov, ball.pov), no warning" povray_mesh_box_sphere
check "a cylinder's frames render through frames.inc (each surface through its own macro)" povray_cylinder_frames
check "Peel_Grime darkens the paint near the cracks where a distance map is beside the mask, and nothing without one" povray_grime
check "Peel_Texture puts the mask on a uv-mapped object of one's own, the right way up" povray_peel_texture
