/* Scene files: one or more surfaces, every parameter with a default. */
#ifndef PEEL_SCENE_H
#define PEEL_SCENE_H

#include "core/base.h"
#include "scene/field.h"

#include <stdio.h>

/* The definition follows the scene file's groups: each stage takes only
 * its own part (the grid the paint, the simulation sim, and so on). */

/* paint (docs/model.md, Table 1) */
typedef struct PeelPaintDef {
    PeelFieldDef stress;          /* sigma */
    PeelFieldDef strength_break;  /* S_b */
    PeelFieldDef strength_crack;  /* S_c, used when has_strength_crack */
    int has_strength_crack;
    double strength_crack_factor; /* S_c = factor * S_b otherwise */
    PeelFieldDef relax_dist;      /* D_r */
    PeelFieldDef adhesion;        /* S_a */
    PeelFieldDef brittleness;     /* 0 ... 1: how loose a region may be and
                                   * still break off (model/flake.h) */
    int strength_crack_line;      /* for messages */
    const char *strength_crack_file; /* the @include'd file that line is in (NULL: the scene's) */
} PeelPaintDef;

/* sim: creation and propagation (4.2-4.5) */
typedef struct PeelSimDef {
    int max_cracks;      /* the most first cracks (0: crack_density's) */
    double crack_density; /* the most first cracks a square metre of the surface */
    double sharpness;    /* p in r_k^p when drawing a direction */
    double inertia;      /* m, weight of the previous direction */
    double guidance;     /* weight of -grad(S_c) */
    double width_scale;  /* crack width per unit of summed deformation */
    double relax_reach;  /* cap on the march, in units of D_r */
    int max_steps;       /* per crack end, a safety net */
    double grow;         /* the age a crack takes to reach its length (0: at once) */
    int cross_cracks;    /* the most second-generation cracks (0: none; docs/model.md, "Cross-cracks") */
    double cross_strength; /* S_c's factor where they start and run */
    int fine_cracks;     /* the most third-generation hairlines (0: none; docs/model.md, "Hairlines inside the cells") */
    double fine_strength; /* S_c's factor where they start and run */
    double fine_width;   /* their opening, a share of what their marches released */
    double fine_grain;   /* how much more than the load a hairline's start favours the paint's
                          * weak direction: S_c,k (S_c,k / the cell's mean)^fine_grain (0: as the load) */
    double fine_contrast; /* ... and its weak patches: (the cell's mean / the surface's)^fine_contrast */
} PeelSimDef;

/* merge: segment merging (4.6) */
typedef struct PeelMergeDef {
    double max_turn;       /* degrees */
    double adhesion_ratio; /* merge when Wa >= ratio * merged length */
    double max_deviation;  /* removed vertex within this many cells of the chord */
    int levels;
} PeelMergeDef;

/* curl: peel geometry (5) */
typedef struct PeelCurlDef {
    double theta;     /* degrees */
    int sections;     /* S */
    double max_poly;  /* largest micro-polygon edge, scene units */
    double offset;    /* lift against surface acne */
    double taper;     /* theta fades to 0 over this length at crack ends */
    double min_width; /* strips narrower than this are not built */
    double radius;    /* paint rolls to this radius: at most R theta of a strip curls */
    double thickness; /* of the paint: the rim along a curl's free edge (0: none) */
    /* not the paper's (docs/model.md, "Curls like paint chips") */
    double vary;       /* how much the strip's width and lift vary along a crack (0: not) */
    double vary_scale; /* over this length (metres) */
    double tear;       /* the deepest tear out of a free edge, times its roll (0: none) */
    double tear_fine;  /* the tear's shortest wavelength and narrowest notch (metres; 0: vary_scale / 40) */
    double cup;        /* degrees the loose sheet turns up across its width (0: flat) */
    double shell;      /* 0: the roll tightens to its free edge (the paper's); 1: it turns
                        * evenly, a stiff cupped shell whose free edge is not rolled over */
    double square;     /* 0: a sheet narrows to a point at its run's ends (the paper's fade);
                        * 1: it ends square, cut at the junctions of the cracks that meet its
                        * side, and lifts most at its corners */
    /* letting go cell by cell (docs/model.md, "Cells let go whole") */
    double max_strip;   /* the widest loose strip a curl takes beside paint that did not
                         * break off; the loose paint past it stays lying (0: all of it) */
    double lift_length; /* a sheet shorter than this along its crack lifts less: theta times
                         * smoothstep(length / lift_length) (0: every sheet the whole theta) */
    double lift_vary;   /* 0 .. 1: how much the lift varies from sheet to sheet (0: not) */
} PeelCurlDef;

/* rough: the crack paths' roughness below the cell (not the paper's:
 * docs/model.md, "Rough paths"); lengths in metres, not cells */
typedef struct PeelRoughDef {
    double amplitude; /* the largest a path moves off the simulated one (0: smooth) */
    double scale;     /* the coarsest knots' spacing, halved (and the fade at the ends) */
    double fine;      /* the finest knots' spacing (the points are no farther apart than a third of it) */
    double angle;     /* degrees: the steepest the path climbs from knot to knot off the simulated one */
    double chips;     /* the deepest chip out of an opening's edge, times the opening (0: none) */
    double jag;       /* the most the jag, straight pieces between knots, moves the path (0: none) */
    double jag_fine;  /* the jag's finest knots' spacing: jag_fine ... 2 jag_fine apart, a point at each */
    double width_vary; /* how much an opening's width varies along a crack and between cracks (0: as simulated) */
} PeelRoughDef;

/* flake: the pieces of paint that broke off (not the paper's: docs/model.md,
 * "Flakes"); lengths in metres, not cells */
typedef struct PeelFlakeDef {
    double size;      /* a chip's typical size across: the pieces a flake breaks into */
    double ground;    /* the ground's height in the surface's frame (0: at its bottom edge) */
    double fallen;    /* the share of the chips that lie on the ground (the rest are gone) */
    int min_cells;    /* a region of fewer cells than this beside a flake goes with it (0: none) */
} PeelFlakeDef;

/* mask: the shading mask (5) */
typedef struct PeelMaskDef {
    int width;        /* pixels across; height follows the aspect */
    int height;       /* resolved */
} PeelMaskDef;

/* exposure: where weather damages the paint (not the paper's: docs/model.md,
 * "Exposure"). Each cell's exposure F = map x (1 + gravity g + run_off r
 * + sun s + edges e), each of g, r, s, e in [0, 1] from the surface's
 * shape in 3D; every paint field is times F to its own `exposure`
 * response. All strengths 0 and the map 1: off, and the grid is as before. */
typedef struct PeelExposureDef {
    double gravity;      /* the lowest paint's extra exposure (g: lowness squared) */
    double down[3];      /* gravity's way, in the surface's own frame (unit once read) */
    double run_off;      /* below a ledge (an edge or border above the paint) */
    double reach;        /* how far below it, metres (r = 1 - drop / reach) */
    double sun;          /* paint facing the sun (s = cos of the angle, 0 facing away) */
    double sun_dir[3];   /* towards the sun (unit once read) */
    double edges;        /* near an edge, a crease or a free border (e = 1 - d / edge_dist) */
    double edge_dist;    /* metres */
    double crease;       /* degrees: a dihedral angle above this is an edge */
    PeelFieldDef map;    /* the user's exposure map: multiplies F (1: none) */
} PeelExposureDef;

/* 1 when def's exposure changes any cell (peel_exposure_cells). */
#define PEEL_EXPOSURE_ON(x)                                                                              \
    ((x)->gravity > 0 || (x)->run_off > 0 || (x)->sun > 0 || (x)->edges > 0 || (x)->map.value != 1 || \
     (x)->map.texture.file || (x)->map.noise.enabled)

enum { PEEL_SHAPE_PLANE, PEEL_SHAPE_CYLINDER, PEEL_SHAPE_MESH, PEEL_SHAPE_BOX, PEEL_SHAPE_SPHERE };

/* quads along each edge of a sphere's six faces (shape/chart.h) */
#define PEEL_SPHERE_QUADS 24

struct PeelChart;

/* a surface's paint layers at most, the top one included (`layers`) */
#define PEEL_MAX_LAYERS 4

typedef struct PeelSurfaceDef {
    char name[64];
    double width, height;  /* scene units */
    double cell_size;      /* h; resolved from "cells" when that is given */
    int cells;             /* cells along the longer side (alternative to cell_size) */
    long long seed;
    double age;            /* 0 fresh paint ... 1 the whole run (docs/model.md, "Time") */
    double coverage;       /* one wear dial: 0 fresh ... 0.5 as the scene says ... 1 heavy
                            * (folded into age, adhesion and max_cracks when read) */
    int tile;              /* periodic in u and v: cracks cross the edges */
    int shape;             /* PEEL_SHAPE_*: the surface's object (plane: a rectangle) */
    double radius;         /* a cylinder's or a sphere's, metres */
    double box[3];         /* a box's size, metres */
    double latitude[2];    /* a sphere's band of latitudes, degrees (-90, 90: all of it) */
    double angle[2];       /* a cylinder's part of the way round, degrees (0, 360: all of it;
                            * a part is laid out as a chart) */
    double arc_height;     /* such a part's height as given (its chart's is a little less:
                            * the facets are chords) */
    struct PeelChart *chart; /* a mesh's, a box's, a sphere's or an arc's chart (shape/chart.h), owned by the scene */
    int chart_borrowed;    /* 1: chart is an earlier surface's (one OBJ in one unit, read once) */
    char mesh_file[1024];  /* a mesh's OBJ, as the scene names it */
    int wrap[2];           /* resolved: periodic in u, in v (tile: both; a cylinder: u) */
    PeelPaintDef paint;    /* the top layer's (or the only one's) */
    int layers;            /* paint layers: 1, or up to PEEL_MAX_LAYERS with `layers` */
    PeelPaintDef below[PEEL_MAX_LAYERS - 1]; /* layer 2, 3, ... under the top */
    PeelSimDef sim;
    PeelMergeDef merge;
    PeelCurlDef curl;
    PeelRoughDef rough;
    PeelFlakeDef flake;
    PeelMaskDef mask;
    PeelExposureDef exposure;
    PeelUnit unit;         /* the scene's: every length above is in metres,
                            * read and written in this unit */
    /* where the scene file gives the surface (PEEL_AT_*, peel_scene_fail):
     * its group, its 'width' (else the group), its 'tile' (else the group) */
    struct { int group, width, tile; } at;
    /* the files those lines are in: an @include'd one's (owned by the
     * scene, PeelScene.sources), NULL for the scene's own */
    struct { const char *group, *width, *tile; } at_file;
} PeelSurfaceDef;

typedef struct PeelScene {
    char name[64];
    char path[4096];
    char dir[4096];         /* textures are relative to the scene file */
    PeelUnit unit;          /* `units`: lengths in the file and the outputs */
    int n_warnings;         /* things that work but are likely mistakes */
    char warnings[8][300];
    int n_surfaces;
    PeelSurfaceDef *surfaces;
    int surfaces_at;        /* where the file gives 'surfaces' (PEEL_AT_*) */
    const char *surfaces_file; /* the @include'd file that line is in (NULL: the scene's) */
    /* the @include'd files that settings came from, each once (for
     * messages: FILE:LINE names the file a line is in) */
    int n_sources;
    char **sources;
} PeelScene;


/* Where a value came from, for a message: a line of the scene file (or
 * of an included one, > 0), the file as a whole, or a --set option. */
enum { PEEL_AT_SET = -1, PEEL_AT_FILE = 0 };
/* Fills err with "FILE:LINE: what", "FILE: what" or "--set: what" as at
 * says (file: the scene's path); returns -1. */
int peel_scene_fail(PeelError *err, const char *file, int at, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* Reads a scene file into caller storage and validates what the scene
 * alone can: every key's type and range, shapes (a mesh's OBJ read), the
 * derived values resolved, warnings for scales the grid cannot resolve.
 * No texture is loaded, and the limits that need the grid's knowledge
 * are the model's (model/limits.h); peel_scene_read (run/load.h) does
 * all of it. Returns 0, or -1 with a message and nothing held. */
int peel_scene_parse(const char *path, const PeelSceneOptions *opt, PeelScene *scene, PeelError *err);
/* Loads every surface's textures, each file once and shared by the fields
 * that name it (peel_field_share), each checked from its header before it
 * is decoded against what is left of max_mb after the ones before it and
 * *bytes (what the run holds already: its meshes); *bytes: that plus the
 * pixels loaded. Returns 0 or -1 with a message naming the texture's key
 * and surface. */
int peel_scene_load_textures(PeelScene *scene, double max_mb, double *bytes, PeelError *err);
/* The memory the scene's charts hold, each (shared by surfaces on one
 * OBJ) once. */
double peel_scene_chart_bytes(const PeelScene *scene);
/* Frees what a scene read into caller storage holds. */
void peel_scene_clear(PeelScene *scene);
/* Every parameter at its schema default, derived values resolved as the
 * scene reader resolves them (for tests and programs that build surfaces
 * without a scene file): a 1 x 1 surface named "s1". */
PeelSurfaceDef peel_surface_def_default(void);
/* Resolves the values that depend on others (cell_size from cells, the
 * curl lengths from the cell size, the mask height from the aspect) after
 * the caller changed a def. Returns 0, or -1 when neither cell_size nor
 * cells is positive. */
int peel_surface_def_resolve(PeelSurfaceDef *def);
/* The most first-generation cracks on a surface of area square metres:
 * sim.max_cracks when it is set (above 0), else sim.crack_density times
 * the area, rounded. */
int peel_sim_def_first_cracks(const PeelSimDef *sim, double area);
/* A surface's area in square metres: its chart's on the object, else
 * width times height. */
double peel_surface_def_area(const PeelSurfaceDef *def);

#endif
