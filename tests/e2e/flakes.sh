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
