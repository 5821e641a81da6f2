/* The shapes peel makes as charts (chart.h): a box's and a sphere's cube
 * of faces laid out as a cross (a sphere's cut to a band of latitudes), and
 * an arc of a cylinder. */
#include "shape/chart.h"

#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"

/* A mesh as flat arrays, grown a vertex and a triangle at a time (the
 * shapes peel makes: the box's and the sphere's cross, an arc of a
 * cylinder, a band of the sphere). oom: an allocation failed on the way. */
typedef struct {
    double *pos, *uv, *nrm;
    int *tri;
    int nv, nt, cap_pos, cap_uv, cap_nrm, cap_tri, oom;
} Flat;

static int flat_vertex(Flat *f, const double *pos, const double *uv, const double *nrm)
{
    if (peel_array_reserve(&f->pos, &f->cap_pos, f->nv + 1, 3 * sizeof *f->pos) ||
        peel_array_reserve(&f->uv, &f->cap_uv, f->nv + 1, 2 * sizeof *f->uv) ||
        peel_array_reserve(&f->nrm, &f->cap_nrm, f->nv + 1, 3 * sizeof *f->nrm))
        return f->oom = 1, -1;
    memcpy(&f->pos[3 * (size_t)f->nv], pos, sizeof *pos * 3);
    memcpy(&f->uv[2 * (size_t)f->nv], uv, sizeof *uv * 2);
    memcpy(&f->nrm[3 * (size_t)f->nv], nrm, sizeof *nrm * 3);
    return f->nv++;
}

static int flat_triangle(Flat *f, int a, int b, int c)
{
    if (peel_array_reserve(&f->tri, &f->cap_tri, f->nt + 1, 3 * sizeof *f->tri))
        return f->oom = 1, -1;
    f->tri[3 * f->nt] = a, f->tri[3 * f->nt + 1] = b, f->tri[3 * f->nt + 2] = c;
    f->nt++;
    return 0;
}

static void flat_free(Flat *f)
{
    free(f->pos);
    free(f->uv);
    free(f->nrm);
    free(f->tri);
    memset(f, 0, sizeof *f);
}

/* The chart of a mesh made here; the mesh is freed either way. */
static int flat_chart(Flat *f, PeelChart *out, PeelError *err)
{
    int rc = -1;
    if (f->oom)
        peel_error_set(err, NULL, 0, "out of memory for the shape's mesh");
    else
        rc = peel_chart_build(f->nv, f->pos, f->uv, f->nrm, f->nt, f->tri, out, err);
    flat_free(f);
    return rc;
}

/* A polygon corner while clipping: a vertex of the sphere's mesh (>= 0),
 * or a point on an edge of two at height y = c (the edge and the plane
 * name it, so the triangles either side share it). */
typedef struct {
    int v;           /* the mesh's vertex, or -1 */
    int a, b, plane; /* else: on the edge a-b (a < b), plane 0 the low one */
} Corner2;

typedef struct {
    int a, b, plane, v;
} Cut;

/* A band being cut out of the sphere's mesh: the mesh in, the band out,
 * the mesh's vertices' numbers in it (-1: not yet), the points made on
 * edges, the sphere and the planes' heights. */
typedef struct {
    const Flat *in;
    Flat *out;
    int *renum;
    Cut *cuts;
    int ncut, capcut;
    double radius, cy[2];
} Clip;

/* The vertex of corner k in the band: the mesh's own (renumbered), or the
 * point where the edge meets y = c on the sphere, made once. */
static int corner_vertex(Clip *cl, Corner2 k)
{
    const double *pos = cl->in->pos, *uv = cl->in->uv, *nrm = cl->in->nrm;
    double radius = cl->radius;
    if (k.v >= 0) {
        if (cl->renum[k.v] < 0)
            cl->renum[k.v] = flat_vertex(cl->out, &pos[3 * (size_t)k.v], &uv[2 * (size_t)k.v], &nrm[3 * (size_t)k.v]);
        return cl->renum[k.v];
    }
    for (int i = 0; i < cl->ncut; i++)
        if (cl->cuts[i].a == k.a && cl->cuts[i].b == k.b && cl->cuts[i].plane == k.plane)
            return cl->cuts[i].v;
    const double *pa = &pos[3 * (size_t)k.a], *pb = &pos[3 * (size_t)k.b];
    double c = cl->cy[k.plane], t = (c - pa[1]) / (pb[1] - pa[1]), p[3], u[2], n[3];
    for (int q = 0; q < 3; q++)
        p[q] = pa[q] + t * (pb[q] - pa[q]);
    for (int q = 0; q < 2; q++)
        u[q] = uv[2 * (size_t)k.a + q] + t * (uv[2 * (size_t)k.b + q] - uv[2 * (size_t)k.a + q]);
    /* on the sphere, on the circle of that latitude */
    double xz = sqrt(p[0] * p[0] + p[2] * p[2]), r = sqrt(fmax(0, radius * radius - c * c));
    if (xz > 0)
        p[0] *= r / xz, p[2] *= r / xz;
    p[1] = c;
    for (int q = 0; q < 3; q++)
        n[q] = p[q] / radius;
    int v = flat_vertex(cl->out, p, u, n);
    if (v < 0 || peel_array_reserve(&cl->cuts, &cl->capcut, cl->ncut + 1, sizeof *cl->cuts))
        return -1;
    cl->cuts[cl->ncut++] = (Cut){k.a, k.b, k.plane, v};
    return v;
}

/* Triangle t of the mesh clipped to y >= cy[0], then y <= cy[1], into
 * poly (room for 8): how many corners are left. */
static int clip_triangle(const Clip *cl, int t, Corner2 *poly)
{
    const Flat *in = cl->in;
    const double *cy = cl->cy;
    Corner2 next[8];
    int n = 3;
    for (int k = 0; k < 3; k++)
        poly[k] = (Corner2){in->tri[3 * t + k], 0, 0, 0};
    for (int plane = 0; plane < 2 && n > 0; plane++) {
        /* a corner on an edge is inside (it lies on the plane already cut) */
        int m = 0;
        for (int k = 0; k < n; k++) {
            Corner2 A = poly[k], B = poly[(k + 1) % n];
            double ya = A.v >= 0 ? in->pos[3 * (size_t)A.v + 1] : cy[A.plane];
            double yb = B.v >= 0 ? in->pos[3 * (size_t)B.v + 1] : cy[B.plane];
            int ia = plane ? ya <= cy[1] : ya >= cy[0], ib = plane ? yb <= cy[1] : yb >= cy[0];
            if (ia)
                next[m++] = A;
            if (ia != ib && A.v >= 0 && B.v >= 0)
                next[m++] = (Corner2){-1, A.v < B.v ? A.v : B.v, A.v < B.v ? B.v : A.v, plane};
        }
        memcpy(poly, next, sizeof next[0] * (size_t)m);
        n = m;
    }
    return n;
}

/* The sphere's mesh cut to the band of latitudes lo ... hi (degrees): each
 * triangle clipped by the planes y = R sin lo and y = R sin hi, the new
 * corners put on the sphere at those heights. */
static int clip_band(const Flat *in, double radius, double lo, double hi, Flat *out)
{
    Clip cl = {in, out, malloc(sizeof *cl.renum * (size_t)in->nv), NULL, 0, 0, radius,
               {radius * sin(lo * M_PI / 180), radius * sin(hi * M_PI / 180)}};
    int rc = -1;
    if (!cl.renum)
        return -1;
    for (int i = 0; i < in->nv; i++)
        cl.renum[i] = -1;
    for (int t = 0; t < in->nt; t++) {
        Corner2 poly[8];
        int n = clip_triangle(&cl, t, poly);
        if (n < 3)
            continue;
        int v0 = corner_vertex(&cl, poly[0]);
        for (int k = 1; k + 1 < n; k++) {
            int v1 = corner_vertex(&cl, poly[k]);
            int v2 = corner_vertex(&cl, poly[k + 1]);
            if (v0 < 0 || v1 < 0 || v2 < 0 || flat_triangle(out, v0, v1, v2))
                goto done;
        }
    }
    rc = 0;
done:
    free(cl.renum);
    free(cl.cuts);
    return rc;
}

/* ---- the box and the sphere: a cube's faces as a cross ---- */

/* Face k of the cube [0,1]^3 at (s, t) in [0,1]^2: the point, the outward
 * normal, and where the face lies in the cross (its corner and which of
 * the box's sizes are its width and height). The sides in a row, front
 * (facing -z) first, u running round them as on a cylinder; the top above
 * the front, the bottom below it; every face's uvs the plane's way round. */
typedef struct {
    double o[3], es[3], et[3], n[3];
    int w, h;        /* the box's sizes (0 x, 1 y, 2 z) across and up the face */
    int col, row;    /* the cross's cells: the column's width adds the sizes before it */
} NetFace;

static const NetFace net_faces[6] = {
    {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, 0, 1, 0, 1},  /* front */
    {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, 2, 1, 1, 1},   /* right */
    {{1, 0, 1}, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0, 1, 2, 1},  /* back */
    {{0, 0, 1}, {0, 0, -1}, {0, 1, 0}, {-1, 0, 0}, 2, 1, 3, 1}, /* left */
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, 0, 2, 0, 2},   /* top */
    {{0, 0, 1}, {1, 0, 0}, {0, 0, -1}, {0, -1, 0}, 0, 2, 0, 0}, /* bottom */
};

/* The cross of faces n x n quads each; size the box's (the sphere's cube
 * is 1 x 1 x 1, each face's uvs a quarter round, its points pushed out
 * to the sphere by equal angles). */
static int chart_net(const double size[3], int n, double radius, double lat_lo, double lat_hi, PeelChart *out,
                     PeelError *err)
{
    Flat m = {0};
    int per = (n + 1) * (n + 1);
    /* the face sizes in the chart: a sphere's faces are quarter rounds */
    double fs[3];
    for (int k = 0; k < 3; k++)
        fs[k] = radius > 0 ? M_PI / 2 * radius : size[k];
    double col_u[4] = {0, fs[0], fs[0] + fs[2], 2 * fs[0] + fs[2]}, row_v[3] = {0, fs[2], fs[2] + fs[1]};
    for (int f = 0; f < 6; f++) {
        const NetFace *F = &net_faces[f];
        for (int j = 0; j <= n; j++)
            for (int i = 0; i <= n; i++) {
                double a = (double)i / n, b = (double)j / n, pos[3], nrm[3];
                double uv[2] = {col_u[F->col] + a * fs[F->w], row_v[F->row] + b * fs[F->h]};
                if (radius > 0) /* equal angles across the face */
                    a = 0.5 + 0.5 * tan((a - 0.5) * M_PI / 2), b = 0.5 + 0.5 * tan((b - 0.5) * M_PI / 2);
                double p[3];
                for (int k = 0; k < 3; k++)
                    p[k] = F->o[k] + a * F->es[k] + b * F->et[k];
                if (radius > 0) {
                    double d[3] = {p[0] - 0.5, p[1] - 0.5, p[2] - 0.5};
                    peel_v3_norm(d);
                    for (int k = 0; k < 3; k++)
                        pos[k] = radius * d[k], nrm[k] = d[k];
                } else
                    for (int k = 0; k < 3; k++)
                        pos[k] = p[k] * size[k], nrm[k] = F->n[k];
                flat_vertex(&m, pos, uv, nrm);
            }
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++) {
                int a = f * per + j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                flat_triangle(&m, a, b, d);
                flat_triangle(&m, a, d, c);
            }
    }
    if (radius > 0 && (lat_lo > -90 || lat_hi < 90) && !m.oom) {
        /* a band of latitudes: the mesh cut to it */
        Flat band = {0};
        if (clip_band(&m, radius, lat_lo, lat_hi, &band))
            band.oom = 1;
        flat_free(&m);
        return flat_chart(&band, out, err);
    }
    return flat_chart(&m, out, err);
}

int peel_chart_arc(double radius, double height, double a0, double a1, PeelChart *out, PeelError *err)
{
    /* a quad every 3.75 degrees round (the sphere's), one up: the uvs are
     * the unrolled arc's, so the chart is the object's to the facets */
    Flat m = {0};
    int na = (int)ceil((a1 - a0) / 3.75);
    for (int i = 0; i <= na; i++)
        for (int j = 0; j < 2; j++) {
            double a = (a0 + (a1 - a0) * i / na) * M_PI / 180;
            /* as the cylinder's frame: u = 0 faces -z and runs towards +x */
            double n[3] = {sin(a), 0, -cos(a)}, p[3] = {radius * n[0], j * height, radius * n[2]};
            double uv[2] = {radius * (a - a0 * M_PI / 180), j * height};
            flat_vertex(&m, p, uv, n);
        }
    for (int i = 0; i < na; i++) {
        int a = 2 * i, b = a + 2, c = a + 1, d = a + 3;
        flat_triangle(&m, a, b, d);
        flat_triangle(&m, a, d, c);
    }
    return flat_chart(&m, out, err);
}

int peel_chart_box(const double size[3], PeelChart *out, PeelError *err)
{
    return chart_net(size, 1, 0, -90, 90, out, err);
}

int peel_chart_sphere(double radius, int n, double lat_lo, double lat_hi, PeelChart *out, PeelError *err)
{
    return chart_net((double[3]){1, 1, 1}, n, radius, lat_lo, lat_hi, out, err);
}
