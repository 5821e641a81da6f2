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
  rm "$T/bandfail/door_curls.inc"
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

check "daylight: render.sh renders a radiosity scene (door.pov) to the same bytes twice, with no seam between its bands" look_daylight_bands
check "daylight: a band that fails while the radiosity pass runs ends the render at once (no writer left waiting on its pipe)" look_daylight_band_fails
check "daylight: the picture without radiosity (Peel_Radiosity = 0) also renders, and differs" look_daylight_off
check "daylight: a draft (render.sh -q draft) leaves daylight.inc's radiosity out, on two threads, the same bytes twice" look_daylight_draft
check "Peel_Crevice and Peel_Lips darken the cracks and their lips: the render darker, no pixel lighter, most of the paint as it was" look_crevices_only_cracks
check "the cracks render darker than the bare base far from them (the door up close, in daylight)" look_crevices_door
check "Peel_Crevice round a cylinder (the pipe): its cracks darker, no pixel lighter" look_crevices_cylinder
check "Peel_Streaks: the paint darkens below an opening and nowhere above or beside it, no pixel lighter" look_streaks
check "every material of povray/materials/ renders without warnings and declares its Peel_Paint/Peel_Underside or Peel_Base" look_materials
check "the cover map: no line of lips' dirt or crevice where a loose sheet meets the paint (the mask alone draws one)" look_cover_no_sheet_outline
check "Peel_Thickness: a grazing light leaves a shadow in the opening along its lip, the paint and the opening's far side lit as before" look_thickness_step
check "a crack narrower than a mask pixel shows as a dark hairline (Peel_Edge), and vanishes with a crisp edge (Peel_Edge = 0)" look_hairline
