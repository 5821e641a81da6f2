// peel_round.inc: part of peel.inc (which includes it; include peel.inc,
// not this file): cylinders, the seams of closed charts, boxes, spheres
// and meshes, single and layered.

// Peel_Cylinder(Radius, Height, Mask, HasCurls, Curls, PaintT, BaseT, UnderT):
// a surface of shape = { type = "cylinder"; ... }: a solid cylinder about
// the y axis from y = 0 to Height, the mask wrapped round it (u = 0 faces
// -z and runs towards +x, as the curls' mesh does), the base inside the
// cracks. The generated NAME_SURFACE_Object macros call it for cylinders.
// The paint and base keep their scene coordinates on the body; on the
// curls the paint is uv-mapped in surface coordinates (u round, v up).
#macro Peel_Cylinder(Radius, Height, Mask0, HasCurls, Curls, PaintT, BaseT, UnderT)
  #local Mask = Peel_Cover_Of(Mask0);
  #local Peel_P = texture { PaintT rotate -y * 90 scale <1, 1 / Height, 1> }
  #local Peel_B = texture { BaseT rotate -y * 90 scale <1, 1 / Height, 1> }
  // the crevices and the lips' dirt as on a flat surface, round the axis
  #local Peel_Round = 2 * pi * Radius;
  #if (Peel_Crevice > 0) #local Peel_B = Peel_Creviced_Around(Peel_B, Mask, Radius, Peel_Round, Height, 0) #end
  #if (Peel_Lips > 0) #local Peel_P = Peel_Creviced_Around(Peel_P, Mask, Radius, Peel_Round, Height, 1) #end
  #if (Peel_Streaks > 0)
    #local Peel_MP = pigment { image_pattern { png Mask interpolate 2 map_type 2 once } color_map { [0 rgb 0] [1 rgb 1] } }
    #local Peel_P = Peel_Streaked(Peel_P, Peel_MP, 1, 1 / Height)
  #end
  #local Peel_Body = cylinder { <0, 0, 0>, <0, Height, 0>, Radius
    texture {
      // map_type 2 wraps the unit square round the y axis from +x; turned
      // a quarter so that u = 0 faces -z
      image_pattern { png Mask interpolate 2 map_type 2 once }
      texture_map {
        [0.5 - Peel_Edge Peel_B]
        [0.5 + Peel_Edge Peel_P]
      }
      scale <1, Height, 1> rotate y * 90
    }
  }
  #if (HasCurls)
    union {
      object { Peel_Body }
      Peel_Curls_Object(Curls, PaintT, UnderT)
    }
  #else
    object { Peel_Body }
  #end
#end

// Peel_Mesh(Body, Width, Height, Mask, HasCurls, Curls, PaintT, BaseT, UnderT):
// a surface of shape = { type = "mesh"; file = "x.obj"; }: Body is the
// OBJ's triangles as a mesh2 whose uvs are surface coordinates (u in
// [0, Width], v in [0, Height], as the curls' are), painted with the mask
// by uv_mapping, the base inside the cracks. The generated
// NAME_SURFACE_Object macros call it for meshes. The paint and the base
// are evaluated in surface coordinates (x = u, y = v, z = 0) on the body
// and the curls alike, so a texture follows the paint onto its curl.
// Seams: a chart that closes round (a lathe's, as the vase's: its u = 0
// and u = Width edges are one seam) is declared so by Peel_Chart_Wraps =
// 1 before peel.inc is included: the paint's and the base's patterns,
// evaluated at (u, v, 0), do not repeat at u = Width, so a seam of broken
// pattern would run down the body where the edges meet. Over the last
// Peel_Seam_Blend (scene units, default a tenth of the width) before
// u = Width they fade into the same texture moved on by Width, which at
// u = Width is the texture at u = 0: no seam, and the patterns as they
// were elsewhere (both are evaluated in the band only). The crevices and
// the lips' dirt lie over each of the two as they are, from the maps.
#macro Peel_Seam_Band(Width)
  #ifdef (Peel_Seam_Blend) #local Peel_R = min(Peel_Seam_Blend, Width / 2); #else #local Peel_R = Width / 10; #end
  Peel_R
#end
// A (in the chart's unit square across u) fading into Z over the seam's
// band before u = 1, on a closed chart; else A
#macro Peel_Seam_Join(A, Z, Width)
  #if (Peel_Chart_Wraps)
    texture { gradient x texture_map { [1 - Peel_Seam_Band(Width) / Width A] [1 Z] } }
  #else
    A
  #end
#end
// T (in scene units over the chart) made to meet itself across u = Width
#macro Peel_Seam_Wrapped(T, Width)
  #if (Peel_Chart_Wraps)
    #local Peel_J = Peel_Seam_Join(texture { T scale 1 / Width }, texture { T translate x * Width scale 1 / Width }, Width)
    texture { Peel_J scale Width }
  #else
    T
  #end
#end
// a mesh's texture T (scene units over the chart) in its unit square,
// darkened in the cracks (Lips 0) or dirty along their lips (Lips 1) when
// those are on, its hairlines dark, and wrapped across a closed chart's
// seam
#macro Peel_Mesh_Dressed(T, Mask, Width, Height, Lips)
  #local Peel_A = texture { T scale <1 / Width, 1 / Height, 1> }
  #local Peel_Z = texture { T translate x * Width scale <1 / Width, 1 / Height, 1> }
  #if ((Lips ? Peel_Lips : Peel_Crevice) > 0)
    #local Peel_A = Peel_Creviced(Peel_A, Mask, Width, Height, Lips)
    #if (Peel_Chart_Wraps) #local Peel_Z = Peel_Creviced(Peel_Z, Mask, Width, Height, Lips) #end
  #end
  // the hairlines' dark as on a flat surface (peel.inc, "Hairlines")
  #local Peel_A = Peel_Hairlined(Peel_A, Mask, 1 - Lips)
  #if (Peel_Chart_Wraps) #local Peel_Z = Peel_Hairlined(Peel_Z, Mask, 1 - Lips) #end
  Peel_Seam_Join(Peel_A, Peel_Z, Width)
#end
#macro Peel_Mesh(Body, Width, Height, Mask0, HasCurls, Curls, PaintT0, BaseT, UnderT)
  #local Mask = Peel_Cover_Of(Mask0);
  // the crevices and the lips' dirt as on a flat surface: the uvs are the
  // same unit square
  #local Peel_B = Peel_Mesh_Dressed(BaseT, Mask, Width, Height, 0)
  #local Peel_P = Peel_Mesh_Dressed(PaintT0, Mask, Width, Height, 1)
  // the curls' paint (uv-mapped in scene units) wrapped the same way
  #local PaintT = Peel_Seam_Wrapped(PaintT0, Width)
  #local Peel_Body = object { Body
    texture {
      uv_mapping
      image_pattern { png Mask interpolate 2 once }
      texture_map {
        [0.5 - Peel_Edge Peel_B]
        [0.5 + Peel_Edge Peel_P]
      }
      scale <Width, Height, 1>
    }
  }
  #if (HasCurls)
    // the curls' paint with the lips' dirt read where it lay (by its uvs,
    // as a flat surface's lying paint): a lip lifted to the sun, clean,
    // drew a pale line along every crack of the crate's top. Dirtied
    // before the seam's join (a patterned texture takes no layer over it)
    #if (Peel_Lips > 0)
      #local Peel_CA = Peel_Creviced(texture { PaintT0 scale <1 / Width, 1 / Height, 1> }, Mask, Width, Height, 2)
      #local Peel_CZ = Peel_CA;
      #if (Peel_Chart_Wraps)
        #local Peel_CZ = Peel_Creviced(texture { PaintT0 translate x * Width scale <1 / Width, 1 / Height, 1> }, Mask, Width, Height, 2)
      #end
      #local Peel_CJ = Peel_Seam_Join(Peel_CA, Peel_CZ, Width)
      #local Peel_CPT = texture { Peel_CJ scale <Width, Height, 1> }
    #else
      #local Peel_CPT = PaintT;
    #end
    union {
      object { Peel_Body }
      Peel_Curls_Object(Curls, Peel_CPT, UnderT)
    }
  #else
    object { Peel_Body }
  #end
#end

// Peel_Mesh_Layered(Body, Width, Height, Masks, N, Textures, HasCurls, Curls, UnderT):
// Peel_Layered for a box, a sphere or a mesh: the stack of paints on the
// body by uv_mapping. The generated NAME_SURFACE_Layered macros call it.
#macro Peel_Mesh_Layered(Body, Width, Height, Masks, N, Textures, HasCurls, Curls, UnderT)
  #local Peel_LT = Peel_Layers_Texture(Width, Height, Masks, N, Textures)
  #local Peel_Body = object { Body texture { uv_mapping Peel_LT } }
  #if (HasCurls)
    union {
      object { Peel_Body }
      Peel_Curls_Object(Curls, Textures[0], UnderT)
    }
  #else
    object { Peel_Body }
  #end
#end

// Peel_Cylinder_Layered(Radius, Height, Masks, N, Textures, HasCurls, Curls, UnderT):
// Peel_Layered for a cylinder: the stack wrapped round it as
// Peel_Cylinder wraps its mask. The generated NAME_SURFACE_Layered macros
// call it.
#macro Peel_Cylinder_Layered(Radius, Height, Masks, N, Textures, HasCurls, Curls, UnderT)
  #local Peel_LT = Peel_Layers_Stack(Masks, N, Textures, transform { rotate -y * 90 scale <1, 1 / Height, 1> }, 2)
  #local Peel_Body = cylinder { <0, 0, 0>, <0, Height, 0>, Radius texture { Peel_LT } }
  #if (HasCurls)
    union {
      object { Peel_Body }
      Peel_Curls_Object(Curls, Textures[0], UnderT)
    }
  #else
    object { Peel_Body }
  #end
#end
