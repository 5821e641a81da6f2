# ---- determinism and golden files ----

golden_runs() { simulate "$T/t1" tests/scenes/tiny.scene; }
golden_identical() {
  t1=$(fixture_tiny)
  simulate "$T/t2" tests/scenes/tiny.scene
  same_files "$t1" "$T/t2" tiny.inc tiny_curls.inc cracks.json cracks.svg tiny_a_mask.png tiny_b_mask.png
}
golden_another_seed() {
  t1=$(fixture_tiny)
  simulate "$T/t3" tests/scenes/tiny.scene --seed 9
  differ "$t1/cracks.json" "$T/t3/cracks.json"
}
golden_hash() {
  t1=$(fixture_tiny)
  (cd "$t1" && cat tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png tiny_b_mask.png) | sha256sum | cut -c1-64 >"$T/hash"
  same "$T/hash" tests/golden/tiny.sha256
}
# golden FILE GOLDEN: the tiny scene's FILE is tests/golden/GOLDEN
golden() {
  t1=$(fixture_tiny)
  same "$t1/$1" "tests/golden/$2"
}
# (docs/simulator.md, the outputs: stats.json)
golden_stats_fields() {
  t1=$(fixture_tiny)
  for k in '"scene"' '"surfaces"' '"totals"' '"cracks"' '"segments"' '"segments_after_merge"' \
    '"grid_cells"' '"polygons"' '"sim_seconds"' '"peak_rss_mb"'; do
    has -F "$t1/stats.json" "$k"
  done
}
golden_mask_kind() {
  t1=$(fixture_tiny)
  oiiotool --info -v "$t1/tiny_a_mask.png" >"$T/mask.info"
  has -E "$T/mask.info" '96 x +64, 1 channel, uint16'
}
check "the tiny scene runs" golden_runs
check "same scene and seed: byte-identical outputs" golden_identical
check "another seed: another network" golden_another_seed
check "the hash of the tiny scene's outputs is the recorded one" golden_hash
check "golden tiny.inc" golden tiny.inc tiny.inc
check "golden tiny_curls.inc" golden tiny_curls.inc tiny_curls.inc
check "golden cracks.json" golden cracks.json tiny_cracks.json
check "stats.json has the fields docs/simulator.md lists" golden_stats_fields
check "masks are 16-bit grey of the scene's size" golden_mask_kind
