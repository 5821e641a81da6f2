/* The public types of peel: what a program embedding the simulator holds.
 * Objects are opaque and come from create functions (peel.h); parameter
 * structs have a defaults function. */
#ifndef PEEL_TYPES_H
#define PEEL_TYPES_H

#include <stddef.h>
#include <stdint.h>

#define PEEL_VERSION "0.1.0"

/* A message for the user: "FILE:LINE: what is wrong" (file and line
 * optional). Filled by whichever module found the problem. One line,
 * except for a scene's errors (peel_scene_load): up to ten, one a line,
 * and then a line with their count when there were more. */
typedef struct PeelError {
    char msg[4096];
} PeelError;

typedef struct PeelVec2 {
    double x, y;
} PeelVec2;

/* A scene file as read: its surfaces' definitions, every default filled in. */
typedef struct PeelScene PeelScene;
/* One surface's definition (size, grid, paint, curls, mask), from a scene. */
typedef struct PeelSurfaceDef PeelSurfaceDef;
/* The curl and mask parameters of a surface definition. */
typedef struct PeelCurlDef PeelCurlDef;
typedef struct PeelMaskDef PeelMaskDef;
/* One surface being simulated: created, stepped, snapshot, destroyed. */
typedef struct PeelSurface PeelSurface;
/* What later stages read: the crack network, its merged paths and curl
 * stations, in the surface's own coordinates (u, v). */
typedef struct PeelSnapshot PeelSnapshot;
/* A whole run of a scene, scheduled by the program (peel_run_*). */
typedef struct PeelRun PeelRun;

/* How a scene is read: --set overrides, a seed offset, the limits. */
typedef struct PeelSceneOptions {
    const char **sets;      /* "KEY=VALUE" or "SURFACE:KEY=VALUE" */
    int n_sets;
    long long seed;         /* added to every surface seed when has_seed */
    int has_seed;
    double max_memory_mb;   /* refuse grids and masks, and runs, above this */
    int threads;            /* surfaces simulated at once (for the run's memory) */
    int load_textures;      /* 0: parse and validate only */
    const char *prefix;     /* --prefix: the name instead of the scene's, or NULL */
} PeelSceneOptions;

/* How far one step goes: at most this many new cracks (0: no bound), and
 * no further than the fraction `until` of the surface's age (0: all of it;
 * --frames steps to 1/N, 2/N, ... 1). */
typedef struct PeelBudget {
    int cracks;
    double until;
} PeelBudget;

/* Asked between cracks: nonzero stops the work ("interrupted"). */
typedef struct PeelStop {
    int (*fn)(void *user);
    void *user;
} PeelStop;

/* Geometry as flat arrays shaped like POV-Ray's mesh2, in surface
 * coordinates. */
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

/* Takes geometry a chunk at a time: chunk's faces index its own vertices
 * from 0, and it is reused after the call. Returns 0, or -1 with err
 * filled to stop. */
typedef int (*PeelMeshSink)(void *ctx, const PeelMesh *chunk, PeelError *err);

/* What --export adds to a run's outputs (peel_export_parse). */
enum {
    PEEL_EXPORT_OBJ = 1,
    PEEL_EXPORT_HEIGHT = 2,
    PEEL_EXPORT_NORMAL = 4,
    PEEL_EXPORT_DISTANCE = 8,
    PEEL_EXPORT_STATE = 16,
    PEEL_EXPORT_COVER = 32,
    PEEL_EXPORT_CREVICE = 64,
    PEEL_EXPORT_LAYER = 128,
    PEEL_EXPORT_LINES = 256
};

typedef struct PeelRunDef {
    const PeelScene *scene;
    const char *dir;     /* the output folder (made if missing) */
    int debug;           /* also the field pictures */
    int bands;           /* a large mask is rendered in this many row bands */
    int frames;          /* 0, or N: also DIR/frames/0001 ... N and DIR/frames.inc */
    double max_output_mb; /* the run's outputs, all frames' together, and its scratch at most this (0: the free disk of DIR) */
    int exports;         /* PEEL_EXPORT_* bits: of the run's final state, into dir */
    /* polled between cracks: nonzero stops the run ("interrupted") */
    int (*stop)(void *user);
    /* after each crack, from the thread that grew it (may be NULL); frame
     * counts from 1 (frames 0 without --frames) */
    void (*progress)(void *user, const char *surface, int cracks, int max_cracks, int done,
                     int surfaces, int frame, int frames);
    void *user;
} PeelRunDef;

#endif
