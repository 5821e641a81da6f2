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
//
// The crazing comes with age, as the simulated panels' cracks do:
// Peel_Age (0 .. 1, default 1: the scene's whole run) is the age the
// render is made at (`make NAME.png AGE=A` declares it in the settings
// header; in an animation, Peel_Animate, frame k of N is at k / N of it,
// as build/peel --frames makes it). None below Peel_Crazed_Onset (0.2),
// then the lines' darkness grows with the age past it, linearly to
// Peel_Crazed_Dark at 1, and their width (the opening) from 0.3 of
// Peel_Crazed_Width to the whole: at 0.3 the frame shows a few faint
// hairlines beside panels that have barely cracked.
#ifndef (Peel_Crazed_Temp)
#declare Peel_Crazed_Temp = version;
#version 3.7;
#ifndef (Peel_Crazed_Cell) #declare Peel_Crazed_Cell = 0.035; #end
#ifndef (Peel_Crazed_Dark) #declare Peel_Crazed_Dark = 0.75; #end
#ifndef (Peel_Crazed_Long) #declare Peel_Crazed_Long = 4; #end
#ifndef (Peel_Crazed_Width) #declare Peel_Crazed_Width = 0.045; #end
#ifndef (Peel_Crazed_Wander) #declare Peel_Crazed_Wander = 0.3; #end
#ifndef (Peel_Crazed_Onset) #declare Peel_Crazed_Onset = 0.2; #end
// the crazing's share of its whole, 0 .. 1, at the render's age
#macro Peel_Crazed_Amount()
  #ifndef (Peel_Age) #local Peel_ZA = 1; #else #local Peel_ZA = Peel_Age; #end
  #ifdef (Peel_Animate) #if (final_frame > 0) #local Peel_ZA = Peel_ZA * frame_number / final_frame; #end #end
  min(1, max(0, (Peel_ZA - Peel_Crazed_Onset) / (1 - Peel_Crazed_Onset)))
#end
// A draft (Peel_Draft, tools/render.sh -q draft) leaves the crazing out:
// its wandering cells cost a draft a few per cent for hairlines that a
// picture without anti-aliasing draws as dots.
#macro Peel_Crazed(T, Along)
  #ifndef (Peel_Draft) #local Peel_ZD = 0; #else #local Peel_ZD = Peel_Draft; #end
  #local Peel_ZK = Peel_Crazed_Amount();
  #if (Peel_ZD | Peel_ZK <= 0)
  #local Peel_ZT = texture { T }
  #else
  #local Peel_ZK_Dark = Peel_Crazed_Dark * Peel_ZK;
  #local Peel_ZK_Width = Peel_Crazed_Width * (1 - 0.7 * (1 - Peel_ZK));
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
    color_map { [0 Peel_ZC transmit 1 - Peel_ZK_Dark] [Peel_ZK_Width * 0.45 Peel_ZC transmit 1 - Peel_ZK_Dark * 0.5] [Peel_ZK_Width Peel_ZC transmit 1] }
    scale (Along ? <Peel_ZS, Peel_Crazed_Long * Peel_ZS, Peel_ZS> : <Peel_Crazed_Long * Peel_ZS, Peel_ZS, Peel_ZS>)
  } };
  #end
  Peel_ZT
#end
#version Peel_Crazed_Temp;
#end
