// weather.inc: a paint's pigment weathered where it stands, so that the
// parts of one painted thing (a door's panels, rails and stiles) do not
// all wear alike (issue 30: "no fading per panel, no extra wear low down").
//
//   Peel_Weather_Pigment(P, Height, Fade, Tint, TintW, Dirt, Splash)
//   Peel_Weather_Set(Height, Fade, Tint, TintW, Dirt, Splash, Shift, Up)
//
// P the paint's pigment on a part whose foot is at y = 0 and whose top at
// y = Height (in the pigment's own space, before the part is placed).
// Fade 0 to 1: chalked and faded towards a pale bloom, most at the top
// (the sun and the rain bleach the top; the foot stays in the shade of
// the step and the dirt); Tint a colour mixed in at weight TintW (a part
// repainted at another time, from another tin); Dirt 0 to 1: dirt washed
// down and standing towards the foot, a quarter of the way up; Splash 0 to
// 1: the bottom tenth to fifth speckled with mud the rain throws up off the ground.
// The pigment P is moved by Peel_Weather_Shift (when declared: each part
// its own stretch of the paint's streaks and fading, not the same one on
// every panel), and the foot and top lie along Peel_Weather_Up (default
// y: x for a texture that is turned a quarter about z after, a rail's).
// The materials that know it (chalkgreen.inc, chalkblue.inc) wrap their pigment in it
// when Peel_Weather is declared (Peel_Weather_Set declares it; #undef it
// and include the material again for the next part); any other material
// ignores it.
#ifndef (Peel_Weather_Temp)
#declare Peel_Weather_Temp = version;
#version 3.7;
// the pale bloom old paint chalks to, the dirt, the mud
#declare Peel_Weather_Chalk = rgb <0.26, 0.27, 0.24>;
#declare Peel_Weather_Dirt = rgb <0.045, 0.035, 0.022>;
#declare Peel_Weather_Mud = rgb <0.09, 0.07, 0.045>;
// One average of P (evaluated once: a pigment_map of P's blends would
// evaluate it twice between its entries, and the door's far view paid
// 10 % for it) and a pigment G of plain colours along the height: the
// result is (P + S G) / (1 + S), S = TintW + Fade + 0.8 Dirt, G at each
// height the mix of the tint, the chalk and the dirt in the shares that
// height has (the chalk Fade at the top, a third of it at 0.6, the dirt
// 0.8 Dirt from 0.08 to 0.3 of the height, mud specks below), made up to
// S with the tint.
#macro Peel_Weather_Pigment(P, Height, Fade, Tint, TintW, Dirt, Splash)
  #ifdef (Peel_Weather_Shift) #local W_P = pigment { P translate Peel_Weather_Shift }
  #else #local W_P = pigment { P } #end
  #ifdef (Peel_Weather_Up) #local W_Up = Peel_Weather_Up; #else #local W_Up = y; #end
  #local W_F = max(Fade, 0);
  #local W_D = 0.8 * max(Dirt, 0);
  #local W_S = max(TintW, 0) + W_F + W_D + 1e-4;
  #local W_Top = (Tint * (W_S - W_F) + Peel_Weather_Chalk * W_F) / W_S;
  #local W_Mid = (Tint * (W_S - W_F / 3) + Peel_Weather_Chalk * W_F / 3) / W_S;
  #local W_Low = (Tint * (W_S - W_D) + Peel_Weather_Dirt * W_D) / W_S;
  #local W_Mud = (Tint * (W_S - W_D - max(Splash, 0)) + Peel_Weather_Dirt * W_D + Peel_Weather_Mud * max(Splash, 0)) / W_S;
  // the foot: mud thrown up in specks a few millimetres wide
  #local W_Foot = pigment { granite scale 0.02 turbulence 0.3
    color_map { [0.45 - 0.3 * Splash color W_Low] [0.6 - 0.3 * Splash color W_Mud] } }
  #local W_G = pigment { gradient W_Up scale Height * 1.0001
    pigment_map { [0 W_Foot] [0.08 W_Foot] [0.18 color W_Low] [0.3 color W_Low] [0.6 color W_Mid] [1 color W_Top] } }
  // (the body of a pigment: used as pigment { Peel_Weather_Pigment(...) })
  average pigment_map { [1 W_P] [W_S W_G] }
#end
// The weather of one part for the materials that read it: Peel_Weather,
// [Height, Fade, TintW, Dirt, Splash], Peel_Weather_Tint, _Shift, _Up.
#macro Peel_Weather_Set(Height, Fade, Tint, TintW, Dirt, Splash, Shift, Up)
  #declare Peel_Weather = array[5] {Height, Fade, TintW, Dirt, Splash}
  #declare Peel_Weather_Tint = Tint;
  #declare Peel_Weather_Shift = Shift;
  #declare Peel_Weather_Up = Up;
#end
#version Peel_Weather_Temp;
#end
