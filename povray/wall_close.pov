// The wall up close (make wall_close.png).
#declare Wall_Close = 1;
#include "wall.pov"
