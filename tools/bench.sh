#!/bin/sh
# make bench: the performance benchmark. Each case runs RUNS times (default
# 5) after a warm-up; the table gives median, min and max; build/bench.json
# holds the same, with the machine. A benchmark, not a test: nothing here
# passes or fails, but each line says how far it is from its target.
set -u
B=${B:-build}
RUNS=${RUNS:-5}
SCALE_MAX=${SCALE_MAX:-12800000}
W=build/bench
mkdir -p "$W"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
cores=$(nproc)
json="$W/cases.jsonl"
: > "$json"

now() { date +%s.%N; }
# stats "v1 v2 ..." -> "median min max"
stats() { echo "$1" | tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {printf "%.4f %.4f %.4f", a[int((NR+1)/2)], a[1], a[NR]}'; }
# field FILE KEY: a number from the totals of a stats.json
field() { sed -n 's/.*"totals": {\(.*\)}.*/\1/p' "$1" | tr ',' '\n' | sed -n "s/ *\"$2\": *//p"; }
# the first surface's value of a field of stats.json
surface_field() { grep -o "\"$2\": [0-9.]*" "$1" | head -1 | cut -d' ' -f2; }
row() { # row NAME "median min max" TARGET_TEXT [extra]
  set -- "$1" $2 "$3" "${4:-}"
  printf '%-34s %9s %9s %9s  %s\n' "$1" "$2" "$3" "$4" "$5 $6"
  printf '{"case": "%s", "median": %s, "min": %s, "max": %s, "target": "%s", "extra": "%s"}\n' "$1" "$2" "$3" "$4" "$5" "$6" >> "$json"
}
# times RUNS+1 runs of a command, the first not counted; prints the walls
wall_times() {
  t=""
  i=0
  while [ $i -le "$RUNS" ]; do
    s=$(now)
    "$@" >/dev/null 2>&1
    e=$(now)
    [ $i -gt 0 ] && t="$t $(echo "$e $s" | awk '{printf "%.4f", $1 - $2}')"
    i=$((i + 1))
  done
  echo "$t"
}
verdict() { # verdict VALUE LIMIT -> "met" or "missed by x%"
  awk -v v="$1" -v l="$2" 'BEGIN { if (v <= l) print "met"; else printf "MISSED by %.0f%%\n", (v / l - 1) * 100 }'
}

echo "peel benchmark on $cpu, $cores cores; $RUNS runs after a warm-up"
printf '%-34s %9s %9s %9s  %s\n' "case" "median" "min" "max" "target"

# ---- the figure scenes as shipped ----
for s in door shutters wall; do
  sims=""
  i=0
  while [ $i -le "$RUNS" ]; do
    "$B/peel" "scenes/$s.scene" --out "$W/$s" --quiet
    [ $i -gt 0 ] && sims="$sims $(field "$W/$s/stats.json" sim_seconds)"
    i=$((i + 1))
  done
  st=$(stats "$sims")
  state=$(field "$W/$s/stats.json" sim_state_mb)
  lim="state $state MB"; [ $s = door ] && lim="<= 0.050 s: $(verdict "${st%% *}" 0.05); state $state MB (<= 35: $(verdict "$state" 35))"
  row "$s: simulation" "$st" "$lim"
  st=$(stats "$(wall_times "$B/peel" "scenes/$s.scene" --out "$W/$s" --quiet)")
  rss=$(field "$W/$s/stats.json" peak_rss_mb)
  lim=""; [ $s = door ] && lim="<= 1 s: $(verdict "${st%% *}" 1.0); peak $rss MB (<= 100: $(verdict "$rss" 100))"
  row "$s: whole build/peel run" "$st" "$lim"
done

# ---- shapes against a plane of as many cells (issue 13: <= 1.5x) ----
sim_median() { # sim_median SCENE OUT: the median simulation time, one thread
  sims=""
  i=0
  while [ $i -le "$RUNS" ]; do
    "$B/peel" "$1" --out "$2" --quiet --threads 1
    [ $i -gt 0 ] && sims="$sims $(field "$2/stats.json" sim_seconds)"
    i=$((i + 1))
  done
  stats "$sims"
}
shape_row() { # shape_row NAME SHAPE_OUT PLANE_OUT SHAPE_STATS PLANE_STATS
  ratio=$(awk -v a="${4%% *}" -v b="${5%% *}" 'BEGIN { printf "%.2f", a / b }')
  # the two networks differ (no side borders round the pipe, a chart's own
  # borders): the work too
  work=$(awk -v a="$(surface_field "$2/stats.json" relax_updates)" -v b="$(surface_field "$3/stats.json" relax_updates)" 'BEGIN { printf "%.2f", a / b }')
  row "$1: simulation" "$4" "plane of as many cells: ${5%% *} s; ratio $ratio (<= 1.5: $(verdict "$ratio" 1.5)); relaxation work x$work"
}
sed 's/  shape = { type = "cylinder"; radius = 0.05; height = 0.8; };/  width = 0.3141592653589793; height = 0.8;/' \
  scenes/pipe.scene > "$W/pipeplane.scene"
shape_row "pipe (cylinder)" "$W/pipe" "$W/pipeplane" "$(sim_median scenes/pipe.scene "$W/pipe")" \
  "$(sim_median "$W/pipeplane.scene" "$W/pipeplane")"
# the vase: its chart's size, from its cracks.json
"$B/peel" scenes/vase.scene --out "$W/vase" --quiet
vw=$(grep -o '"width": [0-9.]*' "$W/vase/cracks.json" | head -1 | cut -d' ' -f2)
vh=$(grep -o '"height": [0-9.]*' "$W/vase/cracks.json" | head -1 | cut -d' ' -f2)
sed "s/  shape = { type = \"mesh\"; file = \"vase.obj\"; };/  width = $vw; height = $vh;/" scenes/vase.scene > "$W/vaseplane.scene"
shape_row "vase (mesh)" "$W/vase" "$W/vaseplane" "$(sim_median scenes/vase.scene "$W/vase")" \
  "$(sim_median "$W/vaseplane.scene" "$W/vaseplane")"
# the ball: a square of the sphere's area (its chart's box is twice that,
# half of it off the chart)
side=$(awk 'BEGIN { printf "%.9f", sqrt(4 * 3.14159265358979 * 0.15 * 0.15) }')
sed "s/  shape = { type = \"sphere\"; radius = 0.15; };/  width = $side; height = $side;/" scenes/ball.scene > "$W/ballplane.scene"
shape_row "ball (sphere)" "$W/ball" "$W/ballplane" "$(sim_median scenes/ball.scene "$W/ball")" \
  "$(sim_median "$W/ballplane.scene" "$W/ballplane")"

# ---- scaling: one isotropic scene, 50 k to 12.8 M cells ----
# The paint peels (adhesion 0.85, as in the writers' mask scene: a third of
# the cells end detached), so every stage runs: simulation, adhesion widths,
# merging, curls, mask. The micro-polygons are 3 cells long (curl.max_poly
# 0.03; the default is 0.75 cell), or the 12.8 M case would write a 6 GB
# .inc no renderer could load; the curls are streamed to disk either way.
prev=""
cells=50000
while [ "$cells" -le "$SCALE_MAX" ]; do
  side=$(awk -v c="$cells" 'BEGIN { printf "%d", sqrt(c) + 0.5 }')
  cracks=$((cells / 250))
  cat > "$W/scale.scene" <<EOS
name = "scale";
surfaces = ({ name = "s"; width = $(awk -v s="$side" 'BEGIN { printf "%.2f", s * 0.01 }');
  height = $(awk -v s="$side" 'BEGIN { printf "%.2f", s * 0.01 }'); cell_size = 0.01; seed = 7;
  paint = { stress = 1.0; strength_break = { value = 0.8; noise = { scale = 0.2; amplitude = 0.2; }; };
            relax_dist = 0.05; adhesion = 0.78; };
  sim = { max_cracks = $cracks; }; mask = { width = 1024; }; curl = { max_poly = 0.03; }; });
EOS
  n=$RUNS
  sims=""
  walls=""
  i=0
  while [ $i -le "$n" ]; do
    s0=$(now)
    "$B/peel" "$W/scale.scene" --out "$W/scale" --quiet
    s1=$(now)
    [ $i -gt 0 ] && sims="$sims $(field "$W/scale/stats.json" sim_seconds)" &&
      walls="$walls $(echo "$s1 $s0" | awk '{printf "%.4f", $1 - $2}')"
    i=$((i + 1))
  done
  whole=$(stats "$walls")
  inc_mb=$(du -cm "$W/scale/scale.inc" "$W/scale/scale_curls.inc" | tail -1 | cut -f1)
  st=$(stats "$sims")
  med=${st%% *}
  f="$W/scale/stats.json"
  rss=$(field "$f" peak_rss_mb)
  upd=$(sed -n 's/.*"relax_updates": \([0-9]*\).*/\1/p' "$f" | head -1)
  ups=$(awk -v u="$upd" -v t="$med" 'BEGIN { printf "%.1f", (t > 0 ? u / t / 1e6 : 0) }')
  bpc=$(awk -v r="$rss" -v c="$cells" 'BEGIN { printf "%.0f", r * 1048576 / c }')
  growth=""
  [ -n "$prev" ] && growth="x$(awk -v a="$med" -v b="$prev" 'BEGIN { printf "%.2f", a / b }') for x4 cells (<= 5: $(verdict "$(awk -v a="$med" -v b="$prev" 'BEGIN { printf "%.4f", a / b }')" 5))"
  lim="$growth"
  [ "$cells" -ge 12800000 ] && lim="$growth; <= 20 s: $(verdict "$med" 20); <= 100 B/cell: $(verdict "$bpc" 100)"
  row "scale $cells cells" "$st" "$lim" "cracks $(field "$f" cracks), segments $(field "$f" segments), detached $(field "$f" detached_cells), peak $rss MB ($bpc B/cell), $ups M cell-updates/s; whole run ${whole%% *} s, $(field "$f" polygons) curl triangles, .inc $inc_mb MB"
  prev=$med
  cells=$((cells * 4))
done

# ---- the writers alone ----
"$B/bench_writers" tests/scenes/bench_mask.scene "$W" "$RUNS" > "$W/writers.txt"
m=$(sed -n 's/^mask_4096 //p' "$W/writers.txt")
row "mask 4096x4096 (render + PNG)" "$m" "<= 1 s: $(verdict "${m%% *}" 1)"
m=$(sed -n 's/^mesh2_400k //p' "$W/writers.txt")
row "mesh2 400 k triangles, written" "$m" "<= 0.5 s: $(verdict "${m%% *}" 0.5)"
cat > "$W/parse.pov" <<'EOP'
#version 3.7;
#include "peel.inc"
#include "bench.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 0.5, -2> look_at <0.5, 0.5, 0> }
object { bench_mesh_Curls pigment { rgb 1 } }
EOP
pt=""
i=0
while [ $i -le "$RUNS" ]; do
  (cd "$W" && povray -D +WT2 +Iparse.pov +Oparse.png +W8 +H8 -A +L../../povray +L. > parse.log 2>&1)
  [ $i -gt 0 ] && pt="$pt $(sed -n 's/.*Parse Time: .*(\([0-9.]*\) seconds).*/\1/p' "$W/parse.log")"
  i=$((i + 1))
done
m=$(stats "$pt")
row "mesh2 400 k triangles, POV parse" "$m" "<= 1.5 s: $(verdict "${m%% *}" 1.5)"

# ---- POV-Ray: the door at the default quality, 640 x 480 ----
make -s door.png WIDTH=640 HEIGHT=480 >/dev/null 2>&1
pp="" tt=""
i=0
while [ $i -le "$RUNS" ]; do
  (cd . && povray -D +WT1 +Ipovray/door.pov +O"$W/door.png" +W640 +H480 +Q9 +A0.05 +AM2 +R3 \
     +Lpovray +Lbuild/door +HIbuild/render/door.settings.inc > "$W/door.log" 2>&1)
  if [ $i -gt 0 ]; then
    pp="$pp $(sed -n 's/.*Parse Time: .*(\([0-9.]*\) seconds).*/\1/p' "$W/door.log")"
    tt="$tt $(sed -n 's/.*Trace Time: .*(\([0-9.]*\) seconds).*/\1/p' "$W/door.log")"
  fi
  i=$((i + 1))
done
row "door.png 640x480: POV parse" "$(stats "$pp")" ""
row "door.png 640x480: POV trace" "$(stats "$tt")" ""
st=$(stats "$(wall_times sh -c 'touch povray/door.pov && make -s door.png')")
row "make door.png (built simulator)" "$st" "<= 30 s: $(verdict "${st%% *}" 30)"

# ---- what a user might pick instead, 4096 x 4096 ----
ours=$(sed -n 's/^mask_4096 //p' "$W/writers.txt")
ours=${ours%% *}
if command -v gmic >/dev/null 2>&1; then
  st=$(stats "$(wall_times gmic 4096,4096,1,1,128 cracks 30,0,1,255 o "$W/gmic.png")")
  row "G'MIC cracks 4096x4096" "$st" "ours / G'MIC = $(awk -v a="$ours" -v b="${st%% *}" 'BEGIN { printf "%.2f", a / b }')"
else
  row "G'MIC cracks 4096x4096" "0 0 0" "not measured: gmic is not installed (apt-get install gmic)"
fi
cat > "$W/crackle.pov" <<'EOP'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0.5, 0.5, -1> look_at <0.5, 0.5, 0> right x up y }
plane { z, 0 pigment { crackle form <1, 0, 0> scale 0.02 color_map { [0 rgb 0] [0.04 rgb 0] [0.06 rgb 1] [1 rgb 1] } }
  finish { ambient 1 diffuse 0 emission 0 } }
EOP
st=$(stats "$(wall_times povray -D +WT2 +I"$W/crackle.pov" +O"$W/crackle.png" +W4096 +H4096 -A)")
row "POV crackle 4096x4096, flat" "$st" "ours / crackle = $(awk -v a="$ours" -v b="${st%% *}" 'BEGIN { printf "%.2f", a / b }')"

# ---- build/bench.json ----
{
  printf '{\n  "machine": {"cpu": "%s", "cores": %s},\n  "runs": %s,\n  "cases": [\n' "$cpu" "$cores" "$RUNS"
  sed '$!s/$/,/' "$json" | sed 's/^/    /'
  printf '  ]\n}\n'
} > build/bench.json
echo "wrote build/bench.json"
