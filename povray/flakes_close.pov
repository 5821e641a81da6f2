// scenes/flakes.scene close: the chips on the ground at the board's foot
// (povray/flakes.pov with Flakes_Close). make flakes_close.png
#version 3.7;
#declare Flakes_Close = 1;
#include "flakes.pov"
