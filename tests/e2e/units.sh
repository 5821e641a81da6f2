# ---- units: the sign in metres and in millimetres ----

# digits FILE: the digits of every number, without the decimal point and
# leading and trailing zeros (0.123456 m and 123.456 mm are both 123456;
# the mesh2's short .61 m and 610 mm both 61), comments and "units" left out
digits() { sed -E '/^"units"/d; /^\/\//d; s/\.//g; s/(^|[^0-9])0+([0-9])/\1\2/g; s/([0-9])0+([^0-9]|$)/\1\2/g' "$1"; }
units_mm_cracks_json() {
  m=$(fixture_sign_m)
  mm=$(fixture_sign_mm)
  has "$mm/cracks.json" '^"units": "mm",'
  has "$mm/cracks.json" '"width": 600.000, "height": 400.000, "cell_size": 4.000'
  has "$m/cracks.json" '"width": 0.600000, "height": 0.400000, "cell_size": 0.004000'
  lacks "$m/cracks.json" '"units"'
  same "$m/sign_board_mask.png" "$mm/sign_board_mask.png"
}
# units_same_digits FILE: FILE of the metres' and the millimetres' sign have the same digits
units_same_digits() {
  m=$(fixture_sign_m)
  mm=$(fixture_sign_mm)
  digits "$m/$1" >"$T/digits_m"
  digits "$mm/$1" >"$T/digits_mm"
  same "$T/digits_m" "$T/digits_mm"
}
units_mm_without_units_warned() {
  printf 'surfaces = ({ name = "a"; width = 600.0; height = 400.0; });\n' >"$T/mm.scene"
  "$PEEL" "$T/mm.scene" --check 2>"$T/err"
  has "$T/err" "warning: .*mm.scene: surface 'a': paint.relax_dist (0.04 m) is smaller than a cell (3 m).*see 'units'"
  "$PEEL" tests/scenes/sign_mm.scene --check 2>"$T/err"
  empty "$T/err"
}
check "units = \"mm\": the sign's cracks.json and curls are the metres' ones in millimetres, its mask the same" units_mm_cracks_json
check "units = \"mm\": every number of cracks.json has the metres' digits (the point moved by 3)" units_same_digits cracks.json
check "units = \"mm\": every number of the curls' mesh2 has the metres' digits" units_same_digits sign_curls.inc
check "a scene in millimetres without units (relax_dist left at 0.04) is warned about" units_mm_without_units_warned
