// The shutters up close (make shutters_close.png).
// the paint as a layer of its thickness (peel.inc, "Thickness"): up close
// the step at every opening shows, its shadow and its broken edge
#ifndef (Peel_Thickness) #declare Peel_Thickness = 0.0003; #end
#declare Shutters_Close = 1;
#include "shutters.pov"
