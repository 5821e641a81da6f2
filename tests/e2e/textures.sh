# ---- textures: PNG read by peel itself, other formats through the plugin ----

textures_no_oiio_linked() {
  ldd "$PEEL" >"$T/ldd.txt"
  has "$T/ldd.txt" libpng
  lacks "$T/ldd.txt" OpenImageIO
}
# the scene with a PNG texture, and the same with its TIFF, in $T/tex
texture_scenes() {
  mkdir -p "$T/tex"
  cp textures/door_strength.png "$T/tex/s.png"
  oiiotool textures/door_strength.png -d uint16 -o "$T/tex/s.tif"
  cat >"$T/tex/png.scene" <<'SCENE'
name = "tex";
surfaces = ({ name = "a"; width = 0.4; height = 0.3; cell_size = 0.01; seed = 3;
  paint = { strength_break = { value = 0.8; texture = { file = "s.png"; min = 0.5; max = 1.6; }; }; }; });
SCENE
  sed 's/s\.png/s.tif/' "$T/tex/png.scene" >"$T/tex/tif.scene"
}
textures_tiff_as_png() {
  texture_scenes
  simulate "$T/tex/p" "$T/tex/png.scene"
  env -u PEEL_OIIO_PLUGIN "$PEEL" "$T/tex/tif.scene" --out "$T/tex/t" --quiet
  same "$T/tex/p/cracks.json" "$T/tex/t/cracks.json"
  has "$T/tex/p/stats.json" '"cracks": [1-9]'
}
textures_tiff_without_plugin() {
  texture_scenes
  exits 1 env PEEL_OIIO_PLUGIN=/nonexistent.so "$PEEL" "$T/tex/tif.scene" --out "$T/tex/n" --quiet 2>"$T/tex/err"
  has "$T/tex/err" 's.tif'
  has "$T/tex/err" 'not a PNG'
  one_line "$T/tex/err"
}
check "build/peel links no OpenImageIO (loaded only for a texture that is not PNG)" textures_no_oiio_linked
check "a TIFF texture (through the plugin beside peel) simulates as the PNG it was made from" textures_tiff_as_png
check "a TIFF texture without the plugin: one message naming it, exit 1" textures_tiff_without_plugin
