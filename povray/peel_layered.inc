// peel_layered.inc: part of peel.inc (which includes it; include
// peel.inc, not this file): a flat surface of several paint layers.

// Peel_Layered(Width, Height, Masks, N, Textures, HasCurls, Curls, UnderT): a
// flat surface of N paint layers (a scene's `layers`): Masks[K] the mask of
// layer K + 1 (top first), Textures an array of N + 1 textures, the layers'
// top first and the base last. Where a layer's mask shows it, it is seen;
// where it is open, the next layer down, and so on to the base. The curls
// are the top layer's (its texture on them). The generated
// NAME_SURFACE_Layered(Textures, UnderT) macros call it.
// Peel_Layers_Stack(Masks, N, Textures, ToMask, MapType): a stack of paints
// as one texture, built in the masks' space from the base up: each texture
// brought there by the transform ToMask, each mask an image_pattern of
// map_type MapType (0 flat, 2 round a cylinder), the result taken back by
// ToMask's inverse, so every texture keeps its own coordinates.
// The top layer is shaded from its cover map where one lies beside its
// mask, as a single paint is (peel.inc, "Cover"): its loose sheets show
// the top coat, not the layer under it, so no sheet's outline is drawn.
// a texture under a layered surface's top coat, darkened in its cracks:
// from the crevice map CF (with the top coat's thin cracks' lines of the
// lines map LF, or "", where the top coat's cover Cover holds some paint), or evenly without one when Peel_Crevice is the
// default (as a single paint's base; a declared Peel_Crevice without a
// map leaves it as it is: the rings are not drawn through a stack)
#macro Peel_Under_Top(T, CF, MapType, LF, Cover)
  #if (strlen(CF) > 0)
    Peel_Crevice_By_Map_Lined(T, CF, MapType, LF, Cover)
  #elseif (Peel_Crevice > 0 & Peel_Crevice_Even)
    #local Peel_F = Peel_Crevice_Filter(Peel_Crevice * 0.8);
    texture { T } texture { pigment { color Peel_F } }
  #else
    T
  #end
#end
// What shows in the top coat's cracks (the layers under it, the base) is
// darkened as a single paint's base is, from the top coat's crevice map.
// Its thin cracks are drawn as lines from its lines map, as Peel_Flat's
// (peel_flat.inc, "Lines"), on a flat stack. Peel_Layers_Hairline 1 (default 0: the stack as before) draws the top
// coat's hairlines dark as Peel_Flat does (Peel_Hairlined, on a flat
// stack only: its pattern lies in the unit square), on the paint's share
// of their pixels (the layers under it are patterned textures, which
// POV-Ray cannot layer over): a crack that stays stuck is otherwise a
// line a pixel's share paler or darker, unseen.
#ifndef (Peel_Layers_Hairline) #declare Peel_Layers_Hairline = 0; #end
// Edges between coats: where a layer under the top coat has gone in its
// turn, its broken edge shows as a line of its own between it and what
// lies under it, when the scene declares Peel_Layer_Edges, an array of
// N + 1 textures (as Textures: entry K the edge of layer K + 1; entries
// 0 and N, and any left undeclared, have none): a torn paper's pale,
// fibrous body (Peel_Wallpaper_Edge), an old coat's step (Peel_Step_Edge:
// dark, in its own shade). It lies where the layer's mask crosses 0.4 to
// 0.65 (with Peel_Edge above 0.1): a mask pixel or so wide. Without it a
// layer ended in a blend, no edge between coats.
#macro Peel_Layers_Stack(Masks, N, Textures, ToMask, MapType)
  #local Peel_CF = "";
  #if (Peel_Crevice > 0) #local Peel_CF = Peel_Crevice_Of(Masks[0]); #end
  // the top coat's thin cracks drawn on what shows in them too (Lines)
  #local Peel_LF = "";
  #if (MapType = 0) #local Peel_LF = Peel_Lines_Of(Masks[0]); #end
  #local Peel_LCover = Peel_Cover_Of(Masks[0]);
  // the lines' noises in the surface's units (peel_flat.inc, "Varied lines")
  #declare Peel_Line_Space = transform { ToMask inverse };
  #local Peel_T = Peel_Under_Top(texture { Textures[N] transform ToMask }, Peel_CF, MapType, Peel_LF, Peel_LCover)
  #local Peel_K = N - 1;
  #while (Peel_K >= 0)
    #local Peel_M = Masks[Peel_K];
    #if (Peel_K = 0) #local Peel_M = Peel_Cover_Of(Peel_M); #end
    #local Peel_L = texture { Textures[Peel_K] transform ToMask }
    #if (Peel_K > 0) #local Peel_L = Peel_Under_Top(Peel_L, Peel_CF, MapType, Peel_LF, Peel_LCover) #end
    // the top coat's thin cracks as even lines (peel_flat.inc, "Lines"),
    // on a flat stack, over the top coat's share of their pixels: in the
    // hairlines' layer, or a layer of their own without it
    #if (Peel_K = 0 & MapType = 0)
      #if (Peel_Layers_Hairline)
        #local Peel_L = Peel_Hairlined(Peel_L, Peel_M, 0)
      #else
        #local Peel_L = Peel_Lined(Peel_L, Peel_M)
      #end
    #end
    // a layer under the top coat with an edge of its own (Peel_Layer_Edges)
    #local Peel_LE = 0;
    #ifdef (Peel_Layer_Edges) #if (Peel_K > 0 & Peel_Edge > 0.1)
      #ifdef (Peel_Layer_Edges[Peel_K]) #local Peel_LE = 1; #end
    #end #end
    #if (Peel_LE)
      #local Peel_EL = Peel_Under_Top(texture { Peel_Layer_Edges[Peel_K] transform ToMask }, Peel_CF, MapType, Peel_LF, Peel_LCover)
      #local Peel_T = texture {
        image_pattern { png Peel_M interpolate 2 map_type MapType once }
        texture_map { [0.5 - Peel_Edge Peel_T] [0.5 - 0.1 Peel_T] [0.5 Peel_EL] [0.5 + 0.15 Peel_L] [0.5 + Peel_Edge Peel_L] }
      }
    #else
      #local Peel_T = texture {
        image_pattern { png Peel_M interpolate 2 map_type MapType once }
        texture_map { [0.5 - Peel_Edge Peel_T] [0.5 + Peel_Edge Peel_L] }
      }
    #end
    #local Peel_K = Peel_K - 1;
  #end
  texture { Peel_T transform { ToMask inverse } }
#end

// Peel_Layers_Texture(Width, Height, Masks, N, Textures): the stack's
// texture over the surface rectangle [0, Width] x [0, Height] (as
// Peel_Layered's board and Peel_Mesh_Layered's body take it).
#macro Peel_Layers_Texture(Width, Height, Masks, N, Textures)
  Peel_Layers_Stack(Masks, N, Textures, transform { scale <1 / Width, 1 / Height, 1> }, 0)
#end

#macro Peel_Layered(Width, Height, Masks, N, Textures, HasCurls, Curls, UnderT)
  #local Peel_LT = Peel_Layers_Texture(Width, Height, Masks, N, Textures)
  #local Peel_Th = Peel_Thickness_Of();
  #if (Peel_Th > 0)
    // the top coat a layer of its thickness, as Peel_Flat's paint
    #local Peel_C = Peel_Cover_Of(Masks[0]);
    #local Peel_Board = union {
      box { <0, 0, 0>, <Width, Height, Peel_Depth> texture { Peel_LT } }
      height_field { png Peel_Layer_Of(Peel_C) smooth water_level 0.01
        rotate -x * 90 scale <Width, Height, Peel_Th>
        Peel_Thick_Texture(texture { Peel_LT scale <1 / Width, 1 / Height, 1> }, Peel_C, Masks[0], Width, Height)
      }
    }
  #else
    #local Peel_Board = box { <0, 0, 0>, <Width, Height, Peel_Depth> texture { Peel_LT } }
  #end
  #if (HasCurls)
    union {
      object { Peel_Board }
      Peel_Curls_Object_Of(Curls, Textures[0], UnderT, 1)
    }
  #else
    object { Peel_Board }
  #end
#end

// Older coats: what shows where a paint has gone is seldom one clean
// layer; earlier coats cling to it in patches (issue 30: "flat beige/grey
// ribbons, no older coats"; then "flat camouflage patches").
// Peel_Older_Coats(T, C1, C2, Share, Size): T (the base, or the layer
// under a coat; a plain texture) with the coat of pigment C1 left on it
// over Share (0 to 1) of it, and the still older C2 showing where C1 in
// its turn flaked off (a quarter of C1's patches, in smaller flakes). An
// old coat breaks as paint does, in flakes: cells about Size across (a
// crackle's, their outlines made ragged), each kept or gone whole, with
// a step at their edge: a dark line a fraction of a millimetre wide where
// the coat's broken edge stands in its own shade, the coat's face round
// it a little dirtier, and the edge's relief (a normal) that catches the
// light. A layered texture (a clear pigment over T where no coat is
// left), so that the crevices' dark can be layered over it as over T.
// Each coat's face is its own (Peel_Old_Coat): chalked and worn.
#ifndef (Peel_Old_Edge_Colour) #declare Peel_Old_Edge_Colour = rgb <0.05, 0.042, 0.032>; #end
// an old coat's broken edge, as an edge between coats (Peel_Layer_Edges)
#declare Peel_Step_Edge = texture {
  pigment { granite scale 0.0008 / Peel_Unit color_map { [0 Peel_Old_Edge_Colour] [0.8 Peel_Old_Edge_Colour * 1.4] [1 Peel_Old_Edge_Colour * 2.4] } }
  finish { ambient 0.02 diffuse 0.6 }
}
#macro Peel_Older_Coats(T, C1, C2, Share, Size)
  #local Peel_S = min(max(Share, 0.01), 0.99);
  // the cells' space: ragged outlines, the same for the cells and their
  // edges (so each edge lies on its cell's outline)
  #local Peel_CW = transform { scale Size }
  #local Peel_Cells = function { pattern { crackle solid turbulence 0.25 octaves 3 lambda 2.5 transform { Peel_CW } } }
  #local Peel_Edges = function { pattern { crackle turbulence 0.25 octaves 3 lambda 2.5 transform { Peel_CW } } }
  // the older coat's own smaller flakes, inside C1's
  #local Peel_Cells2 = function { pattern { crackle solid turbulence 0.3 octaves 3 lambda 2.5 scale Size * 0.45 translate <0.37, 0.11, 0> } }
  #local Peel_Edges2 = function { pattern { crackle turbulence 0.3 octaves 3 lambda 2.5 scale Size * 0.45 translate <0.37, 0.11, 0> } }
  // 0 no coat; 1 .. 2 C1 (its edge at 1); 3 .. 4 C2 (its edge at 3): one
  // value a point through one map
  #local Peel_W = 0.07;
  #local Peel_CF = function(x, y, z) {
    select(Peel_Cells(x, y, z) - (1 - Peel_S), 0,
      select(Peel_Cells2(x, y, z) - 0.75, 1 + min(1, Peel_Edges(x, y, z) / Peel_W),
        3 + min(1, min(Peel_Edges2(x, y, z), Peel_Edges(x, y, z)) / Peel_W))) }
  texture { T }
  texture {
    pigment { function { Peel_CF(x, y, z) / 4 }
      pigment_map {
        [0 rgbt <0, 0, 0, 1>] [0.2499 rgbt <0, 0, 0, 1>]
        [0.25 Peel_Old_Edge_Colour] [0.3 C1] [0.5 C1]
        [0.7499 C1]
        [0.75 Peel_Old_Edge_Colour] [0.8 C2] [1 C2]
      }
    }
    // the edges' relief: the coat's step catches the light on one side
    normal { function { min(1, Peel_Edges(x, y, z) / Peel_W) } 0.35 }
    finish { ambient 0.04 diffuse 0.8 brilliance 0.8 specular 0.01 roughness 0.2 }
  }
#end
// Coats for it, chalky and fine grained (in metres; Peel_Unit scales): a
// cream oil paint, an earlier mid green, a red oxide, a pale distemper.
// Each worn its own way: the grain of its pigment, a chalky bloom in
// patches a centimetre or two across, and the dirt of its years in fine
// specks.
#macro Peel_Old_Coat(Colour)
  pigment { average pigment_map {
    [3 granite scale 0.003 / Peel_Unit color_map { [0 Colour * 0.8] [0.6 Colour] [1 Colour * 1.15] }]
    [1 bozo turbulence 0.4 scale 0.012 / Peel_Unit color_map { [0 Colour * 0.75] [0.55 Colour] [1 Colour * 0.55 + <0.2, 0.2, 0.19>] }]
    [1 granite scale 0.0009 / Peel_Unit color_map { [0 Colour] [0.7 Colour] [0.85 Colour * 0.5] [1 Colour * 0.2] }]
  } }
#end
#declare Peel_Old_Cream = Peel_Old_Coat(rgb <0.44, 0.35, 0.15>)
#declare Peel_Old_Green = Peel_Old_Coat(rgb <0.05, 0.15, 0.075>)
#declare Peel_Old_Red = Peel_Old_Coat(rgb <0.20, 0.065, 0.035>)
#declare Peel_Old_Distemper = Peel_Old_Coat(rgb <0.36, 0.36, 0.31>)
