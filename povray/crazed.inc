// crazed.inc: old paint's fine crazing on the painted parts round a
// simulated surface that peel does not simulate (a door's stiles and
// rails, a shutter's frame): one painted texture over them, sound but for
// hairlines, read beside the simulated panels' cracks as the same paint
// aged alike (a frame of the same paint left clean read as new).
// A texture, not a simulation: no openings, no curls, no lifting.
//
//   #include "crazed.inc"
//   texture { Peel_Crazed(T, Along) }   T with hairline cells, long along
//                                       x (Along = 0) or y (1): the grain
//
// Peel_Crazed_Cell (metres, default 0.035) the cells' width across the
// grain, Peel_Crazed_Long times (4) that along it (as the door panels'
// cells of old oil paint); Peel_Crazed_Dark (0 .. 1, default 0.75)
// how dark a hairline's middle is; Peel_Crazed_Width (default 0.045) its
// width as crackle's F2 - F1 (a fraction of a cell); Peel_Crazed_Wander
// (default 0.3) how far the lines wander from the cells' straight borders
// (from afar 0.1 is enough: the wander is below a pixel, and each wiggle
// asks the anti-aliasing for samples); the lines Peel_Crazed_Colour
// (default Peel_Crevice_Colour of peel.inc, or a dark brown-grey; a paint
// over a white primer: the primer's white).
#ifndef (Peel_Crazed_Temp)
#declare Peel_Crazed_Temp = version;
#version 3.7;
#ifndef (Peel_Crazed_Cell) #declare Peel_Crazed_Cell = 0.035; #end
#ifndef (Peel_Crazed_Dark) #declare Peel_Crazed_Dark = 0.75; #end
#ifndef (Peel_Crazed_Long) #declare Peel_Crazed_Long = 4; #end
#ifndef (Peel_Crazed_Width) #declare Peel_Crazed_Width = 0.045; #end
#ifndef (Peel_Crazed_Wander) #declare Peel_Crazed_Wander = 0.3; #end
// A draft (Peel_Draft, tools/render.sh -q draft) leaves the crazing out:
// its wandering cells cost a draft a few per cent for hairlines that a
// picture without anti-aliasing draws as dots.
#macro Peel_Crazed(T, Along)
  #ifndef (Peel_Draft) #local Peel_ZD = 0; #else #local Peel_ZD = Peel_Draft; #end
  #if (Peel_ZD)
  #local Peel_ZT = texture { T }
  #else
  #ifdef (Peel_Crazed_Colour) #local Peel_ZC = Peel_Crazed_Colour;
  #elseif (defined(Peel_Crevice_Colour)) #local Peel_ZC = Peel_Crevice_Colour;
  #else #local Peel_ZC = rgb <0.06, 0.05, 0.04>; #end
  #ifndef (Peel_Unit) #local Peel_ZU = 1; #else #local Peel_ZU = Peel_Unit; #end
  #local Peel_ZS = Peel_Crazed_Cell / Peel_ZU;
  #local Peel_ZT = texture { T }
  texture { pigment {
    // crackle's F2 - F1: 0 on a cell's border; a line Peel_Crazed_Width of
    // a cell wide (a millimetre or two; the close views a third of it),
    // wandering (turbulence: a smooth cell border read as a net up close)
    crackle form <-1, 1, 0> turbulence Peel_Crazed_Wander octaves 4 lambda 2.5 omega 0.55
    color_map { [0 Peel_ZC transmit 1 - Peel_Crazed_Dark] [Peel_Crazed_Width * 0.45 Peel_ZC transmit 1 - Peel_Crazed_Dark * 0.5] [Peel_Crazed_Width Peel_ZC transmit 1] }
    scale (Along ? <Peel_ZS, Peel_Crazed_Long * Peel_ZS, Peel_ZS> : <Peel_Crazed_Long * Peel_ZS, Peel_ZS, Peel_ZS>)
  } };
  #end
  Peel_ZT
#end
#version Peel_Crazed_Temp;
#end
