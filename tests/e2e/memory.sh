# ---- memory: --max-memory bounds the whole run (plus 120 MB: the curls' and
# reports' text budget of 64 MB, the program and its libraries, 2 KB a surface) ----

# many_surfaces FILE N DEFAULTS: a scene of N surfaces s0 ... that differ in their seed
many_surfaces() {
  {
    echo "defaults = { $3 };"
    echo 'surfaces = ('
    i=0
    while [ "$i" -lt "$2" ]; do
      [ "$i" -eq 0 ] || echo ','
      echo "{ name = \"s$i\"; seed = $i; }"
      i=$((i + 1))
    done
    echo ');'
  } >"$1"
}
# within_100 SCENE OUT: a run with --max-memory 100 whose peak stays below
# 100 MB plus the documented 120 (not measured under AddressSanitizer,
# whose shadow memory and quarantine multiply the peak)
within_100() {
  simulate "$2" "$1" --max-memory 100
  [ -n "$sanitized" ] && return 0
  peak=$(awk -F'"peak_rss_mb": ' 'NF > 1 { split($2, a, "}"); print a[1] + 0; exit }' "$2/stats.json")
  num "$peak" '<' $((100 + 120))
}
# the scene of 50 surfaces sharing one 2048 x 2048 texture, in $T/mem
shared_texture_scene() {
  mkdir -p "$T/mem"
  need oiiotool
  [ -f "$T/mem/big.png" ] || oiiotool --pattern noise:type=uniform 2048x2048 1 -d uint16 -o "$T/mem/big.png"
  many_surfaces "$T/mem/shared.scene" 50 'width = 0.3; height = 0.3; cell_size = 0.01; mask = { width = 64; };
    paint = { strength_break = { value = 0.8; texture = { file = "big.png"; min = 0.6; max = 1.2; }; }; };'
}
memory_shared_texture() {
  shared_texture_scene
  within_100 "$T/mem/shared.scene" "$T/mem/o1"
}
memory_refused_before() {
  shared_texture_scene
  exits 1 "$PEEL" "$T/mem/shared.scene" --out "$T/mem/o2" --quiet --max-memory 10 2>"$T/err"
  has "$T/err" 'big.png: cannot decode PNG: 2048 x 2048 pixels, 1 channel(s), would take 16 MB as floats; the run has 10 MB left for it (--max-memory)'
  absent "$T/mem/o2"
  exits 1 "$PEEL" "$T/mem/shared.scene" --out "$T/mem/o2" --quiet --max-memory 16.01 --threads 1 2>"$T/err"
  has "$T/err" 'the run would need 16 MB (textures 16 MB'
  absent "$T/mem/o2"
}
memory_many_surfaces() {
  mkdir -p "$T/mem3"
  many_surfaces "$T/mem3/many.scene" 3000 'width = 0.1; height = 0.1; cell_size = 0.01; mask = { width = 16; }; sim = { max_cracks = 60; };
    paint = { adhesion = 0.6; strength_break = { value = 0.8; noise = { scale = 0.05; }; }; };'
  within_100 "$T/mem3/many.scene" "$T/mem3/o3"
  num "$(stat -c %s "$T/mem3/o3/many_curls.inc")" '>' 100000000
  rm -rf "$T/mem3"
}
check "50 surfaces sharing one 2048 x 2048 texture load it once: within --max-memory 100" memory_shared_texture
check "--max-memory below the run's textures is refused before the run" memory_refused_before
check "3000 small surfaces (170 MB of curl text) stay within --max-memory 100" memory_many_surfaces

# ---- heavy curls: Ctrl-C is heard while they are built, and their text has a bound ----

heavy_scene() {
  printf 'surfaces = ({ name = "big"; width = 1.0; height = 1.0; cell_size = 0.005;\n  paint = { adhesion = 0.3; }; curl = { max_poly = 0.0002; }; mask = { width = 64; }; });\n' >"$T/heavy.scene"
}
memory_max_output() {
  heavy_scene
  exits 1 "$PEEL" "$T/heavy.scene" --out "$T/hv1" --quiet --max-output 1 2>"$T/err"
  has "$T/err" 'the curls need more than 1 MB of disk (--max-output)'
  absent "$T/hv1"
  exits 2 "$PEEL" "$T/heavy.scene" --max-output 0 2>/dev/null
}
# the simulation of this scene takes well under a second; its curls, a minute
# (AddressSanitizer slows the curls several times over: five seconds there)
memory_ctrl_c_in_curls() {
  heavy_scene
  "$PEEL" "$T/heavy.scene" --out "$T/hv2" --quiet 2>"$T/hv2.err" &
  pid=$!
  sleep 2
  t0=$(date +%s%N)
  kill -INT "$pid"
  rc=0
  wait "$pid" || rc=$?
  t1=$(date +%s%N)
  [ "$rc" -eq 1 ] || fail "exit $rc, not 1"
  has "$T/hv2.err" 'interrupted'
  limit=2000
  [ -z "$sanitized" ] || limit=5000
  say "exited $(((t1 - t0) / 1000000)) ms after SIGINT"
  num $(((t1 - t0) / 1000000)) '<' "$limit"
  absent "$T/hv2"
}
check "--max-output: curls that would need more disk stop the run first, leaving nothing" memory_max_output
check "Ctrl-C while a heavy surface's curls are built: exit 1 within two seconds, nothing left" memory_ctrl_c_in_curls

# ---- many surfaces with large curls: one scratch file a run, whatever the open-file limit ----

memory_open_files() {
  {
    echo 'name = "many"; surfaces = ('
    for i in 1 2 3 4 5 6 7 8 9 10 11 12; do
      [ "$i" -eq 1 ] || echo ','
      echo "{ name = \"s$i\"; width = 1.5; height = 1.5; cell_size = 0.01; seed = $i;
      paint = { strength_break = { value = 0.8; noise = { scale = 0.2; amplitude = 0.2; }; };
                relax_dist = 0.05; adhesion = 0.78; }; sim = { max_cracks = 100; }; mask = { width = 64; }; }"
    done
    echo ');'
  } >"$T/many.scene"
  ulimit -Sn 30
  "$PEEL" "$T/many.scene" --out "$T/many" --quiet
  count_is 12 "$T/many/many_curls.inc" 'mesh2 {'
  if ls -A "$T/many" | grep tmp >&3; then fail "temporaries left"; fi
}
check "12 surfaces whose curls spill past the memory budget run under a soft limit of 30 open files" memory_open_files

# ---- meshes and textures count against --max-memory before they are held ----

# grid_obj FILE N: an OBJ of N x N quads over the unit square
grid_obj() {
  awk -v n="$2" 'BEGIN {
    for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) printf "v %g %g 0\n", i / n, j / n
    for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) printf "vt %g %g\n", i / n, j / n
    for (j = 0; j < n; j++) for (i = 0; i < n; i++) {
      a = j * (n + 1) + i + 1; c = a + n + 1
      printf "f %d/%d %d/%d %d/%d %d/%d\n", a, a, a + 1, a + 1, c + 1, c + 1, c, c
    } }' >"$1"
}
memory_mesh_bounded() {
  mkdir -p "$T/mesh"
  grid_obj "$T/mesh/grid.obj" 400
  printf 'surfaces = ({ cells = 40; shape = { type = "mesh"; file = "grid.obj"; }; });\n' >"$T/mesh/grid.scene"
  "$PEEL" "$T/mesh/grid.scene" --check
  exits 1 "$PEEL" "$T/mesh/grid.scene" --check --max-memory 20 2>"$T/err"
  one_line "$T/err"
  has "$T/err" "grid.obj:[0-9]*: the mesh needs more than 20 MB to read .* above the 20 MB the run has left for it (--max-memory)"
  exits 1 "$PEEL" "$T/mesh/grid.scene" --out "$T/mesh/o" --max-memory 20 2>/dev/null
  absent "$T/mesh/o"
}
memory_mesh_long_line() {
  mkdir -p "$T/mesh"
  { echo 'v 0 0 0'; head -c 2000000 /dev/zero | tr '\0' '#'; echo; } >"$T/mesh/long.obj"
  printf 'surfaces = ({ cells = 40; shape = { type = "mesh"; file = "long.obj"; }; });\n' >"$T/mesh/long.scene"
  exits 1 "$PEEL" "$T/mesh/long.scene" --check 2>"$T/err"
  has "$T/err" "long.obj:2: a line longer than 1048576 bytes"
}
# 300 surfaces on one OBJ read it once: as quick as one (the old reading
# took each its own copy, 5 s and 120 MB for the vase)
memory_shared_mesh() {
  mkdir -p "$T/mesh"
  cp scenes/vase.obj "$T/mesh/"
  awk 'BEGIN { printf "surfaces = ("; for (i = 0; i < 300; i++) printf "%s{ name = \"s%d\"; cells = 40; shape = { type = \"mesh\"; file = \"vase.obj\"; }; }", i ? "," : "", i; print ");" }' \
    >"$T/mesh/many.scene"
  start=$(date +%s)
  "$PEEL" "$T/mesh/many.scene" --check --max-memory 20
  num $(($(date +%s) - start)) '<' 3
}
# a texture's size is read from its header and checked against what the
# run has left before it is decoded (12000 x 12000 grey: 549 MB as floats)
memory_texture_header() {
  need oiiotool
  mkdir -p "$T/tex"
  for f in big.tif big.png; do
    [ -f "$T/tex/$f" ] || oiiotool --pattern constant:color=0.5 12000x12000 1 -d uint8 --compression zip -o "$T/tex/$f"
    printf 'surfaces = ({ width = 0.3; height = 0.2; cell_size = 0.01; paint = { stress = { texture = { file = "%s"; }; }; }; });\n' \
      "$f" >"$T/tex/t.scene"
    exits 1 "$PEEL" "$T/tex/t.scene" --check --max-memory 100 2>"$T/err"
    has "$T/err" "$f: cannot .*12000 x 12000 pixels, 1 channel(s), would take 549 MB as floats; the run has 100 MB left for it (--max-memory)"
  done
}
check "a mesh over --max-memory is refused while it is read (FILE:LINE), nothing written" memory_mesh_bounded
check "an OBJ line over 1 MB is refused with its FILE:LINE, not read whole" memory_mesh_long_line
check "300 surfaces on one OBJ read it once" memory_shared_mesh
check "a texture over what --max-memory leaves is refused from its header, before it is decoded (PNG and TIFF)" memory_texture_header
