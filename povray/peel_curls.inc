// peel_curls.inc: part of peel.inc (which includes it; include peel.inc,
// not this file): the curls' objects and their paint, and Peel_Surface,
// a flat surface with its curls.

// The curls: where a curl's paint turns up from the surface (a flat
// surface's: by more than Peel_Curl_Turn degrees, 30, blending in from
// half that) it carries the lips' dirt as the paint round the opening does
// (Peel_Lips x Peel_Curl_Dirt, default 0.6): that paint was the crack's
// lip; without it the lifted paint, cleaner and tilted to the light, read
// as a pale rim round every lift, brighter than the dirty lips it rises
// from. Paint that came loose but lies flat stays as clean as the paint
// round it (dirt on the whole curl read as a grey halo round each peel
// from afar). Round and meshed surfaces' curls are not in one plane: a
// mesh's (a box's, a sphere's) wear the lips' dirt read where their paint
// lay (Peel_Curl_Paint, by their uvs), a cylinder's stay clean.
// Their underside lies in the curl's own shade, darkened by
// Peel_Curl_Shade (0 .. 1, default 0.35: a filter, its grain still
// shows), which the far views' radiosity pass (without the curls) does
// not give it. Flat is 1 for a flat surface's curls.
// Over it lies the base's dust (Peel_Curl_Dust, 0 .. 1, default 0.55,
// of Peel_Curl_Dust_Colour, a dry grey-brown): the back of paint that
// lay on the base is chalky and dirty, in fine specks and patches, no
// gloss (an even colour read as vinyl); in the surface's coordinates
// (the curl's uvs, where its paint lay), so the dust does not follow the
// strip.
#ifndef (Peel_Curl_Dirt) #declare Peel_Curl_Dirt = 0.6; #end
#ifndef (Peel_Curl_Shade) #declare Peel_Curl_Shade = 0.35; #end
#ifndef (Peel_Curl_Dust) #declare Peel_Curl_Dust = 0.55; #end
#ifndef (Peel_Curl_Dust_Colour) #declare Peel_Curl_Dust_Colour = rgb <0.30, 0.27, 0.22>; #end
// the dust over a curl's underside (Peel_Curl_Dust): specks at most
// Peel_Curl_Dust opaque, thinner patches between, matte
#macro Peel_Curl_Dust_Texture()
  #local Peel_D = Peel_Curl_Dust;
  texture {
    pigment { average pigment_map {
      [2 granite scale 0.0012 / Peel_Unit color_map { [0 Peel_Curl_Dust_Colour transmit 1 - 0.5 * Peel_D] [0.55 Peel_Curl_Dust_Colour transmit 1 - 0.8 * Peel_D] [1 Peel_Curl_Dust_Colour transmit 1 - Peel_D] }]
      [1 bozo scale 0.006 / Peel_Unit color_map { [0 Peel_Curl_Dust_Colour transmit 1 - Peel_D] [1 Peel_Curl_Dust_Colour transmit 1 - 0.3 * Peel_D] }]
    } }
    normal { granite 0.25 scale 0.001 / Peel_Unit }
    finish { ambient 0.03 diffuse 0.75 specular 0 }
  }
#end
// a chip's or a sheet's broken edge (NAME_SURFACE_Flakes' EdgeT,
// povray/flakes.pov): the paint's own colour through its thickness, in
// the edge's shade (Peel_Edge_Shade, 0.3: a filter), not the underside's
// pale back (which drew a white rim round every chip). Two layers: for a
// #declare (#declare E = Peel_Chip_Edge(T)), not inside texture { }
#ifndef (Peel_Edge_Shade) #declare Peel_Edge_Shade = 0.3; #end
#macro Peel_Chip_Edge(PaintT)
  texture { PaintT } texture { pigment { rgbf <1 - Peel_Edge_Shade, 1 - Peel_Edge_Shade, 1 - Peel_Edge_Shade, 1> } }
#end
#ifndef (Peel_Curl_Turn) #declare Peel_Curl_Turn = 30; #end
// The sheet's free edge and the paint that stands steepest beside it
// (turned more than Peel_Curl_Steep degrees, 62 unless declared, blending
// from 12 less) lie in the edge's shade: darkened by Peel_Curl_Edge_Shade
// (0 .. 1, 0.8 unless declared; 0: as the lips). The rim along a sheet's
// free edge (its thickness, under a pixel wide) faces out and up, and a
// low sun lit it several times brighter than the paint beside it: a line
// thinner than the anti-aliasing's samples, drawn as a dotted white line
// round every lifted sheet (wallpaper_close); and a sheet turned to the
// sun read as a pale ghost band beside its opening (primer_close). A
// real broken edge is rough and dirty, half in its own shade.
#ifndef (Peel_Curl_Steep) #declare Peel_Curl_Steep = 62; #end
#ifndef (Peel_Curl_Edge_Shade) #declare Peel_Curl_Edge_Shade = 0.8; #end
#macro Peel_Curls_Object(Curls, PaintT, UnderT)
  Peel_Curls_Object_Of(Curls, PaintT, UnderT, 0)
#end
#macro Peel_Curls_Object_Of(Curls, PaintT, UnderT, Flat)
  Peel_Curls_Object_Lying(Curls, PaintT, PaintT, UnderT, Flat)
#end
// the same, where the curl lies flat its paint LyingT (a flat surface's:
// Peel_Curl_Paint, the lips' dirt as on the paint round it)
#macro Peel_Curls_Object_Lying(Curls, PaintT, LyingT, UnderT, Flat)
  #local Peel_CS = texture { pigment { rgbf <1 - Peel_Curl_Shade, 1 - Peel_Curl_Shade, 1 - Peel_Curl_Shade, 1> } }
  #if (Peel_Curl_Dust > 0)
    #local Peel_CD = Peel_Curl_Dust_Texture()
    #if (Peel_Curl_Shade > 0)
      #local Peel_CU = texture { UnderT } texture { Peel_CD } texture { Peel_CS }
    #else
      #local Peel_CU = texture { UnderT } texture { Peel_CD }
    #end
  #elseif (Peel_Curl_Shade > 0)
    #local Peel_CU = texture { UnderT } texture { Peel_CS }
  #else
    #local Peel_CU = texture { UnderT }
  #end
  // uv_mapping: a curl's uvs are where its paint lay on the surface, so
  // the paint's texture (lettering, stripes, grain) stays on the paint as
  // it curls
  #if (Flat & Peel_Lips * Peel_Curl_Dirt > 0)
    #local Peel_CP = texture { PaintT } texture { pigment { Peel_Lips_Colour transmit 1 - Peel_Lips * Peel_Curl_Dirt } }
    // steeper still (Peel_Curl_Steep): the broken edge's shade as well
    // (one filter for the dirt and the shade: a layer more is lit again)
    #local Peel_CEK = (1 - Peel_Curl_Edge_Shade) * (1 - 0.5 * Peel_Lips * Peel_Curl_Dirt);
    #local Peel_CE = texture { PaintT } texture { pigment { rgbf <Peel_CEK, Peel_CEK, Peel_CEK, 1> } }
    object { Curls
      // by the slope of the curl's paint against the surface's (-z):
      // 1 where it lies flat (clean), dirty where it has turned more than
      // Peel_Curl_Turn degrees (and blending from half that), in its
      // edge's shade where it stands steeper than Peel_Curl_Steep
      #local Peel_S0 = (1 + cos(radians(Peel_Curl_Turn))) / 2;
      #local Peel_S1 = (1 + cos(radians(Peel_Curl_Turn / 2))) / 2;
      #local Peel_S2 = (1 + cos(radians(Peel_Curl_Steep))) / 2;
      #local Peel_S3 = (1 + cos(radians(Peel_Curl_Steep - 12))) / 2;
      #if (Peel_Curl_Edge_Shade > 0 & Peel_S3 < Peel_S0)
        texture { slope { -z }
          texture_map { [Peel_S2 uv_mapping Peel_CE] [Peel_S3 uv_mapping Peel_CP] [Peel_S0 uv_mapping Peel_CP] [Peel_S1 uv_mapping LyingT] } }
      #else
        texture { slope { -z }
          texture_map { [Peel_S0 uv_mapping Peel_CP] [Peel_S1 uv_mapping LyingT] } }
      #end
      interior_texture { uv_mapping Peel_CU } }
  #else
    object { Curls texture { uv_mapping PaintT } interior_texture { uv_mapping Peel_CU } }
  #end
#end

// A flat surface's curls, where they lie flat, wear the lips' dirt as the
// flat paint under them does, from the same map, by their uvs (the
// surface's coordinates): a loose sheet lying over the dirty lips of its
// own opening is as dirty as they are. Clean, each lift had a pale halo
// round it where its sheet hid the lips' dirt. Where the rings lie deep in
// the opening a lifted sheet left (the cover is base there: the sheet no
// longer lies on it), the sheet's paint is clean (Lips = 2's map): with
// the flat paint's map it wore the dirt over its whole width.
// With Peel_Curl_Runs = 1 they wear the runs of dirt below the openings
// (Peel_Runs, peel_flat.inc) as the flat paint does, where the cover is
// paint.
#macro Peel_Curl_Paint(PaintT, Width, Height, Mask0)
  #local Peel_M = Peel_Cover_Of(Mask0);
  #local Peel_P = texture { PaintT scale <1 / Width, 1 / Height, 1> }
  #if (Peel_Lips > 0) #local Peel_P = Peel_Creviced(Peel_P, Peel_M, Width, Height, 2) #end
  #if (Peel_Runs > 0 & Peel_Curl_Runs) #if (strlen(Peel_Crevice_Of(Peel_M)) > 0)
    #local Peel_RP = Peel_Runs_Pigment(Peel_M, Width, Height)
    #local Peel_MC = pigment { Peel_Mask_Pigment(Peel_M) }
    #local Peel_P = texture { Peel_P } texture { pigment { pigment_pattern { Peel_MC } pigment_map { [0.5 rgbt 1] [0.75 Peel_RP] } } }
  #end #end
  #if (Peel_Lips > 0 | (Peel_Runs > 0 & Peel_Curl_Runs))
    texture { Peel_P scale <Width, Height, 1> }
  #else
    PaintT
  #end
#end
#macro Peel_Surface(Width, Height, Mask, HasCurls, Curls, PaintT, BaseT, UnderT)
  #if (HasCurls)
    #local Peel_CPT = Peel_Curl_Paint(PaintT, Width, Height, Mask)
    union {
      Peel_Flat(Width, Height, Mask, PaintT, BaseT)
      Peel_Curls_Object_Lying(Curls, PaintT, Peel_CPT, UnderT, 1)
    }
  #else
    Peel_Flat(Width, Height, Mask, PaintT, BaseT)
  #end
#end
