# ---- layers (scene `layers`) ----

fixture_layers() { sim layers tests/scenes/layers.scene; }
layers_outputs() {
  need oiiotool
  ly=$(fixture_layers)
  m=$(image_info "$ly/layers_board_mask.png")
  echo "$m" | has - '1 channel, uint16 png'
  for k in _2 _3; do
    [ "$(image_info "$ly/layers_board_mask$k.png")" = "$m" ] || fail "layers_board_mask$k.png: $(image_info "$ly/layers_board_mask$k.png"), not$m"
  done
  has "$ly/cracks.json" '"layer": 2, "points"'
  has "$ly/cracks.json" '"layer": 3, "points"'
  has "$ly/layers.inc" '^#declare layers_board_Masks = array\[3\] {"layers_board_mask.png", "layers_board_mask_2.png", "layers_board_mask_3.png"}'
  has "$ly/layers.inc" '^#macro layers_board_Layered(Textures, UnderT)'
}
layers_stack_of_one() {
  printf 'name = "o"; surfaces = ( { name = "b"; width = 0.3; height = 0.2; paint = { adhesion = 0.9; }; } );\n' >"$T/one_p.scene"
  printf 'name = "o"; surfaces = ( { name = "b"; width = 0.3; height = 0.2; layers = ( { adhesion = 0.9; } ); } );\n' >"$T/one_l.scene"
  simulate "$T/one_p" "$T/one_p.scene"
  simulate "$T/one_l" "$T/one_l.scene"
  same_files "$T/one_p" "$T/one_l" o.inc o_curls.inc cracks.json cracks.svg o_b_mask.png
}
layers_frames() {
  simulate "$T/lyf" tests/scenes/layers.scene --frames 2
  nonempty "$T/lyf/frames/0001/layers_f0001_board_mask_3.png" "$T/lyf/frames/0002/layers_board_mask_2.png" \
    "$T/lyf/layers_board_mask_3.png"
  has "$T/lyf/frames.inc" 'macro layers_Layered(I, Textures, UnderT) layers_f0001_Layered(I, Textures, UnderT)'
  has "$T/lyf/frames.inc" 'declare layers_f0001_board_Masks\[2\] = "frames/0001/layers_f0001_board_mask_3.png"'
}
# flat colours: layer 2 renders green, layer 3 blue; the mask's edge crisp
# (Peel_Edge = 0), so that which layer shows where is exact to a pixel
layers_rendered() {
  need povray
  ly=$(fixture_layers)
  r=$T/layers-render
  mkdir -p "$r"
  cd "$ly"
  pov "$r/pov.log" +I"$top/tests/scenes/layers.pov" +W1024 +H683 -A +WT2 Declare=Peel_Edge=0 +L"$top/povray" +L. +O"$r/flat.png"
  # oiiotool steps (split into words on purpose): a mask's open area,
  # (m - 0.5) x -1000 clamped, is 1 where it shows what is under its layer;
  # times "a channel of the render is not dark" is where a layer shows
  # outside the openings above it (dilated 3x3 for a pixel of grace)
  open="--subc 0.5 --mulc -1000 --clamp:min=0:max=1"
  shows="--subc 0.5 --mulc 1000 --clamp:min=0:max=1 --swap --mulc -1 --addc 1 --mul"
  g=$(stat_of Max layers_board_mask.png $open --dilate 3x3 "$r/flat.png" --ch G $shows)
  b=$(stat_of Max layers_board_mask.png $open layers_board_mask_2.png $open --mul --dilate 3x3 "$r/flat.png" --ch B $shows)
  sg=$(stat_of Max "$r/flat.png" --ch G)
  sb=$(stat_of Max "$r/flat.png" --ch B)
  say "outside: layer 2 $g, layer 3 $b; shown: $sg $sb"
  num "$g" == 0
  num "$b" == 0
  num "$sg" '>' 0.5
  num "$sb" '>' 0.5
}
layers_rendered_with_curls() {
  need povray
  ly=$(fixture_layers)
  r=$T/layers-curls
  mkdir -p "$r"
  cd "$ly"
  pov "$r/pov.log" +I"$top/tests/scenes/layers.pov" +W160 +H107 -A +WT2 Declare=Layers_Curls=1 +L"$top/povray" +L. +O"$r/curls.png"
  nonempty "$r/curls.png"
}
check "layers: a mask a layer, cracks.json says each crack's layer, NAME.inc the layered macro" layers_outputs
check "layers: a stack of one is the paint, byte for byte" layers_stack_of_one
check "layers with --frames: every frame has its layers' masks, frames.inc points the layered macro at them" layers_frames
check "layers: rendered, each layer shows only inside the openings of the layers above (to a pixel), and each shows" layers_rendered
check "layers: the layered surface renders with its curls" layers_rendered_with_curls
