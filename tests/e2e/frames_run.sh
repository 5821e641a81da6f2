# ---- --frames over a whole run: the bound of --max-output, stale frames
# removed by the next run's commit, frames.inc's names rendered ----
# These checks test each step's status themselves (`|| return 1`), so they
# run without set -e (`explicit`); their files are under $F.
F=$T/frames-run
mkdir -p "$F"
explicit() {
  set +e
  "$@"
}
explicit_pov() {
  require povray
  require idiff
  explicit "$@"
}

# every file under a folder with its checksum, to compare a folder before and after
tree_sums() {
  (cd "$1" && find . -type f | LC_ALL=C sort | xargs sha256sum)
}

# ---- --max-output bounds the whole run, every frame's outputs together ----
max_output_whole_run() {
  # one frame of tiny is about 0.6 MB (0.25 MB before the defaults' rough
  # paths, with points a quarter of a cell apart): 100 of them do not fit in 1 MB
  "$PEEL" tests/scenes/tiny.scene --out "$F/mo" --quiet --frames 100 --max-output 1 2>"$F/mo.err"
  test $? -eq 1 || { echo "exit status not 1"; return 1; }
  grep -q 'need more than 1 MB of disk (--max-output), all 100 frames together; stopped before filling it' "$F/mo.err" ||
    { cat "$F/mo.err"; return 1; }
  test "$(wc -l < "$F/mo.err")" -eq 1 || return 1
  test ! -e "$F/mo" || { echo "left:"; ls -AR "$F/mo"; return 1; }
  # the same frames within a bound they fit in
  "$PEEL" tests/scenes/tiny.scene --out "$F/mo" --quiet --frames 3 --max-output 4
}

max_output_keeps_earlier() {
  "$PEEL" tests/scenes/tiny.scene --out "$F/mk" --quiet --frames 3 || return 1
  tree_sums "$F/mk" > "$F/mk.before"
  "$PEEL" tests/scenes/tiny.scene --out "$F/mk" --quiet --frames 20 --seed 4 --max-output 1 2>"$F/mk.err"
  test $? -eq 1 && grep -q 'MB of disk (--max-output), all 20 frames together' "$F/mk.err" || { cat "$F/mk.err"; return 1; }
  tree_sums "$F/mk" > "$F/mk.after"
  cmp "$F/mk.before" "$F/mk.after" || { diff "$F/mk.before" "$F/mk.after" | head; return 1; }
  test -z "$(find "$F/mk" -name '.tmp-*')" || { find "$F/mk" -name '.tmp-*'; return 1; }
}

max_output_without_frames() {
  # without --frames the bound counts every output too: the masks alone
  # of a 2000 x 2000 mask surface are more than 0.05 MB (its curls are 0.2 KB)
  printf 'surfaces = ({ name = "big"; width = 0.2; height = 0.2; cell_size = 0.02; sim = { max_cracks = 1; }; mask = { width = 2000; }; });\n' > "$F/bigmask.scene"
  "$PEEL" "$F/bigmask.scene" --out "$F/bm" --quiet --max-output 0.05 2>"$F/bm.err"
  test $? -eq 1 && grep -q 'the outputs need more than 0.05 MB of disk (--max-output); stopped before filling it' "$F/bm.err" ||
    { cat "$F/bm.err"; return 1; }
  test ! -e "$F/bm" || return 1
  "$PEEL" "$F/bigmask.scene" --out "$F/bm" --quiet --max-output 10
}

# ---- stale frames: a run's commit removes the frames that are not its own ----
fewer_frames() {
  "$PEEL" tests/scenes/tiny.scene --out "$F/ff" --quiet --frames 5 || return 1
  echo mine > "$F/ff/frames/0004/notes.txt"
  echo mine > "$F/ff/frames/notes.txt"
  "$PEEL" tests/scenes/tiny.scene --out "$F/ff" --quiet --frames 3 || return 1
  # frame 5's folder is gone; frame 4's keeps only the user's file
  test ! -e "$F/ff/frames/0005" || { ls -A "$F/ff/frames/0005"; return 1; }
  test "$(ls -A "$F/ff/frames/0004")" = notes.txt || { ls -A "$F/ff/frames/0004"; return 1; }
  test -f "$F/ff/frames/notes.txt" || return 1
  test "$(grep -c '^#case' "$F/ff/frames.inc")" -eq 3 || return 1
  ls "$F/ff/frames/0001" "$F/ff/frames/0002" "$F/ff/frames/0003" > /dev/null || return 1
  # the three frames are those of a fresh run of three
  "$PEEL" tests/scenes/tiny.scene --out "$F/ff3" --quiet --frames 3 || return 1
  rm "$F/ff/frames/0004/notes.txt" "$F/ff/frames/notes.txt" && rmdir "$F/ff/frames/0004" || return 1
  tree_sums "$F/ff" > "$F/ff.sums" && tree_sums "$F/ff3" > "$F/ff3.sums" || return 1
  # stats.json holds times: compare every other file
  grep -v stats.json "$F/ff.sums" > "$F/a" && grep -v stats.json "$F/ff3.sums" > "$F/b" && cmp "$F/a" "$F/b" ||
    { diff "$F/a" "$F/b" | head; return 1; }
}

no_frames_after_frames() {
  "$PEEL" tests/scenes/tiny.scene --out "$F/nf" --quiet --frames 3 || return 1
  echo mine > "$F/nf/frames/0002/notes.txt"
  "$PEEL" tests/scenes/tiny.scene --out "$F/nf" --quiet --seed 3 || return 1
  test ! -e "$F/nf/frames.inc" || { echo "frames.inc kept"; return 1; }
  test ! -e "$F/nf/frames/0001" && test ! -e "$F/nf/frames/0003" || { ls -AR "$F/nf/frames"; return 1; }
  test "$(ls -A "$F/nf/frames")" = 0002 && test "$(ls -A "$F/nf/frames/0002")" = notes.txt || { ls -AR "$F/nf/frames"; return 1; }
  # once the user's file is gone too, nothing of the frames is left
  rm "$F/nf/frames/0002/notes.txt"
  "$PEEL" tests/scenes/tiny.scene --out "$F/nf" --quiet --frames 2 || return 1
  "$PEEL" tests/scenes/tiny.scene --out "$F/nf" --quiet || return 1
  test ! -e "$F/nf/frames" && test ! -e "$F/nf/frames.inc" || { ls -A "$F/nf"; return 1; }
  # and the folder holds what a fresh run writes
  "$PEEL" tests/scenes/tiny.scene --out "$F/nf1" --quiet || return 1
  test "$(ls -A "$F/nf")" = "$(ls -A "$F/nf1")" || { ls -A "$F/nf" "$F/nf1"; return 1; }
}

users_files_stay() {
  # files peel did not write keep their places, whatever they are called
  mkdir -p "$F/uf/frames/0001" "$F/uf/frames/0002/sub" "$F/uf/frames/takes" || return 1
  echo "// my own animation" > "$F/uf/frames.inc"
  echo "// my own" > "$F/uf/frames/0001/scene.inc"
  echo x > "$F/uf/frames/0001/photo.png"
  echo x > "$F/uf/frames/0002/sub/stats.json"
  echo x > "$F/uf/frames/takes/stats.json"
  ln -s /etc/hostname "$F/uf/frames/0002/stats.json"
  "$PEEL" tests/scenes/tiny.scene --out "$F/uf" --quiet || return 1
  test -L "$F/uf/frames/0002/stats.json" && test -f "$F/uf/frames/takes/stats.json" &&
    test -f "$F/uf/frames/0002/sub/stats.json" || { ls -AR "$F/uf"; return 1; }
  test "$(cat "$F/uf/frames.inc")" = "// my own animation" || return 1
  test -f "$F/uf/frames/0001/scene.inc" && test -f "$F/uf/frames/0001/photo.png" || return 1
}

own_frame_leftovers() {
  # in the run's own frame folders, files of peel's naming that are not
  # its outputs (a layer no longer there, another scene's) go too
  "$PEEL" tests/scenes/tiny.scene --out "$F/ol" --quiet --frames 2 || return 1
  cp "$F/ol/frames/0001/tiny_f0001_a_mask.png" "$F/ol/frames/0001/tiny_f0001_a_mask_2.png"
  cp "$F/ol/frames/0001/tiny.inc" "$F/ol/frames/0001/old.inc"
  echo "// mine" > "$F/ol/frames/0001/mine.inc"
  "$PEEL" tests/scenes/tiny.scene --out "$F/ol" --quiet --frames 2 || return 1
  test ! -e "$F/ol/frames/0001/tiny_f0001_a_mask_2.png" && test ! -e "$F/ol/frames/0001/old.inc" &&
    test -f "$F/ol/frames/0001/mine.inc" && test -f "$F/ol/frames/0001/tiny.inc" || { ls -A "$F/ol/frames/0001"; return 1; }
}

failed_run_keeps_stale_frames() {
  # a run that fails removes nothing: the earlier frames stay as they were
  "$PEEL" tests/scenes/tiny.scene --out "$F/fk" --quiet --frames 4 || return 1
  tree_sums "$F/fk" > "$F/fk.before"
  "$PEEL" tests/scenes/tiny.scene --out "$F/fk" --quiet --frames 2 --max-output 0.2 2>/dev/null
  test $? -eq 1 || return 1
  "$PEEL" tests/scenes/tiny.scene --out "$F/fk" --quiet --max-output 0.01 2>/dev/null
  test $? -eq 1 || return 1
  tree_sums "$F/fk" > "$F/fk.after"
  cmp "$F/fk.before" "$F/fk.after" || { diff "$F/fk.before" "$F/fk.after" | head; return 1; }
}

# ---- frames.inc: NAME.inc's names, each surface's too, for the frame ----
# the names NAME.inc (and NAME_curls.inc) of the last frame declare, and
# those frames.inc declares in frame 1's case, one a line
names_of_inc() { # folder scene-name
  grep -ho "#\(declare\|macro\) $2_[A-Za-z0-9_]*" "$1/$2.inc" "$1/$2_curls.inc" | awk '{print $2}' | LC_ALL=C sort -u
}
names_of_frame1() { # folder scene-name
  awk '/^#case \(1\)/ {on = 1} /^#break/ {on = 0} on' "$1/frames.inc" |
    grep -o "#\(declare\|macro\) $2_[A-Za-z0-9_]*" | awk '{print $2}' | LC_ALL=C sort -u
}

frames_inc_names() {
  # a plane, layers, a cylinder, flakes, millimetres, a mesh's chart, a
  # layered cylinder: every name of NAME.inc is declared for frame 1
  for run in tests/scenes/tiny.scene:tiny tests/scenes/layers.scene:layers scenes/pipe.scene:pipe \
             scenes/flakes.scene:flakes tests/scenes/sign_mm.scene:sign tests/scenes/board.scene:board \
             tests/scenes/tube_layers.scene:tubel; do
    scene=${run%%:*} sn=${run#*:} d="$F/nm_$sn"
    "$PEEL" "$scene" --out "$d" --quiet --frames 2 || return 1
    names_of_inc "$d" "$sn" > "$d.want" && names_of_frame1 "$d" "$sn" > "$d.have" || return 1
    test -s "$d.want" || return 1
    missing=$(LC_ALL=C comm -23 "$d.want" "$d.have")
    [ -z "$missing" ] || { echo "$scene: frames.inc does not declare for frame 1: $missing"; return 1; }
  done
  grep -q '#macro tiny_a_Object(PaintT, BaseT, UnderT) tiny_f0001_a_Object(PaintT, BaseT, UnderT) #end' "$F/nm_tiny/frames.inc"
}

# a .pov of the tiny scene through frames.inc: surface a by its own macro
# (tiny_a_Object), or with Use_Index by index (tiny_Object(0, ...))
write_tiny_frames_pov() {
  cat > "$F/tinyf.pov" <<'POV'
#version 3.7;
#include "peel.inc"
#include "frames.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.15, 0.1, -0.35> look_at <0.15, 0.1, 0> }
light_source { <-1, 2, -2> color rgb 1 }
background { rgb 0.2 }
#declare P = texture { pigment { rgb <1, 0.9, 0.8> } }
#declare B = texture { pigment { rgb 0.1 } }
#declare U = texture { pigment { rgb 0.5 } }
#ifdef (Use_Index) object { tiny_Object(0, P, B, U) } #else object { tiny_a_Object(P, B, U) } #end
#if (tiny_a_Width != 0.3 | tiny_a_Height != 0.2 | tiny_b_Width != 0.2) #error "tiny_a_Width, tiny_a_Height or tiny_b_Width is wrong" #end
#if (!tiny_a_HasCurls | !tiny_Curls_Loaded) #error "tiny_a_HasCurls or tiny_Curls_Loaded is wrong" #end
#if (strcmp(tiny_a_Mask, concat("frames/", str(tiny_Frame, -4, 0), "/", tiny_Masks[0])) != 0 &
     strcmp(tiny_a_Mask, tiny_Masks[0]) != 0) #error concat("tiny_a_Mask is not the frame's: ", tiny_a_Mask) #end
POV
}

render_tiny_frame() { # frame name [Declare=...]
  povray -D +I"$F/tinyf.pov" +O"$F/$2.png" +W64 +H48 -A Declare=tiny_Frame="$1" $3 \
    +L"$top/povray" +L"$F/rt" > "$F/$2.log" 2>&1 || { tail -5 "$F/$2.log"; return 1; }
  ! grep -E 'Parse Warning|Possible' "$F/$2.log" || return 1
}

frames_inc_surface_macros_render() {
  "$PEEL" tests/scenes/tiny.scene --out "$F/rt" --quiet --frames 2 || return 1
  write_tiny_frames_pov
  for f in 1 2; do
    render_tiny_frame $f "own$f" && render_tiny_frame $f "index$f" Declare=Use_Index=1 || return 1
    # a surface's own macro draws what the index macro draws, frame by frame
    idiff -fail 0 -warn 0 "$F/own$f.png" "$F/index$f.png" > /dev/null || { echo "frame $f: tiny_a_Object differs"; return 1; }
  done
  # and it is the current frame's: frame 1 (fewer cracks) is not frame 2
  ! idiff -fail 0 -warn 0 "$F/own1.png" "$F/own2.png" > /dev/null || { echo "frames 1 and 2 look the same"; return 1; }
}

# every surface of a scene through its own macros of frames.inc, in frame 1
write_surfaces_pov() { # folder scene-name
  sn=$2
  {
    printf '#version 3.7;\n#include "peel.inc"\n#declare %s_Frame = 1;\n#include "frames.inc"\n' "$sn"
    printf 'global_settings { assumed_gamma 1.0 }\ncamera { location <0, 0.4, -3> look_at <0, 0.3, 0> }\n'
    printf 'light_source { <-1, 2, -2> color rgb 1 }\n'
    printf '#declare P = texture { pigment { rgb 1 } }\n#declare U = texture { pigment { rgb 0.5 } }\n'
    sed -n 's/^\/\/ surface \([A-Za-z0-9_]*\):.*/\1/p' "$1/frames/0001/$sn.inc" | while read -r nm; do
      printf 'object { %s_%s_Object(P, P, U) }\n' "$sn" "$nm"
      printf '#ifdef (%s_%s_Layers) #declare L = array[%s_%s_Layers + 1]\n' "$sn" "$nm" "$sn" "$nm"
      printf '  #for (K, 0, %s_%s_Layers) #declare L[K] = P; #end object { %s_%s_Layered(L, U) } #end\n' "$sn" "$nm" "$sn" "$nm"
      printf '#ifdef (%s_%s_Flakes_Chips) object { %s_%s_Flakes(P, U, P) }\n' "$sn" "$nm" "$sn" "$nm"
      # (where each rests: one a chip)
      printf '  #if (dimension_size(%s_%s_Flakes_Rests, 1) != %s_%s_Flakes_Chips) #error "rests" #end #end\n' "$sn" "$nm" "$sn" "$nm"
    done
  } > "$1.pov"
}

frames_inc_shapes_render() {
  for sn in layers pipe flakes tubel board; do
    d="$F/nm_$sn"
    test -f "$d/frames.inc" || { echo "no $d/frames.inc (the names check makes it)"; return 1; }
    write_surfaces_pov "$d" "$sn"
    grep -q "_Object(P, P, U)" "$d.pov" || return 1
    povray -D +I"$d.pov" +O"$d.png" +W32 +H24 -A +L"$top/povray" +L"$d" > "$d.log" 2>&1 ||
      { echo "$sn:"; grep -B2 -A3 -i error "$d.log" | head -12; return 1; }
    ! grep -E 'Parse Warning|Possible' "$d.log" || { echo "$sn"; return 1; }
  done
}

# ---- peel-film: the installed film of a .pov of one's own ----
film_installed() (
  MAKEFLAGS= make -s -o "$B/peel" -o "$B/peel_oiio.so" install B="$B" PREFIX="$F/pfx" > /dev/null || exit 1
  test -x "$F/pfx/bin/peel-film" && test -f "$F/pfx/share/peel/animate.sh" || exit 1
  "$F/pfx/bin/peel-film" --help | grep -q 'peel-film \[options\] SCENE.pov SIM OUT' || exit 1
  "$F/pfx/bin/peel-film" -h | grep -q -- '-r FPS' || exit 1
  mkdir -p "$F/film" && cd "$F/film" || exit 1
  "$F/pfx/bin/peel" "$top/tests/scenes/tiny.scene" --frames 3 --out sim --quiet || exit 1
  cp "$top/tests/scenes/tiny_film.pov" film.pov || exit 1
  # from a folder of one's own: the installed peel.inc and animate.sh are found from bin/
  "$F/pfx/bin/peel-film" -W 48 -H 36 -q draft film.pov sim strip.png > film.log 2>&1 || { cat film.log; exit 1; }
  oiiotool --info strip.png | grep -q '152 x   36' || { oiiotool --info strip.png; exit 1; }
  "$F/pfx/bin/peel-film" -W 48 -H 36 -q draft film.pov sim strip2.png > /dev/null 2>&1 && cmp strip.png strip2.png || exit 1
  # its three frames are not alike (the paint ages)
  oiiotool strip.png --cut 48x36+0+0 -o f1.png && oiiotool strip.png --cut 48x36+104+0 -o f3.png || exit 1
  ! idiff -fail 0 -warn 0 f1.png f3.png > /dev/null || { echo "frames 1 and 3 are alike"; exit 1; }
  if command -v ffmpeg > /dev/null 2>&1; then
    "$F/pfx/bin/peel-film" -W 48 -H 36 -q draft -r 6 film.pov sim film.gif > /dev/null 2>&1 && test -s film.gif || exit 1
  fi
  test -z "$(ls -A | grep -e '^\.film' -e '^build$')" || { ls -A; exit 1; }
  "$F/pfx/bin/peel-film" film.pov nosim x.png 2> err; test $? -eq 1 && grep -q 'simulate the frames first' err || exit 1
  "$F/pfx/bin/peel-film" -q bogus film.pov sim x.png 2> /dev/null; test $? -eq 2 || exit 1
  "$F/pfx/bin/peel-film" film.pov sim x.avi 2> /dev/null; test $? -eq 2 && test ! -e x.png && test ! -e x.avi || exit 1
  cd "$top" && MAKEFLAGS= make -s uninstall B="$B" PREFIX="$F/pfx" > /dev/null || exit 1
  test ! -e "$F/pfx/bin/peel-film" && test ! -e "$F/pfx/share/peel" || { ls -R "$F/pfx"; exit 1; }
)

check "--max-output bounds the whole run: 100 frames of a tiny scene in 1 MB stop, one message, nothing written" explicit max_output_whole_run
check "--max-output over every frame into an earlier run's folder leaves its outputs byte for byte" explicit max_output_keeps_earlier
check "--max-output without --frames counts every output (the masks too), not only the curls" explicit max_output_without_frames
check "--frames 5 then --frames 3: frames/0004 and 0005 go (a user's files in them stay), the three are a fresh run's" explicit fewer_frames
check "a run without --frames removes an earlier run's frames.inc and frames (a user's files stay)" explicit no_frames_after_frames
check "files peel did not write stay: a frames.inc of one's own, other names, links, subfolders" explicit users_files_stay
check "leftovers of peel's naming in the run's own frame folders go (a layer no longer there, another .inc of peel's)" explicit own_frame_leftovers
check "a run that fails removes no stale frame: the folder stays byte for byte" explicit failed_run_keeps_stale_frames
check "frames.inc declares every name of NAME.inc for the frame (each surface's too) for planes, layers, shapes, flakes, units" explicit frames_inc_names
check "POV-Ray: tiny_a_Object of frames.inc draws the current frame (as tiny_Object(0) does; frame 1 is not frame 2)" explicit_pov frames_inc_surface_macros_render
check "POV-Ray: every surface's own macros of frames.inc (Object, Layered, Flakes) render frame 1 of shaped, layered, flaking scenes" explicit_pov frames_inc_shapes_render
check "peel-film, installed: a film of a .pov of one's own from a folder of one's own, the same bytes twice, uninstalled" explicit_pov film_installed
