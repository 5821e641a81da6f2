// peel_flat.inc: part of peel.inc (which includes it; include peel.inc,
// not this file): a flat surface's paint and base, the grime, the
// crevices and the lips' dirt, the paint layer's thickness, the broken
// edge, the streaks, the hairlines, and Peel_Flat (the board).

// Grime: with Peel_Grime > 0 (0 .. 1, how dark) and a surface's distance
// map beside its mask (build/peel --export distance writes
// NAME_SURFACE_distance.png), the paint darkens in and near its cracks,
// fading out over Peel_Grime_Reach of the map's range (the map reaches its
// end at relax_dist). Without either, the paint is as given.
// How the mask blends base into paint: over the mask's values 0.5 -
// Peel_Edge to 0.5 + Peel_Edge. 0.5 (the default): in proportion to the
// paint a pixel holds, so a crack narrower than a mask pixel still shows as
// a faint dark hairline instead of vanishing; 0: a crisp edge where the
// mask crosses one half.
#ifndef (Peel_Edge) #declare Peel_Edge = 0.5; #end
#if (Peel_Edge < 0 | Peel_Edge > 0.5) #error "Peel_Edge must be from 0 to 0.5" #end
#ifndef (Peel_Grime) #declare Peel_Grime = 0; #end
#ifndef (Peel_Grime_Reach) #declare Peel_Grime_Reach = 0.25; #end
#ifndef (Peel_Grime_Colour) #declare Peel_Grime_Colour = rgb <0.16, 0.12, 0.08>; #end

// T (in scene units) for a flat surface's texture map, with the grime
// layered over it when there is some (the dirt lies in the cracks too).
#macro Peel_Grimy(T, Width, Height, Mask)
  #local Peel_G = 0;
  #if (Peel_Grime > 0 & strlen(Mask) > 8)
    #local Peel_DF = concat(substr(Mask, 1, strlen(Mask) - 8), "distance.png");
    #if (file_exists(Peel_DF)) #local Peel_G = 1; #end
  #end
  #if (Peel_G)
    texture { T scale <1 / Width, 1 / Height, 1> }
    texture {
      pigment {
        // the distance map covers the unit square, as the mask does
        image_pattern { png Peel_DF interpolate 2 once }
        color_map {
          [0 Peel_Grime_Colour transmit 1 - Peel_Grime]
          [Peel_Grime_Reach Peel_Grime_Colour transmit 1]
          [1 Peel_Grime_Colour transmit 1]
        }
      }
    }
  #else
    texture { T scale <1 / Width, 1 / Height, 1> }
  #end
#end

// Crevices: with Peel_Crevice > 0 (0 .. 1, how dark; 0.85 unless
// declared) the base darkens inside the cracks as the paint closes round
// it: a narrow crack is dark (the shadow of its walls and the dirt
// inside), the middle of a wide opening or of the bare wood under a peel
// is lighter, its lips darker. It is a filter: the base times
// (1 - darkness), towards Peel_Crevice_Colour, so the base's own grain
// still shows. With Peel_Lips > 0 (0 .. 1) the paint is dirty along the
// lips, within Peel_Crevice_Radius (metres, default 2.5 mm) of the crack's
// edge, and nowhere else (no halo). The crevice reads the surface's
// crevice map where it lies beside the mask (build/peel --export crevice
// writes NAME_SURFACE_crevice.png, make's simulations do: the distance to
// the cover's edge, signed, one look-up a point). Without one it reads the
// mask, as the lips always do (their dirt follows the amount of base
// nearby, which a distance does not tell): the fraction of paint round
// each point, the mask looked up on two rings (12 samples) of that radius
// and half of it, many times the cost; so without a map and without a
// declared Peel_Crevice the base in the cracks is darkened evenly
// (Peel_Crevice x 0.8, no look-up).
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #declare Peel_Crevice_Even = 1; #end
#ifndef (Peel_Crevice_Even) #declare Peel_Crevice_Even = 0; #end
// the crevice map's range, metres (maps.h's PEEL_CREVICE_RANGE): a point
// this far from the cover's edge, or farther, reads 0 (base) or 1 (paint)
#declare Peel_Crevice_Range = 0.02;
// Thickness: with Peel_Paint_Layer = 1 a flat surface's paint is a layer
// of its scene's own curl.thickness (NAME.inc declares it a surface,
// NAME_SURFACE_Thickness, and its object macros pass it on as
// Peel_Surface_Thickness; a Peel_Surface or Peel_Layered of your own
// without it: 0.3 mm, curl.thickness's default), a height field of the
// layer map (the cover with its hairlines closed: Peel_Layer_Of; or the
// cover, or the mask, without one) over the board, so that an
// opening has a step at its lips that catches the light or casts a shadow
// into the crack, and its broken edge (Peel_Broken_Edge) shows; a layered
// surface's top coat the same. Peel_Thickness > 0 (metres) sets one
// thickness for every surface instead. A loose sheet (curl.offset above
// the board, lower than the layer's top) lies inside the layer, whose top
// is paint there: the curl comes out of it where it lifts. Worth it up
// close only (the figures' close views declare Peel_Paint_Layer): from
// afar the step is far below a pixel.
#ifndef (Peel_Paint_Layer) #declare Peel_Paint_Layer = 0; #end
#ifndef (Peel_Thickness) #declare Peel_Thickness = 0; #end
// the paint layer's thickness in scene units (0: none), as said above
#macro Peel_Thickness_Of()
  #local Peel_Th = 0;
  #if (Peel_Thickness > 0)
    #local Peel_Th = Peel_Thickness / Peel_Unit;
  #elseif (Peel_Paint_Layer)
    #ifdef (Peel_Surface_Thickness) #local Peel_Th = Peel_Surface_Thickness; #else #local Peel_Th = 0.0003 / Peel_Unit; #end
  #end
  Peel_Th
#end
// The broken edge: where the paint's layer falls to the base, on the
// upper part of its slope (the map from Peel_Edge_Low to Peel_Edge_High of
// the paint), Peel_Broken_Edge shows: the paint's broken grain, dirty and
// in the step's shade, a dark line, paling only at its very top to a thin
// edge where the primer shows (not a pale rim round every opening).
// (A crack narrower than a fifth of a map pixel, the map above
// Peel_Edge_High, keeps the crevice's dark.)
#ifndef (Peel_Edge_Low) #declare Peel_Edge_Low = 0.55; #end
#ifndef (Peel_Edge_High) #declare Peel_Edge_High = 0.8; #end
// Its walls are steep, so they face a low sun squarely: at the albedo of
// the paint's grain (up to 0.24, diffuse 0.8) a hairline's groove, all
// broken edge, caught the sun and read paler than the paint round it. A
// broken edge is dirty and rough, half in its own crack's shade: dark.
#ifndef (Peel_Broken_Edge) #declare Peel_Broken_Edge = texture {
  pigment { granite scale 0.0008 / Peel_Unit color_map { [0 rgb <0.045, 0.042, 0.036>] [0.8 rgb <0.07, 0.065, 0.055>] [1 rgb <0.12, 0.115, 0.10>] } }
  finish { ambient 0.02 diffuse 0.55 }
} #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0; #end
// a closed chart (a lathe's mesh): see "Seams" in peel_round.inc
#ifndef (Peel_Chart_Wraps) #declare Peel_Chart_Wraps = 0; #end
#ifndef (Peel_Crevice_Radius) #declare Peel_Crevice_Radius = 0.0025; #end
#ifndef (Peel_Crevice_Colour) #declare Peel_Crevice_Colour = rgb <0.06, 0.05, 0.04>; #end
#ifndef (Peel_Lips_Colour) #declare Peel_Lips_Colour = rgb <0.10, 0.08, 0.06>; #end

// the mask file Mask as a pigment, grey 0 .. 1, on the unit square: POV-Ray
// reads the file again at every image_pattern that names it (15 ms for a
// 1024 x 1317 map of 16 bits), and a copy of a declared pigment shares
// its image, so the flat paint and its curls' paint read each surface's
// cover once (the last file asked for is kept: a scene's surfaces one by
// one). As a pattern (pigment_pattern) its value is the map's.
#macro Peel_Mask_Pigment(Mask)
  #ifndef (Peel_MP_Name) #declare Peel_MP_Name = ""; #end
  #if (strcmp(Peel_MP_Name, Mask) != 0)
    #declare Peel_MP_Name = Mask;
    #declare Peel_MP_Pigment = pigment { image_pattern { png Mask interpolate 2 once } color_map { [0 rgb 0] [1 rgb 1] } }
  #end
  Peel_MP_Pigment
#end

// the map file File (a crevice map, Slot 0; a lines map, Slot 1) as a
// function of the unit square, its grey 0 .. 1, declared Peel_MF_0 or
// Peel_MF_1 (the function a function calls is the one declared when that
// function was, so the next surface's does not change it): read once for the
// surface's every use of it (the crevice's dark, the lines, the runs):
// each image_pattern, each function of one, reads its file again (the
// runs' own two reads cost the far door's parse a fifth more)
#macro Peel_Map_Read(File, Slot)
  #ifndef (Peel_MF_Names) #declare Peel_MF_Names = array[2] {"", ""} #end
  #if (strcmp(Peel_MF_Names[Slot], File) != 0)
    #declare Peel_MF_Names[Slot] = File;
    #if (Slot = 0)
      #ifdef (Peel_MF_0) #undef Peel_MF_0 #end
      #declare Peel_MF_0 = function { pattern { image_pattern { png File interpolate 2 once } } }
    #else
      #ifdef (Peel_MF_1) #undef Peel_MF_1 #end
      #declare Peel_MF_1 = function { pattern { image_pattern { png File interpolate 2 once } } }
    #end
  #end
#end

// the fraction of paint round a point of the unit square (0 .. 1) through
// the colour map Map, as a pigment
#macro Peel_Paint_Near(Mask, Width, Height, Map)
  Peel_Paint_Around(Mask, 0, Width, Height, Map)
#end

// the same round a point of a surface Width across and Height up: the
// unit square of a flat one (Radius 0), or a cylinder's space (Radius > 0:
// the mask wrapped by map_type 2, an offset across it a turn about y)
#macro Peel_Near_Sample(M, DX, DY, Radius, Width, Height)
  #if (Radius > 0)
    M rotate y * degrees(DX / Radius) translate y * DY / Height
  #else
    M translate <DX / Width, DY / Height, 0>
  #end
#end
#macro Peel_Paint_Around(Mask, Radius, Width, Height, Map)
  #local Peel_R = Peel_Crevice_Radius / Peel_Unit;
  #if (Radius > 0)
    #local Peel_M = pigment { image_pattern { png Mask interpolate 2 map_type 2 once } color_map { [0 rgb 0] [1 rgb 1] } }
  #elseif (Peel_Chart_Wraps)
    // a chart closed round (peel.inc, "Seams"): the rings go on across
    // u = 0 = 1 (else the samples past the edge read base, and the lips'
    // dirt drew the seam)
    #local Peel_M = pigment { Peel_Mask_Pigment(Mask) warp { repeat x } }
  #else
    #local Peel_M = pigment { Peel_Mask_Pigment(Mask) }
  #end
  #local Peel_Near = pigment { average pigment_map {
    #for (Peel_K, 0, 7)
      [1 Peel_Near_Sample(Peel_M, cos(Peel_K * pi / 4 + 0.3) * Peel_R, sin(Peel_K * pi / 4 + 0.3) * Peel_R, Radius, Width, Height)]
    #end
    #for (Peel_K, 0, 3)
      [1 Peel_Near_Sample(Peel_M, cos(Peel_K * pi / 2) * Peel_R / 2, sin(Peel_K * pi / 2) * Peel_R / 2, Radius, Width, Height)]
    #end
  } }
  pigment { pigment_pattern { Peel_Near } color_map { Map } }
#end

// the layer map beside a surface's mask or cover (Mask: its file: build/peel
// --export layer writes NAME_SURFACE_layer.png, make's simulations do: the
// cover with its hairlines closed), or Mask itself without one. The paint
// layer's height field is made of it: of the cover, a hairline a pixel or
// two across dips the layer by each pixel's share of it, a string of beads
// along every crack; the mask draws the hairline.
// the map of kind Kind ("cover", "crevice", "layer") that peel writes
// beside a surface's mask or cover (Mask: its file, NAME_SURFACE_mask.png
// or NAME_SURFACE_cover.png): NAME_SURFACE_Kind.png, or "" when Mask is
// named neither way or no such file is there
#macro Peel_Beside(Mask, Kind)
  #local Peel_BF = "";
  #local Peel_N = strlen(Mask);
  #if (Peel_N > 8) #if (strcmp(substr(Mask, Peel_N - 7, 8), "mask.png") = 0)
    #local Peel_BF = concat(substr(Mask, 1, Peel_N - 8), Kind, ".png");
  #end #end
  #if (Peel_N > 9) #if (strcmp(substr(Mask, Peel_N - 8, 9), "cover.png") = 0)
    #local Peel_BF = concat(substr(Mask, 1, Peel_N - 9), Kind, ".png");
  #end #end
  #if (strlen(Peel_BF) > 0) #if (!file_exists(Peel_BF)) #local Peel_BF = ""; #end #end
  Peel_BF
#end
#macro Peel_Layer_Of(Mask)
  #local Peel_LF = Peel_Beside(Mask, "layer");
  #if (strlen(Peel_LF) = 0) #local Peel_LF = Mask; #end
  Peel_LF
#end

// a colour that darkens what is under it by D (0 .. 1) towards the dirt
#macro Peel_Crevice_Filter(D)
  rgbft <1 - D * (1 - Peel_Crevice_Colour.red), 1 - D * (1 - Peel_Crevice_Colour.green), 1 - D * (1 - Peel_Crevice_Colour.blue), 1, 0>
#end

// the same, with cores (Peel_Core > 0), times the dirt that lies on the
// bare base in every opening, Peel_Base_Dirt: warm (grey wood in the
// blue sky's light read slate blue-grey; old bare wood in a crack is a
// dirty grey-brown)
#ifndef (Peel_Base_Dirt) #declare Peel_Base_Dirt = rgb <1, 0.9, 0.76>; #end
#macro Peel_Core_Filter(D)
  #local Peel_F = Peel_Crevice_Filter(D);
  rgbft <Peel_F.red * Peel_Base_Dirt.red, Peel_F.green * Peel_Base_Dirt.green, Peel_F.blue * Peel_Base_Dirt.blue, 1, 0>
#end

// the crevice map beside a surface's mask or cover (Mask: its file), or ""
#macro Peel_Crevice_Of(Mask)
  Peel_Beside(Mask, "crevice")
#end

// T (in the crevice map CF's space, an image_pattern of map_type MapType)
// darkened in the cracks from the map
#macro Peel_Crevice_By_Map(T, CF, MapType)
  Peel_Crevice_By_Map_Lined(T, CF, MapType, "", "")
#end
// the same, with the thin cracks' lines of the lines map LF (or "": none;
// flat only, MapType 0) in the same layer where the cover Cover holds some
// paint (Lines, below)
#macro Peel_Crevice_By_Map_Lined(T, CF, MapType, LF, Cover)
  #local Peel_K = min(Peel_Crevice_Radius / Peel_Crevice_Range, 1);
  #if (Peel_Core > 0)
    // a core (Cores, below): darkest 0.5 to 1.2 mm in from the paint's
    // edge (a narrow crack's middle, the foot of a wide opening's wall),
    // the base at the edge itself lighter, its broken lip dirty
    #local Peel_C1 = 0.5 * 0.0012 / Peel_Crevice_Range;
    #local Peel_C0 = 0.5 * 0.0005 / Peel_Crevice_Range;
    #local Peel_KD = 1 - (1 - Peel_Crevice) * (1 - Peel_Core);
    #local Peel_Map = color_map {
      [min(0.5 - 0.5 * Peel_K, 0.5 - 2 * Peel_C1) Peel_Core_Filter(Peel_Crevice * 0.35)]
      [min(0.5 - 0.22 * Peel_K, 0.5 - 1.5 * Peel_C1) Peel_Core_Filter(Peel_Crevice * 0.8)]
      [0.5 - Peel_C1 Peel_Core_Filter(Peel_KD)]
      [0.5 - Peel_C0 Peel_Core_Filter(Peel_KD)]
      [0.5 Peel_Core_Filter(Peel_Crevice * 0.75)]
    }
  #else
    #local Peel_Map = color_map {
      [0.5 - 0.5 * Peel_K Peel_Crevice_Filter(Peel_Crevice * 0.35)]
      [0.5 - 0.22 * Peel_K Peel_Crevice_Filter(Peel_Crevice * 0.8)]
      [0.5 Peel_Crevice_Filter(Peel_Crevice)]
    }
  #end
  #if (MapType = 0)
    // (the map's one read, Peel_Map_F, shared with the runs)
    Peel_Map_Read(CF, 0)
    #local Peel_Dirt = pigment { function { Peel_MF_0(x, y, z) } color_map { Peel_Map } }
  #else
    #local Peel_Dirt = pigment { image_pattern { png CF interpolate 2 map_type MapType once } color_map { Peel_Map } }
  #end
  #if (strlen(LF) > 0 & MapType = 0) #local Peel_Dirt = Peel_Lines_Pigment_In(LF, Cover, Peel_Dirt) #end
  texture { T } texture { pigment { Peel_Dirt } }
#end

// T (in unit-square coordinates: already scaled) with the crevice's dark
// layer over it, or the lips' dirt (Lips = 1; 2: on a curl's flat-lying paint)
#macro Peel_Creviced(T, Mask, Width, Height, Lips)
  Peel_Creviced_Around(T, Mask, 0, Width, Height, Lips)
#end
// the same on a cylinder of Radius (> 0; T in its space)
#macro Peel_Creviced_Around(T, Mask, Radius, Width, Height, Lips)
  // the crevice (not the lips: their dirt follows the amount of base
  // nearby, which a distance does not tell) from the crevice map
  #local Peel_CF = "";
  #if (!Lips) #local Peel_CF = Peel_Crevice_Of(Mask); #end
  #if (strlen(Peel_CF) > 0)
    // the map: 0.5 on the cover's edge, falling into the base, Peel_K / 2
    // a radius away (the radius as a part of the map's range); the knots
    // where the rings' fractions (below) fall beside a straight edge
    Peel_Crevice_By_Map(T, Peel_CF, (Radius > 0 ? 2 : 0))
  #elseif (Peel_Crevice_Even & !Lips)
    #local Peel_F = Peel_Crevice_Filter(Peel_Crevice * 0.8);
    texture { T } texture { pigment { color Peel_F } }
  #else
    #if (Lips = 2)
      // a curl's paint where it lies flat (Peel_Curl_Paint), read where it
      // lay: its lip (the crack's edge, half paint) as dirty as the flat
      // paint's, and clean once the rings lie in the opening it left. The
      // flat paint's map below reads the full dirt there: a board's paint
      // never lies so far in the base, but a wide loose sheet lifted above
      // it (no longer cover) does, and it wore the dirt over its whole width
      #local Peel_Map = color_map { [0.02 Peel_Lips_Colour transmit 1] [0.3 Peel_Lips_Colour transmit 1 - Peel_Lips]
        [0.8 Peel_Lips_Colour transmit 1 - Peel_Lips * 0.35] [0.97 Peel_Lips_Colour transmit 1] }
    #elseif (Lips)
      #local Peel_Map = color_map { [0.45 Peel_Lips_Colour transmit 1 - Peel_Lips] [0.8 Peel_Lips_Colour transmit 1 - Peel_Lips * 0.35] [0.97 Peel_Lips_Colour transmit 1] }
    #else
      // a filter: the base times (1 - darkness), tinted by the dirt's colour
      // (its grain still shows, darker), and a little of the dirt itself
      #local Peel_Map = color_map {
        [0.0 Peel_Crevice_Filter(Peel_Crevice * 0.35)]
        [0.25 Peel_Crevice_Filter(Peel_Crevice * 0.8)]
        [0.5 Peel_Crevice_Filter(Peel_Crevice)]
      }
    #end
    #local Peel_Dirt = Peel_Paint_Around(Mask, Radius, Width, Height, Peel_Map)
    texture { T } texture { pigment { Peel_Dirt } }
  #end
#end

// Streaks: with Peel_Streaks > 0 (0 .. 1, how strong) what rain washes out
// of the openings (rust off bare steel, dirt off wood) runs down the paint
// below them in thin streaks, within Peel_Streak_Length (metres, default
// 8 cm) of the opening and fading with the distance, in
// Peel_Streak_Colour. Down is the surface's -y (a flat surface's, a
// cylinder's axis). Read from the mask only: the paint's share on the
// column above a point (16 samples, nearer ones closer together and
// weighing more).
#ifndef (Peel_Streaks) #declare Peel_Streaks = 0; #end
#ifndef (Peel_Streak_Length) #declare Peel_Streak_Length = 0.08; #end
#ifndef (Peel_Streak_Colour) #declare Peel_Streak_Colour = rgb <0.085, 0.032, 0.012>; #end

// T with the streaks layered over it, in a space where the mask is the
// pigment M and a scene unit is SX across and SY up
#macro Peel_Streaked(Peel_ST, Peel_SM, SX, SY)
  #local Peel_L = Peel_Streak_Length / Peel_Unit * SY;
  // thin runs: a noise drawn out along y, a few millimetres across
  #local Peel_SRuns = pigment { bozo turbulence <0.3, 0, 0>
    color_map { [0.35 Peel_Streak_Colour transmit 1] [0.7 Peel_Streak_Colour transmit 1 - Peel_Streaks] [1 Peel_Streak_Colour transmit 1 - Peel_Streaks] }
    scale <0.003 / Peel_Unit * SX, 0.05 / Peel_Unit * SY, 0.003 / Peel_Unit * SX> }
  // (the clean side the same colour, all transmitted: a blend lightens nothing)
  #local Peel_Clean = pigment { Peel_Streak_Colour transmit 1 }
  // above the surface's top (y > 1) there is only paint
  #local Peel_SM1 = pigment { object { box { <-1e6, -1e6, -1e6>, <1e6, 1, 1e6> } pigment { rgb 1 } pigment { Peel_SM } } }
  #local Peel_Above = pigment { average pigment_map {
    #for (Peel_K, 1, 16)
      [17 - Peel_K Peel_SM1 translate <0, -Peel_L * Peel_K * Peel_K / 256, 0>]
    #end
  } }
  #local Peel_Streak = pigment { pigment_pattern { Peel_Above } pigment_map { [0.45 Peel_SRuns] [0.985 Peel_Clean] } }
  texture { Peel_ST }
  texture { pigment { Peel_Streak } }
#end

// Cover: a surface's cover map beside its mask (build/peel --export
// cover writes NAME_SURFACE_cover.png; make's simulations do) is the mask
// with the paint that came loose but lies flat over the base counted as
// paint. Where it is found, the flat surface is shaded from it instead of
// the mask: the base under a loose sheet is paint there, so no line of
// base, of crevice darkening or of the lips' dirt is drawn where the sheet
// meets the paint round it (it would run round every peel at the sheet's
// width, like a sticker's border), and the lips' dirt and the crevices
// lie only where the base shows. Without it, the mask (as before).
#macro Peel_Cover_Of(Mask)
  #local Peel_CF = Peel_Beside(Mask, "cover");
  #if (strlen(Peel_CF) = 0) #local Peel_CF = Mask; #end
  Peel_CF
#end

// the paint layer's texture (Peel_Paint_Layer, Peel_Thickness): T (in the unit square) on
// its top and in the openings, Peel_Broken_Edge on its edges' upper part
// (the cover Mask from Peel_Edge_Low to Peel_Edge_High) where the paint
// broke (the mask Mask0 turns from base to paint there too: not where a
// loose sheet lifts into a curl, whose paint goes on into the curl)
#macro Peel_Thick_Texture(T, Mask, Mask0, Width, Height)
  // with cores (Peel_Core > 0) the broken edge lies where the layer's
  // height field slopes (its layer map), not in a crack it closed: there
  // the core's dark shows, as wide as the opening, where the broken edge
  // drew every narrow crack one even dark stroke
  #local Peel_EM = Mask;
  #if (Peel_Core > 0) #local Peel_EM = Peel_Layer_Of(Mask); #end
  texture {
    image_pattern { png Peel_EM interpolate 2 once }
    texture_map {
      [Peel_Edge_Low - 0.05 T]
      [Peel_Edge_Low
        image_pattern { png Mask0 interpolate 2 once }
        texture_map { [0.5 T] [0.8 Peel_Broken_Edge scale <1 / Width, 1 / Height, 1>] }]
      [Peel_Edge_High
        image_pattern { png Mask0 interpolate 2 once }
        texture_map { [0.5 T] [0.8 Peel_Broken_Edge scale <1 / Width, 1 / Height, 1>] }]
      [Peel_Edge_High + 0.05 T]
    }
    scale <Width, Height, 1>
  }
#end

// Hairlines: a crack finer than a mask pixel leaves the mask a little
// below 1 (the paint's share of the pixel), so the base would show in
// that share only: a faint line of the base's own colour (pale wood reads
// paler than a dark paint). A real hairline reads dark: the shadow of its
// walls and the dirt in it reach wider than the opening. With Peel_Edge >
// 0, where the mask (the cover) falls from 0.98 to Peel_Edge_High the
// paint darkens towards Peel_Crevice_Colour, by Peel_Hairline (0 .. 1,
// default 0.75) at Peel_Edge_High and below; the base in that share too,
// as the map falls from Peel_Edge_High to 0.45 (a hairline's pixel holds
// a quarter to a half of paint), fading out below 0.2 (the middle of a
// wide opening keeps its own light). Up close (Peel_Paint_Layer) the
// hairline is a groove in the layer, one map pixel wide, whose walls
// caught the sun: now they are dark as well.
#ifndef (Peel_Hairline) #declare Peel_Hairline = 0.75; #end
// Cores: with Peel_Core > 0 (0 .. 1, how dark; 0 unless declared: the
// hairlines' one even dark above) a crack reads darkest in its middle and
// dirty, not dark, at its lips, as real cracks do (the shadow of the walls
// deepest at the bottom, dirt smeared on the lips): the paint darkens
// towards Peel_Core_Colour by Peel_Core where the mask (the cover) is 0.5
// (a crack's middle, or the line where a wider opening's paint ends),
// Peel_Hairline at 0.75, and only towards Peel_Lips_Colour by 0.45
// Peel_Hairline at 0.88, nothing from 0.96 (the mask's bilinear fringe
// beside a thin crack stays paint); the base in the crack by
// Peel_Core over the mask's 0.3 ... Peel_Edge_High (a crack a pixel or
// two across), fading out below 0.15 (a wide opening's middle keeps its
// own light). Then a crack's darkness and width follow its opening
// (a hairline, the mask 0.85 ... 0.95, a thin dirty line; a crack of two
// pixels a black core with dirty lips) instead of every crack's fringe
// one even stroke of dark.
#ifndef (Peel_Core) #declare Peel_Core = 0; #end
#ifndef (Peel_Core_Colour) #declare Peel_Core_Colour = rgb <0.03, 0.024, 0.018>; #end
// Lines: with a lines map beside a surface's mask or cover (build/peel
// --export lines writes NAME_SURFACE_lines.png, make's simulations do: the
// distance to the nearest thin crack's middle, a crack of four mask pixels
// across at most) every thin crack is drawn as a dark line Peel_Line_Width
// wide (metres, 1.5 mm unless declared), darkened towards the cores' colour
// (Peel_Core_Colour with cores, else Peel_Crevice_Colour) by Peel_Line
// (0 .. 1; 0 unless declared: the figures that declare it draw lines, the
// others as before), over the paint and the base alike. The
// mask draws such a crack as each pixel's share of it, which rises and
// falls along it as it passes a pixel's centre or runs between two: beads
// or dashes; the distance is even along it. Its width is the figure's to
// choose: the real line is a fraction of a millimetre, far below a far
// view's pixel, where the dirt and shadow in it still read as a dark line
// of about a pixel, so a figure declares about its own pixel (the door's
// far view 2.6 mm, its close view 1.4 mm). It should be at least two mask
// pixels: narrower, the interpolated distance no longer reaches its half
// where a crack runs between two pixels' centres, and the beads come back.
// The line is drawn in the hairlines' own layer (Peel_Hairlined): every
// layer of a texture is lit on its own, and a layer more cost the far
// door a quarter more of its render.
#ifndef (Peel_Line_Width) #declare Peel_Line_Width = 0.0015; #end
#ifndef (Peel_Line) #declare Peel_Line = 0; #end
// the lines map's range, metres (maps.h's PEEL_LINES_RANGE)
#declare Peel_Line_Range = 0.004;
// the lines map beside Mask (its file), or "" without one or lines
#macro Peel_Lines_Of(Mask)
  #local Peel_LF = "";
  #if (Peel_Line > 0 & Peel_Line_Width > 0) #local Peel_LF = Peel_Beside(Mask, "lines"); #end
  Peel_LF
#end
// Varied lines: with Peel_Line_Vary > 0 (0 .. 1, 1 unless declared; 0:
// every line the one even stroke above) no two stretches of a line are
// drawn alike, as real cracks are not: a noise along it (a couple of
// centimetres long) sets its width, from Peel_Line_Narrow to
// Peel_Line_Wide of Peel_Line_Width, and its darkness with it (a stretch
// nearly closed is narrow and paler, never the paint's own: at least
// 1 - 0.25 Peel_Line_Vary of Peel_Line (in sRGB a line's darkness falls
// faster than its opacity); a wider one darker, up to 1 + 0.12
// Peel_Line_Vary of it, the dirt in it), and a fine noise (0.4 mm) frays its edges by Peel_Line_Ragged of
// the width. Beyond its edge, out to twice its half-width, the dirt that
// gathers on a crack's lips (Peel_Lips_Colour, by Peel_Line_Dirt of
// Peel_Line where the line is widest, a tenth of that where narrowest):
// narrow and patchy, no halo. Peel_Line_Narrow stays at or above about
// half a mask pixel over Peel_Line_Width's half (the beads, above). The
// noises lie in the surface's own units: Peel_Line_Space, the transform
// from the lines map's unit square to them (Peel_Flat and
// Peel_Layers_Stack declare it; the unit square without one).
#ifndef (Peel_Line_Vary) #declare Peel_Line_Vary = 1; #end
#ifndef (Peel_Line_Narrow) #declare Peel_Line_Narrow = 0.8; #end
#ifndef (Peel_Line_Wide) #declare Peel_Line_Wide = 1.5; #end
#ifndef (Peel_Line_Ragged) #declare Peel_Line_Ragged = 0.6; #end
#ifndef (Peel_Line_Dirt) #declare Peel_Line_Dirt = 0.25; #end
// a pigment (in the unit square): the lines of the lines map LF, dark to
// half their width and clear at it (both in the linear part of the
// interpolated distance, beyond the crack's own pixel), Else elsewhere
#macro Peel_Lines_Pigment(LF, Else)
  #local Peel_H = min(0.5 * Peel_Line_Width / Peel_Line_Range, 1);
  #local Peel_LC = Peel_Crevice_Colour;
  #if (Peel_Core > 0) #local Peel_LC = Peel_Core_Colour; #end
  #if (Peel_Line_Vary > 0)
    #ifdef (Peel_Line_Space) #local Peel_LS = transform { Peel_Line_Space }; #else #local Peel_LS = transform { scale 1 }; #end
    Peel_Map_Read(LF, 1)
    #local Peel_LA = function { pattern { bozo scale 0.02 / Peel_Unit transform { Peel_LS inverse } } }
    #local Peel_LR = function { pattern { bozo scale 0.0004 / Peel_Unit transform { Peel_LS inverse } } }
    #local Peel_N = Peel_Line_Narrow;
    #local Peel_W = Peel_Line_Wide - Peel_Line_Narrow;
    #local Peel_R = Peel_Line_Ragged * Peel_Line_Vary;
    // the width here as a part of Peel_Line_Width
    #local Peel_LW = function(x, y, z) { max(0.2, Peel_N + Peel_W * min(1, max(0, (Peel_LA(x, y, z) - 0.3) / 0.4))
                                         + Peel_R * (Peel_LR(x, y, z) - 0.5)) }
    // the line's darkness and its lips' dirt, both with the width
    #local Peel_LK = pigment { function { Peel_LA(x, y, z) } color_map {
      [0.3 Peel_LC transmit 1 - Peel_Line * (1 - 0.25 * Peel_Line_Vary)]
      [0.7 Peel_LC transmit 1 - min(1, Peel_Line * (1 + 0.12 * Peel_Line_Vary))] } }
    #local Peel_LG = pigment { function { Peel_LA(x, y, z) } color_map {
      [0.3 Peel_Lips_Colour transmit 1 - 0.1 * Peel_Line_Dirt * Peel_Line * Peel_Line_Vary]
      [0.7 Peel_Lips_Colour transmit 1 - Peel_Line_Dirt * Peel_Line * Peel_Line_Vary] } }
    // 0.5 at the line's edge, 1 at twice its half-width and wherever the
    // map reaches its range (the paint far from any line is Else alone)
    // (the distance read once: an argument)
    #local Peel_LV = function(Peel_LV_D, Peel_LV_W) { min(1, max(Peel_LV_D / (2 * Peel_H * Peel_LV_W), (Peel_LV_D - 0.75) * 4)) }
    pigment { function { Peel_LV(Peel_MF_1(x, y, z), Peel_LW(x, y, z)) }
      pigment_map { [0 Peel_LK] [0.25 Peel_LK] [0.5 Peel_LG] [1 Else] } }
  #else
    pigment { image_pattern { png LF interpolate 2 once }
      pigment_map { [0 Peel_LC transmit 1 - Peel_Line] [0.5 * Peel_H Peel_LC transmit 1 - Peel_Line] [Peel_H Else] } }
  #end
#end
// the same on what shows in a crack (the base, a layer under the top
// coat): only where the cover Cover (its file) holds some paint, so a thin
// crack that runs on across another's wide opening draws no line over
// the bare base there
#macro Peel_Lines_Pigment_In(LF, Cover, Else)
  #local Peel_LI = Peel_Lines_Pigment(LF, Else)
  // (the cover through Peel_Mask_Pigment: the surface's one read of it)
  pigment { pigment_pattern { Peel_Mask_Pigment(Cover) } pigment_map { [0.1 Else] [0.3 Peel_LI] } }
#end
// T (in the unit square) with the thin cracks' lines over it, from the
// lines map beside Mask, or T without one (a layer of its own: Peel_Hairlined
// draws them in its layer)
#macro Peel_Lined(T, Mask)
  #local Peel_LF = Peel_Lines_Of(Mask);
  #local Peel_Clear = pigment { rgbt 1 };
  // the runs of dirt below the openings (Runs, below) in the same layer,
  // where Peel_Flat declared them (the paint's side of the mask only,
  // from the middle of its edge: beyond it the texture is the base's)
  #ifdef (Peel_Runs_Under)
    #local Peel_Clear = pigment { pigment_pattern { Peel_Mask_Pigment(Mask) } pigment_map { [0.5 rgbt 1] [0.75 Peel_Runs_Under] } }
  #end
  #if (strlen(Peel_LF) > 0)
    #local Peel_LP = Peel_Lines_Pigment(Peel_LF, Peel_Clear)
    texture { T }
    texture { pigment { Peel_LP } }
  #else
    #ifdef (Peel_Runs_Under) texture { T } texture { pigment { Peel_Clear } } #else T #end
  #end
#end
// T (in the unit square) with the hairlines' dark over it: the paint's
// (Base 0) or the base's (Base 1), and the thin cracks' lines (Lines above)
#macro Peel_Hairlined(T, Mask, Base)
  #if (Peel_Core > 0 & Peel_Edge > 0)
    #local Peel_KC = Peel_Core_Colour;
    #if (Base)
      #local Peel_HM = color_map { [0.15 Peel_KC transmit 1] [0.3 Peel_KC transmit 1 - Peel_Core]
        [Peel_Edge_High Peel_KC transmit 1 - Peel_Core] [0.98 Peel_KC transmit 1] }
    #else
      #local Peel_HM = color_map { [0.5 Peel_KC transmit 1 - Peel_Core] [0.75 Peel_KC transmit 1 - Peel_Hairline]
        [0.88 Peel_Lips_Colour transmit 1 - 0.45 * Peel_Hairline] [0.96 Peel_Lips_Colour transmit 1] }
    #end
    Peel_Hairline_Layer(T, Mask, Peel_HM, Base)
  #elseif (Peel_Hairline > 0 & Peel_Edge > 0)
    #local Peel_HC = Peel_Crevice_Colour;
    #if (Base)
      #local Peel_HM = color_map { [0.2 Peel_HC transmit 1] [0.45 Peel_HC transmit 1 - Peel_Hairline]
        [Peel_Edge_High Peel_HC transmit 1 - Peel_Hairline] [0.98 Peel_HC transmit 1] }
    #else
      #local Peel_HM = color_map { [Peel_Edge_High Peel_HC transmit 1 - Peel_Hairline] [0.98 Peel_HC transmit 1] }
    #end
    Peel_Hairline_Layer(T, Mask, Peel_HM, Base)
  #else
    Peel_Lined(T, Mask)
  #end
#end
// T with one layer over it: the mask through the colour map HM, and the
// lines (when a lines map lies beside Mask) over that (on the base, Base 1,
// only where Mask holds some paint)
#macro Peel_Hairline_Layer(T, Mask, HM, Base)
  #local Peel_HP = pigment { image_pattern { png Mask interpolate 2 once } color_map { HM } }
  // the runs of dirt below the openings (Runs, below) in the same layer,
  // on the paint where Peel_Flat declared them
  #ifdef (Peel_Runs_Under) #if (!Base)
    // (from the hairline's lips on: from 0.985 on, the mask's fringe
    // beside every crack, 0.9 to 0.985, was neither, a pale line along
    // it)
    #local Peel_HP = pigment { pigment_pattern { Peel_Mask_Pigment(Mask) } pigment_map { [0.88 Peel_HP] [0.96 Peel_Runs_Under] } }
  #end #end
  #local Peel_LF = Peel_Lines_Of(Mask);
  #if (strlen(Peel_LF) > 0)
    #if (Base) #local Peel_HP = Peel_Lines_Pigment_In(Peel_LF, Mask, Peel_HP)
    #else #local Peel_HP = Peel_Lines_Pigment(Peel_LF, Peel_HP) #end
  #end
  texture { T }
  texture { pigment { Peel_HP } }
#end
// Runs: with Peel_Runs > 0 (0 .. 1, how dark; 0 unless declared) the
// dirt that rain washes out of every opening runs DOWN the paint below
// it: darkest on the lower lip (the first few millimetres under a crack
// or a peel's edge, where the water stands and drops its dust), then in
// streaks a few millimetres wide, some long and some short, over a
// fainter wash, fading out Peel_Run_Length (metres, 5 cm unless
// declared) below the opening; nothing above it (a crack's upper lip
// stays as clean as the paint). In Peel_Run_Colour (a grey-brown dust).
// Read from the surface's crevice map (--export crevice; without one, no
// runs): the distance to the nearest opening at the point and at five
// points above it, its lip (where the opening lies above) and the nearest
// weighing most (and the lip of the nearest thin crack, from its lines
// map where there is one: a hairline lets the rain in too, less), in the hairlines' own layer (a layer
// more cost the far door a quarter of its render). Down is the surface's
// -y. With Peel_Curl_Runs = 1 (0 unless declared) a loose sheet lying
// flat wears the same runs (Peel_Curl_Paint): a layer more on the curls,
// lit again, which cost the far door 5 % and the close wall more (the
// runs lie below the openings, the sheets mostly beside them).
#ifndef (Peel_Runs) #declare Peel_Runs = 0; #end
#ifndef (Peel_Run_Length) #declare Peel_Run_Length = 0.05; #end
#ifndef (Peel_Run_Colour) #declare Peel_Run_Colour = rgb <0.065, 0.05, 0.035>; #end
#ifndef (Peel_Curl_Runs) #declare Peel_Curl_Runs = 0; #end
// the runs' strength 0 .. 1 as a pigment over the unit square of a
// surface Width x Height whose cover is Mask (its file), from the crevice
// map beside it (which must be there)
// (kept for the last surface asked for, as Peel_Mask_Pigment keeps its
// mask: the flat paint and its curls' paint share one read of each map)
#macro Peel_Runs_Pigment(Mask, Width, Height)
  #ifndef (Peel_RP_Name) #declare Peel_RP_Name = ""; #end
  #if (strcmp(Peel_RP_Name, concat(Mask, str(Width, 0, 6), str(Height, 0, 6))) != 0)
    #declare Peel_RP_Name = concat(Mask, str(Width, 0, 6), str(Height, 0, 6));
    #declare Peel_RP_Pigment = Peel_Runs_Make(Mask, Width, Height)
  #end
  Peel_RP_Pigment
#end
#macro Peel_Runs_Make(Mask, Width, Height)
  #local Peel_RF = Peel_Crevice_Of(Mask);
  Peel_Map_Read(Peel_RF, 0)
  // The fall down the paint, as a sum of hats of the distance to the
  // nearest opening read at points above the point (each 1 at the
  // opening, or in it, falling to 0 its width away). The distance does
  // not tell up from across, so a hat as wide as the run drew a halo
  // beside every upright crack: the hats are narrow, Peel_RG (0.08 of
  // Peel_Run_Length, 4 mm), as far apart as they are wide, so they join
  // into one even fall (narrow ones further apart drew each crack again
  // as a faint line at each offset below it), none wider than its
  // offset (a point above an opening reads none: its upper lip stays
  // clean):
  // - the lip: the point's own distance, where the opening lies above it:
  //   then the distance 2 mm above is less than its own plus 2 mm (where
  //   it lies below, the same: the upper lip reads none), so the fall runs
  //   on up to the lip itself (from the first point above alone a pale
  //   line ran along under every crack);
  // - four points Peel_RG apart below it, the weights Peel_RW falling
  //   (a faint wash further down, a wide hat at 0.6 of the length, and
  //   the distances each read again where a function used them twice,
  //   cost the far door a tenth of its render);
  // below them the streaks alone, long and faint.
  #local Peel_RG = 0.08 * Peel_Run_Length;
  #local Peel_RW = array[4] {0.5, 0.4, 0.3, 0.2}
  #local Peel_RS0 = 0.002;
  #local Peel_RL = 1 / Peel_Unit / Height;
  // the crevice map's distance into the paint (metres; 0 in an opening)
  #local Peel_RC = function(Peel_R_X, Peel_R_Y, Peel_R_O) {
    select(1 - Peel_R_Y - Peel_RL * Peel_R_O, Peel_Crevice_Range,
      max(0, (Peel_MF_0(Peel_R_X, Peel_R_Y + Peel_RL * Peel_R_O, 0) - 0.5) * 2 * Peel_Crevice_Range)) }
  #local Peel_RN = function(Peel_RN_D, Peel_RN_W) { max(0, 1 - Peel_RN_D / Peel_RN_W) }
  // the opening above: 1 where it is (0 where it lies below)
  #local Peel_RU = function(Peel_RU_0, Peel_RU_S) { min(1, max(0, 4 * (Peel_RU_0 + Peel_RS0 - Peel_RU_S) / Peel_RS0)) }
  // (each distance read once: an argument)
  #local Peel_RL2 = function(Peel_RL_0, Peel_RL_S, Peel_RL_W) { Peel_RU(Peel_RL_0, Peel_RL_S) * Peel_RN(Peel_RL_0, Peel_RL_W) }
  #local Peel_RCL = function(Peel_R_X, Peel_R_Y) {
    0.55 * Peel_RL2(Peel_RC(Peel_R_X, Peel_R_Y, 0), Peel_RC(Peel_R_X, Peel_R_Y, Peel_RS0), Peel_RG) }
  // (and the lip of the nearest thin crack, from the lines map where
  // there is one, its reach Peel_Line_Range: a hairline lets the rain
  // in too, less; its run is short)
  #local Peel_RLF = Peel_Beside(Mask, "lines");
  #if (strlen(Peel_RLF) > 0)
    Peel_Map_Read(Peel_RLF, 1)
    #local Peel_RHD = function(Peel_R_X, Peel_R_Y, Peel_R_O) {
      select(1 - Peel_R_Y - Peel_RL * Peel_R_O, Peel_Line_Range, Peel_MF_1(Peel_R_X, Peel_R_Y + Peel_RL * Peel_R_O, 0) * Peel_Line_Range) }
    #local Peel_RLip = function(Peel_R_X, Peel_R_Y) { max(Peel_RCL(Peel_R_X, Peel_R_Y),
      0.45 * Peel_RL2(Peel_RHD(Peel_R_X, Peel_R_Y, 0), Peel_RHD(Peel_R_X, Peel_R_Y, Peel_RS0), min(Peel_RG, 0.9 * Peel_Line_Range))) }
  #else
    #local Peel_RLip = function(Peel_R_X, Peel_R_Y) { Peel_RCL(Peel_R_X, Peel_R_Y) }
  #end
  // streaks: a noise drawn out along y (4 mm across, 5 cm along); a
  // long streak where it is high, a wash where low (one noise, no
  // turbulence: every paint point of a far view pays for it)
  #local Peel_RS = function { pattern { bozo scale <0.004 / Peel_Unit / Width, 0.05 / Peel_Unit / Height, 1> } }
  #local Peel_RV = function(Peel_R_X, Peel_R_Y) {
    (Peel_RLip(Peel_R_X, Peel_R_Y)
     + Peel_RW[0] * Peel_RN(Peel_RC(Peel_R_X, Peel_R_Y, Peel_RG), Peel_RG) + Peel_RW[1] * Peel_RN(Peel_RC(Peel_R_X, Peel_R_Y, 2 * Peel_RG), Peel_RG)
     + Peel_RW[2] * Peel_RN(Peel_RC(Peel_R_X, Peel_R_Y, 3 * Peel_RG), Peel_RG) + Peel_RW[3] * Peel_RN(Peel_RC(Peel_R_X, Peel_R_Y, 4 * Peel_RG), Peel_RG))
    * (0.3 + 0.7 * min(1, max(0, (Peel_RS(Peel_R_X, Peel_R_Y, 0) - 0.35) * 3))) }
  #local Peel_RP = pigment { function { min(1, 1.3 * Peel_RV(x, y)) }
    color_map { [0 Peel_Run_Colour transmit 1] [1 Peel_Run_Colour transmit 1 - Peel_Runs] } }
  Peel_RP
#end
#macro Peel_Flat(Width, Height, Mask0, PaintT, BaseT)
  // the lines' noises in the surface's units (Varied lines)
  #declare Peel_Line_Space = transform { scale <Width, Height, 1> };
  #local Peel_B = Peel_Grimy(BaseT, Width, Height, Mask0)
  #local Peel_P = Peel_Grimy(PaintT, Width, Height, Mask0)
  #local Mask = Peel_Cover_Of(Mask0);
  #if (Peel_Crevice > 0) #local Peel_B = Peel_Creviced(Peel_B, Mask, Width, Height, 0) #end
  #if (Peel_Lips > 0) #local Peel_P = Peel_Creviced(Peel_P, Mask, Width, Height, 1) #end
  #if (Peel_Streaks > 0)
    #local Peel_MP = pigment { image_pattern { png Mask interpolate 2 once } color_map { [0 rgb 0] [1 rgb 1] } }
    #local Peel_P = Peel_Streaked(Peel_P, Peel_MP, 1 / Width, 1 / Height)
  #end
  #if (Peel_Runs > 0) #if (strlen(Peel_Crevice_Of(Mask)) > 0) #local Peel_RP = Peel_Runs_Pigment(Mask, Width, Height) #end #end
  #ifdef (Peel_RP) #declare Peel_Runs_Under = pigment { Peel_RP }; #end
  #local Peel_P = Peel_Hairlined(Peel_P, Mask, 0)
  #ifdef (Peel_Runs_Under) #undef Peel_Runs_Under #end
  #local Peel_B = Peel_Hairlined(Peel_B, Mask, 1)
  // in the unit square (the inner textures scaled back so that they keep
  // scene units), then scaled to the surface
  #local Peel_TU = texture {
    // the mask covers the unit square, row 0 at y = 1; once: no wrap
    pigment_pattern { Peel_Mask_Pigment(Mask) }
    texture_map { [0.5 - Peel_Edge Peel_B] [0.5 + Peel_Edge Peel_P] }
  }
  #local Peel_T = texture { Peel_TU scale <Width, Height, 1> }
  #local Peel_Th = Peel_Thickness_Of();
  #if (Peel_Th > 0)
    union {
      box { <0, 0, 0>, <Width, Height, Peel_Depth> texture { Peel_T } }
      // the paint's own layer: the layer map (or the cover, or the mask)
      // as a height field, the paint Peel_Th proud of the base, its edges
      // a slope about two map pixels wide (the layer map is smoothed: a
      // one-pixel cliff stepped with the pixels and drew black beads along
      // every wide crack) (parts below 1 % of the thickness are left out: the
      // box's face is the base there). The slope's upper part is the
      // paint's broken edge (Peel_Thick_Texture), the top the paint.
      height_field { png Peel_Layer_Of(Mask) smooth water_level 0.01
        rotate -x * 90 scale <Width, Height, Peel_Th>
        Peel_Thick_Texture(Peel_TU, Mask, Mask0, Width, Height)
      }
    }
  #else
    box { <0, 0, 0>, <Width, Height, Peel_Depth> texture { Peel_T } }
  #end
#end
