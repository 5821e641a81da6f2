#!/bin/sh
# Every output of every shipped and test scene (--export all), the tiny
# scene's frames and a tile, as one "sha256  file" line each: run it before
# and after a change that must not change outputs, and compare.
#   sh tools/outputs.sh [PEEL] > before.txt   ...   diff before.txt after.txt
# Writes into build/outputs/ (made anew).
set -u
PEEL=${1:-build/peel}
O=build/outputs
rm -rf "$O" && mkdir -p "$O" || exit 1
run() { # name args...
  name=$1; shift
  "$PEEL" "$@" --out "$O/$name" --quiet --export all >"$O/$name.log" 2>&1 || echo "run $name failed: $(tail -1 "$O/$name.log")"
}
for s in scenes/*.scene tests/scenes/*.scene; do
  n=$(basename "$s" .scene)
  case $s in tests/*) n="t_$n" ;; esac
  case $n in t_alloc*|t_bench_mask) continue ;; esac   # allocation and benchmark scenes: large or slow
  run "$n" "$s"
done
run t_tiny_frames tests/scenes/tiny.scene --frames 3
run t_tiny_tile tests/scenes/tiny.scene --set tile=true
run t_tiny_seed tests/scenes/tiny.scene --seed 9
"$PEEL" tests/scenes/tiny.scene --print-scene > "$O/print_tiny.txt" 2>&1
"$PEEL" scenes/door.scene --print-scene > "$O/print_door.txt" 2>&1
# stats.json holds times and memory: its other fields only
find "$O" -type f ! -name '*.log' | sort | while read -r f; do
  case $f in
    */stats.json) printf '%s  %s\n' "$(sed -E 's/"(sim_seconds|peak_rss_mb)": [-0-9.e+]+/"\1"/g' "$f" | sha256sum | cut -c1-64)" "$f" ;;
    *) sha256sum "$f" ;;
  esac
done
