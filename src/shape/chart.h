/* A shape laid out as a uv chart (a mesh's OBJ, a box's or a sphere's
 * cross of faces): its triangles, their uvs laid out as the surface
 * rectangle the simulation runs on, and the way back from a surface point
 * (u, v, height) to the object (docs/model.md, "Meshes").
 *
 * The uvs are scaled as one so that the chart has the object's area: a
 * surface length is then a length on the object where the map neither
 * stretches nor shrinks. Each triangle's `scale` says how much longer its
 * lengths are on the object, and its `tmetric` how that varies with the
 * direction (for a conformal map, not at all); the grid takes both.
 *
 * chart.c lays a chart out, chart_obj.c reads one from an OBJ,
 * chart_shapes.c makes the box, sphere and arc, chart_query.c answers
 * where a point is, chart_seam.c finds and crosses the seams,
 * chart_weld.c finds the vertices that are one point on the object. */
#ifndef PEEL_CHART_H
#define PEEL_CHART_H

#include "core/base.h"

/* A chart whose triangles all stretch one way at most this much more than
 * another is taken as conformal: its scale alone is its metric. */
#define PEEL_CONFORMAL 1.1
/* A triangle that stretches one way more than this over another has cells
 * that much longer one way than the other on the object (`anisotropic`:
 * the share of the area so stretched, warned about). */
#define PEEL_STRETCHED 3.0

typedef struct PeelChart {
    int nv, nt;
    double *pos;      /* 3 a vertex, as the file gives them */
    double *nrm;      /* 3 a vertex: unit, out of the paint */
    double *uv;       /* 2 a vertex: surface coordinates in [0, width] x [0, height] */
    double *vscale;   /* a vertex: the mean scale of its triangles (area-weighted) */
    int *tri;         /* 3 a triangle: its vertices */
    double *tscale;   /* a triangle: object length per surface length, sqrt of the areas' ratio */
    double width, height; /* the chart's box, surface units (metres) */
    double area;      /* on the object */
    double uv_factor; /* surface length per unit of the file's uvs */
    double umin, vmin; /* the file's uv box corner */
    int wrap;         /* 1: the chart closes round in u (a lathe's seam): u wraps */
    int mirrored;     /* 1: the uvs run the other way round than the plane's (faces
                       * are then written reversed, map.h) */
    int turned;       /* 1: a closed part's normals (vn, or its winding's) pointed
                       * inwards, and were turned to paint its outside */
    double anisotropic; /* share of the area whose map stretches one way over
                         * PEEL_STRETCHED times the other */
    double stretch_max; /* the most a triangle stretches one way over the other (1: conformal) */
    double *tmetric;  /* 3 a triangle: its metric E, F, G (the squared lengths and
                       * the product on the object of the chart's unit steps
                       * along u and v) over its determinant's square root: the
                       * way lengths vary with direction, the scale taken out */
    double *vmetric;  /* 3 a vertex: the area-weighted mean of its triangles'
                       * tmetric (of all the twins at its place on the object
                       * and on the chart), so that the stretch a curl sees
                       * varies continuously over the chart
                       * (peel_chart_stretch_at) */
    double scale_min, scale_max; /* over the triangles */
    /* seams: boundary edges of the chart that are, on the object, another
     * boundary edge (a box's top against its sides, a mesh's uv seam), so
     * that paint goes on across them; 3 ints each: the edge's two vertices
     * (as its triangle runs), its third vertex; and seam_to: the partner
     * seam, and whether it runs the same way on the object (1) or back (0) */
    int n_seams;
    int *seam;
    int *seam_to;
    /* seam lookup: a grid of sgx x sgy buckets of sgw x sgh over the box,
     * each the seams whose box meets it (u wraps round a closing chart) */
    int sgx, sgy;
    double sgw, sgh;
    int *seam_bucket; /* sgx * sgy + 1 starts into seam_bucket_s */
    int *seam_bucket_s;
    /* point location: a grid of buckets over the box, each its triangles */
    int gx, gy;
    double gw, gh;
    int *bucket;      /* gx * gy + 1 starts into bucket_tri */
    int *bucket_tri;
} PeelChart;

/* Reads path (a Wavefront OBJ: v, vt, optional vn, f with v/vt or
 * v/vt/vn, polygons fanned into triangles; other statements ignored) into
 * a chart, its positions times metres (the scene's unit). Returns 0, or -1 with "PATH:LINE: what" in err. */
int peel_chart_read_obj(const char *path, double metres, PeelChart *out, PeelError *err);
/* The same within max_mb MB: the reading and the chart it makes (a line
 * over 1 MB, or a mesh past the memory, refused with PATH:LINE). */
int peel_chart_read_obj_within(const char *path, double metres, double max_mb, PeelChart *out, PeelError *err);
/* The memory chart c holds. */
double peel_chart_bytes(const PeelChart *c);
/* A chart from arrays (tests, generated shapes): nv vertices of pos (3
 * each) and uv (2 each, the file's units), nt triangles; nrm may be NULL
 * (the faces' normals, counter-clockwise outwards, summed over each place
 * on the object: twins get one). A closed part whose normals point into
 * it is turned to paint its outside (turned). */
int peel_chart_build(int nv, const double *pos, const double *uv, const double *nrm, int nt, const int *tri,
                     PeelChart *out, PeelError *err);
/* The shapes made of a cube's six faces laid out as a cross on one chart:
 * the four sides in a row (u runs round them, front first: the face
 * towards -z, as a plane's paint), the top above the front, the bottom
 * below it. Six of the cube's twelve edges are joined on the chart (the
 * four upright ones, the front's top and bottom); the other six are
 * seams, which cracks go on across (docs/model.md, "Seams").
 * A box from (0, 0, 0) to size; a sphere of radius about the origin, each
 * face n x n quads pushed out to it by equal angles (its cells within
 * 1.5 x of one another in area), cut to the latitudes lat_lo ... lat_hi
 * (degrees; -90, 90: all of it). */
int peel_chart_box(const double size[3], PeelChart *out, PeelError *err);
/* A part of a cylinder about the y axis, from angle a0 to a1 (degrees, as
 * the cylinder shape's u: 0 faces -z, towards +x) and from y = 0 to height;
 * its uvs the unrolled arc's. */
int peel_chart_arc(double radius, double height, double a0, double a1, PeelChart *out, PeelError *err);
int peel_chart_sphere(double radius, int n, double lat_lo, double lat_hi, PeelChart *out, PeelError *err);
void peel_chart_free(PeelChart *c);
/* A crack end at p heading along dir (chart coordinates, unit) that meets
 * a seam within tol: where the crack goes on across it (*q, just inside
 * the other side) and which way (*qdir, unit). Returns 1, or 0 when no
 * seam is there (a border). */
int peel_chart_cross_seam(const PeelChart *c, PeelVec2 p, PeelVec2 dir, double tol, PeelVec2 *q, PeelVec2 *qdir);

/* The triangle at surface point (u, v) (u wrapped round a closing chart)
 * and its barycentric weights. inside: only a triangle that holds the
 * point (returns -1 when none does); otherwise the nearest triangle, the
 * weights extrapolated. */
int peel_chart_locate(const PeelChart *c, double u, double v, int inside, double bary[3]);
/* How much longer a unit step along dir (unit, on the chart) at (u, v) is
 * on the object than the scale alone makes it: sqrt(dir' M dir), M the
 * vertices' metrics (vmetric) interpolated over the triangle there (its
 * nearest off the chart, the weights clamped to it) and made of
 * determinant 1 again. Continuous over the chart, not a triangle's own
 * tmetric: a rough path zigzags across the triangles' edges, and a curl's
 * rows, each rolling to radius / stretch, jumped between two triangles'
 * stretches row to row and cut through each other. */
double peel_chart_stretch_at(const PeelChart *c, double u, double v, PeelVec2 dir);
/* The scale at (u, v): the vertices' scales interpolated (1 outside). */
double peel_chart_scale_at(const PeelChart *c, double u, double v);
/* (u, v, height) on the object: the point, and the frame (the ways u and v
 * run on the object, and out of the paint), all unit. */
void peel_chart_point(const PeelChart *c, const double uvh[3], double xyz[3]);
void peel_chart_frame(const PeelChart *c, double u, double v, double eu[3], double ev[3], double eh[3]);

#endif
