// scenes/crate.scene: a painted crate on a floor, a box shape (make crate.png).
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
#include "peel.inc"
// the sun 3 x 3 lights, as the door's far view (its shadow, now in view,
// has a penumbra of a pixel or two; 4 x 4 cost a third more)
#ifndef (Peel_Sun_Samples) #declare Peel_Sun_Samples = 3; #end
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/rollerpaint.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/oldwood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("crate")
global_settings { assumed_gamma 1.0 }
camera { location <-0.45, 0.75, -0.95> look_at <0.25, 0.16, 0.2> angle 40 right x * image_width / image_height }
// the sun from the camera's right: the crate's shadow falls to the left
// and back across the ground where the camera sees it (from behind the
// camera's left shoulder it lay hidden behind the crate, which then seemed
// to float), its front lit and its left side in shade
Peel_Daylight(-50, 36)
object { Peel_Ground(<-20, -20>, <20, 20>) }
// a brick wall behind it, standing on the ground: the ground's far edge
// then has something to meet (an open plain faded into a grey void)
box { <-4, 0, 0.85>, <4, 3, 1.2> texture { Peel_Brick_Wall } }
object { crate_crate_Object(Peel_Paint, Peel_Base, Peel_Underside) }
// an opaque box just inside the painted one, seen by nothing but shadow
// rays: the ground's rays towards the sun in the crate's shadow stop on it
// (POV-Ray tries first the object that last blocked a light) before they
// search the crate's mesh and curls (the shadow in view cost the picture a
// quarter more); the faces' own rays go out away from it
box { <0.004, 0.004, 0.004>, <0.496, 0.346, 0.396> no_image no_reflection no_radiosity }
