// The door up close (make door_close.png): the same scene, another camera.
#declare Door_Close = 1;
#include "door.pov"
