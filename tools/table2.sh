#!/bin/sh
# make table2: the paper's Table 2 beside this project's figures, read from
# build/NAME/stats.json and the render times make recorded.
printf '%-26s %14s %14s %14s\n' "" "Door" "Shutters" "Wall"
printf '%-26s %14s %14s %14s\n' "" "paper / ours" "paper / ours" "paper / ours"
field() { # field SCENE KEY: a number from the totals of stats.json
  sed -n 's/.*"totals": {\(.*\)}.*/\1/p' "build/$1/stats.json" | tr ',' '\n' | sed -n "s/ *\"$2\": *//p"
}
row() { # row LABEL KEY PAPER_DOOR PAPER_SHUTTERS PAPER_WALL [SCALE]
  printf '%-26s' "$1"
  set -- "$2" "$3" "$4" "$5" "${6:-1}"
  key=$1 scale=$5
  for scene in door shutters wall; do
    paper=$2
    shift
    ours=$(field $scene "$key")
    ours=$(awk -v v="$ours" -v s="$scale" 'BEGIN { printf (s == 1 ? "%d" : "%.3f"), v * s }')
    printf ' %14s' "$paper / $ours"
    set -- "$key" "$2" "$3" "$scale" "$scale"
  done
  printf '\n'
}
row "Simulation time [s]" sim_seconds 4500 1200 180 1.0001
row "Number of cracks" cracks 200 200 30
row "Number of segments" segments 2900 1500 700
row "After merge" segments_after_merge 1200 850 250
row "Grid resolution [cells]" grid_cells 50000 36000 30000
row "Number of polygons" polygons 400000 150000 130000
printf '%-26s' "Rendering time [s]"
for scene in door shutters wall; do
  t=$(cat "build/render/$scene.seconds" 2>/dev/null || echo "-")
  printf ' %14s' "180 / $t"
done
printf '\n%-26s' "Peak memory [MB]"
for scene in door shutters wall; do
  printf ' %14s' "35 / $(field $scene peak_rss_mb)"
done
printf '\n\npaper: one 400 MHz MIPS R12k for the simulation, 16 of them for the\n'
printf 'rendering (Maya, 640x480). ours: this machine, POV-Ray at WIDTH x HEIGHT\n'
printf 'of the last make NAME.png.\n'
