# ---- a failed run leaves earlier outputs as they were ----

runs_failing_changes_nothing() {
  tiny=$(fixture_tiny)
  cp -r "$tiny" "$T/t1"
  cp -r "$T/t1" "$T/keep"
  exits 1 "$PEEL" tests/scenes/tiny.scene --out "$T/t1" --set paint.relax_dist=-1 2>/dev/null
  diff -r "$T/t1" "$T/keep" >&3
  if ls -a "$T/t1" | grep tmp >&3; then fail "temporaries left (above)"; fi
}
runs_set_one_surface() {
  simulate "$T/t4" tests/scenes/tiny.scene --set b:sim.max_cracks=1
  has "$T/t4/stats.json" '"name": "a", "cracks": 6'
  has "$T/t4/stats.json" '"name": "b", "cracks": 1'
}
runs_debug_pictures() {
  simulate "$T/t5" tests/scenes/tiny.scene --debug
  for k in ratio deformation shear detached; do
    nonempty "$T/t5/tiny_a_$k.png"
  done
}
check "a failing run (--set out of range) exits 1 and changes nothing" runs_failing_changes_nothing
check "--set on one surface changes only that surface" runs_set_one_surface
check "--debug writes the field pictures" runs_debug_pictures

# ---- interrupted and concurrent runs ----

# runs_interrupted SIGNAL: a long run stopped by SIGNAL a second in
runs_interrupted() {
  cat >"$T/slow.scene" <<'SCENE'
name = "slow";
surfaces = ({ name = "s"; width = 12.0; height = 12.0; cell_size = 0.01; seed = 1;
  paint = { adhesion = 2.0; }; sim = { max_cracks = 100000; }; mask = { width = 64; }; });
SCENE
  d=$T/int-$1
  mkdir -p "$d"
  echo "earlier output" >"$d/slow.inc"
  cp "$d/slow.inc" "$d.keep"
  "$PEEL" "$T/slow.scene" --out "$d" --quiet 2>"$d.err" &
  pid=$!
  sleep 1
  kill -s "$1" "$pid"
  rc=0
  wait "$pid" || rc=$?
  [ "$rc" -eq 1 ] || fail "exit $rc, not 1"
  has "$d.err" interrupted
  same "$d/slow.inc" "$d.keep"
  [ "$(ls -A "$d" | wc -l)" -eq 1 ] || fail "more than slow.inc in $d: $(ls -A "$d")"
}
runs_two_at_once() {
  simulate "$T/seq-alloc" tests/scenes/alloc.scene
  simulate "$T/par-tiny" tests/scenes/tiny.scene &
  p1=$!
  simulate "$T/par-alloc" tests/scenes/alloc.scene &
  p2=$!
  wait "$p1"
  wait "$p2"
  tiny=$(fixture_tiny)
  same_files "$tiny" "$T/par-tiny" tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png
  same_files "$T/seq-alloc" "$T/par-alloc" alloc.inc cracks.json alloc_b_mask.png
}
runs_one_thread() {
  simulate "$T/one" tests/scenes/tiny.scene --threads 1
  tiny=$(fixture_tiny)
  same_files "$T/one" "$tiny" tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png tiny_b_mask.png
}
runs_valgrind() {
  need valgrind "tools/deps.sh installs it"
  valgrind --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite \
    "$PEEL" tests/scenes/alloc.scene --out "$T/vg" --quiet --threads 1 >"$T/vg.log" 2>&1
  has "$T/vg.log" 'ERROR SUMMARY: 0 errors'
}
for sig in INT TERM; do
  check "SIG$sig: exit 1, 'interrupted', earlier output intact, no temporary file" runs_interrupted "$sig"
done
check "two simulations at once into two folders do not interfere" runs_two_at_once
check "one thread or two: the same outputs" runs_one_thread
if [ "$B" = build ]; then
  check "valgrind memcheck: no errors, no leaks of peel's own" runs_valgrind
else
  skip "valgrind memcheck: no errors, no leaks of peel's own" "not under $B (only the plain build)"
fi
