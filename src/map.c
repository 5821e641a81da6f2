#include "peel/map.h"

PeelMap peel_map_plane(void) { return (PeelMap){PEEL_MAP_PLANE}; }

void peel_map_point(const PeelMap *m, const double uvh[3], double xyz[3])
{
    (void)m; /* the plane: the only shape so far */
    xyz[0] = uvh[0];
    xyz[1] = uvh[1];
    xyz[2] = -uvh[2];
}

void peel_map_normal(const PeelMap *m, const double uvh[3], const double n[3], double out[3])
{
    (void)m;
    (void)uvh; /* a plane's frame is the same everywhere */
    out[0] = n[0];
    out[1] = n[1];
    out[2] = -n[2];
}
