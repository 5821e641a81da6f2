# ---- the whole pipeline in a scratch copy (`project`, tests/e2e/lib.sh):
# make door.png, twice, and PAINT= ----

make_n_writes_nothing() {
  p=$(project proj-n)
  make -n -C "$p" door.png >/dev/null 2>&1 || true
  absent "$p/build/render" "$p/build/door"
}
make_refuses_raw_values() {
  p=$(project proj-refuse)
  cd "$p"
  not make -s door.png "PAINT=\`touch $T/pwned\`gloss" >/dev/null 2>&1
  absent "$T/pwned"
  not make -s door.png 'PAINT=gloss"; #declare Peel_Depth=1; //' >/dev/null 2>&1
  not make -s door.png "BASE=wood \$\$(touch $T/pwned)" >/dev/null 2>&1
  absent "$T/pwned"
  not make -s door.png "WIDTH=80 +O$T/elsewhere.png" >/dev/null 2>&1
  absent "$T/elsewhere.png"
  timeout 20 make -s door.png HEIGHT=-5 >"$T/height.txt" 2>&1 || true
  has "$T/height.txt" 'HEIGHT must be'
  make -s door.png QUALITY=bogus >"$T/quality.txt" 2>&1 || true
  has "$T/quality.txt" 'QUALITY must be draft or final'
}
make_paint_not_from_environment() {
  p=$(project proj-env)
  cd "$p"
  PAINT=primer make -n door.png >"$T/env.txt" 2>/dev/null
  has "$T/env.txt" 'chalkgreen on oldwood'
}
make_door() {
  p=$(project proj-door)
  make -s -j2 -C "$p" door.png WIDTH=96 HEIGHT=72 QUALITY=draft
  nonempty "$p/door.png"
}
make_door_twice() {
  p=$(project proj-twice)
  make -s -C "$p" door.png WIDTH=96 HEIGHT=72 QUALITY=draft
  mv "$p/door.png" "$T/door1.png"
  make -s -C "$p" door.png WIDTH=96 HEIGHT=72 QUALITY=draft
  same "$T/door1.png" "$p/door.png"
}
# two makes of one simulation at once: the second waits for the first's
# lock and then finds the simulation up to date (its own make says so)
make_two_at_once() {
  p=$(project proj-two)
  cd "$p"
  make -s build/peel
  # the first: holds the lock a moment before it simulates
  flock build/.door.lock sh -c 'sleep 2 && make -s PEEL_LOCKED=1 build/door/stats.json' &
  first=$!
  sleep 0.5
  make --no-print-directory door.png WIDTH=48 HEIGHT=36 QUALITY=draft >"$T/second.txt" 2>&1
  wait $first
  has "$T/second.txt" "'build/door/stats.json' is up to date"
  lacks "$T/second.txt" 'build/peel scenes/door.scene'
  nonempty door.png build/door/stats.json
  # and two whole makes at once both succeed
  rm -rf build/door door.png
  make -s door.png WIDTH=48 HEIGHT=36 QUALITY=draft &
  a=$!
  make -s door.png WIDTH=48 HEIGHT=36 QUALITY=draft
  wait $a
  nonempty door.png
}
make_door_close_twice() {
  p=$(project proj-close)
  make -s -C "$p" door_close.png WIDTH=96 HEIGHT=72
  mv "$p/door_close.png" "$T/dc1.png"
  make -s -C "$p" door_close.png WIDTH=96 HEIGHT=72
  same "$T/dc1.png" "$p/door_close.png"
}
# a close view includes its far view's .pov, and every .pov includes
# povray/*.inc (daylight.inc): an edit to either renders it again
make_close_follows_its_includes() {
  p=$(project proj-closedep)
  make -s -C "$p" door_close.png WIDTH=48 HEIGHT=36 QUALITY=draft
  for f in povray/door.pov povray/daylight.inc; do
    before=$(stat -c %Y "$p/door_close.png")
    make -s -C "$p" door_close.png WIDTH=48 HEIGHT=36 QUALITY=draft
    [ "$(stat -c %Y "$p/door_close.png")" = "$before" ] || fail "door_close.png rendered again with nothing changed"
    sleep 1
    touch "$p/$f"
    make -s -C "$p" door_close.png WIDTH=48 HEIGHT=36 QUALITY=draft
    [ "$(stat -c %Y "$p/door_close.png")" != "$before" ] || fail "door_close.png not rendered again after $f changed"
  done
}
make_paint_rerenders_only() {
  p=$(project proj-paint)
  make -s -C "$p" door.png WIDTH=96 HEIGHT=72 QUALITY=draft
  cp "$p/door.png" "$T/door-gloss.png"
  before=$(stat -c %Y "$p/build/door/stats.json")
  sleep 1
  make -s -C "$p" door.png WIDTH=96 HEIGHT=72 QUALITY=draft PAINT=primer
  [ "$(stat -c %Y "$p/build/door/stats.json")" = "$before" ] || fail "build/door/stats.json was written again"
  differ "$T/door-gloss.png" "$p/door.png"
}
make_own_materials() {
  p=$(project proj-materials)
  s=$p/build/render/plain.settings.inc
  make -s -C "$p" build/render/plain.settings.inc
  lacks "$s" 'Peel_Paint_File\|Peel_Base_File'
  make -s -C "$p" build/render/plain.settings.inc PAINT=primer
  has "$s" 'Peel_Paint_File = "materials/primer.inc"'
  lacks "$s" 'Peel_Base_File'
  make -s -C "$p" build/render/door.settings.inc
  has "$p/build/render/door.settings.inc" 'Peel_Base_File = "materials/oldwood.inc"'
  lacks "$p/build/render/door.settings.inc" 'Peel_Age'
  # AGE= reaches the render (crazed.inc's crazing comes with it)
  make -s -C "$p" build/render/door.settings.inc AGE=0.3
  has "$p/build/render/door.settings.inc" 'declare Peel_Age = 0.3;'
  make -s -C "$p" plain.png WIDTH=64 HEIGHT=48 QUALITY=draft
  nonempty "$p/plain.png"
}
# interrupt_make SECONDS MAKE_ARGS...: make in a session of its own, sent
# SIGTERM (the process group: make and POV-Ray) after SECONDS; a script's
# background jobs ignore SIGINT, so this plays the terminal's Ctrl-C
interrupt_make() {
  _s=$1
  shift
  setsid make -s "$@" >/dev/null 2>&1 &
  mpid=$!
  sleep "$_s"
  /bin/kill -s TERM -- -"$mpid" 2>/dev/null || true
  wait "$mpid" || true
}
# an interrupted render leaves no picture, and the next make finishes it
make_interrupted_render() {
  p=$(project proj-int)
  interrupt_make 3 -C "$p" wall.png WIDTH=800 HEIGHT=600
  absent "$p/wall.png"
  make -s -C "$p" wall.png WIDTH=96 HEIGHT=72 QUALITY=draft
  nonempty "$p/wall.png"
}
make_age() {
  p=$(project proj-age)
  cd "$p"
  make -s door.png WIDTH=64 HEIGHT=48 QUALITY=draft AGE=0.3
  has build/door_age0.3/stats.json '"age": 0.3'
  make -s door.png AGE=1.5 >"$T/age.txt" 2>&1 || true
  has "$T/age.txt" 'AGE must be a number from 0 to 1'
  make -s door.png 'AGE=0.3 +O/tmp/x' >"$T/age2.txt" 2>&1 || true
  has "$T/age2.txt" 'AGE must be'
}
make_aging_strip() {
  p=$(project proj-aging)
  make -s -C "$p" door_aging.png WIDTH=48 HEIGHT=36 QUALITY=draft >/dev/null
  image_info "$p/door_aging.png" | has - '256 x  *36'
}
make_video_twice() {
  need ffmpeg
  p=$(project proj-video)
  make -s -C "$p" door.mp4 FRAMES=3 WIDTH=48 HEIGHT=36 QUALITY=draft >/dev/null
  mv "$p/door.mp4" "$T/v1.mp4"
  make -s -C "$p" door.mp4 FRAMES=3 WIDTH=48 HEIGHT=36 QUALITY=draft >/dev/null
  same "$T/v1.mp4" "$p/door.mp4"
  num "$(stat -c %s "$T/v1.mp4")" '>' 1000
}
make_interrupted_video() {
  need ffmpeg
  p=$(project proj-video-int)
  interrupt_make 4 -C "$p" door.mp4 FRAMES=8 WIDTH=320 HEIGHT=240
  # (make returns first; the script removes its frames once POV-Ray is gone)
  for i in 1 2 3 4 5 6 7 8 9 10; do
    ls -d "$p/build/render/anim."* >/dev/null 2>&1 || break
    sleep 1
  done
  absent "$p/door.mp4"
  if ls -d "$p/build/render/anim."* 2>/dev/null >&3; then fail "frames left (above)"; fi
}
make_figures_twice() {
  p=$(project proj-figures)
  make -s -j2 -C "$p" figures WIDTH=64 HEIGHT=48 QUALITY=draft >/dev/null 2>&1
  mkdir "$T/figs1"
  cp "$p/"*.png "$T/figs1/"
  rm -f "$p/"*.png
  make -s -j2 -C "$p" figures WIDTH=64 HEIGHT=48 QUALITY=draft >/dev/null 2>&1
  for f in "$T/figs1/"*.png; do
    same "$f" "$p/$(basename "$f")"
    # a picture, not one colour (a draft that lost its scene renders blank)
    oiiotool --stats "$f" >"$T/figs1.stats"
    has "$T/figs1.stats" 'Constant: No'
  done
}
check "reading the Makefile writes nothing (make -n door.png leaves no file)" make_n_writes_nothing
check "make refuses PAINT, BASE, WIDTH, HEIGHT and QUALITY that would reach a shell or POV-Ray raw" make_refuses_raw_values
check "PAINT= from the environment is not read (only the command line)" make_paint_not_from_environment
check "make door.png renders the door" make_door
check "two renders give the same bytes" make_door_twice
check "two makes of one simulation at once: the second waits for the first's lock, then finds it up to date" make_two_at_once
check "two anti-aliased renders give the same bytes" make_door_close_twice
check "a close view is rendered again when its far view's .pov or daylight.inc changes" make_close_follows_its_includes
check "PAINT= re-renders without re-simulating" make_paint_rerenders_only
check "make NAME.png keeps a .pov's own materials unless PAINT=/BASE= are given (plain.pov: its own; door: the figure's)" make_own_materials
check "an interrupted render leaves no wall.png, the next make renders it" make_interrupted_render
check "AGE= simulates its own folder; a bad AGE is refused" make_age
check "make door_aging.png: a strip of five frames" make_aging_strip
check "make door.mp4 FRAMES=3: a video, the same bytes twice" make_video_twice
check "an interrupted make door.mp4 leaves no video and no frames behind" make_interrupted_video
check "make -j2 figures twice, drafts: the same pictures, none of one colour" make_figures_twice
