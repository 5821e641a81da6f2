# ---- the paper's Table 2: the figures within x 2 of its counts ----

# table2 SCENE CRACKS SEGMENTS AFTER_MERGE POLYGONS (the paper's)
table2() {
  dir=$(fixture_scene "$1")
  awk -v c="$2" -v s="$3" -v m="$4" -v p="$5" '
    function near(ours, paper) { return ours >= paper / 2 && ours <= paper * 2 }
    function num(key) { match(t, "\"" key "\": [0-9]+"); return substr(t, RSTART + length(key) + 4, RLENGTH - length(key) - 4) + 0 }
    /"totals"/ { t = $0 }
    END { printf "cracks %d, segments %d, after merge %d, polygons %d\n", num("cracks"), num("segments"), num("segments_after_merge"), num("polygons")
          exit !(near(num("cracks"), c) && near(num("segments"), s) && near(num("segments_after_merge"), m) && near(num("polygons"), p)) }' \
    "$dir/stats.json"
}
check "Table 2: the door within x 2 of the paper's cracks, segments, segments after merge and polygons" table2 door 200 2900 1200 400000
check "Table 2: the shutters within x 2 of the paper's" table2 shutters 200 1500 850 150000
check "Table 2: the wall within x 2 of the paper's" table2 wall 30 700 250 130000

# Figure 9: each slat peels its own way. The peeled share of each mask row
# (the slat's height, top to bottom) for the 40 slats; the mean correlation
# of two slats' profiles. With gravity's weakening alone placing the
# weakest line (no noise in the strength), every slat peeled in one strip
# at the same height: 0.55. The slats still peel (a share of their paint).
shutters_slats_differ() {
  dir=$(fixture_scene shutters)
  for m in "$dir"/shutters_[lr][0-9][0-9]_mask.png; do
    oiiotool "$m" --resize:filter=box 1x74 -d float -o "$T/row.tif"
    oiiotool --dumpdata "$T/row.tif" | awk '/Pixel/ { printf "%s ", 1 - $NF } END { print "" }'
  done >"$T/rows.txt"
  awk '{ n = NR; for (r = 1; r <= NF; r++) { b[n, r] = $r; s[n] += $r } w = NF }
    END {
      for (i = 1; i <= n; i++) { m[i] = s[i] / w; v[i] = 0; for (r = 1; r <= w; r++) v[i] += (b[i, r] - m[i]) ^ 2; area += m[i] }
      for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) {
        if (v[i] == 0 || v[j] == 0) continue
        c = 0; for (r = 1; r <= w; r++) c += (b[i, r] - m[i]) * (b[j, r] - m[j])
        sum += c / sqrt(v[i] * v[j]); pairs++ }
      printf "%d slats, peeled %.3f of their paint; row profiles correlate %.3f on average (%d pairs)\n", n, area / n, sum / pairs, pairs
      exit !(n == 40 && area / n > 0.03 && sum / pairs < 0.4) }' "$T/rows.txt" >&3
}
check "Figure 9: the shutters' slats peel each at its own height (their peeled rows correlate little), and still peel" shutters_slats_differ
# ... and not only the lower slats: the upper half of each leaf (slats
# 11 to 20) peels too, less than the lower (the strength texture's top
# 1.1, its noise 0.35; at 1.2 and 0.15 the upper slats lost 0.007 of their
# paint, the lower 0.091: the peeling all on the lowest eight slats)
shutters_upper_slats_peel() {
  dir=$(fixture_scene shutters)
  for m in "$dir"/shutters_[lr][0-9][0-9]_mask.png; do
    oiiotool "$m" --resize:filter=box 1x1 -d float -o "$T/mean.tif"
    oiiotool --dumpdata "$T/mean.tif" | awk '/Pixel/ { print 1 - $NF }'
  done >"$T/means.txt"
  awk '{ k = (NR - 1) % 20; if (k >= 10) { u += $1; nu++ } else { l += $1; nl++ } }
    END { printf "the lower slats peeled %.3f of their paint, the upper %.3f\n", l / nl, u / nu
          exit !(nl == 20 && nu == 20 && u / nu > 0.02 && u / nu < l / nl) }' "$T/means.txt" >&3
}
check "Figure 9: the shutters' upper slats peel too, less than the lower" shutters_upper_slats_peel
