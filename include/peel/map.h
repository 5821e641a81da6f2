/* From surface coordinates to 3D: the one place where a surface's shape
 * is applied to the geometry peel emits (the mesh sink, pov.c). A curl
 * vertex is (u, v, height above the surface); its normal is given in the
 * same frame. Today's only shape is the flat rectangle of interfaces.md:
 * x = u, y = v, z = -height (paint faces -z, curls rise towards a camera
 * on the -z side). */
#ifndef PEEL_MAP_H
#define PEEL_MAP_H

typedef enum { PEEL_MAP_PLANE } PeelMapKind;

typedef struct PeelMap {
    PeelMapKind kind;
} PeelMap;

PeelMap peel_map_plane(void);
/* A point (u, v, height) to (x, y, z). */
void peel_map_point(const PeelMap *m, const double uvh[3], double xyz[3]);
/* A unit normal at uvh, in the surface frame, to a unit normal in 3D. */
void peel_map_normal(const PeelMap *m, const double uvh[3], const double n[3], double out[3]);

#endif
