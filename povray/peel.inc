// peel.inc: turns a surface simulated by peel into one POV-Ray object.
//
//   #include "peel.inc"
//   #include "door.inc"          // written by build/peel into build/door/
//   object { door_panel1_Object(T_Paint, T_Base, T_Underside) translate ... }
//
// A surface lies in the x-y plane from <0,0,0> to <Width,Height,0>, its
// paint facing -z (towards a camera on the -z side); curls rise into z < 0,
// and their uvs are the surface coordinates where their paint lay.
// Put the folder holding the generated .inc and masks on POV-Ray's library
// path (+L build/door), so the mask files are found.
//
// Peel_Surface(Width, Height, Mask, HasCurls, Curls, PaintT, BaseT, UnderT)
//   Width, Height  the surface's size in scene units
//   Mask           file name of the 16-bit mask (1 paint, 0 base)
//   HasCurls       0 when the surface has no curl geometry
//   Curls          the curl mesh2 (any value when HasCurls is 0)
//   PaintT         the paint: on the flat paint and on the top of the curls
//   BaseT          what shows inside the cracks and under the peels
//   UnderT         the underside of the curled paint
// The generated NAME_SURFACE_Object(PaintT, BaseT, UnderT) macros call it.
//
// NAME.inc also declares arrays over its surfaces, in scene order, so a
// scene can loop over them:
//   NAME_Surfaces                 how many
//   NAME_Names[I], NAME_Widths[I], NAME_Heights[I], NAME_Masks[I]
//   NAME_HasCurls[I], NAME_Curls[I] (set only where NAME_HasCurls[I])
//   NAME_Object(I, PaintT, BaseT, UnderT)   surface I's object
//   #for (I, 0, door_Surfaces - 1) object { door_Object(I, P, B, U) ... } #end
// Peel_Index(Names, Name) finds a surface's index by its name (-1: none).
//
// Aging: `build/peel SCENE --frames N` also writes frames.inc, which
// includes the frame that clock selects and declares NAME.inc's names for
// it. `#include Peel_Inc("NAME")` is "NAME.inc", or "frames.inc" when
// Peel_Animate is declared (make NAME.mp4 passes Declare=Peel_Animate=1),
// so one .pov renders the still and the animation; with Peel_Draft = 1
// declared (tools/render.sh -q draft) "NAME_draft.inc", where the
// simulation wrote one: the same names, lighter curls, parsed faster.
#ifndef (Peel_Inc_Temp)
#declare Peel_Inc_Temp = version;
#version 3.7;

// Units: a scene file with units = "mm" (or "cm", "in") writes its lengths
// in that unit, and its NAME.inc declares NAME_Unit, metres per unit
// (0.001). Declare Peel_Unit the same before including this file and the
// materials, so that the board's depth and the materials' patterns (made
// in metres) keep their real size: #declare Peel_Unit = 0.001;
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
// Depth of the board behind the paint (its edges show at grazing angles),
// in scene units: 2 cm.
#ifndef (Peel_Depth) #declare Peel_Depth = 0.02 / Peel_Unit; #end

// The parts, in the order they build on each other: the flat surface,
// its curls, the layered surface, the round and meshed shapes.
#include "peel_flat.inc"
#include "peel_curls.inc"
#include "peel_layered.inc"
#include "peel_round.inc"

// Peel_Texture(Mask, PaintT, BaseT): the mask as a texture in unit uv
// space, for an object of your own with uvs (a mesh from a modeller, a
// lathe, a sphere...): paint where the mask is 1, the base in the cracks.
//   object { MyMesh texture { uv_mapping Peel_Texture(door_Masks[0], T_Paint, T_Base) } }
// The inner textures keep their own coordinates; scale them into uv space
// yourself if they are in scene units. The curls are not part of it.
#macro Peel_Texture(Mask, PaintT, BaseT)
  texture {
    image_pattern { png Mask interpolate 2 once }
    texture_map { [0.5 - Peel_Edge BaseT] [0.5 + Peel_Edge PaintT] }
  }
#end

// Surface I of a scene's arrays (see above).
#macro Peel_Surface_Of(Widths, Heights, Masks, HasCurls, Curls, I, PaintT, BaseT, UnderT)
  #if (HasCurls[I])
    Peel_Surface(Widths[I], Heights[I], Masks[I], 1, Curls[I], PaintT, BaseT, UnderT)
  #else
    Peel_Surface(Widths[I], Heights[I], Masks[I], 0, 0, PaintT, BaseT, UnderT)
  #end
#end

#macro Peel_Inc(Name)
  #ifdef (Peel_Animate) "frames.inc"
  // a draft (tools/render.sh -q draft): NAME_draft.inc, its lighter curls,
  // when the simulation wrote one
  #elseif (Peel_Draft_File(Name)) concat(Name, "_draft.inc")
  #else concat(Name, ".inc") #end
#end
#macro Peel_Draft_File(Name)
  #local Peel_D = 0;
  #ifdef (Peel_Draft) #if (Peel_Draft) #local Peel_D = file_exists(concat(Name, "_draft.inc")); #end #end
  Peel_D
#end

#macro Peel_Index(Names, Name)
  #local Found = -1;
  #for (Peel_I, 0, dimension_size(Names, 1) - 1)
    #if (Found < 0 & strcmp(Names[Peel_I], Name) = 0) #local Found = Peel_I; #end
  #end
  Found
#end

#version Peel_Inc_Temp;
#end
