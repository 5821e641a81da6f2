// The door up close (make door_close.png): the same scene, another camera.
// the paint as a layer of its thickness (curl.thickness; peel.inc,
// "Thickness"): up close the step at every opening shows, its shadow and
// its broken edge
#ifndef (Peel_Paint_Layer) #declare Peel_Paint_Layer = 1; #end
#declare Door_Close = 1;
#include "door.pov"
