// The door up close (make door_close.png): the same scene, another camera.
// the paint as a layer of its thickness (peel.inc, "Thickness"): up close
// the step at every opening shows, its shadow and its broken edge
#ifndef (Peel_Thickness) #declare Peel_Thickness = 0.0003; #end
#declare Door_Close = 1;
#include "door.pov"
