# ---- outputs that are really all-or-nothing ----

# limited_write ARGS...: peel ARGS with files limited to one block (writes fail)
limited_write() (
  trap '' XFSZ
  ulimit -f 1
  exec "$PEEL" "$@"
)
outputs_link_not_followed() {
  mkdir -p "$T/sym"
  echo precious >"$T/victim"
  cd "$T/sym"
  sh "$top/tests/e2e/exec-with-links" "$T/victim" cracks.svg tiny_a_mask.png -- \
    "$PEEL" "$top/tests/scenes/tiny.scene" --out . --quiet 2>/dev/null || true
  has -x "$T/victim" precious
}
outputs_all_or_none() {
  simulate "$T/aon" tests/scenes/tiny.scene
  cp -r "$T/aon" "$T/aon.before"
  rm -f "$T/aon/stats.json"
  mkdir -p "$T/aon/stats.json"
  exits 1 "$PEEL" tests/scenes/tiny.scene --out "$T/aon" --quiet --seed 5 2>"$T/err"
  has "$T/err" 'a folder is in the way'
  same_files "$T/aon" "$T/aon.before" tiny.inc tiny_curls.inc tiny_draft.inc cracks.json cracks.svg tiny_a_mask.png tiny_b_mask.png
  no_temporaries "$T/aon"
}
# the names a .inc declares, one a line
inc_names() { # scene-name file...
  _n=$1
  shift
  grep -ho "#\(declare\|macro\) ${_n}_[A-Za-z0-9_]*" "$@" | awk '{print $2}' | LC_ALL=C sort -u
}
# the curl triangles of a .inc's mesh2 (the head line before each says
# how many: "curls in N triangles")
inc_triangles() {
  awk 'prev ~ /^\/\/ surface .*curls in [0-9]* triangles$/ && /_Curls = mesh2/ {
         split(prev, w, "curls in "); n += w[2] + 0 }
       { prev = $0 } END { print n + 0 }' "$1"
}
outputs_draft_inc() {
  simulate "$T/dft" tests/scenes/tiny.scene
  inc_names tiny "$T/dft/tiny.inc" "$T/dft/tiny_curls.inc" >"$T/dft.names"
  inc_names tiny "$T/dft/tiny_draft.inc" >"$T/dft.draft"
  same "$T/dft.names" "$T/dft.draft"
  has "$T/dft/tiny_draft.inc" '^#ifdef (Peel_No_Curls) #declare tiny_Curls_Loaded = 0;'
  lacks "$T/dft/tiny_draft.inc" '#include'
  full=$(inc_triangles "$T/dft/tiny_curls.inc") draft=$(inc_triangles "$T/dft/tiny_draft.inc")
  num "$draft" '>' 0
  num "$((draft * 4))" '<' "$full"
  # --frames: the output folder's NAME.inc (the last frame's) has it, no frame's folder
  simulate "$T/dff" tests/scenes/tiny.scene --frames 2
  nonempty "$T/dff/tiny_draft.inc"
  if ls "$T/dff/frames/"*/*draft* 2>/dev/null >&3; then fail "a frame's folder has a draft (above)"; fi
  same "$T/dff/tiny_draft.inc" "$T/dft/tiny_draft.inc"
}
outputs_failed_write_named() {
  exits 1 limited_write tests/scenes/tiny.scene --out "$T/fsz" --quiet 2>"$T/err"
  has "$T/err" "^peel: $T/fsz/tiny_a_mask.png: cannot write image"
  lacks "$T/err" '\.tmp-'
}
outputs_failed_run_removes_folders() {
  mkdir -p "$T/mkd"
  exits 1 limited_write tests/scenes/tiny.scene --out "$T/mkd/new/deep" --quiet 2>/dev/null
  [ -d "$T/mkd" ] || fail "$T/mkd is gone"
  absent "$T/mkd/new"
}
outputs_control_characters() {
  printf 'surfaces = ({ name = "a\\nb"; });\n' >"$T/nl.scene"
  exits 1 "$PEEL" "$T/nl.scene" --check 2>"$T/err"
  one_line "$T/err"
  has -F "$T/err" "name 'a\\nb'"
  "$PEEL" tests/scenes/tiny.scene --seed "$(printf '1\n2')" 2>"$T/err2" || true
  one_line "$T/err2"
}
outputs_one_run_a_folder() {
  mkdir -p "$T/locked"
  flock "$T/locked" sleep 3 &
  sleep 0.5
  rc=0
  "$PEEL" tests/scenes/tiny.scene --out "$T/locked" --quiet 2>"$T/err" || rc=$?
  wait
  [ "$rc" -eq 1 ] || fail "the second run: exit $rc, not 1"
  has "$T/err" 'another run is writing into this folder'
  "$PEEL" tests/scenes/tiny.scene --out "$T/locked" --quiet
}
outputs_stale_temporaries() {
  mkdir -p "$T/stale"
  : >"$T/stale/.tmp-999999999-tiny.inc"
  : >"$T/stale/.tmp-999999998-scratch-abc"
  "$PEEL" tests/scenes/tiny.scene --out "$T/stale" --quiet
  no_temporaries "$T/stale"
}
check "a symbolic link planted at a temporary name is not followed" outputs_link_not_followed
check "all outputs or none: a folder in one output's place fails the run and the others stay the old ones" outputs_all_or_none
check "NAME_draft.inc: NAME.inc's names, its curls in it and a quarter of the triangles or fewer; with --frames in the output folder only" outputs_draft_inc
check "a write that fails names the output, never its temporary" outputs_failed_write_named
check "a run that fails removes the output folders it made (and only those)" outputs_failed_run_removes_folders
check "names with control characters are shown escaped, on one line" outputs_control_characters
check "two runs into one folder: the second is refused while the first holds it" outputs_one_run_a_folder
check "temporary files that killed runs left are removed by the next run" outputs_stale_temporaries
