// The wall up close (make wall_close.png).
// the paint as a layer of its thickness (peel.inc, "Thickness"): up close
// the step at every opening shows, its shadow and its broken edge
#ifndef (Peel_Thickness) #declare Peel_Thickness = 0.0003; #end
#declare Wall_Close = 1;
#include "wall.pov"
