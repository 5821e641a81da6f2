# ---- defaults: a scene of a name and a size is lightly cracked paint ----

# defaults_light_cracks WIDTH HEIGHT: a surface of nothing but its size
# cracks lightly: its cracks follow its area (sim.crack_density, 120 a
# square metre: the count rounded), 0 < detached <= 5 %,
# <= 100 k triangles, simulated in under 5 s (0.3 s on 2 x 1.5 m)
defaults_light_cracks() {
  dir=$T/plain-$1x$2
  mkdir -p "$dir"
  printf 'surfaces = ({ name = "a"; width = %s; height = %s; });\n' "$1" "$2" >"$dir/plain.scene"
  simulate "$dir/out" "$dir/plain.scene"
  awk -v want="$(awk -v w="$1" -v h="$2" 'BEGIN { print int(120 * w * h + 0.5) }')" '
    /"surfaces"/ { s = 1 } s && /"name": "a"/ {
      match($0, /"cracks": [0-9]+/); c = substr($0, RSTART + 10, RLENGTH - 10) + 0
      match($0, /"grid_cells": [0-9]+/); g = substr($0, RSTART + 14, RLENGTH - 14) + 0
      match($0, /"polygons": [0-9]+/); p = substr($0, RSTART + 12, RLENGTH - 12) + 0
      match($0, /"detached_share": [0-9.]+/); d = substr($0, RSTART + 18, RLENGTH - 18) + 0
      match($0, /"sim_seconds": [0-9.]+/); t = substr($0, RSTART + 15, RLENGTH - 15) + 0
      ok = c == want && g > 0 && d <= 0.05 && d > 0 && p <= 100000 && t < 5
      printf "cracks %d, detached %.1f %%, triangles %d, %.2f s\n", c, 100 * d, p, t }
    END { exit !ok }' "$dir/out/stats.json"
}
defaults_printed() {
  "$PEEL" scenes/plain.scene --print-scene >"$T/plain.txt"
  grep -A1 'strength_break = { value = 0.8;' "$T/plain.txt" >"$T/plain.next"
  has "$T/plain.next" 'noise = { scale = 0.15; octaves = 4; amplitude = 0.2;'
  has "$T/plain.txt" 'relax_dist = { value = 0.04;'
  has "$T/plain.txt" 'adhesion = { value = 0.95;'
  has "$T/plain.txt" 'max_cracks = 0;'
  has "$T/plain.txt" 'crack_density = 120.0;'
  has "$T/plain.txt" 'amplitude = 0.0015;'
  has "$T/plain.txt" 'fine = 0.006;'
  has "$T/plain.txt" 'chips = 1.0;'
}
for size in "0.6 0.4" "1.0 0.75" "2.0 1.5" "0.2 0.3"; do
  set -- $size
  check "defaults: a $1 x $2 surface of nothing but its size cracks lightly (120 cracks a square metre, <= 5 % detached, <= 100 k triangles, under 5 s)" \
    defaults_light_cracks "$1" "$2"
done
check "defaults: --print-scene shows the default strength's noise, the relaxation, the adhesion, the crack density and the rough paths with chips" defaults_printed
