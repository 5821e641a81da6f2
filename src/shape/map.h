/* From surface coordinates to 3D: the one place where a surface's shape
 * is applied to the geometry peel emits (the mesh sinks, pov.c and the
 * OBJ). A curl vertex is (u, v, height above the surface); its normal is
 * given in the same frame. A plane (the flat rectangle): x = u,
 * y = v, z = -height (paint faces -z, curls rise towards a camera on the
 * -z side); a cylinder: the same wrapped round the y axis. */
#ifndef PEEL_MAP_H
#define PEEL_MAP_H

typedef enum { PEEL_MAP_PLANE, PEEL_MAP_CYLINDER, PEEL_MAP_MESH } PeelMapKind;

struct PeelChart;

typedef struct PeelMap {
    PeelMapKind kind;
    double radius; /* a cylinder's */
    const struct PeelChart *chart; /* a chart's (mesh, box, sphere, arc) */
} PeelMap;

PeelMap peel_map_plane(void);
/* A cylinder about the y axis: u the way round (u = 0 facing -z, as the
 * plane's paint, towards +x), v up the axis, height outwards. */
PeelMap peel_map_cylinder(double radius);
/* A uv chart (chart.h): (u, v) on its triangles, the height along
 * the paint's normal times the chart's scale there (the curls are built in
 * surface lengths, so they keep their shape on the object). */
PeelMap peel_map_mesh(const struct PeelChart *chart);
/* 1 when the map turns the surface frame over (a chart whose uvs run the
 * other way round): triangles must then be written the other way round to
 * face as they did. */
int peel_map_mirrored(const PeelMap *m);
/* A point (u, v, height) to (x, y, z). */
void peel_map_point(const PeelMap *m, const double uvh[3], double xyz[3]);
/* A unit normal at uvh, in the surface frame, to a unit normal in 3D. */
void peel_map_normal(const PeelMap *m, const double uvh[3], const double n[3], double out[3]);

#endif
