# ---- the look: daylight, dark crevices, materials, hairlines ----

# povray/daylight.inc: radiosity through tools/render.sh, the samples of
# the whole picture shared by both bands: the same bytes twice, no seam
look_daylight_bands() {
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  door=$(fixture_scene door)
  for k in 1 2; do
    sh tools/render.sh -W 160 -H 120 -L povray -L "$door" -I "$T/none.inc" -l "$T/rad$k.log" povray/door.pov "$T/rad$k.png" >/dev/null
  done
  same "$T/rad1.png" "$T/rad2.png"
  has "$T/rad1.log" 'Radiosity samples'
  # the samples' pass at a quarter of the size each way
  has "$T/rad1.log" 'Image resolution.....40 by 30'
  oiiotool "$T/rad1.png" --cut 160x119+0+0 "$T/rad1.png" --cut 160x119+0+1 --absdiff -d uint8 -o "$T/radrows.png"
  oiiotool --dumpdata "$T/radrows.png" >"$T/radrows.txt"
  # row r: rows r and r + 1 compared; the bands meet between rows 59 and 60
  awk -F'[(): ,]+' '/Pixel/ { r = $4; d[r] += $5 + $6 + $7 } END {
    n = 0; k = 0; for (r in d) if (r != 59) { n++; if (d[r] >= d[59]) k++ }
    printf "seam %.3f; %d of %d other pairs of rows differ as much or more\n", d[59], k, n; exit !(k >= n * 0.1) }' "$T/radrows.txt" >&3
}
# the bands read the radiosity pass's samples through pipes: a band that
# fails before it opens its pipe (its curls missing; the far view's pass
# needs none) leaves no writer waiting, and render.sh fails at once
look_daylight_band_fails() {
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  door=$(fixture_scene door)
  mkdir "$T/bandfail"
  cp "$door"/*.inc "$door"/*.png "$T/bandfail/"
  # (the far view reads door_draft.inc's curls where it is there: without
  # it, door.inc's include of the full curls, which the bands miss)
  rm "$T/bandfail/door_curls.inc" "$T/bandfail/door_draft.inc"
  start=$(date +%s)
  exits 1 timeout 120 sh tools/render.sh -W 40 -H 30 -L povray -L "$T/bandfail" -I "$T/none.inc" povray/door.pov "$T/nc.png" 2>"$T/nc.err"
  has "$T/nc.err" 'Cannot open include file door_curls.inc'
  absent "$T/nc.png"
  say "failed in $(( $(date +%s) - start )) s"
}
look_daylight_off() {
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  door=$(fixture_scene door)
  sh tools/render.sh -W 80 -H 60 -D Peel_Radiosity=0 -L povray -L "$door" -I "$T/none.inc" povray/door.pov "$T/norad.png" >/dev/null
  sh tools/render.sh -W 80 -H 60 -L povray -L "$door" -I "$T/none.inc" povray/door.pov "$T/rad80.png" >/dev/null
  differ "$T/norad.png" "$T/rad80.png"
}
# a draft of a daylight.inc scene: without its radiosity, on both threads,
# the same bytes twice, and not the final picture's light
look_daylight_draft() {
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  door=$(fixture_scene door)
  for k in 1 2; do
    sh tools/render.sh -W 80 -H 60 -q draft -L povray -L "$door" -I "$T/none.inc" -l "$T/dr$k.log" povray/door.pov "$T/dr$k.png" >/dev/null
  done
  same "$T/dr1.png" "$T/dr2.png"
  has "$T/dr1.log" 'using 2 thread'
  lacks "$T/dr1.log" 'Radiosity samples calculated'
  sh tools/render.sh -W 80 -H 60 -D Peel_Radiosity=0 -q draft -L povray -L "$door" -I "$T/none.inc" povray/door.pov "$T/dr0.png" >/dev/null
  same "$T/dr1.png" "$T/dr0.png"
}
# a draft reads NAME_draft.inc (its lighter curls) where the simulation
# wrote one, NAME.inc where not; 8 bits, without POV-Ray's dated chunks
look_draft_file() {
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  cp -r "$(fixture_scene door)" "$T/dd"
  d() { sh tools/render.sh -W 160 -H 120 -q draft -L povray -L "$T/dd" -I "$T/none.inc" "$@"; }
  d -l "$T/dd1.log" povray/door.pov "$T/dd1.png" >/dev/null
  lacks -aF "$T/dd1.png" 'tIME'
  lacks -aF "$T/dd1.png" 'Render Date'
  oiiotool --info "$T/dd1.png" >"$T/dd1.info"
  has "$T/dd1.info" '160 x  120, 3 channel, uint8 png'
  # the curls show: without them the picture differs
  d -D Peel_No_Curls=1 povray/door.pov "$T/dd0.png" >/dev/null
  differ "$T/dd1.png" "$T/dd0.png"
  # the draft file is the one parsed
  cp "$T/dd/door_draft.inc" "$T/door_draft.keep"
  printf '#error "the draft file was read"\n' >"$T/dd/door_draft.inc"
  not d povray/door.pov "$T/ddx.png" 2>"$T/ddx.err"
  has "$T/ddx.err" 'the draft file was read'
  # without it, NAME.inc: as a render that does not ask for the draft's
  rm "$T/dd/door_draft.inc"
  d povray/door.pov "$T/ddn.png" >/dev/null
  d -D Peel_Draft=0 povray/door.pov "$T/ddf.png" >/dev/null
  same "$T/ddn.png" "$T/ddf.png"
}
# the far door reads the simulation's lighter curls (door_draft.inc) in a
# final render too, the close view the full ones; without the draft file
# the far view reads door.inc
look_far_draft_curls() {
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  cp -r "$(fixture_scene door)" "$T/fd"
  printf '#error "the draft file was read"\n' >"$T/fd/door_draft.inc"
  f() { sh tools/render.sh -W 40 -H 30 -q final -L povray -L "$T/fd" -I "$T/none.inc" "$@"; }
  not f povray/door.pov "$T/fdx.png" 2>"$T/fdx.err"
  has "$T/fdx.err" 'the draft file was read'
  f povray/door_close.pov "$T/fdc.png" >/dev/null
  rm "$T/fd/door_draft.inc"
  f povray/door.pov "$T/fdn.png" >/dev/null
}
# a flat surface's cover is read once for its paint and its lips and its
# curls' paint (peel_flat.inc's Peel_Mask_Pigment): POV-Ray reads a file
# again at every image_pattern that names it, 15 ms a door panel's map
look_cover_read_once() {
  require povray
  need strace "to count the reads"
  cp -r "$(fixture_scene door)" "$T/co"
  printf '#version 3.7;\n' >"$T/none.inc"
  strace -f -e trace=openat,read,close -o "$T/co.trace" povray -D +Ipovray/door.pov +O"$T/co.png" +W8 +H6 -A +WT1 \
    +Lpovray +L"$T/co" +HI"$T/none.inc" Declare=Peel_Radiosity=0 >"$T/co.log" 2>&1 || fail "povray failed"
  # the opens of p1's cover that read more than its header: whole reads
  n=$(awk '
    /openat\(.*door_p1_cover\.png.*= [0-9]+$/ { fd[$NF] = 1; got[$NF] = 0; next }
    /read\([0-9]+,/ { split($0, a, /[(,]/); f = a[2]; if (f in fd) { split($0, b, "= "); got[f] += b[2] } ; next }
    /close\([0-9]+\)/ { split($0, a, /[()]/); f = a[2]; if (f in fd) { if (got[f] > 10000) n++; delete fd[f] } }
    END { print n + 0 }' "$T/co.trace")
  say "door_p1_cover.png read whole $n times (the flat paint, its lips, its curls' paint once; the hairlines' two layers their own)"
  num "$n" "<=" 3
  num "$n" ">=" 1
}
# peel.inc's Peel_Crevice and Peel_Lips: only the cracks and their lips darken
look_crevices_only_cracks() {
  require povray
  t1=$(fixture_tiny)
  for c in 0 1; do
    (cd "$t1" && povray -D +I"$top/tests/scenes/tiny.pov" +O"$T/cr$c.png" +W240 +H160 -A +WT2 \
      Declare=Peel_Crevice=$c Declare=Peel_Lips=$c +L"$top/povray" +L.) >"$T/cr$c.log" 2>&1 || fail "povray failed"
    lacks -E "$T/cr$c.log" 'Warning:|Possible'
  done
  lo=$(oiiotool "$T/cr0.png" "$T/cr1.png" --sub --chsum --printstats | sed -n 's/.*Min: *\([-0-9.e]*\).*/\1/p')
  avg=$(oiiotool "$T/cr0.png" "$T/cr1.png" --sub --chsum --printstats | sed -n 's/.*Avg: *\([-0-9.e]*\).*/\1/p')
  changed=$(idiff -fail 0 "$T/cr0.png" "$T/cr1.png" | sed -n 's/.*(\([0-9.]*\)%).*/\1/p' | head -1) || true
  say "darker by $avg on average, at least $lo; $changed % of pixels changed"
  num "$lo" ">" -0.02
  num "$avg" ">" 0.002
  num "$changed" "<" 50
}
# the crevices round a cylinder (the pipe): its cracks darker, no pixel
# lighter (the lips' dirt may be paler than a dark paint: it is left out)
look_crevices_cylinder() {
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  pipe=$(fixture_pipe)
  for c in 0 1; do
    pov "$T/pc$c.log" +Ipovray/pipe.pov +O"$T/pc$c.png" +W120 +H90 -A +WT2 +Lpovray +L"$pipe" +HI"$T/none.inc" \
      Declare=Peel_Crevice=$c Declare=Peel_Lips=0 Declare=Peel_Streaks=0 Declare=Peel_Radiosity=0
    no_warnings "$T/pc$c.log"
  done
  lo=$(oiiotool "$T/pc0.png" "$T/pc1.png" --sub --chsum --printstats | sed -n 's/.*Min: *\([-0-9.e]*\).*/\1/p')
  avg=$(oiiotool "$T/pc0.png" "$T/pc1.png" --sub --chsum --printstats | sed -n 's/.*Avg: *\([-0-9.e]*\).*/\1/p')
  say "darker by $avg on average, at least $lo"
  num "$lo" ">" -0.02
  num "$avg" ">" 0.0005
}
look_crevices_door() {
  require povray
  printf '#version 3.7;\n' >"$T/none.inc"
  door=$(fixture_scene door)
  pov "$T/dc0.log" +Ipovray/door_close.pov +O"$T/dc0.png" +W160 +H120 -A +WT1 +Lpovray +L"$door" +HI"$T/none.inc" Declare=Peel_Crevice=0
  pov "$T/dc1.log" +Ipovray/door_close.pov +O"$T/dc1.png" +W160 +H120 -A +WT1 +Lpovray +L"$door" +HI"$T/none.inc"
  a=$(oiiotool "$T/dc0.png" "$T/dc1.png" --sub --chsum --printstats | sed -n 's/.*Avg: *\([-0-9.e]*\).*/\1/p')
  say "darker by $a on average"
  num "$a" ">" 0.001
}
# every material of povray/materials/ parses and renders (the new ones and
# the old names kept), and declares what its kind must
look_materials() {
  require povray
  for f in povray/materials/*.inc; do
    m=$(basename "$f" .inc)
    k=0
    if grep -q 'declare Peel_Base =' "$f"; then k=1; fi
    printf '#version 3.7;\n#declare Peel_Material_File = "materials/%s.inc";\n#declare Peel_Kind = %s;\n' "$m" "$k" >"$T/mat.inc"
    pov "$T/mat_$m.log" +Itests/scenes/material.pov +O"$T/mat_$m.png" +W64 +H48 -A +WT2 +Lpovray +HI"$T/mat.inc"
    lacks -E "$T/mat_$m.log" 'Warning:|Possible'
  done
  for m in gloss weathered primer wood plaster metal wallpaper oldwood limeplaster chalkgreen chalkblue rollerpaint rust redoxide; do
    nonempty "$T/mat_$m.png"
  done
}
# mask_board DIR NAME FILL AREA [DECLARATION]: DIR/m.png, a 64 x 64 mask of
# paint with AREA filled with FILL (oiiotool's --fill:color=V WxH+X+Y), and
# DIR/NAME.pov, a unit board of it seen straight on, the paint white and
# the base black, both lit by ambient alone (DECLARATION before peel.inc)
mask_board() {
  mkdir -p "$1"
  oiiotool --pattern constant:color=1 64x64 1 "$3" "$4" -d uint16 -o "$1/m.png"
  board_pov "$1/$2.pov" m.png "${5:-}"
}
# board_pov POV MASK DECLARATION: POV, a unit board of MASK seen straight on,
# the paint white and the base black, lit by ambient alone
board_pov() {
  cat >"$1" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
$3
#include "peel.inc"
camera { orthographic location <0.5, 0.5, -2> right x up y direction z look_at <0.5, 0.5, 0> }
#declare W = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#declare K = texture { pigment { rgb 0 } finish { ambient 1 diffuse 0 } }
object { Peel_Flat(1, 1, "$2", W, K) }
POV
}
# cover_board DIR [DECLARATION]: DIR/t.pov, a unit board seen straight on
# (as mask_board's, paint white, base black, ambient alone) of
# DIR/t_mask.png: 64 x 64 of paint with the base shown over columns 20-43
# (a loose sheet, 20-35, and the opening, 36-43), and DIR/t_cover.png, the
# same with the sheet as paint (what build/peel --export cover writes)
cover_board() {
  mkdir -p "$1"
  oiiotool --pattern constant:color=1 64x64 1 --fill:color=0 24x64+20+0 -d uint16 -o "$1/t_mask.png"
  oiiotool --pattern constant:color=1 64x64 1 --fill:color=0 8x64+36+0 -d uint16 -o "$1/t_cover.png"
  board_pov "$1/t.pov" t_mask.png "${2:-}"
}
# col_stat PNG COLUMN Min/Max/Avg: of rows 8-55 (the board's top and bottom
# edges have the base beyond them, and dirt along them)
col_stat() { oiiotool "$1" --cut "1x48+$2+8" --printstats | sed -n "s/.*$3: *\([0-9.]*\).*/\1/p"; }
# the cover map beside the mask: the flat paint is shaded from it, so the
# lips' dirt and the crevices draw no line where a loose sheet meets the
# paint round it (its hinge), and still darken the opening's lips; without
# the cover (the mask alone) the same board draws the line
look_cover_no_sheet_outline() {
  require povray
  require oiiotool
  d=$T/cover
  cover_board "$d" '#declare Peel_Lips = 1; #declare Peel_Crevice = 1; #declare Peel_Crevice_Radius = 0.04;'
  (cd "$d" && povray -D +It.pov +Ocov.png +W64 +H64 -A +L"$top/povray" +L.) >"$d/cov.log" 2>&1 || fail "povray failed"
  lacks -E "$d/cov.log" 'Warning:|Possible'
  mv "$d/t_cover.png" "$d/t_cover.off.png"
  (cd "$d" && povray -D +It.pov +Onone.png +W64 +H64 -A +L"$top/povray" +L.) >"$d/none.log" 2>&1 || fail "povray failed"
  hinge=$(col_stat "$d/cov.png" 18 Min) sheet=$(col_stat "$d/cov.png" 28 Min) lip=$(col_stat "$d/cov.png" 45 Max)
  open=$(col_stat "$d/cov.png" 40 Max) old=$(col_stat "$d/none.png" 18 Max)
  say "with the cover: beside the hinge $hinge, the sheet $sheet, beside the opening $lip, in it $open; the mask alone: beside the hinge $old"
  num "$hinge" "==" 1
  num "$sheet" "==" 1
  num "$lip" "<" 0.9
  num "$open" "<" 0.05
  num "$old" "<" 0.9
}
# plane_board DIR NAME SIZE DECLARATIONS SETUP TEXTURE: DIR/NAME.png, SIZE
# pixels square, of the unit square of the plane z = 0 seen straight on in
# TEXTURE (an identifier SETUP declares; W is a white lit by ambient
# alone), DECLARATIONS before peel.inc
plane_board() {
  cat >"$1/$2.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
$4
#include "peel.inc"
camera { orthographic location <0.5, 0.5, -2> right x up y direction z look_at <0.5, 0.5, 0> }
#declare W = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
$5
plane { z, 0 texture { $6 } }
POV
  (cd "$1" && povray -D +I"$2.pov" +O"$2.png" +W"$3" +H"$3" -A +L"$top/povray" +L.) >"$1/$2.log" 2>&1 || fail "povray failed"
  no_warnings "$1/$2.log"
}
# a curl's paint where it lies flat wears the lips' dirt read where it lay
# (Peel_Curl_Paint): dirty at its lip, clean where it lay deep in the
# opening it left (a wide sheet lifted above a thickness is no longer
# cover: the rings read base all round, and the lips' map read that as the
# dirtiest, a grey halo the sheet's width round every lift of the wall)
look_curl_paint_clean_over_its_opening() {
  require povray
  require oiiotool
  d=$T/curlpaint
  mkdir -p "$d"
  # paint, the base shown over columns 16-47 (the lifted sheet's footprint)
  oiiotool --pattern constant:color=1 64x64 1 --fill:color=0 32x64+16+0 -d uint16 -o "$d/t_mask.png"
  cp "$d/t_mask.png" "$d/t_cover.png"
  plane_board "$d" t 64 '#declare Peel_Lips = 1; #declare Peel_Crevice_Radius = 0.04;' \
    '#declare CP = Peel_Curl_Paint(W, 1, 1, "t_mask.png")' CP
  lip=$(col_stat "$d/t.png" 17 Max) mid=$(col_stat "$d/t.png" 32 Min) paint=$(col_stat "$d/t.png" 5 Min)
  say "the curl's paint at its lip $lip, where it lay mid-opening $mid, over the paint far from it $paint"
  num "$lip" "<" 0.9
  num "$mid" "==" 1
  num "$paint" "==" 1
}
# crazed.inc: the paint round a simulated surface crazed with age, dark
# hairlines over it and the paint as it was between them; their cells long
# along the grain (Along: y 1, x 0), so a column crosses fewer of them than
# a row does where the grain is y
look_crazed_hairlines() {
  require povray
  require oiiotool
  d=$T/crazed
  mkdir -p "$d"
  for a in 0 1; do
    cat >"$d/z$a.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "crazed.inc"
camera { orthographic location <0.15, 0.15, -2> right x * 0.3 up y * 0.3 direction z look_at <0.15, 0.15, 0> }
#declare W = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
plane { z, 0 texture { Peel_Crazed(W, $a) } }
POV
    (cd "$d" && povray -D +Iz$a.pov +Oz$a.png +W200 +H200 -A +L"$top/povray") >"$d/z$a.log" 2>&1 || fail "povray failed"
    no_warnings "$d/z$a.log"
  done
  # every pixel's red value (0-255), the whole picture or a line of it
  vals() { oiiotool "$1" --ch R ${2:+--cut "$2"} -o "$d/v.png" && oiiotool --dumpdata "$d/v.png" | sed -n 's/.*Pixel ([0-9]*, [0-9]*): \([0-9]*\) .*/\1/p'; }
  lo=$(vals "$d/z1.png" | sort -n | head -1)
  white=$(vals "$d/z1.png" | awk '$1 == 255 { w++ } END { printf "%.3f", w / NR }')
  # dark crossings down the middle column and along the middle row
  runs() { vals "$1" "$2" | awk '{ dark = $1 < 200; if (dark && !was) c++; was = dark } END { print c + 0 }'; }
  col=$(runs "$d/z1.png" 1x200+100+0) row=$(runs "$d/z1.png" 200x1+0+100)
  say "darkest $lo, white $white of the pixels; along y (Along 1): $col lines down a column, $row along a row"
  num "$lo" "<" 170
  num "$white" ">" 0.6
  num "$col" "<" "$row"
  differ "$d/z0.png" "$d/z1.png"
}
# crazed.inc's crazing comes with the render's age (Peel_Age, from make's
# AGE=): none at 0, a few faint lines at 0.3, the whole at 1 (as without
# Peel_Age); in an animation frame k of N at k / N of it
look_crazed_with_age() {
  require povray
  require oiiotool
  d=$T/crazedage
  mkdir -p "$d"
  cat >"$d/z.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "crazed.inc"
camera { orthographic location <0.15, 0.15, -2> right x * 0.3 up y * 0.3 direction z look_at <0.15, 0.15, 0> }
#declare W = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
plane { z, 0 texture { Peel_Crazed(W, 1) } }
POV
  zr() {
    _n=$1
    shift
    (cd "$d" && povray -D +Iz.pov +O"$_n.png" +W200 +H200 -A +L"$top/povray" "$@") >"$d/$_n.log" 2>&1 || fail "povray failed"
    no_warnings "$d/$_n.log"
  }
  zr full
  zr a1 Declare=Peel_Age=1
  zr a03 Declare=Peel_Age=0.3
  zr a0 Declare=Peel_Age=0
  # frame 3 of 10 of an animation at age 1: as age 0.3
  zr f3 Declare=Peel_Animate=1 +KFI1 +KFF10 +SF3 +EF3
  # the darkness the hairlines take from the white: 1 - the average
  dark() { oiiotool "$d/$1.png" --ch R --printstats | sed -n 's/.*Avg: *\([-0-9.e]*\).*/\1/p' | awk '{ printf "%.4f\n", 1 - $1 }'; }
  k1=$(dark a1) k03=$(dark a03) k0=$(dark a0)
  say "the lines' darkness over the picture: age 1 $k1, 0.3 $k03, 0 $k0"
  same_pixels "$d/full.png" "$d/a1.png"
  num "$k1" ">" 0.02
  num "$k03" "<" "$(echo "$k1 * 0.15" | bc -l)"
  num "$k03" ">" 0
  num "$k0" "==" 0
  f3=$(ls "$d"/f3*.png | head -1)
  same_pixels "$d/a03.png" "$f3"
}
# daylight.inc's brickwork laid by hand: the head joints of two courses
# of the same bond (0 and 2) do not fall in the same places (a perfect
# grid repeats them every other course), and the bricks' lengths differ;
# the joints read as mortar (grey) between red bricks
look_bricks_not_a_grid() {
  require povray
  require oiiotool
  d=$T/bricks
  mkdir -p "$d"
  cat >"$d/b.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Radiosity = 0;
#include "daylight.inc"
// 4 m of wall, three courses from y = 0, a pixel 2 mm
camera { orthographic location <2, 0.1125, -2> right x * 4 up y * 0.225 direction z look_at <2, 0.1125, 0> }
box { <-1, -1, 0>, <5, 1, 1> texture { Peel_Brick_Wall finish { ambient 1 diffuse 0 } } }
POV
  (cd "$d" && povray -D +Ib.pov +Ob.png +W2000 +H112 -A +L"$top/povray") >"$d/b.log" 2>&1 || fail "povray failed"
  no_warnings "$d/b.log"
  # along the middle of course c (row of pixels r): 1 where mortar (red
  # hardly above green), else 0
  joints() { oiiotool "$d/b.png" --cut "2000x1+0+$1" --chsum:weight=1,-1,0 -o "$d/r$1.exr" && oiiotool --dumpdata "$d/r$1.exr" |
    sed -n 's/.*Pixel (\([0-9]*\), [0-9]*): \([-0-9.e]*\).*/\1 \2/p' | awk '{ print ($2 < 0.025) }'; }
  # rows from the top: course 2 at y 0.15 .. 0.225, course 0 at 0 .. 0.075
  joints 19 >"$d/c2"
  joints 93 >"$d/c0"
  # the head joints' middles along each row, and the bricks between them
  mids() { awk '{ if ($1 && !w) s = NR; if (!$1 && w && NR - s < 12) print (s + NR - 1) / 2; w = $1 }' "$1"; }
  mids "$d/c0" >"$d/m0"
  mids "$d/c2" >"$d/m2"
  n0=$(wc -l <"$d/m0")
  # for each joint of course 0, the nearest of course 2's (in pixels of 2 mm)
  near=$(awk 'NR == FNR { m[n++] = $1; next } { b = 1e9; for (i = 0; i < n; i++) { e = $1 - m[i]; if (e < 0) e = -e; if (e < b) b = e }
    if (b >= 2) off++; k++ } END { printf "%.3f\n", off / k }' "$d/m2" "$d/m0")
  lens=$(awk 'NR > 1 { l = $1 - p; s += l; ss += l * l; k++ } { p = $1 } END { printf "%.1f %.1f\n", s / k, sqrt(ss / k - (s / k) ^ 2) }' "$d/m0")
  # the head joints' phase on a lattice of the brick's length (112.5
  # pixels): how closely they keep to one (1: every joint on it; a
  # course that drifts from its place along the wall, well under it)
  keep=$(awk '{ a = 6.283185 * $1 / 112.5; c += cos(a); s += sin(a); n++ } END { printf "%.3f\n", sqrt(c * c + s * s) / n }' "$d/m0")
  say "$n0 head joints along course 0; $near of them 4 mm or more off course 2's; bricks $lens pixels (mean, deviation); on one lattice $keep"
  num "$n0" ">" 12
  num "$n0" "<" 22
  num "$near" ">" 0.5
  num "$(echo "$lens" | cut -d' ' -f2)" ">" 2
  num "$keep" "<" 0.6
}
# daylight.inc's Peel_Stone knows its box's edges: seen from above, its
# top darker towards z = Back (dirt against the wall), and paler bites
# broken out of its arrises here and there, not all along them
look_stone_edges() {
  require povray
  require oiiotool
  d=$T/stone
  mkdir -p "$d"
  cat >"$d/s.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Radiosity = 0;
#include "daylight.inc"
// a step 2 m x 0.4 m from above, its back (z = 0.2) at the picture's top
camera { orthographic location <1, 2, 0> sky z right x * 2 up z * 0.4 look_at <1, 0, 0> }
box { <0, -0.1, -0.2>, <2, 0, 0.2> Peel_Stone(<0, -0.1, -0.2>, <2, 0, 0.2>, 0.2) finish { ambient 1 diffuse 0 } }
POV
  (cd "$d" && povray -D +Is.pov +Os.png +W500 +H100 -A +L"$top/povray") >"$d/s.log" 2>&1 || fail "povray failed"
  no_warnings "$d/s.log"
  avg() { oiiotool "$d/s.png" --cut "$1" --chsum --printstats | sed -n 's/.*Avg: *\([-0-9.e]*\).*/\1/p'; }
  back=$(avg 500x10+0+1) front=$(avg 500x10+0+60)
  # the front arris' row against a row 2 cm in: pixels much paler (bites)
  oiiotool "$d/s.png" --cut 500x1+0+98 --chsum -o "$d/edge.exr"
  oiiotool "$d/s.png" --cut 500x1+0+93 --chsum -o "$d/in.exr"
  bites=$(oiiotool --dumpdata "$d/edge.exr" | sed -n 's/.*): *\([-0-9.e]*\).*/\1/p' >"$d/e.txt"
    oiiotool --dumpdata "$d/in.exr" | sed -n 's/.*): *\([-0-9.e]*\).*/\1/p' >"$d/i.txt"
    paste "$d/e.txt" "$d/i.txt" | awk '{ if ($1 > $2 * 1.08) b++; n++ } END { printf "%.3f\n", b / n }')
  say "the top by its back $back, 12 cm in front $front; $bites of the front arris pale (broken)"
  num "$back" "<" "$(echo "$front * 0.85" | bc -l)"
  num "$bites" ">" 0.05
  num "$bites" "<" 0.6
}
# Peel_Thickness: the paint a layer over the base, from the cover map: a
# light grazing from the left (-x) leaves a shadow in the opening along its
# left lip; the opening's middle and the paint's top are lit as without it
look_thickness_step() {
  require povray
  require oiiotool
  d=$T/thick
  cover_board "$d" 'light_source { <-1000, 0, -1000> rgb 1 parallel point_at 0 }'
  sed -i 's/ambient 1 diffuse 0/ambient 0 diffuse 1/; s/pigment { rgb 0 }/pigment { rgb 0.5 }/' "$d/t.pov"
  for k in 0 1; do
    (cd "$d" && povray -D +It.pov +Ot$k.png +W64 +H64 -A Declare=Peel_Thickness=$(echo "$k * 0.05" | bc) +L"$top/povray" +L.) \
      >"$d/t$k.log" 2>&1 || fail "povray failed"
    lacks -E "$d/t$k.log" 'Warning:|Possible'
  done
  lip0=$(col_stat "$d/t0.png" 37 Avg) lip1=$(col_stat "$d/t1.png" 37 Avg)
  mid0=$(col_stat "$d/t0.png" 41 Avg) mid1=$(col_stat "$d/t1.png" 41 Avg)
  top0=$(col_stat "$d/t0.png" 10 Avg) top1=$(col_stat "$d/t1.png" 10 Avg)
  say "the opening beside its left lip $lip0 -> $lip1, its right side $mid0 -> $mid1, the paint $top0 -> $top1"
  num "$lip1" "<" "$(echo "$lip0 * 0.5" | bc -l)"
  num "$mid1" ">" "$(echo "$mid0 * 0.95" | bc -l)"
  num "$top1" ">" "$(echo "$top0 * 0.99" | bc -l)"
}
# masked_avg PNG MASK LO HI: the average of PNG over the pixels where
# MASK (same size) is from LO to HI (a weight clamped from the mask; 1/1000
# of the mask's range soft at each end), over all channels
masked_avg() {
  oiiotool "$2" --ch 0 --subc "$3" --mulc 1000 --clamp:min=0:max=1 "$2" --ch 0 --mulc -1 --addc "$4" --mulc 1000 \
    --clamp:min=0:max=1 --mul -o "$T/w.exr"
  w=$(oiiotool "$T/w.exr" --printstats | sed -n 's/.*Avg: *\([-0-9.e]*\).*/\1/p')
  v=$(oiiotool "$1" --chsum --mulc 0.333333 "$T/w.exr" --mul --printstats | sed -n 's/.*Avg: *\([-0-9.e]*\).*/\1/p')
  echo "$v $w" | awk '{ printf "%.4f\n", ($2 > 0 ? $1 / $2 : -1) }'
}
# crev_board DIR: DIR/c.pov, the tiny scene's surface a seen straight on at
# its mask's pixels, a dark paint (0.3) over a light base (0.8) lit by
# ambient alone, no Peel_Crevice declared
crev_board() {
  mkdir -p "$1"
  cat >"$1/c.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "peel.inc"
camera { orthographic location <0.15, 0.1, -2> right x * 0.3 up y * 0.2 direction z look_at <0.15, 0.1, 0> }
#declare P = texture { pigment { rgb 0.3 } finish { ambient 1 diffuse 0 } }
#declare B = texture { pigment { rgb 0.8 } finish { ambient 1 diffuse 0 } }
object { Peel_Flat(0.3, 0.2, "tiny_a_mask.png", P, B) }
POV
}
# without Peel_Crevice declared the cracks render darker than the paint
# round them (shadow and dirt inside), on a light base under a dark paint:
# with the crevice map beside the mask (one look-up), and without it (the
# base evenly darkened); their anti-aliased lips too; a declared
# Peel_Crevice = 0 still shows the base as it is
look_crevice_default() {
  require povray
  require oiiotool
  # half-millimetre pixels: a crack's lips a few pixels apart
  ex=$(sim tiny-crevice tests/scenes/tiny.scene --export cover,crevice --set mask.width=600)
  d=$T/crevdef
  for k in map none off; do
    crev_board "$d/$k"
    cp "$ex/tiny_a_mask.png" "$ex/tiny_a_cover.png" "$d/$k/"
  done
  cp "$ex/tiny_a_crevice.png" "$d/map/"
  cp "$ex/tiny_a_crevice.png" "$d/off/"
  for k in map none off; do
    set --
    [ "$k" != off ] || set -- Declare=Peel_Crevice=0
    (cd "$d/$k" && povray -D +Ic.pov +Oc.png +W600 +H400 -A "$@" +L"$top/povray" +L.) >"$d/$k.log" 2>&1 || fail "povray failed"
    no_warnings "$d/$k.log"
  done
  # the crack: the base within a millimetre of the paint (the crevice map
  # from 0.5 - 0.5 x 0.001 / 0.02 to 0.5); its lips: the cover's
  # anti-aliased edge; the paint: all paint, 3 mm or more from the base
  c=$d/map/tiny_a_crevice.png m=$d/map/tiny_a_cover.png
  paint=$(masked_avg "$d/map/c.png" "$c" 0.575 2)
  crack=$(masked_avg "$d/map/c.png" "$c" 0.475 0.4999) lip=$(masked_avg "$d/map/c.png" "$m" 0.5 0.97)
  crack0=$(masked_avg "$d/none/c.png" "$c" 0.475 0.4999) lip0=$(masked_avg "$d/none/c.png" "$m" 0.5 0.97)
  off=$(masked_avg "$d/off/c.png" "$c" 0.475 0.4999)
  say "paint $paint; with the crevice map the cracks $crack, their lips $lip; without it $crack0, $lip0; Peel_Crevice 0: $off"
  num "$crack" "<" "$paint"
  num "$lip" "<" "$paint"
  num "$crack0" "<" "$paint"
  num "$lip0" "<" "$paint"
  num "$off" ">" "$paint"
}
# no pale rim round a lift: the tiny scene's surface a in the wall's paint
# (rollerpaint on limeplaster, its lips dirty as the figures'), a low sun
# from the side and a faint fill, rendered with its curls and without;
# the curls (where the two differ) are at their brightest (the 95th
# percentile of their pixels' grey) not much brighter than the paint
# round them (the median of the picture without curls; 5 % at most,
# 12 % before): the lifted paint
# carries the lips' dirt, its underside its shade, the broken edge is dark
# rim_board DIR PAINT BASE [DECLARATION]: tests/scenes/tiny.scene's curls
# up close in a low sun, with materials/PAINT.inc and materials/BASE.inc,
# rendered with (DIR/r1.png) and without (r0.png) its curls, their pixels
# as "R G B" lines in DIR/r0.txt and r1.txt
rim_board() {
  rd=$1 rp=$2 rb=$3 rdecl=${4:-}
  ex=$(sim tiny-crevice tests/scenes/tiny.scene --export cover,crevice --set mask.width=600)
  mkdir -p "$rd"
  cp "$ex"/* "$rd/"
  cat >"$rd/r.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
$rdecl
#include "peel.inc"
#include "materials/$rp.inc"
#include "materials/$rb.inc"
#include "tiny.inc"
camera { location <0.15, 0.1, -0.3> look_at <0.15, 0.1, 0> angle 50 right x * 1.5 }
light_source { <-0.8, 0.35, -0.45> * 1000 rgb 1.4 parallel point_at 0 }
light_source { <0, 0, -1000> rgb 0.3 shadowless }
object { tiny_a_Object(Peel_Paint, Peel_Base, Peel_Underside) }
POV
  for k in 0 1; do
    set --
    [ "$k" = 1 ] || set -- Declare=Peel_No_Curls=1
    (cd "$rd" && povray -D +Ir.pov +Or$k.png +W300 +H200 -A "$@" +L"$top/povray" +L.) >"$rd/r$k.log" 2>&1 || fail "povray failed"
    no_warnings "$rd/r$k.log"
    oiiotool --dumpdata "$rd/r$k.png" | sed -n 's/.*Pixel ([0-9, ]*): *\([0-9]*\) \([0-9]*\) \([0-9]*\).*/\1 \2 \3/p' >"$rd/r$k.txt"
  done
}
# rim_paint DIR: the paint's median grey without the curls (rim_board's)
rim_paint() { awk '{ print $1 + $2 + $3 }' "$1/r0.txt" | sort -n | awk '{ v[NR] = $1 } END { print v[int(NR / 2)] / 3 }'; }
# rim_curls DIR Q: the count of the pixels the curls changed, and the
# Q-quantile of their grey (rim_board's)
rim_curls() {
  paste -d ' ' "$1/r0.txt" "$1/r1.txt" | awk '{ a = $1 + $2 + $3; b = $4 + $5 + $6; if (b - a > 8 || a - b > 8) print b }' |
    sort -n | awk -v q="$2" '{ v[NR] = $1 } END { i = int(NR * q); if (i < 1) i = 1; print NR, (NR ? v[i] / 3 : -1) }'
}
look_no_pale_rim() {
  require povray
  require oiiotool
  d=$T/rim
  rim_board "$d" rollerpaint limeplaster '#declare Peel_Lips = 0.5;'
  paint=$(rim_paint "$d") rim=$(rim_curls "$d" 0.95)
  say "the curls' pixels and their 95th percentile grey: $rim; the paint's median $paint"
  num "${rim% *}" ">" 200
  num "${rim#* }" "<" "$(echo "$paint * 1.05" | bc -l)"
}
# layered_board DIR [DECLARATION]: DIR/l.pov, cover_board's board (its
# mask t_mask.png, its cover t_cover.png) as the top coat of a layered
# surface (Peel_Layered) over a primer that holds everywhere
# (t_mask_2.png): the top coat white, the primer grey (0.5), the base
# black, ambient alone
layered_board() {
  cover_board "$1" "${2:-}"
  oiiotool --pattern constant:color=1 64x64 1 -d uint16 -o "$1/t_mask_2.png"
  cat >"$1/l.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
${2:-}
#include "peel.inc"
camera { orthographic location <0.5, 0.5, -2> right x up y direction z look_at <0.5, 0.5, 0> }
#declare L = array[3]
#declare L[0] = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#declare L[1] = texture { pigment { rgb 0.5 } finish { ambient 1 diffuse 0 } }
#declare L[2] = texture { pigment { rgb 0 } finish { ambient 1 diffuse 0 } }
#declare M = array[2] { "t_mask.png", "t_mask_2.png" }
object { Peel_Layered(1, 1, M, 2, L, 0, 0, L[1]) }
POV
}
# a layered surface is shaded from its top coat's cover map as a single
# paint is: the loose sheet shows the top coat, not the primer under it
# (no sheet drawn in the primer's grey), the opening shows the primer;
# without the cover the sheet shows the primer. With Peel_Paint_Layer its
# top coat is a layer too: a grazing light shadows the opening along its lip
look_layered_no_sheet_outline() {
  require povray
  require oiiotool
  d=$T/layered
  layered_board "$d"
  (cd "$d" && povray -D +Il.pov +Ocov.png +W64 +H64 -A +L"$top/povray" +L.) >"$d/cov.log" 2>&1 || fail "povray failed"
  no_warnings "$d/cov.log"
  mv "$d/t_cover.png" "$d/t_cover.off.png"
  (cd "$d" && povray -D +Il.pov +Onone.png +W64 +H64 -A +L"$top/povray" +L.) >"$d/none.log" 2>&1 || fail "povray failed"
  sheet=$(col_stat "$d/cov.png" 28 Min) open=$(col_stat "$d/cov.png" 40 Avg) old=$(col_stat "$d/none.png" 28 Max)
  say "with the cover: the sheet $sheet, the opening $open (the primer); the mask alone: the sheet $old"
  num "$sheet" "==" 1
  num "$open" "<" 0.9
  num "$open" ">" 0.1
  num "$old" "<" 0.9
  mv "$d/t_cover.off.png" "$d/t_cover.png"
  e=$T/layered_thick
  layered_board "$e" 'light_source { <-1000, 0, -1000> rgb 1 parallel point_at 0 }'
  sed -i 's/ambient 1 diffuse 0/ambient 0 diffuse 1/' "$e/l.pov"
  for k in 0 1; do
    (cd "$e" && povray -D +Il.pov +Ot$k.png +W64 +H64 -A Declare=Peel_Paint_Layer=$k Declare=Peel_Surface_Thickness=0.05 \
      +L"$top/povray" +L.) >"$e/t$k.log" 2>&1 || fail "povray failed"
    no_warnings "$e/t$k.log"
  done
  lip0=$(col_stat "$e/t0.png" 37 Avg) lip1=$(col_stat "$e/t1.png" 37 Avg)
  say "a layer of its thickness: the opening beside its left lip $lip0 -> $lip1"
  num "$lip1" "<" "$(echo "$lip0 * 0.5" | bc -l)"
}
# tiny_board_pov FILE Y Z: a scene of tests/scenes/tiny.scene's surface a,
# orthographic, lit by a parallel light from (-1000, Y, Z), grey paint
# over a darker base
tiny_board_pov() {
  cat >"$1" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "peel.inc"
#include "tiny.inc"
camera { orthographic location <0.15, 0.1, -2> right x * 0.3 up y * 0.2 direction z look_at <0.15, 0.1, 0> }
light_source { <-1000, $2, $3> rgb 1 parallel point_at 0 }
#declare P = texture { pigment { rgb 0.8 } finish { ambient 0 diffuse 1 } }
#declare B = texture { pigment { rgb 0.5 } finish { ambient 0 diffuse 1 } }
object { tiny_a_Object(P, B, P) }
POV
}
# Peel_Paint_Layer: the paint a layer of the scene's own curl.thickness,
# which NAME.inc declares a surface (NAME_SURFACE_Thickness): the tiny
# scene's surface a, straight on in a grazing light, with its declared
# 0.3 mm and with 3 mm written into its .inc renders as Peel_Thickness
# 0.0003 and 0.003 do (the same pixels), and the two differ
look_thickness_from_scene() {
  require povray
  require oiiotool
  ex=$(sim tiny-crevice tests/scenes/tiny.scene --export cover,crevice --set mask.width=600)
  has "$ex/tiny.inc" '#declare tiny_a_Thickness = 0.0003000;'
  thick=$(sim tiny-thick tests/scenes/tiny.scene --set curl.thickness=0.003 --set mask.width=600)
  has "$thick/tiny.inc" '#declare tiny_a_Thickness = 0.0030000;'
  d=$T/thscene
  mkdir -p "$d/a" "$d/b"
  cp "$ex"/* "$d/a/"
  cp "$ex"/* "$d/b/"
  sed -i 's/^#declare tiny_a_Thickness = 0.0003000;/#declare tiny_a_Thickness = 0.003;/' "$d/b/tiny.inc"
  for k in a b; do
    tiny_board_pov "$d/$k/s.pov" 300 -1000
  done
  r() { (cd "$d/$1" && povray -D +Is.pov +O"$2" +W300 +H200 -A Declare=Peel_No_Curls=1 Declare=Peel_Crevice=0 "$3" \
    +L"$top/povray" +L.) >"$d/$1/$2.log" 2>&1 || fail "povray failed"; no_warnings "$d/$1/$2.log"; }
  r a layer.png Declare=Peel_Paint_Layer=1
  r a fixed.png Declare=Peel_Thickness=0.0003
  r b layer.png Declare=Peel_Paint_Layer=1
  r b fixed.png Declare=Peel_Thickness=0.003
  r a flat.png Declare=Peel_Paint_Layer=0
  same_pixels "$d/a/layer.png" "$d/a/fixed.png"
  same_pixels "$d/b/layer.png" "$d/b/fixed.png"
  differ "$d/a/layer.png" "$d/b/layer.png"
  differ "$d/a/layer.png" "$d/a/flat.png"
}
# the paint layer is a height field of the layer map (the cover with its
# hairlines closed) where one lies beside the cover: the render changes
# with it, is the cover's without it, and a layer map that is the cover
# renders as the cover does
look_layer_map() {
  require povray
  require oiiotool
  ex=$(sim tiny-layer tests/scenes/tiny.scene --export cover,crevice,layer --set mask.width=600)
  cmp -s "$ex/tiny_a_cover.png" "$ex/tiny_a_layer.png" && fail "tiny_a's layer map is its cover: no hairline closed"
  d=$T/layermap
  for k in a b c; do
    mkdir -p "$d/$k"
    cp "$ex"/* "$d/$k/"
    tiny_board_pov "$d/$k/s.pov" 100 -300
  done
  rm "$d/b/tiny_a_layer.png"
  cp "$d/c/tiny_a_cover.png" "$d/c/tiny_a_layer.png"
  for k in a b c; do
    (cd "$d/$k" && povray -D +Is.pov +Oout.png +W600 +H400 -A Declare=Peel_No_Curls=1 Declare=Peel_Crevice=0 \
      Declare=Peel_Paint_Layer=1 Declare=Peel_Thickness=0.002 +L"$top/povray" +L.) >"$d/$k/log" 2>&1 ||
      fail "povray failed"
    no_warnings "$d/$k/log"
  done
  differ "$d/a/out.png" "$d/b/out.png"
  same_pixels "$d/b/out.png" "$d/c/out.png"
}
# a crack narrower than a mask pixel (a column of 30 % base) shows as a
# hairline, darker than the paint beside it, with Peel_Edge's default; with
# Peel_Edge = 0 (a crisp edge at one half) it vanishes
look_hairline() {
  require povray
  require oiiotool
  d=$T/hairline
  mask_board "$d" hl --fill:color=0.7 1x64+32+0
  (cd "$d" && povray -D +Ihl.pov +Ohl.png +W64 +H64 -A +L"$top/povray" +L.) >"$d/hl.log" 2>&1 || fail "povray failed"
  (cd "$d" && povray -D +Ihl.pov +Ohl0.png +W64 +H64 -A Declare=Peel_Edge=0 +L"$top/povray" +L.) >"$d/hl0.log" 2>&1 ||
    fail "povray failed"
  line=$(oiiotool "$d/hl.png" --cut 1x64+32+0 --printstats | sed -n 's/.*Max: *\([0-9.]*\).*/\1/p')
  paint=$(oiiotool "$d/hl.png" --cut 1x64+10+0 --printstats | sed -n 's/.*Min: *\([0-9.]*\).*/\1/p')
  crisp=$(oiiotool "$d/hl0.png" --cut 1x64+32+0 --printstats | sed -n 's/.*Min: *\([0-9.]*\).*/\1/p')
  say "hairline column at most $line, paint $paint; with a crisp edge $crisp"
  num "$line" "<" 0.95
  num "$paint" "==" 1
  num "$crisp" "==" 1
}
# Peel_Streaks: the paint darkens below an opening, within the length,
# and nowhere above it or beside it; no pixel lighter
look_streaks() {
  require povray
  require oiiotool
  d=$T/streaks
  # a bare square at columns 28-35, rows 20-27 (row 0 is the top)
  mask_board "$d" st --fill:color=0 8x8+28+20 '#declare Peel_Streak_Length = 0.3;'
  for k in 0 1; do
    (cd "$d" && povray -D +Ist.pov +Ost$k.png +W64 +H64 -A Declare=Peel_Streaks=$k +L"$top/povray" +L.) >"$d/st$k.log" 2>&1 ||
      fail "povray failed"
    lacks -E "$d/st$k.log" 'Warning:|Possible'
  done
  stat() { oiiotool "$d/st0.png" "$d/st1.png" --sub --cut "$1" --chsum --printstats | sed -n "s/.*$2: *\([-0-9.e]*\).*/\1/p"; }
  below=$(stat 8x20+28+30 Avg)
  above=$(stat 64x18+0+0 Max)
  beside=$(stat 16x64+4+0 Max)
  least=$(stat 64x64+0+0 Min)
  say "below the opening darker by $below on average; above at most $above, beside at most $beside; least $least"
  num "$below" ">" 0.05
  num "$above" "==" 0
  num "$beside" "==" 0
  num "$least" ">=" 0
}

# a crack finer than a fifth of a mask pixel (the mask 0.9 on one column)
# reads as a dark line (Peel_Hairline): not the tenth of the base that
# the mask's share alone would show; Peel_Hairline = 0 leaves the share
look_hairline_fine() {
  require povray
  require oiiotool
  d=$T/hairfine
  mask_board "$d" hf --fill:color=0.9 1x64+32+0
  for h in 0.75 0; do
    (cd "$d" && povray -D +Ihf.pov +Ohf$h.png +W64 +H64 -A Declare=Peel_Hairline=$h +L"$top/povray" +L.) >"$d/hf$h.log" 2>&1 ||
      fail "povray failed"
  done
  line=$(oiiotool "$d/hf0.75.png" --cut 1x64+32+0 --printstats | sed -n 's/.*Max: *\([0-9.]*\).*/\1/p')
  share=$(oiiotool "$d/hf0.png" --cut 1x64+32+0 --printstats | sed -n 's/.*Min: *\([0-9.]*\).*/\1/p')
  paint=$(oiiotool "$d/hf0.75.png" --cut 1x64+10+0 --printstats | sed -n 's/.*Min: *\([0-9.]*\).*/\1/p')
  say "the fine crack's column at most $line (without Peel_Hairline $share), the paint $paint"
  num "$line" "<" 0.85
  num "$share" ">" 0.9
  num "$paint" "==" 1
}
# the same fine crack in the top coat of a stack of two layers (Peel_Layered):
# dark with Peel_Layers_Hairline = 1, the mask's share alone without it
look_layers_hairline() {
  require povray
  require oiiotool
  d=$T/layhair
  mkdir -p "$d"
  oiiotool --pattern constant:color=1 64x64 1 --fill:color=0.9 1x64+32+0 -d uint16 -o "$d/m1.png"
  oiiotool --pattern constant:color=1 64x64 1 -d uint16 -o "$d/m2.png"
  cat >"$d/lh.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "peel.inc"
camera { orthographic location <0.5, 0.5, -2> right x up y direction z look_at <0.5, 0.5, 0> }
#macro Flat(C) texture { pigment { rgb C } finish { ambient 1 diffuse 0 } } #end
#declare M = array[2] { "m1.png", "m2.png" }
#declare T = array[3]
#declare T[0] = Flat(1);
#declare T[1] = Flat(0.5);
#declare T[2] = Flat(0);
object { Peel_Layered(1, 1, M, 2, T, 0, 0, Flat(1)) }
POV
  for h in 1 0; do
    (cd "$d" && povray -D +Ilh.pov +Olh$h.png +W64 +H64 -A Declare=Peel_Layers_Hairline=$h +L"$top/povray" +L.) \
      >"$d/lh$h.log" 2>&1 || fail "povray failed"
    no_warnings "$d/lh$h.log"
  done
  line=$(col_stat "$d/lh1.png" 32 Max) share=$(col_stat "$d/lh0.png" 32 Min) paint=$(col_stat "$d/lh1.png" 10 Min)
  say "the top coat's fine crack at most $line (without Peel_Layers_Hairline $share), the paint $paint"
  num "$line" "<" 0.85
  num "$share" ">" 0.9
  num "$paint" "==" 1
}
# a mesh whose chart closes round (Peel_Chart_Wraps = 1, the vase's): its
# paint meets itself across u = 0 = Width, and the lips' dirt draws no line
# down the seam; without it both show at the seam
seam_pov() { # file: a unit quad of a mesh2 (uvs its corners), the chart's u a ramp
  cat >"$1" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Lips = 1;
#declare Peel_Crevice_Radius = 0.05;
#include "peel.inc"
camera { orthographic location <0.5, 0.5, -2> right x up y direction z look_at <0.5, 0.5, 0> }
#declare Q = mesh2 { vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0> }
  uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> } face_indices { 2, <0, 1, 2>, <0, 2, 3> } uv_mapping }
// the paint a ramp across u, smooth from u = -0.5 to 2 (0.5 at u = 0,
// 0.75 at u = 1): it does not repeat at u = 1
#declare W = texture { pigment { gradient x scale 4 translate -x * 2 color_map { [0 rgb 0] [1 rgb 1] } } finish { ambient 1 diffuse 0 } }
#declare K = texture { pigment { rgb 0 } finish { ambient 1 diffuse 0 } }
object { Peel_Mesh(Q, 1, 1, "m.png", 0, 0, W, K, K) }
POV
}
look_seam_wraps() {
  require povray
  require oiiotool
  d=$T/seam
  mkdir -p "$d"
  oiiotool --pattern constant:color=1 64x64 1 -d uint16 -o "$d/m.png"
  seam_pov "$d/s.pov"
  for w in 0 1; do
    (cd "$d" && povray -D +Is.pov +Os$w.png +W64 +H64 -A Declare=Peel_Chart_Wraps=$w +L"$top/povray" +L.) >"$d/s$w.log" 2>&1 ||
      fail "povray failed"
    no_warnings "$d/s$w.log"
  done
  # columns 0 and 63 meet at the seam; the middle is far from it
  col() { oiiotool "$1" --cut "1x64+$2+0" --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p'; }
  l0=$(col "$d/s0.png" 0) r0=$(col "$d/s0.png" 63) m0=$(col "$d/s0.png" 20)
  l1=$(col "$d/s1.png" 0) r1=$(col "$d/s1.png" 63) m1=$(col "$d/s1.png" 20)
  say "without the wrap: columns 0, 63 and 20 $l0 $r0 $m0; with it $l1 $r1 $m1"
  # the wrap: the two sides of the seam alike, the middle as it was
  num "$(echo "$r1 - $l1" | bc -l | tr -d -)" "<" 0.03
  num "$m1" "==" "$m0"
  # the lips' dirt: without the wrap the edge columns of an all-paint mask
  # are dirty (the rings' samples past the edge read base)
  num "$l0" "<" 0.5
  num "$r0" "<" 0.55
  num "$l1" ">" 0.65
}
# rollerpaint's stipple by a curved body's terminator (the ball's, the
# vase's shaded sides): a sun from the side lights the grains only as far
# as the surface turns, no white specks over the shade beyond it (its
# bumps at 0.25 lit every grain tilted to the sun: the band's fine
# contrast was 0.021, now under 0.01)
look_stipple_terminator() {
  require povray
  require oiiotool
  d=$T/stipple
  mkdir -p "$d"
  cat >"$d/s.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "materials/rollerpaint.inc"
camera { location <0, 0, -0.5> look_at 0 angle 30 right x }
light_source { <1000, 0, 150> rgb 1.4 }
sphere { 0, 0.1 texture { Peel_Paint } }
POV
  (cd "$d" && povray -D +Is.pov +Os.png +W200 +H200 -A +L"$top/povray" +L.) >"$d/s.log" 2>&1 || fail "povray failed"
  no_warnings "$d/s.log"
  # the band from the terminator (the middle column) into the light: each
  # pixel against its 5 x 5 blur
  oiiotool "$d/s.png" --cut 40x120+100+40 -o "$d/band.png"
  fine=$(oiiotool "$d/band.png" "$d/band.png" --blur 5x5 --absdiff --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p')
  say "the terminator band's fine contrast $fine"
  num "$fine" "<" 0.013
}
check "daylight: render.sh renders a radiosity scene (door.pov) to the same bytes twice, with no seam between its bands" look_daylight_bands
check "daylight: a band that fails while the radiosity pass runs ends the render at once (no writer left waiting on its pipe)" look_daylight_band_fails
check "daylight: the picture without radiosity (Peel_Radiosity = 0) also renders, and differs" look_daylight_off
check "daylight: a draft (render.sh -q draft) leaves daylight.inc's radiosity out, on two threads, the same bytes twice" look_daylight_draft
check "a draft (render.sh -q draft) parses NAME_draft.inc where there is one, NAME.inc where not; its curls show; 8 bits, no date in the file" look_draft_file
check "a curl's flat-lying paint: the lips' dirt at its lip, clean where it lay deep in its opening (no halo the sheet's width)" look_curl_paint_clean_over_its_opening
check "crazed.inc: dark hairlines over the paint, most of it as it was, the cells long along the grain" look_crazed_hairlines
check "daylight.inc's bricks laid by hand: head joints off a grid from course to course, the bricks' lengths varied" look_bricks_not_a_grid
check "daylight.inc's Peel_Stone: its top dirtier towards the wall it stands against, bites broken out of its arrises here and there" look_stone_edges
check "crazed.inc: the crazing comes with the render's age (Peel_Age: none at 0, faint at 0.3, whole at 1; an animation's frame k of N at k / N)" look_crazed_with_age
check "the far door (door.pov) renders the simulation's lighter curls (door_draft.inc) in a final render too, the close view the full ones, door.inc without a draft file" look_far_draft_curls
check "a flat surface's cover map is read once for its paint, its lips and its curls' paint (Peel_Mask_Pigment), not at every image_pattern" look_cover_read_once
check "Peel_Crevice and Peel_Lips darken the cracks and their lips: the render darker, no pixel lighter, most of the paint as it was" look_crevices_only_cracks
check "the cracks render darker than the bare base far from them (the door up close, in daylight)" look_crevices_door
check "Peel_Crevice round a cylinder (the pipe): its cracks darker, no pixel lighter" look_crevices_cylinder
check "Peel_Streaks: the paint darkens below an opening and nowhere above or beside it, no pixel lighter" look_streaks
check "every material of povray/materials/ renders without warnings and declares its Peel_Paint/Peel_Underside or Peel_Base" look_materials
check "the cover map: no line of lips' dirt or crevice where a loose sheet meets the paint (the mask alone draws one)" look_cover_no_sheet_outline
check "Peel_Thickness: a grazing light leaves a shadow in the opening along its lip, the paint and the opening's far side lit as before" look_thickness_step
check "without a declared Peel_Crevice the cracks render darker than the paint round them (a light base under a dark paint), with the crevice map and without" look_crevice_default
check "no pale rim round a lift: the curls at their brightest not much brighter than the lit paint round them (rollerpaint, a low sun)" look_no_pale_rim
check "a layered surface is shaded from its top coat's cover map: no loose sheet drawn in the primer's grey; with Peel_Paint_Layer its top coat a layer" look_layered_no_sheet_outline
check "Peel_Paint_Layer: the paint a layer of the scene's own curl.thickness (NAME_SURFACE_Thickness), as Peel_Thickness of that value renders it" look_thickness_from_scene
check "Peel_Paint_Layer: a height field of the layer map (the cover with its hairlines closed) beside the cover, the cover without one" look_layer_map
check "a crack narrower than a mask pixel shows as a dark hairline (Peel_Edge), and vanishes with a crisp edge (Peel_Edge = 0)" look_hairline
check "a crack finer than a fifth of a mask pixel reads as a dark line (Peel_Hairline), not as the base's share of the pixel" look_hairline_fine
check "a layered surface's top coat draws a crack finer than a fifth of a mask pixel as a dark line with Peel_Layers_Hairline = 1, the share alone without" look_layers_hairline
check "a mesh whose chart closes round (Peel_Chart_Wraps): its paint meets itself across the seam and no lips' dirt runs down it" look_seam_wraps
check "rollerpaint by a curved body's terminator: its stipple leaves no white specks over the shade (a sun from the side)" look_stipple_terminator
# edges.inc: a board's edge, seen square on from below (200 x 20 pixels:
# x along the board, the front arris the bottom row, the back the top):
# painted where the face's border is, bare under the face's bare border
# (mask columns 20-43), worn at the arris here and there and nowhere past
# half the depth, dirtier towards the back than the face (white)
# a unit board's edge rendered square on from below (200 x 20 pixels) in
# DIR, DECLARES before peel.inc; its grey pixels to stdout, "x y v"
edge_pixels() {
  mkdir -p "$1"
  oiiotool --pattern constant:color=1 64x64 1 --fill:color=0 24x8+20+56 -d uint16 -o "$1/m.png"
  cat >"$1/e.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Depth = 0.1;
$2
#include "peel.inc"
#include "edges.inc"
camera { orthographic location <0.5, -1, 0.05> look_at <0.5, 0, 0.05> right x up z * 0.1 sky z }
#declare W = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#declare K = texture { pigment { rgb 0 } finish { ambient 1 diffuse 0 } }
object { Peel_Flat(1, 1, "m.png", W, K) }
Peel_Board_Edges(1, 1, Peel_Depth, "m.png", W, K)
POV
  (cd "$1" && povray -D +Ie.pov +Oe.png +W200 +H20 -A +L"$top/povray" +L.) >"$1/e.log" 2>&1 || fail "povray failed"
  no_warnings "$1/e.log"
  oiiotool "$1/e.png" --ch R -o "$1/v.png"
  oiiotool --dumpdata "$1/v.png" | sed -n 's/.*Pixel (\([0-9]*\), \([0-9]*\)): \([0-9]*\) .*/\1 \2 \3/p'
}
look_board_edges() {
  require povray
  require oiiotool
  edge_pixels "$T/edges" "" | awk '
    { x = $1; y = $2; v = $3; paint = x < 50 || x >= 150 }
    y == 19 && paint { n++; if (v < 80) worn++ }
    y == 10 && paint { if (v < 80) deep++ }
    y == 0 && paint { b++; back += v }
    x >= 85 && x < 115 { m++; bare += v }
    END { printf "worn %d of %d at the arris, %d at half the depth; the back %.0f; under the bare border %.1f\n", worn, n, deep, back / b, bare / m
          exit !(worn >= 5 && worn <= 60 && deep == 0 && back / b > 150 && back / b < 240 && bare / m < 20) }' >&3
}
check "edges.inc: a board's edge painted where its face's border is, bare under a bare border, worn at the arris here and there, dirtier at the back" look_board_edges
# The same edge with the fray 5 % of the board: a bare stretch's ends
# slant back from the arris and fray (the paint holds further towards the
# back), not cut square: the bare run under the bare border is shorter at
# the back (row 0) than at the arris (row 19), and its ends wander
look_board_edges_fray() {
  require povray
  require oiiotool
  edge_pixels "$T/fray" "#declare Peel_Edge_Wear = 0; #declare Peel_Edge_Blur = 0.05;" | awk '
    $1 >= 30 && $1 < 170 && $3 < 80 { bare[$2]++ }
    END { lo = 1e9; hi = 0
          for (y = 0; y < 20; y++) { lo = bare[y] < lo ? bare[y] : lo; hi = bare[y] > hi ? bare[y] : hi }
          printf "the bare run at the arris %d px, at the back %d px; from %d to %d over the depth\n", bare[19], bare[0], lo, hi
          exit !(bare[19] - bare[0] >= 4 && bare[0] >= 20) }' >&3
}
check "edges.inc: a bare stretch on a board's edge frays and slants back from the arris (Peel_Edge_Blur), its ends not cut square" look_board_edges_fray
# panels.inc: an ovolo round a panel 0.2 behind its frame's face, lit and
# seen from straight in front (100 x 100 pixels over the unit panel): each
# run from the frame's face (facing the light, white) down to the panel
# (edge on, dark), over the panel's outer 0.2 and no further, the bottom
# run and the left one the same curve (turned, not mirrored or shifted)
look_panel_moulding() {
  require povray
  require oiiotool
  d=$T/moulding
  mkdir -p "$d"
  cat >"$d/m.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "panels.inc"
camera { orthographic location <0.5, 0.5, -2> right x up y direction z look_at <0.5, 0.5, 0> }
light_source { <0, 0, -1000> rgb 1 parallel point_at 0 }
#declare W = texture { pigment { rgb 1 } finish { ambient 0 diffuse 1 } }
plane { z, 0.2 texture { W } }
Peel_Panel_Moulding(0, 0, 1, 1, 0.2, W)
POV
  (cd "$d" && povray -D +Im.pov +Om.png +W100 +H100 -A +L"$top/povray") >"$d/m.log" 2>&1 || fail "povray failed"
  no_warnings "$d/m.log"
  oiiotool "$d/m.png" --ch R -o "$d/v.png"
  oiiotool --dumpdata "$d/v.png" | sed -n 's/.*Pixel (\([0-9]*\), \([0-9]*\)): \([0-9]*\) .*/\1 \2 \3/p' | awk '
    # column 50 from the bottom (row 99) up; row 50 from the left
    $1 == 50 { up[99 - $2] = $3 }
    $2 == 50 { across[$1] = $3 }
    END {
      ok = up[0] > 250 && up[19] < 170 && up[20] > 250 && up[30] > 250
      for (k = 1; k < 20; k++) if (up[k] > up[k - 1]) ok = 0
      for (k = 0; k < 30; k++) if (up[k] != across[k]) ok = 0
      printf "the bottom run from its outer edge: %d ... %d, the panel beyond %d\n", up[0], up[19], up[20]
      exit !ok }' >&3
}
check "panels.inc: the moulding round a sunk panel runs from the frame's face (lit) down onto the panel (edge on) over its outer Recess, alike on every side" look_panel_moulding
# Cores (peel_flat.inc, "Cores"): with Peel_Core declared a crack two mask
# pixels across (its paint's share 0.85, 0.35, 0.35, 0.85 across four
# columns) reads darkest in its middle and only dirty at its lips, paint
# and base alike grey (0.6) so that the shading alone tells: the middle at
# most half its lips' grey (0.39; without cores one even dark, the middle
# lighter than beside it: 0.81), the lips still darker than the paint
look_crack_core() {
  require povray
  require oiiotool
  d=$T/core
  mkdir -p "$d"
  oiiotool --pattern constant:color=1 64x64 1 --fill:color=0.85 1x64+30+0 --fill:color=0.35 2x64+31+0 \
    --fill:color=0.85 1x64+33+0 -d uint16 -o "$d/m.png"
  board_pov "$d/core.pov" m.png "#declare Peel_Core = 0.9;"
  sed -i 's/rgb 1 } finish/rgb 0.6 } finish/; s/rgb 0 } finish/rgb 0.6 } finish/' "$d/core.pov"
  (cd "$d" && povray -D +Icore.pov +Ocore.png +W256 +H256 -A +L"$top/povray" +L.) >"$d/core.log" 2>&1 ||
    fail "povray failed"
  no_warnings "$d/core.log"
  # the middle: between columns 31 and 32 (x 128); the lips: the middle of
  # columns 30 and 33 (x 122, 134); the paint: column 10
  mid=$(oiiotool "$d/core.png" --cut 2x200+127+28 --chsum --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p')
  lip=$(oiiotool "$d/core.png" --cut 1x200+122+28 "$d/core.png" --cut 1x200+134+28 --add --mulc 0.5 --chsum \
    --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p')
  paint=$(oiiotool "$d/core.png" --cut 1x200+40+28 --chsum --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p')
  say "a crack's middle $mid, its lips $lip, the paint $paint"
  num "$mid" "<" "$(echo "$lip" | awk '{ print $1 * 0.5 }')"
  num "$lip" "<" "$(echo "$paint" | awk '{ print $1 * 0.9 }')"
}
check "Peel_Core: a crack two mask pixels across reads darkest in its middle, its lips only dirty (half their grey at most)" look_crack_core
# door_setting.inc: the rails' paint is brushed along them (the stiles' and
# the panels' brush marks run up): a paint of stripes across x, seen square
# on at the middle rail (y 1.0 ... 1.1) between stiles, is the same along a
# row of the rail and striped down a column of it; the recess above it
# (the stiles' union) keeps the stripes across x
look_rails_brushed_along() {
  require povray
  require oiiotool
  d=$T/rails
  mkdir -p "$d"
  cat >"$d/r.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "peel.inc"
#include "daylight.inc"
#declare Peel_Paint = texture { pigment { gradient x color_map { [0.5 rgb 0] [0.5 rgb 1] } scale 0.02 } finish { ambient 0 emission 1 diffuse 0 } }
#declare Peel_Age = 0;
#declare Door_Recess = 0.012;
#include "door_setting.inc"
camera { orthographic location <1.2, 1.05, -1> look_at <1.2, 1.05, 0> right x * 0.2 up y * 0.2 }
POV
  (cd "$d" && povray -D +Ir.pov +Or.png +W100 +H100 -A +L"$top/povray") >"$d/r.log" 2>&1 || fail "povray failed"
  no_warnings "$d/r.log"
  sd() { oiiotool "$d/r.png" --cut "$1" --chsum --printstats | sed -n 's/.*StdDev: *\([0-9.]*\).*/\1/p'; }
  row=$(sd 100x1+0+50) col=$(sd 1x20+50+40) above=$(sd 100x1+0+10)
  say "the rail: along a row $row, down a column $col; the recess above, along a row $above"
  num "$row" "<" 0.1
  num "$col" ">" 1
  num "$above" ">" 1
}
check "door_setting.inc: the rails' paint is brushed along them, the stiles' and recesses' up" look_rails_brushed_along

# a curl's underside (Peel_Curls_Object's interior_texture): the base's
# dust over it (Peel_Curl_Dust) in the surface's coordinates (its uvs),
# so it is darker than the paint, not one flat colour, and the same
# across a strip as along it. The board: a square of mesh2 turned
# underside to the camera, its uvs the surface's, the paint and the
# underside white under ambient alone; the old underside was one even
# 0.83 (the shade filter's 0.65 in sRGB, and nothing else)
look_curl_underside_dusty() {
  require povray
  require oiiotool
  d=$T/under
  mkdir -p "$d"
  cat >"$d/u.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "peel.inc"
camera { orthographic location <0.02, 0.02, 2> right -x * 0.04 up y * 0.04 direction -z look_at <0.02, 0.02, 0> }
#declare W = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#declare C = mesh2 { vertex_vectors { 4, <0, 0, 0>, <0.04, 0, 0>, <0.04, 0.04, 0>, <0, 0.04, 0> }
  normal_vectors { 4, -z, -z, -z, -z }
  uv_vectors { 4, <0, 0>, <0.04, 0>, <0.04, 0.04>, <0, 0.04> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> } }
object { Peel_Curls_Object(C, W, W) }
POV
  (cd "$d" && povray -D +Iu.pov +Ou.png +W96 +H96 -A +L"$top/povray" +L.) >"$d/u.log" 2>&1 || fail "povray failed"
  no_warnings "$d/u.log"
  stats=$(oiiotool "$d/u.png" --ch R --printstats)
  avg=$(echo "$stats" | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p') dev=$(echo "$stats" | sed -n 's/.*Dev: *\([0-9.]*\).*/\1/p')
  # the variation along rows and along columns alike (no stripes either way)
  row=$(oiiotool "$d/u.png" --ch R --resize 1x96 --printstats | sed -n 's/.*Dev: *\([0-9.]*\).*/\1/p')
  col=$(oiiotool "$d/u.png" --ch R --resize 96x1 --printstats | sed -n 's/.*Dev: *\([0-9.]*\).*/\1/p')
  say "the underside's grey $avg (the paint 1), its spread $dev; of the rows' means $row, of the columns' $col"
  num "$avg" "<" 0.75
  num "$avg" ">" 0.3
  num "$dev" ">" 0.008
  num "$row" "<" "$(echo "$dev * 0.6 + 0.005" | bc -l)"
  num "$col" "<" "$(echo "$dev * 0.6 + 0.005" | bc -l)"
}
check "Peel_Curls_Object: a curl's underside is dusty, darker than its paint, and no striped along or across" look_curl_underside_dusty

# a curl of gloss paint (materials/gloss.inc) in a low sun that the bent
# paint mirrors: no white line along its bend (the sheen broad and dim: a
# new enamel's tight highlight drew one on every curl, "a glossy white
# rim"): the curls' brightest pixel under 1.9 of the paint's median (a
# curl tilted to the sun is brighter than the flat paint by its diffuse
# light alone, 1.63 here; the old enamel's highlight 2.25)
look_gloss_curl_no_white_rim() {
  require povray
  require oiiotool
  d=$T/glossrim
  rim_board "$d" gloss wood
  paint=$(rim_paint "$d") rim=$(rim_curls "$d" 1)
  say "the curls' pixels and their brightest grey: $rim; the paint's median $paint"
  num "${rim% *}" ">" 200
  num "${rim#* }" "<" "$(echo "$paint * 1.9" | bc -l)"
}
check "materials/gloss.inc: a gloss curl in a low sun shows no white line along its bend" look_gloss_curl_no_white_rim

# Peel_Chip_Edge (peel_curls.inc; flakes.pov's chips' broken edges): the
# paint's own colour in the edge's shade, not a pale rim: a red paint's
# edge is red, 0.7 of the paint (ambient alone), its green and blue none
look_chip_edge_paint_colour() {
  require povray
  require oiiotool
  d=$T/chipedge
  mkdir -p "$d"
  plane_board "$d" e 16 '' \
    '#declare R = texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } } #declare E = Peel_Chip_Edge(R)' E
  r=$(oiiotool "$d/e.png" --ch R --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p')
  g=$(oiiotool "$d/e.png" --ch G --printstats | sed -n 's/.*Avg: *\([0-9.]*\).*/\1/p')
  say "the red paint's edge: red $r, green $g (sRGB)"
  # 0.7 linear is 0.85 in sRGB
  num "$r" ">" 0.8
  num "$r" "<" 0.9
  num "$g" "<" 0.02
}
check "Peel_Chip_Edge: a chip's broken edge is its paint's colour in shade, not a pale rim" look_chip_edge_paint_colour
# peel_flat.inc's Lines: a thin crack (0.3 of a mask pixel across, at a
# slant of 1 in 10 across the pixels) beside a lines map (what build/peel
# --export lines writes: the distance to its middle over 4 mm) is one even
# dark line: its darkness, summed across it, varies little along it. From
# the mask alone (no lines map: the old drawing) the same crack is a string
# of beads, as it passes the pixels' centres and runs between them
lines_maps() { # DIR: t_mask.png and t_lines.png, 256 x 256 over a 0.25 m board
  awk 'BEGIN {
    n = 256; px = 0.25 / n; o = 0.3
    printf "P2\n%d %d\n65535\n", n, n
    printf "P2\n%d %d\n65535\n", n, n > "/dev/stderr"
    for (j = 0; j < n; j++) for (i = 0; i < n; i++) {
      # the crack: y = 128 + (x - 128) / 10 (pixels, down the picture),
      # s the signed distance of the pixel centre from it
      s = ((j + 0.5) - 128 - ((i + 0.5) - 128) / 10) / sqrt(1.01)
      a = 0.5 + o / 2 - s; b = 0.5 + o / 2 + s; c = a < b ? a : b; if (o < c) c = o; if (c < 0) c = 0
      printf "%d\n", int(65535 * (1 - c) + 0.5)
      d = (s < 0 ? -s : s) * px / 0.004; if (d > 1) d = 1
      printf "%d\n", int(65535 * d + 0.5) > "/dev/stderr"
    } }' >"$1/m.pgm" 2>"$1/l.pgm"
  oiiotool "$1/m.pgm" -d uint16 -o "$1/t_mask.png"
  oiiotool "$1/l.pgm" -d uint16 -o "$1/t_lines.png"
}
# the line's darkness (1 - the darkest grey of 13 pixels across it), every
# 3rd column of the render (512 x 512, two a mask pixel) over its middle:
# "min max mean"
# line_samples IMG STAT: oiiotool's STAT (Min, Avg) of the 13 pixels
# across the slanted line, every 3rd column from 80 to 430, one a line
line_samples() {
  x=80
  while [ $x -le 430 ]; do
    y=$(awk -v x="$x" 'BEGIN { printf "%d", 2 * (128 + (x / 2 - 128) / 10) - 6 }')
    oiiotool "$1" --cut "1x13+$x+$y" --chsum --printstats | sed -n "s/.*$2: *\([0-9.]*\).*/\1/p"
    x=$((x + 3))
  done
}
line_darkness() {
  line_samples "$1" Min | awk '{ d = 1 - $1 / 3; s += d; n++; if (n == 1 || d < lo) lo = d; if (d > hi) hi = d }
    END { printf "%.4f %.4f %.4f\n", lo, hi, s / n }'
}
# lines_pov FILE VARY: the slanted thin crack of lines_maps on white,
# drawn black, with Peel_Line_Vary VARY
lines_pov() {
  cat >"$1" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Line_Width = 0.002;
#declare Peel_Line = 0.85;
#declare Peel_Line_Vary = $2;
#include "peel.inc"
camera { orthographic location <0.125, 0.125, -2> right x * 0.25 up y * 0.25 direction z look_at <0.125, 0.125, 0> }
#declare W = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#declare K = texture { pigment { rgb 0 } finish { ambient 1 diffuse 0 } }
object { Peel_Flat(0.25, 0.25, "t_mask.png", W, K) }
POV
}
look_lines_even() {
  require povray
  require oiiotool
  d=$T/lines
  mkdir -p "$d"
  lines_maps "$d"
  # (Peel_Line_Vary 0: the one even stroke the lines map gives, against
  # which the beads show; the varied line is look_lines_varied's)
  lines_pov "$d/l.pov" 0
  (cd "$d" && povray -D +Il.pov +Onew.png +W512 +H512 -A +L"$top/povray" +L.) >"$d/new.log" 2>&1 || fail "povray failed"
  no_warnings "$d/new.log"
  rm "$d/t_lines.png"
  (cd "$d" && povray -D +Il.pov +Oold.png +W512 +H512 -A +L"$top/povray" +L.) >"$d/old.log" 2>&1 || fail "povray failed"
  set -- $(line_darkness "$d/new.png")
  new_spread=$(awk -v lo="$1" -v hi="$2" -v m="$3" 'BEGIN { printf "%.3f", (hi - lo) / m }') new_mean=$3
  set -- $(line_darkness "$d/old.png")
  old_spread=$(awk -v lo="$1" -v hi="$2" -v m="$3" 'BEGIN { printf "%.3f", (hi - lo) / m }')
  say "a thin crack's darkness along it: from the lines map $new_mean pixels' worth, varying $new_spread of it; from the mask alone $3, varying $old_spread"
  num "$new_spread" "<" 0.1
  num "$old_spread" ">" 0.2
  num "$new_mean" ">" "$3"
}
check "Lines: a thin crack drawn from the lines map is one even dark line (the mask alone draws beads)" look_lines_even
# the line's width in pixels' worth of darkness (the darkness of 13 pixels
# across it, summed), every 3rd column as line_darkness: "min max mean"
line_width() {
  line_samples "$1" Avg | awk '{ w = 13 * (1 - $1 / 3); s += w; n++; if (n == 1 || w < lo) lo = w; if (w > hi) hi = w }
    END { printf "%.4f %.4f %.4f\n", lo, hi, s / n }'
}
# Varied lines (peel_flat.inc, Peel_Line_Vary): the same crack drawn as the
# figures draw it varies in width along it, at least half its mean
# between its narrowest and widest stretch (the even line: an eighth, as it
# crosses the pixels),
# and stays a line: its darkest pixel never lighter than 0.25 anywhere
# along it (the paint is white here; the mask's beads fall to 0.39)
look_lines_varied() {
  require povray
  require oiiotool
  d=$T/linesv
  mkdir -p "$d"
  lines_maps "$d"
  for v in 1 0; do
    lines_pov "$d/l$v.pov" "$v"
    (cd "$d" && povray -D +Il$v.pov +Ol$v.png +W512 +H512 -A +L"$top/povray" +L.) >"$d/l$v.log" 2>&1 || fail "povray failed"
    no_warnings "$d/l$v.log"
  done
  set -- $(line_width "$d/l1.png")
  varied=$(awk -v lo="$1" -v hi="$2" -v m="$3" 'BEGIN { printf "%.3f", (hi - lo) / m }') vmean=$3
  set -- $(line_width "$d/l0.png")
  even=$(awk -v lo="$1" -v hi="$2" -v m="$3" 'BEGIN { printf "%.3f", (hi - lo) / m }')
  set -- $(line_darkness "$d/l1.png")
  say "a thin crack's width along it: varied $vmean pixels' worth, from narrowest to widest $varied of it (even: $even); its darkness at least $1"
  num "$varied" ">" 0.5
  num "$even" "<" 0.25
  num "$1" ">" 0.25
}
check "Lines: a thin crack's width and darkness vary along it, and it stays one unbroken line" look_lines_varied
# door.pov's panels each weathered their own way (weather.inc): in a small
# draft the six panels' mean colours lie farther apart than without the
# weather (Door_Weather 0: the panels differ only by their cracks)
look_door_panels_weathered() {
  require povray
  require oiiotool
  printf '#version 3.7;\n' >"$T/none.inc"
  door=$(fixture_scene door)
  # the largest distance between two panels' mean colours (0 to 1 a channel),
  # each panel's middle at 160 x 120
  spread() {
    for y in 20 72; do for x in 29 68 106; do
      oiiotool "$1" --cut 25x30+$x+$y --printstats | sed -n 's/.*Stats Avg: *\([0-9.]*\) \([0-9.]*\) \([0-9.]*\).*/\1 \2 \3/p'
    done; done | awk '{ r[NR] = $1; g[NR] = $2; b[NR] = $3 }
      END { if (NR != 6) exit 1; m = 0
            for (i = 1; i <= 6; i++) for (j = i + 1; j <= 6; j++) {
              d = sqrt((r[i] - r[j]) ^ 2 + (g[i] - g[j]) ^ 2 + (b[i] - b[j]) ^ 2); if (d > m) m = d }
            printf "%.4f\n", m }'
  }
  for w in 1 0; do
    sh tools/render.sh -W 160 -H 120 -q draft -D Door_Weather=$w -L povray -L "$door" -I "$T/none.inc" povray/door.pov "$T/w$w.png" >/dev/null
  done
  on=$(spread "$T/w1.png") off=$(spread "$T/w0.png")
  say "the panels' mean colours at most $on apart weathered, $off without"
  num "$on" ">" 0.09
  num "$off" "<" 0.09
}
check "door.pov: each panel weathered its own way (tint, chalk, dirt low): the panels' mean colours differ" look_door_panels_weathered
# Older coats (peel_layered.inc): where primer.pov's top coat has gone the
# primer shows older coats in patches (a cream, a red oxide), not one flat
# ribbon: with the top coat black, the colour of what shows varies more
# than with the primer alone (Primer_Older 0)
look_older_coats_in_the_openings() {
  require povray
  require oiiotool
  primer=$(fixture_scene primer)
  printf '#declare Peel_Paint = texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 } }\n#declare Peel_Underside = Peel_Paint;\n' >"$T/black.inc"
  printf '#version 3.7;\n#declare Peel_Paint_File = "%s";\n' "$T/black.inc" >"$T/black_h.inc"
  for o in 1 0; do
    sh tools/render.sh -W 160 -H 120 -q draft -D Primer_Older=$o -L povray -L "$primer" -I "$T/black_h.inc" povray/primer_close.pov "$T/o$o.png" >/dev/null
  done
  # the deviation of red minus blue over the picture: the top coat's black
  # is 0 in both, so what differs is what shows in the openings
  sd() { oiiotool "$1" --chsum:weight=1,0,-1 --printstats | sed -n 's/.*StdDev: *\([0-9.]*\).*/\1/p'; }
  with=$(sd "$T/o1.png") alone=$(sd "$T/o0.png")
  say "red minus blue in the openings: deviation $with with the older coats, $alone the primer alone"
  num "$with" ">" "$(awk -v a="$alone" 'BEGIN { print 1.4 * a }')"
}
check "primer.pov: the openings show older coats in patches over the primer (their colour varies)" look_older_coats_in_the_openings
# hardware.inc: the iron rusted (reddish, blotched, not one flat colour)
# and its rust run down the paint below it (Peel_Hinge_Run): on a white
# board lit evenly, just below the strap redder and darker than beside it,
# fading downwards to nothing, in streaks (the columns differ), not one
# even wash
look_rust_runs() {
  require povray
  require oiiotool
  d=$T/rust
  mkdir -p "$d"
  cat >"$d/r.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
// (the longest run 25 cm: none reaches the lowest band)
#declare Peel_Rust_Run_Len = 0.25;
#include "hardware.inc"
// 0.6 x 0.4 m, a pixel 2 mm: the strap from x = 0 along +x at y = 0
camera { orthographic location <0.25, -0.12, -1> right x * 0.6 up y * 0.4 direction z look_at <0.25, -0.12, 0> }
light_source { <0.25, -0.12, -100> color rgb 1 parallel point_at <0.25, -0.12, 0> shadowless }
box { <-1, -1, 0>, <2, 1, 0.1> pigment { rgb 0.8 } finish { ambient 1 diffuse 0 } }
object { Peel_Strap_Hinge(0.5, 0.05) }
Peel_Hinge_Run(0.5, 0.05, <-0.004, -0.32>, <0.5, -0.02>)
POV
  (cd "$d" && povray -D +Ir.pov +Or.png +W300 +H200 -A +L"$top/povray") >"$d/r.log" 2>&1 || fail "povray failed"
  no_warnings "$d/r.log"
  # mean R, G, B of a band: columns 30 .. 230 (x 0.01 .. 0.41), rows of y
  band() { oiiotool "$d/r.png" --cut "$1" --printstats | sed -n 's/.*Stats Avg: *\([0-9.]*\) \([0-9.]*\) \([0-9.]*\).*/\1 \2 \3/p'; }
  beside=$(band 200x15+30+2)    # y 0.04 .. 0.076, above the strap
  near=$(band 200x8+30+54)      # y -0.028 .. -0.044, just below it
  mid=$(band 200x10+30+85)      # y -0.09 .. -0.11
  low=$(band 200x10+30+185)     # y -0.29 .. -0.31
  lum() { echo "$1" | awk '{ print ($1 + $2 + $3) / 3 }'; }
  red() { echo "$1" | awk '{ print $1 / ($3 + 0.001) }'; }
  say "beside $beside; just below $near; 8 cm below $mid; 28 cm below $low"
  num "$(lum "$near")" "<" "$(awk -v b="$(lum "$beside")" 'BEGIN { print b * 0.85 }')"
  num "$(red "$near")" ">" "$(awk -v b="$(red "$beside")" 'BEGIN { print b * 1.15 }')"
  num "$(lum "$near")" "<" "$(lum "$mid")"
  num "$(lum "$mid")" "<" "$(lum "$low")"
  num "$(lum "$low")" ">" "$(awk -v b="$(lum "$beside")" 'BEGIN { print b * 0.97 }')"
  # streaks: the band's columns (each averaged down 10 rows) differ
  sd=$(stat_of StdDev "$d/r.png" --cut 200x10+30+85 --resize:filter=box 200x1 --chsum:weight=0.333,0.333,0.333)
  say "8 cm below: its columns' deviation $sd"
  num "$sd" ">" 0.02
  # the strap's middle (rows 37 .. 42, y 0.006 .. -0.004) rusted: red over
  # blue, blotched brown to orange with the black left in islands (its red
  # minus blue varies); the black iron of before 1.08 and 0.007
  strap=$(band 200x6+40+37)
  ssd=$(stat_of StdDev "$d/r.png" --cut 200x6+40+37 --chsum:weight=1,0,-1)
  say "the strap $strap, its red minus blue's deviation $ssd"
  num "$(red "$strap")" ">" 1.35
  num "$ssd" ">" 0.025
}
check "hardware.inc: the iron rusted, its rust run down the paint below it in streaks that fade downwards" look_rust_runs
# daylight.inc's brickwork: each brick its own clay and firing (the
# bricks' mean colours spread, neighbours differ; each face mottled its own
# depth, reported), no repeat from course to course; and the
# mortar recessed behind the arrises (Peel_Brick_Relief): lit grazing from
# above and from below, a flat wall reads the same both ways, the joints'
# relief does not (the difference's rows differ across each joint)
brick_wall_pov() { # FILE LIGHT FINISH [RELIEF]: 1.8 m x 0.45 m of wall (6 courses), a pixel 2 mm
  cat >"$1" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Radiosity = 0;
#declare Peel_Brick_Relief = ${4:-1};
#include "daylight.inc"
camera { orthographic location <0.9, 0.225, -2> right x * 1.8 up y * 0.45 direction z look_at <0.9, 0.225, 0> }
$2
box { <-1, -1, 0>, <5, 1, 1> texture { Peel_Brick_Wall $3 } }
POV
}
look_bricks_own_colours() {
  require povray
  require oiiotool
  d=$T/brickc
  mkdir -p "$d"
  brick_wall_pov "$d/b.pov" "" "finish { ambient 1 diffuse 0 }"
  (cd "$d" && povray -D +Ib.pov +Ob.png +W900 +H225 -A +L"$top/povray") >"$d/b.log" 2>&1 || fail "povray failed"
  no_warnings "$d/b.log"
  # a 40 x 12 pixel patch in the middle of each brick of courses 1 .. 4
  # (rows from the top: course c's middle at 225 - (c + 0.5) * 37.5), its
  # place along the course by the bond (every other course half a brick on)
  for c in 1 2 3 4; do
    y=$(awk -v c="$c" 'BEGIN { printf "%d", 225 - (c + 0.5) * 37.5 - 6 }')
    for k in 1 2 3 4 5 6; do
      x=$(awk -v c="$c" -v k="$k" 'BEGIN { printf "%d", ((k + 0.5) - 0.5 * (c % 2)) * 112.5 - 20 }')
      printf '%s %s ' "$c" "$k"
      oiiotool "$d/b.png" --cut "40x12+$x+$y" --printstats | sed -n 's/.*Stats \(Avg\|StdDev\): *\([0-9.]*\) \([0-9.]*\) \([0-9.]*\).*/\2 \3 \4/p' | tr '\n' ' '
      echo
    done
  done >"$d/bricks.txt"
  # per brick: c k R G B sdR sdG sdB. The spread of the bricks' lightness
  # and redness, the mean difference of neighbours along a course, how
  # much the faces' own mottle differs from brick to brick, and the
  # correlation of a brick's lightness with the one two courses up at the
  # same place in the bond (a wall that repeats: 1)
  awk '{ l = ($3 + $4 + $5) / 3; L[$1, $2] = l; r = $3 / ($5 + 0.001); n++; sl += l; sll += l * l; sr += r; srr += r * r
         sd = ($6 + $7 + $8) / 3; ss += sd; sss += sd * sd }
    END { for (c = 1; c <= 4; c++) for (k = 1; k < 6; k++) { e = L[c, k] - L[c, k + 1]; nb += (e < 0 ? -e : e); m++ }
      for (c = 1; c <= 2; c++) for (k = 1; k <= 6; k++) { a = L[c, k]; b = L[c + 2, k]; sa += a; sb += b; saa += a * a; sbb += b * b; sab += a * b; q++ }
      cov = sab / q - sa / q * sb / q; va = saa / q - (sa / q) ^ 2; vb = sbb / q - (sb / q) ^ 2
      printf "%d bricks: lightness deviation %.4f, redness deviation %.3f, neighbours %.4f apart; mottle %.4f, its deviation %.4f; two courses up correlate %.2f\n",
        n, sqrt(sll / n - (sl / n) ^ 2), sqrt(srr / n - (sr / n) ^ 2), nb / m, ss / n, sqrt(sss / n - (ss / n) ^ 2), cov / sqrt(va * vb) }' "$d/bricks.txt" >"$d/stats.txt"
  say "$(cat "$d/stats.txt")"
  set -- $(sed 's/[^0-9. -]//g; s/  */ /g' "$d/stats.txt")
  # (fields: bricks, lightness sd, redness sd, neighbours, mottle, its sd, corr)
  # (the bricks of before, a tone of five bands each and one face for all:
  # 0.031, 0.076, 0.027, 0.0048, 0.19)
  num "$1" "==" 24
  num "$2" ">" 0.033
  num "$3" ">" 0.1
  num "$4" ">" 0.033
  num "$7" "<" 0.6
}
look_bricks_relief() {
  require povray
  require oiiotool
  d=$T/brickr
  mkdir -p "$d"
  for r in 1 0; do
    for s in 1 -1; do
      # the sun 20 degrees off the wall's plane, above (1) or below (-1)
      brick_wall_pov "$d/b$r$s.pov" "light_source { <0, $s * 0.342, -0.94> * 1000 color rgb 2 parallel point_at 0 }" \
        "finish { ambient 0 diffuse 1 }" "$r"
      (cd "$d" && povray -D +Ib$r$s.pov +Ob$r$s.png +W900 +H225 -A +L"$top/povray") >"$d/b$r$s.log" 2>&1 || fail "povray failed"
      no_warnings "$d/b$r$s.log"
    done
    # the difference (above minus below), each row averaged along the wall:
    # its rows' deviation
    oiiotool "$d/b${r}1.png" "$d/b${r}-1.png" --sub --chsum:weight=0.333,0.333,0.333 --resize:filter=box 1x225 -o "$d/rows$r.exr"
    eval "sd$r=\$(stat_of StdDev \"\$d/rows$r.exr\")"
  done
  say "lit from above minus from below, its rows' deviation: $sd1 with the joints' relief, $sd0 without"
  num "$sd1" ">" 0.004
  num "$sd1" ">" "$(awk -v b="$sd0" 'BEGIN { print 3 * b }')"
}
check "daylight.inc: each brick its own colour, neighbours differ, no repeat from course to course" look_bricks_own_colours
check "daylight.inc: the bricks' mortar recessed behind their arrises (a normal): grazing light from above and below differ at the joints" look_bricks_relief
# edges.inc's Peel_Edge_Round: a board's long arrises rounded (a bead in
# the edge's paint): seen straight on, lit from above at a graze, its top
# border catches the light (brighter than the face) and its bottom border
# turns away from it (darker); a knife-sharp arris shows the face's own
# light up to the border
look_board_edges_round() {
  require povray
  require oiiotool
  d=$T/round
  mkdir -p "$d"
  oiiotool --pattern constant:color=1 64x64 1 -d uint16 -o "$d/m.png"
  for r in 0.004 0; do
    cat >"$d/r$r.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Depth = 0.02;
#declare Peel_Edge_Round = $r;
#include "peel.inc"
#include "edges.inc"
// a board 0.2 x 0.05 m, a pixel 0.5 mm, the light 70 degrees above the face's normal
camera { orthographic location <0.1, 0.025, -1> right x * 0.2 up y * 0.06 direction z look_at <0.1, 0.025, 0> }
light_source { <0, 0.94, -0.342> * 1000 color rgb 1 parallel point_at 0 }
background { rgb 0 }
#declare W = texture { pigment { rgb 0.8 } finish { ambient 0 diffuse 1 } }
object { Peel_Flat(0.2, 0.05, "m.png", W, W) }
Peel_Board_Edges(0.2, 0.05, Peel_Depth, "m.png", W, W)
POV
    (cd "$d" && povray -D +Ir$r.pov +Or$r.png +W400 +H120 -A +L"$top/povray" +L.) >"$d/r$r.log" 2>&1 || fail "povray failed"
    no_warnings "$d/r$r.log"
  done
  # rows: the board from row 10 (y 0.05) to row 110 (y 0); 2 mm in from
  # its top border, its middle, 2 mm in from its bottom border
  avg() { stat_of Avg "$d/r$1.png" --cut "300x$3+50+$2" --chsum:weight=0.333,0.333,0.333; }
  top1=$(avg 0.004 11 3) mid1=$(avg 0.004 55 10) bot1=$(avg 0.004 106 3)
  top0=$(avg 0 11 3) mid0=$(avg 0 55 10) bot0=$(avg 0 106 3)
  say "rounded: top border $top1, face $mid1, bottom border $bot1; sharp: $top0, $mid0, $bot0"
  num "$top1" ">" "$(awk -v m="$mid1" 'BEGIN { print m * 1.05 }')"
  num "$bot1" "<" "$(awk -v m="$mid1" 'BEGIN { print m * 0.93 }')"
  num "$top0" "<" "$(awk -v m="$mid0" 'BEGIN { print m * 1.02 }')"
  num "$bot0" ">" "$(awk -v m="$mid0" 'BEGIN { print m * 0.98 }')"
}
check "edges.inc: Peel_Edge_Round rounds a board's long arrises (the top one catches a grazing light, the bottom one turns from it)" look_board_edges_round
# shutters.pov: behind the louvres a dim room through the window's glass
# (a net curtain in uneven folds, its mesh), not a grey sine of folds: the
# slot between two slats of the close view dark, and its pixels differ
# from their neighbours (a texture, not a smooth gradient); its slats'
# arrises rounded (Peel_Edge_Round: the picture differs without)
look_shutters_slot() {
  require povray
  require oiiotool
  printf '#version 3.7;\n' >"$T/none.inc"
  sh=$(fixture_scene shutters)
  sh tools/render.sh -W 200 -H 150 -q draft -L povray -L "$sh" -I "$T/none.inc" povray/shutters_close.pov "$T/s.png" >/dev/null
  sh tools/render.sh -W 200 -H 150 -q draft -D Peel_Edge_Round=0 -L povray -L "$sh" -I "$T/none.inc" povray/shutters_close.pov "$T/s0.png" >/dev/null
  differ "$T/s.png" "$T/s0.png"
  # the slot between the second and third slats from the top: rows 49-54,
  # columns 5-89 (left of the casements' meeting stiles)
  m=$(stat_of Avg "$T/s.png" --cut 85x6+5+49 --chsum:weight=0.333,0.333,0.333)
  a=$(stat_of Avg "$T/s.png" --cut 84x6+5+49 "$T/s.png" --cut 84x6+6+49 --absdiff --chsum:weight=0.333,0.333,0.333)
  rel=$(awk -v a="$a" -v m="$m" 'BEGIN { printf "%.4f\n", a / m }')
  # (the curtain of before, a sine of folds lit from the room: 0.195, 0.040)
  say "the slot's mean $m; neighbouring pixels differ by $a, $rel of it"
  num "$m" "<" 0.16
  num "$rel" ">" 0.06
}
check "shutters.pov: the slot behind the louvres dark with a texture (the window's curtain in uneven folds), the slats' arrises rounded" look_shutters_slot
# The paints' face (paintface.inc): a paint square on, 20 cm across at 400
# pixels, lit from the upper left. face_stats prints "stripe fine coarse"
# of its grey: stripe, how far its columns' means vary (less their 41-pixel
# running mean) beside its rows' (an even pinstripe down the whole picture
# keeps its columns' contrast: the old brush marks, 62 for chalkgreen, 10
# for rollerpaint; broken, mottled brushing 2 to 4); fine and coarse, down
# a column (along the grain, where a stripe is the same), the grey's
# spread within 5 pixels (2.5 mm: the speckle, the bristles) and between
# blocks of 20 (1 cm: the blotches of grime), 0 to 255 (the old faces:
# 0.4 and 2.4, nearly flat down a stripe)
face_board() { # DIR MATERIAL: DIR/MATERIAL.png
  cat >"$1/$2.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "materials/$2.inc"
camera { orthographic location <0, 0, -1> look_at <0, 0, 0> right x * 0.2 up y * 0.2 }
light_source { <-1, 2, -3> rgb 1.5 }
plane { z, 0 texture { Peel_Paint } }
POV
  (cd "$1" && povray -D +I"$2.pov" +O"$2.png" +W400 +H400 +A0.2 +AM2 +R2 +L"$top/povray") >"$1/$2.log" 2>&1 || fail "povray failed"
  no_warnings "$1/$2.log"
}
face_stats() {
  oiiotool "$1" --chsum:weight=0.3333,0.3333,0.3333 -d uint8 -o "$1.grey.png"
  oiiotool --dumpdata "$1.grey.png" | sed -n 's/.*Pixel (\([0-9]*\), \([0-9]*\)): \([0-9]*\).*/\1 \2 \3/p' | awk '
    { v[$1, $2] = $3; if ($1 + 1 > n) n = $1 + 1 }
    function hp(p, m,   i, j, s, c, d, q) { # the spread of profile p (m long) less its running mean
      q = 0; c = 0
      for (i = 20; i < m - 20; i++) { s = 0; for (j = -20; j <= 20; j++) s += p[i + j]; d = p[i] - s / 41; q += d * d; c++ }
      return sqrt(q / c) }
    END {
      for (i = 0; i < n; i++) { cs[i] = 0; rs[i] = 0 }
      for (i = 0; i < n; i++) for (j = 0; j < n; j++) { cs[i] += v[i, j] / n; rs[j] += v[i, j] / n }
      stripe = hp(cs, n) / (hp(rs, n) + 0.01)
      fq = 0; fc = 0; bq = 0; bc = 0
      for (i = 0; i < n; i += 10) {
        for (j = 2; j < n - 2; j++) { s = 0; for (k = -2; k <= 2; k++) s += v[i, j + k]; d = v[i, j] - s / 5; fq += d * d; fc++ }
        m = 0; for (b = 0; b < n / 20; b++) { s = 0; for (k = 0; k < 20; k++) s += v[i, 20 * b + k]; bm[b] = s / 20; m += bm[b] }
        m /= n / 20; for (b = 0; b < n / 20; b++) { bq += (bm[b] - m) ^ 2; bc++ }
      }
      printf "%.2f %.2f %.2f\n", stripe, sqrt(fq / fc), sqrt(bq / bc) }'
}
look_paint_face() {
  require povray
  require oiiotool
  d=$T/face
  mkdir -p "$d"
  for m in chalkgreen chalkblue redoxide rollerpaint; do
    face_board "$d" $m
    set -- $(face_stats "$d/$m.png")
    say "$m: the columns' contrast $1 of the rows', down a column $2 within 2.5 mm and $3 between centimetres"
    num "$1" "<" 6
    num "$2" ">" 1
    num "$3" ">" 4
  done
}
check "Paints: no even pinstripe (columns' contrast near the rows'), the colour mottled at two scales (speckle, blotches)" look_paint_face
# chalkblue.inc (the shutters) reads weather.inc as chalkgreen.inc does: a
# board a metre tall weathered (faded at the top, dirt low) is paler at its
# top than its foot, by more than the paint's own fading differs between
# the two (the old chalkblue ignored the weather: the two the same)
look_chalkblue_weathered() {
  require povray
  require oiiotool
  d=$T/blueweather
  mkdir -p "$d"
  for w in 1 0; do
    cat >"$d/b$w.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "weather.inc"
#if ($w) Peel_Weather_Set(1, 0.8, rgb <0.1, 0.18, 0.27>, 0.05, 1, 0, <0, 0, 0>, y) #end
#include "materials/chalkblue.inc"
camera { orthographic location <0.1, 0.5, -1> look_at <0.1, 0.5, 0> right x * 0.2 up y }
plane { z, 0 texture { Peel_Paint finish { ambient 1 diffuse 0 } } }
POV
    (cd "$d" && povray -D +Ib$w.pov +Ob$w.png +W40 +H200 -A +L"$top/povray") >"$d/b$w.log" 2>&1 || fail "povray failed"
    no_warnings "$d/b$w.log"
  done
  mean() { stat_of Avg "$1" --cut "$2" --chsum:weight=0.3333,0.3333,0.3333; }
  t1=$(mean "$d/b1.png" 40x40+0+0) f1=$(mean "$d/b1.png" 40x40+0+150) t0=$(mean "$d/b0.png" 40x40+0+0) f0=$(mean "$d/b0.png" 40x40+0+150)
  say "chalkblue's top and foot: weathered $t1 and $f1, without $t0 and $f0"
  num "$(awk -v a="$t1" -v b="$f1" -v c="$t0" -v e="$f0" 'BEGIN { print (a - b) - (c > e ? c - e : e - c) }')" ">" 0.04
}
check "chalkblue.inc reads weather.inc (Peel_Weather_Set): paler at the top, dirty at the foot" look_chalkblue_weathered
# The paint layer's broken edge up close (Peel_Paint_Layer) is a height
# field of the layer map: where that map stepped from base to paint in one
# pixel (the cover's own edge, its rough chips and a slant's staircase),
# the field's one-pixel slope turned its facets to the sun and away by
# turns along the edge, black beads along every wide crack (door_close,
# wall_close, primer_close). Now the layer's edge is a slope of two pixels
# or more everywhere: no two neighbouring pixels (across or up) differ by
# more than 0.6 of the range, where the cover's one-pixel cliffs do (1.0),
# and the map still holds base and paint (its range 0 to 65535)
layer_step() { # MAP: the largest difference between neighbours, across or up
  w=$(oiiotool --info "$1" | sed -n 's/.*: *\([0-9]*\) x *\([0-9]*\).*/\1/p')
  h=$(oiiotool --info "$1" | sed -n 's/.*: *\([0-9]*\) x *\([0-9]*\).*/\2/p')
  a=$(oiiotool "$1" --cut "$((w - 1))x${h}+0+0" "$1" --cut "$((w - 1))x${h}+1+0" --absdiff --printstats |
    sed -n 's/.*Max: *\([0-9.]*\).*/\1/p')
  b=$(oiiotool "$1" --cut "${w}x$((h - 1))+0+0" "$1" --cut "${w}x$((h - 1))+0+1" --absdiff --printstats |
    sed -n 's/.*Max: *\([0-9.]*\).*/\1/p')
  awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f\n", (a > b ? a : b) }'
}
look_thick_edge_no_beads() {
  require oiiotool
  ex=$(sim tiny-edge tests/scenes/tiny.scene --export cover,layer --set mask.width=300)
  layer=$(layer_step "$ex/tiny_a_layer.png") cover=$(layer_step "$ex/tiny_a_cover.png")
  lo=$(oiiotool "$ex/tiny_a_layer.png" --printstats | sed -n 's/.*Min: *\([0-9.]*\).*/\1/p')
  hi=$(oiiotool "$ex/tiny_a_layer.png" --printstats | sed -n 's/.*Max: *\([0-9.]*\).*/\1/p')
  say "the largest step between neighbouring pixels: the layer map's $layer, the cover's $cover (the layer from $lo to $hi)"
  num "$cover" ">" 0.9
  num "$layer" "<" 0.6
  num "$lo" "<" 655
  num "$hi" ">" 64880
}
check "Thickness: the paint layer's edge is a slope of two pixels or more, never a one-pixel cliff (beads along wide cracks)" look_thick_edge_no_beads
# daylight.inc's concrete ground varies at the scale of its stones and of
# its stains, as old concrete does: seen from above over a metre, the
# means of 4 cm squares spread (the stains: over 2 % of their mean; the
# old concrete's one granite ripple, 1 %) and the grain left by a 9-pixel
# blur stands out (the stones and the sand: over 4.5 %; 3.5 %)
look_ground_scales() {
  require povray
  require oiiotool
  d=$T/ground
  mkdir -p "$d"
  cat >"$d/g.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Radiosity = 0;
#include "daylight.inc"
// a metre of ground from above, a pixel 2 mm
camera { orthographic location <0.5, 2, 0.5> sky z right x * 1 up z * 1 look_at <0.5, 0, 0.5> }
Peel_Daylight(45, 38)
object { Peel_Ground(<-2, -2>, <3, 3>) }
POV
  (cd "$d" && povray -D +Ig.pov +Og.png +W500 +H500 -A +L"$top/povray") >"$d/g.log" 2>&1 || fail "povray failed"
  no_warnings "$d/g.log"
  stat() { sed -n "s/.*Stats $1: *\([-0-9.e]*\).*/\1/p"; }
  oiiotool "$d/g.png" --chsum -o "$d/y.exr"
  mean=$(oiiotool "$d/y.exr" --printstats | stat Avg)
  coarse=$(oiiotool "$d/y.exr" --resize 25x25 --printstats | stat StdDev)
  fine=$(oiiotool "$d/y.exr" "$d/y.exr" --blur 9x9 --sub --printstats | stat StdDev)
  c=$(echo "$coarse / $mean" | bc -l) f=$(echo "$fine / $mean" | bc -l)
  say "the ground's 4 cm squares spread $c of its mean, its grain $f"
  num "$c" ">" 0.02
  num "$f" ">" 0.045
}
# shutters.pov: each slat its own paint (weather.inc, Shutters_Weather):
# down the left leaf, the lit faces' mean brightness slat by slat spreads
# over 4 % of their mean (every slat one paint: about 1 %)
look_slats_own_paint() {
  require povray
  require oiiotool
  printf '#version 3.7;\n' >"$T/none.inc"
  sh_dir=$(fixture_scene shutters)
  # the rows' mean over the left leaf's slats, then each run of lit rows
  # (a slat's face) its mean; their spread over their mean
  slats() {
    oiiotool "$1" --cut 96x384+192+64 --chsum --resize 1x384 -o "$1.exr"
    oiiotool --dumpdata "$1.exr" | sed -n 's/.*Pixel (0, \([0-9]*\)): *\([0-9.e-]*\).*/\2/p' | awk '
      { lit = $1 > 0.9; if (lit) { s += $1; k++ } else if (k) { if (k >= 3) m[n++] = s / k; s = 0; k = 0 } }
      END { if (n < 12) { print "few"; exit 1 }
            for (i = 0; i < n; i++) { a += m[i]; b += m[i] * m[i] }
            a /= n; printf "%d %.4f\n", n, sqrt(b / n - a * a) / a }'
  }
  for w in 1 0; do
    sh tools/render.sh -W 640 -H 480 -q draft -D Shutters_Weather=$w -L povray -L "$sh_dir" -I "$T/none.inc" povray/shutters.pov "$T/s$w.png" >/dev/null
  done
  on=$(slats "$T/s1.png") off=$(slats "$T/s0.png")
  say "slats (how many, their spread): $on each its own paint, $off one paint"
  num "${on#* }" ">" 0.04
  num "${off#* }" "<" 0.04
}
check "daylight.inc's concrete ground: stones and stains, varying at a chip's scale and a stride's" look_ground_scales
check "shutters.pov: each slat its own paint (weather.inc): the slats' mean brightness differs" look_slats_own_paint
# runs_maps DIR: DIR/t_mask.png and DIR/t_crevice.png, 256 x 256 over a
# 0.25 m board (a pixel 1 mm): paint, with a bare strip across it at rows
# 120-135 (16 mm tall; row 0 is the top), and its crevice map (0.5 on the
# strip's edge, falling by 0.5 over Peel_Crevice_Range, 2 cm, into the
# strip, rising as far into the paint)
runs_maps() {
  awk 'BEGIN {
    n = 256
    printf "P2\n%d %d\n65535\n", n, n
    printf "P2\n%d %d\n65535\n", n, n > "/dev/stderr"
    for (j = 0; j < n; j++) for (i = 0; i < n; i++) {
      c = j + 0.5; open = (c > 120 && c < 136)
      printf "%d\n", open ? 0 : 65535
      # the signed distance to the strip edge, metres, + in the paint
      s = (c < 128 ? 120 - c : c - 136) * 0.001
      v = 0.5 + 0.5 * s / 0.02; if (v < 0) v = 0; if (v > 1) v = 1
      printf "%d\n", int(65535 * v + 0.5) > "/dev/stderr"
    } }' >"$1/m.pgm" 2>"$1/c.pgm"
  oiiotool "$1/m.pgm" -d uint16 -o "$1/t_mask.png"
  oiiotool "$1/c.pgm" -d uint16 -o "$1/t_crevice.png"
}
# Runs (peel_flat.inc, Peel_Runs): the dirt rain washes out of an opening
# runs DOWN the paint below it, darkest on its lower lip and fading down:
# on white paint lit by ambient alone, the band just below a bare strip
# is darker than the band just above it (which stays clean: the same as
# without runs), darker than the band 12-18 mm below, and nothing is
# drawn 4 cm below; without runs (the old look) above and below are alike
look_runs_below_crack() {
  require povray
  require oiiotool
  d=$T/runs
  mkdir -p "$d"
  runs_maps "$d"
  cat >"$d/r.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Lips = 0;
#include "peel.inc"
camera { orthographic location <0.125, 0.125, -2> right x * 0.25 up y * 0.25 direction z look_at <0.125, 0.125, 0> }
#declare W = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#declare K = texture { pigment { rgb 0 } finish { ambient 1 diffuse 0 } }
object { Peel_Flat(0.25, 0.25, "t_mask.png", W, K) }
POV
  for k in 0 1; do
    (cd "$d" && povray -D +Ir.pov +Or$k.png +W256 +H256 -A Declare=Peel_Runs=$k +L"$top/povray" +L.) >"$d/r$k.log" 2>&1 ||
      fail "povray failed"
    no_warnings "$d/r$k.log"
  done
  avg() { stat_of Avg "$d/r$1.png" --cut "$2" --chsum:weight=0.333,0.333,0.333; }
  above=$(avg 1 256x6+0+112) below=$(avg 1 256x6+0+138) far=$(avg 1 256x6+0+148) gone=$(avg 1 256x12+0+176)
  above0=$(avg 0 256x6+0+112) below0=$(avg 0 256x6+0+138)
  say "with runs: 2-8 mm above the strip $above, 2-8 mm below $below, 12-18 mm below $far, 4-5 cm below $gone; without: above $above0, below $below0"
  num "$below" "<" "$(awk -v a="$above" 'BEGIN { print a - 0.12 }')"
  num "$above" "==" "$above0"
  num "$below" "<" "$far"
  num "$far" "<" "$above"
  num "$gone" "==" "$above"
  num "$below0" "==" "$above0"
}
check "Runs: dirt runs down the paint below an opening, darkest on its lower lip, fading; its upper lip clean" look_runs_below_crack
# hardware.inc's rust run (Peel_Hinge_Run) bleeds as iron does: one or two
# strong runs over a faint wash, not an even comb of equal thin runs: on
# the white board of look_rust_runs, the columns' darkness 4-6 cm below
# the strap (each column's mean over 10 rows, against the paint beside
# the strap) has at most three separate runs above half the darkest
# column's darkness, and the darkest column is over three times as dark
# as the median column
look_rust_few_runs() {
  require povray
  require oiiotool
  d=$T/rustfew
  mkdir -p "$d"
  cat >"$d/r.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Peel_Rust_Run_Len = 0.25;
#include "hardware.inc"
camera { orthographic location <0.25, -0.12, -1> right x * 0.6 up y * 0.4 direction z look_at <0.25, -0.12, 0> }
light_source { <0.25, -0.12, -100> color rgb 1 parallel point_at <0.25, -0.12, 0> shadowless }
box { <-1, -1, 0>, <2, 1, 0.1> pigment { rgb 0.8 } finish { ambient 1 diffuse 0 } }
object { Peel_Strap_Hinge(0.5, 0.05) }
Peel_Hinge_Run(0.5, 0.05, <-0.004, -0.32>, <0.5, -0.02>)
POV
  (cd "$d" && povray -D +Ir.pov +Or.png +W300 +H200 -A +L"$top/povray") >"$d/r.log" 2>&1 || fail "povray failed"
  no_warnings "$d/r.log"
  beside=$(stat_of Avg "$d/r.png" --cut 200x15+30+2 --chsum:weight=0.333,0.333,0.333)
  # columns 30 .. 279 (x 0.01 .. 0.51), rows 70 .. 79 (y -0.06 .. -0.08)
  oiiotool "$d/r.png" --cut 250x10+30+70 --resize:filter=box 250x1 --chsum:weight=0.333,0.333,0.333 -o "$d/prof.png"
  oiiotool --dumpdata "$d/prof.png" | sed -n 's/.*Pixel (\([0-9]*\), 0): [0-9]* (\([0-9.]*\)).*/\1 \2/p' >"$d/prof.txt"
  med=$(awk -v b="$beside" '{ k = b - $2; print (k < 0 ? 0 : k) }' "$d/prof.txt" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
  set -- $(awk -v b="$beside" -v med="$med" '{ k = b - $2; if (k < 0) k = 0; v[$1] = k; if (k > m) m = k }
    END {
      runs = 0; on = 0
      for (i = 0; i < NR; i++) { if (v[i] > m / 2) { if (!on) runs++; on = 1 } else on = 0 }
      printf "%d %.4f %.4f\n", runs, m, med }' "$d/prof.txt")
  say "4-6 cm below the strap: $1 runs above half the darkest column's darkness $2; the median column's $3 (the paint beside $beside)"
  num "$1" "<=" 3
  num "$1" ">=" 1
  num "$2" ">" "$(awk -v m="$3" 'BEGIN { print 3 * m }')"
}
check "hardware.inc: the rust under a hinge runs in one or two strong runs over a faint wash, not an even comb" look_rust_few_runs
# thin_ridges IMG: the pixels of IMG's 140 x 140 window at 200, 260 that
# stand out as a thin bright line (brighter than both their neighbours two
# pixels either way by 40 of 255)
thin_ridges() {
  oiiotool "$1" --cut 140x140+200+260 --chsum:weight=0.333,0.333,0.333 -o "$1.win.png"
  oiiotool --dumpdata "$1.win.png" | awk -F'[(),: ]+' '/Pixel/ { v[$3, $4] = $6 } END { n = 0
    for (y = 0; y < 140; y++) for (x = 2; x < 138; x++) {
      m = v[x - 2, y]; if (v[x + 2, y] > m) m = v[x + 2, y]; if (v[x, y] - m > 40 / 255) n++ }
    print n }'
}
# close_window_pair NAME OUT WINDOW OLD: a window (POV-Ray's +SC +EC +SR
# +ER) of povray/NAME_close.pov at 800 x 600 with the figures'
# anti-aliasing and no radiosity, twice: OUT1.png as it is, OUT0.png with
# the declarations OLD (the old look)
close_window_pair() {
  sc=$(fixture_scene "$1")
  mkdir -p "$(dirname "$2")"
  for v in 0 1; do
    e=$([ $v = 1 ] && echo "" || echo "$4")
    povray -D +Ipovray/"$1"_close.pov +O"$2$v.png" +W800 +H600 $3 +A0.2 +AM2 +R2 +WT1 \
      +Lpovray +L"$sc" Declare=Peel_Radiosity=0 $e +FN16 >"$2$v.log" 2>&1 || fail "povray failed (log $2$v.log)"
  done
}
# a lifted sheet's free edge (its rim, a fraction of a pixel) is in its
# edge's shade (peel_curls.inc, Peel_Curl_Edge_Shade): in wallpaper_close
# (800 x 600, the figures' anti-aliasing, without radiosity) the window
# over the big opening's lifted sheet has few pixels standing out as a
# thin bright line; unshaded (the old look) the low sun drew the rim as a
# dotted white line round the sheet, many
look_curl_rim_no_dots() {
  require povray
  require oiiotool
  d=$T/rim_dots
  close_window_pair wallpaper "$d/w" "+SC200 +EC340 +SR260 +ER400" "Declare=Peel_Curl_Edge_Shade=0"
  new=$(thin_ridges "$d/w1.png") old=$(thin_ridges "$d/w0.png")
  say "pixels drawn as a thin bright line over the lifted sheet: $new with its edge shaded, $old without"
  num "$new" "<" 30
  num "$new" "<" "$(awk -v o="$old" 'BEGIN { print 0.5 * o + 5 }')"
}
check "Curls: a lifted sheet's free edge is in its shade, no dotted white line round it (wallpaper_close)" look_curl_rim_no_dots
# window_ratio IMG: of IMG's 90 x 100 window at 690, 200, the brightest
# percent's least grey over the median grey
window_ratio() {
  oiiotool "$1" --cut 90x100+690+200 --chsum:weight=0.333,0.333,0.333 -o "$1.win.png"
  oiiotool --dumpdata "$1.win.png" | sed -n 's/.*Pixel ([0-9]*, [0-9]*): [0-9]* (\([0-9.]*\)).*/\1/p' | sort -g |
    awk '{ v[NR] = $1 } END { printf "%.3f\n", v[int(NR * 0.99)] / v[int(NR / 2)] }'
}
# a sheet lifted beside primer_close's right opening, turned to the low
# sun, wears its lip's dirt and its steep edge's shade: the window over it
# (800 x 600, the figures' anti-aliasing, without radiosity) has no pale
# ghost band, its brightest percent under 1.25 times the paint's median;
# clean (Peel_Lips 0.4, no edge shade: the old look) 1.34
look_primer_ghost_band() {
  require povray
  require oiiotool
  d=$T/ghost
  close_window_pair primer "$d/p" "+SC690 +EC780 +SR200 +ER300" "Declare=Peel_Curl_Edge_Shade=0 Declare=Peel_Lips=0.4"
  new=$(window_ratio "$d/p1.png") old=$(window_ratio "$d/p0.png")
  say "the brightest percent beside the opening over the paint's median: $new; clean and unshaded $old"
  num "$new" "<" 1.25
  num "$old" ">" "$(awk -v n="$new" 'BEGIN { print n + 0.08 }')"
}
check "Curls: no pale ghost band beside primer_close's opening (a sheet turned to the sun wears its lip's dirt)" look_primer_ghost_band
