# ---- aging: --frames and the age setting ----

fixture_frames3() { sim frames3 tests/scenes/tiny.scene --frames 3; }
frames_three() {
  fr=$(fixture_frames3)
  one=$(fixture_tiny)
  for f in tiny.inc tiny_curls.inc cracks.json cracks.svg tiny_a_mask.png tiny_b_mask.png; do
    same "$fr/frames/0003/$f" "$one/$f"
    same "$fr/$f" "$one/$f"
  done
  nonempty "$fr/frames.inc" "$fr/frames/0001/tiny_f0001_a_mask.png"
  absent "$fr/frames/0004"
}
frames_own_identifiers() {
  fr=$(fixture_frames3)
  has "$fr/frames/0001/tiny.inc" '^#declare tiny_f0001_Names'
  lacks "$fr/frames/0001/tiny.inc" '^#declare tiny_[a-zA-Z]* '
  has "$fr/frames/0001/tiny_f0001_curls.inc" '^#declare tiny_f0001_a_Curls = mesh2'
  lacks "$fr/frames/0001/tiny_f0001_curls.inc" '^#declare tiny_[a-zA-Z]* '
  lacks "$fr/frames/0002/tiny.inc" 'tiny_f0001'
}
frames_grow() {
  fr=$(fixture_frames3)
  c1=$(stats_total "$fr/frames/0001/stats.json" cracks)
  c3=$(stats_total "$fr/frames/0003/stats.json" cracks)
  num "$c1" '<' "$c3"
}
frames_bad_count() {
  for f in 0 x 10000; do
    exits 2 "$PEEL" tests/scenes/tiny.scene --frames "$f" 2>/dev/null
  done
}
frames_age0() {
  simulate "$T/age0" tests/scenes/tiny.scene --set age=0
  lacks "$T/age0/stats.json" '"cracks": [1-9]'
  has "$T/age0/stats.json" '"age": 0'
}
check "--frames 3: three frame folders, frames.inc, the last frame is the normal output" frames_three
check "--frames: earlier frames have identifiers of their own, none of the last frame's" frames_own_identifiers
check "--frames: the frames grow (more cracks, the last with all of them)" frames_grow
check "--frames wants 1 to 9999 (exit 2)" frames_bad_count
check "--set age=0 is fresh paint: no crack, a mask of paint only" frames_age0
