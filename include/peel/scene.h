/* Scene files: one or more surfaces, every parameter with a default. */
#ifndef PEEL_SCENE_H
#define PEEL_SCENE_H

#include "peel/base.h"
#include "peel/field.h"

#include <stdio.h>

typedef struct PeelSurfaceDef {
    char name[64];
    double width, height;  /* scene units */
    double cell_size;      /* h; resolved from "cells" when that is given */
    int cells;             /* cells along the longer side (alternative to cell_size) */
    long long seed;

    /* paint fields (model.md, Table 1) */
    PeelFieldDef stress;          /* sigma */
    PeelFieldDef strength_break;  /* S_b */
    PeelFieldDef strength_crack;  /* S_c, used when has_strength_crack */
    int has_strength_crack;
    double strength_crack_factor; /* S_c = factor * S_b otherwise */
    PeelFieldDef relax_dist;      /* D_r */
    PeelFieldDef adhesion;        /* S_a */
    int strength_crack_line;      /* for messages */

    /* simulation */
    int max_cracks;
    double sharpness;    /* p in r_k^p when drawing a direction */
    double inertia;      /* m, weight of the previous direction */
    double guidance;     /* weight of -grad(S_c) */
    double width_scale;  /* crack width per unit of summed deformation */
    double relax_reach;  /* cap on the march, in units of D_r */
    int max_steps;       /* per crack end, a safety net */

    /* merging (4.6) */
    double merge_max_turn;       /* degrees */
    double merge_adhesion_ratio; /* merge when Wa >= ratio * merged length */
    double merge_max_deviation;  /* removed vertex within this many cells of the chord */
    int merge_levels;

    /* curls (5) */
    double curl_theta;     /* degrees */
    int curl_sections;     /* S */
    double curl_max_poly;  /* largest micro-polygon edge, scene units */
    double curl_offset;    /* lift against surface acne */
    double curl_taper;     /* theta fades to 0 over this length at crack ends */
    double curl_min_width; /* strips narrower than this are not built */

    /* shading mask */
    int mask_width;        /* pixels across; height follows the aspect */
    int mask_height;       /* resolved */
} PeelSurfaceDef;

typedef struct PeelScene {
    char name[64];
    char path[4096];
    char dir[4096];         /* textures are relative to the scene file */
    int n_surfaces;
    PeelSurfaceDef *surfaces;
} PeelScene;

typedef struct PeelSceneOptions {
    const char **sets;      /* "KEY=VALUE" or "SURFACE:KEY=VALUE" */
    int n_sets;
    long long seed;         /* added to every surface seed when has_seed */
    int has_seed;
    double max_memory_mb;   /* refuse grids and masks above this */
    int load_textures;      /* 0: parse and validate only */
} PeelSceneOptions;

PeelSceneOptions peel_scene_options_default(void);
int peel_scene_load(const char *path, const PeelSceneOptions *opt,
                    PeelScene *scene, PeelError *err);
void peel_scene_free(PeelScene *scene);
/* The scene as read, every default filled in, in scene-file syntax. */
void peel_scene_print(const PeelScene *scene, FILE *out);
/* Bytes a surface's simulation will need (grid and mask), for refusing
 * what cannot fit before allocating. */
double peel_surface_memory_mb(const PeelSurfaceDef *s);

#endif
