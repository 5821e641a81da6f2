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
