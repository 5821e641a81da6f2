# ---- installed, and used from a folder of one's own: a scene with a TIFF
# texture (the plugin found from bin/) and a .pov that includes peel.inc by
# name, from share/peel/povray (installed from a scratch project, `project`) ----

# install_user_folder DIR: a user's scene with a TIFF texture, a .pov of the
# scene, and one of two paints and two simulations
install_user_folder() {
  mkdir -p "$1"
  oiiotool textures/wall_strength.png -o "$1/weak.tif"
  printf 'name = "sign";\nsurfaces = ({ name = "board"; width = 0.6; height = 0.3; cell_size = 0.006;\n  paint = { adhesion = 0.9; strength_break = { value = 0.9; texture = { file = "weak.tif"; min = 0.6; max = 1.3; }; }; }; });\n' >"$1/sign.scene"
  cat >"$1/sign.pov" <<'POV'
#version 3.7;
#include "peel.inc"
#include "materials/primer.inc"
#include "materials/wood.inc"
#include "sign.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 0.15, -0.8> look_at <0.3, 0.15, 0> }
light_source { <-1, 2, -3> color rgb 1.3 }
object { sign_Object(Peel_Index(sign_Names, "board"), Peel_Paint, Peel_Base, Peel_Underside) }
POV
  cat >"$1/two.pov" <<'POV'
#version 3.7;
#include "peel.inc"
#include "materials/gloss.inc"
#include "materials/primer.inc"
#include "materials/wood.inc"
#include "sign.inc"
#include "tiny.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.4, 0.15, -1.0> look_at <0.4, 0.15, 0> }
light_source { <-1, 2, -3> color rgb 1.3 }
object { sign_Object(0, Peel_Gloss_Paint, Peel_Wood_Base, Peel_Gloss_Underside) }
object { tiny_Object(0, Peel_Primer_Paint, Peel_Wood_Base, Peel_Primer_Underside) translate x * 0.65 }
POV
}
install_and_use() {
  require povray
  p=$(project proj-install)
  pfx=$T/pfx
  make -s -C "$p" install PREFIX="$pfx" >/dev/null
  [ -x "$pfx/bin/peel" ] || fail "no $pfx/bin/peel"
  nonempty "$pfx/lib/peel/peel_oiio.so" "$pfx/share/peel/povray/peel.inc" \
    "$pfx/share/peel/povray/hardware.inc" "$pfx/share/peel/povray/crazed.inc" \
    "$pfx/share/peel/povray/edges.inc" "$pfx/share/peel/povray/panels.inc" "$pfx/share/peel/povray/weather.inc"
  install_user_folder "$T/user"
  cd "$T/user"
  env -u PEEL_OIIO_PLUGIN "$pfx/bin/peel" sign.scene --out out --quiet
  nonempty out/sign_board_mask.png
  pov pov.log +Isign.pov +Osign.png +W64 +H32 -A +L"$pfx/share/peel/povray" +Lout
  nonempty sign.png
  "$pfx/bin/peel" "$top/tests/scenes/tiny.scene" --out tinyout --quiet
  pov two.log +Itwo.pov +Otwo.png +W64 +H32 -A +L"$pfx/share/peel/povray" +Lout +Ltinyout
  nonempty two.png
  "$pfx/bin/peel-render" -W 64 -H 32 -L out -L tinyout two.pov two2.png >render.log
  nonempty two2.png
  has render.log 'two2.png in'
  if ls -A | grep '^\.render' >&3; then fail "render.sh left its scratch (above)"; fi
}
check "make install PREFIX=: a user's scenes and .pov, outside the checkout, render with the installed peel (two paints, two simulations)" install_and_use
