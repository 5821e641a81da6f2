# ---- tiling: tile = true ----

tiling_tile() {
  simulate "$T/tile" tests/scenes/sign.scene --set tile=true --export height,state
  lacks "$T/tile/cracks.json" '"kind": "boundary"'
  has "$T/tile/cracks.json" '"kind": "junction"'
  has "$T/tile/cracks.json" '\[-0\.[0-9]*,\|\[0\.6[0-9]*[1-9][0-9]*,'
  nonempty "$T/tile/sign_board_height.png"
  simulate "$T/tile0" tests/scenes/sign.scene
  has "$T/tile0/cracks.json" '"kind": "boundary"'
}
check "tile = true: no crack ends at a border, some run on past an edge, the maps are written" tiling_tile
