/* Curl geometry (5): the detached strips beside each crack, curled as a
 * spiral of S sections, as flat arrays shaped like POV-Ray's mesh2, in
 * surface coordinates: the mesh sink maps them to 3D (map.h). */
#ifndef PEEL_CURL_H
#define PEEL_CURL_H

#include "peel/scene.h"
#include "peel/surface.h"

typedef struct PeelMesh {
    int nv, nf;
    int capv, capf;
    double *v;    /* 3 per vertex: u, v on the surface, height above it */
    double *n;    /* 3 per vertex: unit normal of the painted (top) side, in
                   * the same frame (height up) */
    double *uv;   /* 2 per vertex: where that paint lay on the surface before it
                   * peeled (u, v, scene units) */
    int *f;       /* 3 per face */
} PeelMesh;

/* The angle of section i (1-based) of S: phi * (1 + 2 + ... + i) with
 * phi = theta / (1 + 2 + ... + S), so the last section reaches theta. */
double peel_curl_section_angle(double theta, int sections, int i);

/* All of a snapshot's curls in one mesh (for tests and small uses). */
int peel_curl_build(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMesh *mesh, PeelError *err);

/* The same curls handed over a crack at a time, so they are never all in
 * memory: chunk's faces index its own vertices from 0, and it is reused
 * after the call. The sink returns 0, or -1 with err filled to stop. *faces
 * gets the number of triangles handed over. */
typedef int (*PeelMeshSink)(void *ctx, const PeelMesh *chunk, PeelError *err);
int peel_curl_stream(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMeshSink sink, void *ctx,
                     long long *faces, PeelError *err);
void peel_mesh_free(PeelMesh *mesh);

#endif
