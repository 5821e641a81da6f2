# ---- flakes (paint.brittleness) ----

flakes_default_changes_nothing() {
  simulate "$T/fl0" tests/scenes/tiny.scene --set paint.brittleness=0
  tiny=$(fixture_tiny)
  same_files "$T/fl0" "$tiny" tiny.inc tiny_curls.inc cracks.json cracks.svg tiny_a_mask.png tiny_b_mask.png
  lacks "$T/fl0/cracks.json" flakes
}
flakes_break_off() {
  simulate "$T/fl1" tests/scenes/flat.scene --set paint.adhesion.value=0.9 --set paint.brittleness=1 --export state
  simulate "$T/fl2" tests/scenes/flat.scene --set paint.adhesion.value=0.9 --export state
  has "$T/fl1/cracks.json" '^ "flakes": \['
  has "$T/fl1/cracks.json" '^  {"outline": \[\['
  has "$T/fl1/cracks.json" '^   "area": 0.0[0-9]*, "cracks": \[[0-9]'
  lacks "$T/fl2/cracks.json" flakes
  # the state map marks flakes 65535
  oiiotool "$T/fl1/flat_p1_state.png" --printstats >"$T/fl1.stats"
  oiiotool "$T/fl2/flat_p1_state.png" --printstats >"$T/fl2.stats"
  has "$T/fl1.stats" 'Max: 65535 '
  lacks "$T/fl2.stats" 'Max: 65535 '
  m1=$(stat_of Avg "$T/fl1/flat_p1_mask.png")
  m2=$(stat_of Avg "$T/fl2/flat_p1_mask.png")
  num "$m1" '<' "$m2"
}
check "paint.brittleness 0 (the default) changes nothing: the same bytes as without the key" flakes_default_changes_nothing
check "brittle loose paint breaks off: cracks.json lists the flakes, the state map marks them, the mask shows more base" flakes_break_off
flakes_chips_on_the_ground() {
  simulate "$T/flc" scenes/flakes.scene
  "$PEEL" scenes/flakes.scene --print-scene >"$T/flc.scene"
  has "$T/flc.scene" '^      ground = -0.02;$'
  has "$T/flc.scene" '^      fallen = 0.6;$'
  n=$(sed -n 's/^#declare flakes_board_Flakes_Chips = \([0-9]*\);$/\1/p' "$T/flc/flakes.inc")
  num "${n:-0}" '>' 100
  # each chip its paint, its underside and its broken edge, laid by a matrix
  count_is "$n" "$T/flc/flakes.inc" '^union { // chip '
  has "$T/flc/flakes.inc" '// chip [0-9]*, underside up'
  has "$T/flc/flakes.inc" '// chip [0-9]*, paint up'
  # where each rests, for its contact shadow: one <x, y, z, r> a chip, in
  # front of the foot (z < 0), on the ground (y -0.02) or on the heap, a
  # few millimetres to two centimetres across
  has "$T/flc/flakes.inc" "^#declare flakes_board_Flakes_Rests = array\\[$n\\] {$"
  sed -n '/^#declare flakes_board_Flakes_Rests/,/^}/p' "$T/flc/flakes.inc" | tr '<' '\n' |
    awk -F'[,>]' 'NF > 4 { k++; if ($3 >= 0 || $2 < -0.02001 || $2 > 0 || $4 < 0.001 || $4 > 0.03) bad++; if ($2 < -0.01999) on++ }
      END { printf "%d %d %d\n", k, bad, on }' >"$T/rests"
  say "rests, out of place, on the ground: $(cat "$T/rests")"
  num "$(cut -d' ' -f1 "$T/rests")" '==' "$n"
  num "$(cut -d' ' -f2 "$T/rests")" '==' 0
  num "$(cut -d' ' -f3 "$T/rests")" '>' "$((n / 3))"
  # the chips' size is in metres: about as many on a finer grid
  simulate "$T/flc4" scenes/flakes.scene --set cell_size=0.004
  n4=$(sed -n 's/^#declare flakes_board_Flakes_Chips = \([0-9]*\);$/\1/p' "$T/flc4/flakes.inc")
  num "${n4:-0}" '>' "$((n * 2 / 3))"
  num "${n4:-0}" '<' "$((n * 2))"
}
flakes_chips_render() {
  require povray
  simulate "$T/flr" scenes/flakes.scene
  pov "$T/flr.log" +Ipovray/flakes_close.pov +O"$T/flr.png" +W80 +H60 -A +Lpovray +L"$T/flr" Declare=Peel_No_Curls=1
  no_warnings "$T/flr.log"
  nonempty "$T/flr.png"
}
check "brittle paint breaks into chips a centimetre or so across (flake.size, in metres), paint or underside up, on the ground" flakes_chips_on_the_ground
check "POV-Ray: the flakes scene's chips render in the close view" flakes_chips_render
