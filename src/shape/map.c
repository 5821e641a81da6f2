#include "shape/map.h"

#include <math.h>

#include "shape/chart.h"

PeelMap peel_map_plane(void) { return (PeelMap){PEEL_MAP_PLANE, 0, NULL}; }
PeelMap peel_map_cylinder(double radius) { return (PeelMap){PEEL_MAP_CYLINDER, radius, NULL}; }
PeelMap peel_map_mesh(const PeelChart *chart) { return (PeelMap){PEEL_MAP_MESH, 0, chart}; }
int peel_map_mirrored(const PeelMap *m) { return m->kind == PEEL_MAP_MESH && m->chart->mirrored; }

/* The cylinder's frame at u: the way round (e_u), and out of the paint
 * (e_h); the axis is y. u = 0 faces -z, as the plane's paint does, and u
 * runs towards +x. */
static void cylinder_frame(const PeelMap *m, double u, double eu[3], double eh[3])
{
    double a = u / m->radius;
    eu[0] = cos(a), eu[1] = 0, eu[2] = sin(a);
    eh[0] = sin(a), eh[1] = 0, eh[2] = -cos(a);
}

void peel_map_point(const PeelMap *m, const double uvh[3], double xyz[3])
{
    if (m->kind == PEEL_MAP_MESH) {
        peel_chart_point(m->chart, uvh, xyz);
        return;
    }
    if (m->kind == PEEL_MAP_CYLINDER) {
        double eu[3], eh[3], r = m->radius + uvh[2];
        cylinder_frame(m, uvh[0], eu, eh);
        xyz[0] = r * eh[0];
        xyz[1] = uvh[1];
        xyz[2] = r * eh[2];
        return;
    }
    xyz[0] = uvh[0];
    xyz[1] = uvh[1];
    xyz[2] = -uvh[2];
}

void peel_map_normal(const PeelMap *m, const double uvh[3], const double n[3], double out[3])
{
    if (m->kind == PEEL_MAP_MESH) {
        double eu[3], ev[3], eh[3];
        peel_chart_frame(m->chart, uvh[0], uvh[1], eu, ev, eh);
        double l = 0;
        for (int k = 0; k < 3; k++) {
            out[k] = n[0] * eu[k] + n[1] * ev[k] + n[2] * eh[k];
            l += out[k] * out[k];
        }
        l = sqrt(l);
        for (int k = 0; k < 3 && l > 0; k++)
            out[k] /= l;
        return;
    }
    if (m->kind == PEEL_MAP_CYLINDER) {
        double eu[3], eh[3];
        cylinder_frame(m, uvh[0], eu, eh);
        for (int k = 0; k < 3; k++)
            out[k] = n[0] * eu[k] + n[2] * eh[k];
        out[1] += n[1];
        return;
    }
    (void)uvh; /* a plane's frame is the same everywhere */
    out[0] = n[0];
    out[1] = n[1];
    out[2] = -n[2];
}
