/* The flakes as chips lying on the ground in front of the surface
 * (flake.h, peel_flakes_pieces).
 *
 * A flake breaks into chips round seeds on a jittered lattice of
 * flake.size in metres (some left out, some added at half the spacing, so
 * the sizes spread), kept where they fall inside the flake. A chip is the
 * part of the flake nearer its seed than any other (the Voronoi cell), cast
 * as rays from the seed: each ray stops at the bisector with a
 * neighbouring seed or where it leaves the flake, whichever is first. The
 * flake's edge is the 0.5 contour of its cells smoothed over 3 x 3 (the
 * crack cells round it half in), so it follows the cracks, not the cells'
 * staircase. The rays' ends are then torn: each pulled in by a random
 * share, and the whole wobbled at low frequency, so the outline is jagged
 * at every few millimetres and straight breaks show between. */
#include "model/flake.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/rng.h"

enum { RAYS = 36, OUTLINE = 2 * RAYS };

/* the share of a ray's length a tear may bite off, and of the low wobble;
 * how far a tooth between two rays stands off their line (of its length) */
#define TEAR 0.22
#define WOBBLE 0.06
#define TOOTH 0.22

static double hash_unit(uint64_t x)
{
    return (double)(peel_hash64(x) >> 11) / 9007199254740992.0;
}

static uint64_t lattice_key(uint64_t seed, long long gx, long long gy, int level)
{
    return peel_hash64(seed ^ ((uint64_t)gx * 0x9e3779b97f4a7c15ull)) ^ ((uint64_t)gy * 0xc2b2ae3d27d4eb4full) ^
           (uint64_t)level * 0x165667b19e3779f9ull;
}

/* A flake's cells smoothed, for its edge: 1 on its cells, 0.5 on the crack
 * cells next to them, 0 elsewhere, blurred by (1 2 1) x (1 2 1) / 16, on
 * the flake's box with a margin of M cells. */
enum { M = 2 };
typedef struct {
    float *b;
    int i0, j0, bw, bh;
    double h;
} Region;

static int region_value(const PeelFlakes *f, const uint8_t *in, const Region *r, int x, int y)
{
    if (in[(size_t)y * r->bw + x])
        return 2;
    int i = x + r->i0, j = y + r->j0;
    if (i < 0 || j < 0 || i >= f->nx || j >= f->ny)
        return 0;
    int c = f->cell[(size_t)j * f->nx + i];
    if (c != PEEL_FLAKE_CRACK && c != PEEL_FLAKE_CRACK_GONE)
        return 0;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            int a = x + dx, b = y + dy;
            if (a >= 0 && b >= 0 && a < r->bw && b < r->bh && in[(size_t)b * r->bw + a])
                return 1;
        }
    return 0;
}

static int region_make(const PeelFlakes *f, const PeelFlake *fl, Region *r)
{
    int i0 = fl->cells[0], i1 = i0, j0 = fl->cells[1], j1 = j0;
    for (int c = 0; c < fl->n_cells; c++) {
        int i = fl->cells[2 * c], j = fl->cells[2 * c + 1];
        i0 = i < i0 ? i : i0, i1 = i > i1 ? i : i1, j0 = j < j0 ? j : j0, j1 = j > j1 ? j : j1;
    }
    *r = (Region){NULL, i0 - M, j0 - M, i1 - i0 + 1 + 2 * M, j1 - j0 + 1 + 2 * M, f->h};
    size_t n = (size_t)r->bw * r->bh;
    uint8_t *in = calloc(n, 1), *v = malloc(n);
    r->b = malloc(n * sizeof *r->b);
    if (!in || !v || !r->b) {
        free(in), free(v), free(r->b);
        r->b = NULL;
        return -1;
    }
    for (int c = 0; c < fl->n_cells; c++)
        in[(size_t)(fl->cells[2 * c + 1] - r->j0) * r->bw + (fl->cells[2 * c] - r->i0)] = 1;
    for (int y = 0; y < r->bh; y++)
        for (int x = 0; x < r->bw; x++)
            v[(size_t)y * r->bw + x] = (uint8_t)region_value(f, in, r, x, y);
    static const int k[3] = {1, 2, 1};
    for (int y = 0; y < r->bh; y++)
        for (int x = 0; x < r->bw; x++) {
            int s = 0;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) {
                    int a = x + dx, b = y + dy;
                    if (a >= 0 && b >= 0 && a < r->bw && b < r->bh)
                        s += k[dx + 1] * k[dy + 1] * v[(size_t)b * r->bw + a];
                }
            r->b[(size_t)y * r->bw + x] = (float)(s / 32.0);
        }
    free(in), free(v);
    return 0;
}

/* How far inside the flake p is: its smoothed cells, bilinear over their
 * centres (0.5 on its edge). */
static double region_at(const Region *r, PeelVec2 p)
{
    double x = p.x / r->h - 0.5 - r->i0, y = p.y / r->h - 0.5 - r->j0;
    int i = (int)floor(x), j = (int)floor(y);
    if (i < 0 || j < 0 || i + 1 >= r->bw || j + 1 >= r->bh)
        return 0;
    double tx = x - i, ty = y - j;
    const float *b = r->b + (size_t)j * r->bw + i;
    return (1 - ty) * ((1 - tx) * b[0] + tx * b[1]) + ty * ((1 - tx) * b[r->bw] + tx * b[r->bw + 1]);
}

/* The seeds inside the flake: the lattice of spacing s over its box, each
 * kept with 0.8 (the chips round a gap larger), one in seven squares of
 * half the spacing gets one more; and where a square of the lattice
 * shattered (one in seven or so) half of its half squares and a quarter
 * of its quarter squares get one: the chips broken smaller there, so that their
 * sizes spread from a few millimetres to twice the spacing. Into *out (n
 * returned, -1 with no memory). */
static int region_seeds(const Region *r, double s, uint64_t seed, PeelVec2 **out)
{
    int n = 0, cap = 0;
    *out = NULL;
    double x0 = r->i0 * r->h, y0 = r->j0 * r->h, x1 = (r->i0 + r->bw) * r->h, y1 = (r->j0 + r->bh) * r->h;
    static const double part[3] = {1, 0.5, 0.25}, keeps[3] = {0.8, 1.0 / 7, 0}, shattered[3] = {0.8, 0.5, 0.25};
    for (int level = 0; level < 3; level++) {
        double g = part[level] * s;
        for (long long gy = (long long)floor(y0 / g); gy <= (long long)floor(y1 / g); gy++)
            for (long long gx = (long long)floor(x0 / g); gx <= (long long)floor(x1 / g); gx++) {
                uint64_t key = lattice_key(seed, gx, gy, level);
                /* the square of the lattice this one lies in */
                long long sx = (long long)floor((gx + 0.5) * g / s), sy = (long long)floor((gy + 0.5) * g / s);
                int shatter = hash_unit(lattice_key(seed, sx, sy, 5)) < 0.15;
                if (hash_unit(key) >= (shatter ? shattered[level] : keeps[level]))
                    continue;
                PeelVec2 p = peel_v2((gx + 0.1 + 0.8 * hash_unit(key + 1)) * g, (gy + 0.1 + 0.8 * hash_unit(key + 2)) * g);
                if (region_at(r, p) < 0.6)
                    continue;
                if (peel_array_reserve(out, &cap, n + 1, sizeof **out))
                    return -1;
                (*out)[n++] = p;
            }
    }
    return n;
}

/* The length of the ray from seeds[k] at angle a: to the nearest bisector
 * with another seed, at most 3 s, then to where it leaves the flake (to
 * within a fifth of a step, by the contour's values on either side). */
static double ray_length(const Region *r, const PeelVec2 *seeds, int ns, int k, double a, double s)
{
    PeelVec2 c = seeds[k], d = peel_v2(cos(a), sin(a));
    double tmax = 3 * s;
    for (int m = 0; m < ns; m++) {
        PeelVec2 q = peel_v2_sub(seeds[m], c);
        double dot = q.x * d.x + q.y * d.y, qq = q.x * q.x + q.y * q.y;
        if (m != k && dot > 0 && qq < 36 * s * s)
            tmax = fmin(tmax, 0.5 * qq / dot);
    }
    double step = fmin(r->h, s) / 6, prev = region_at(r, c), t = 0;
    while (t < tmax) {
        double tn = fmin(t + step, tmax), v = region_at(r, peel_v2_add(c, peel_v2_scale(d, tn)));
        if (v < 0.5)
            return t + (tn - t) * (prev - 0.5) / fmax(prev - v, 1e-12);
        t = tn, prev = v;
    }
    return tmax;
}

/* Room for nv more vertices and nf more faces. */
static int mesh_reserve(PeelMesh *m, int nv, int nf)
{
    if (m->nv + nv > m->capv) {
        int cap = m->capv ? 2 * m->capv : 64;
        while (cap < m->nv + nv)
            cap *= 2;
        double *v = realloc(m->v, sizeof *v * 3 * (size_t)cap);
        if (v)
            m->v = v;
        double *n = v ? realloc(m->n, sizeof *n * 3 * (size_t)cap) : NULL;
        if (!n)
            return -1;
        m->n = n;
        m->capv = cap;
    }
    return peel_array_reserve(&m->f, &m->capf, 3 * (m->nf + nf), sizeof *m->f);
}

static void mesh_vertex(PeelMesh *m, double x, double y, double z, const double n[3])
{
    double *v = &m->v[3 * m->nv], *vn = &m->n[3 * m->nv];
    v[0] = x, v[1] = y, v[2] = z;
    vn[0] = n[0], vn[1] = n[1], vn[2] = n[2];
    m->nv++;
}

/* Triangle a b c, wound so that POV-Ray's flat normal (P3 - P1) x (P2 - P1)
 * agrees with the vertex normals (their sum). */
static void mesh_tri(PeelMesh *m, int a, int b, int c)
{
    const double *p1 = &m->v[3 * a], *p2 = &m->v[3 * b], *p3 = &m->v[3 * c];
    double u[3] = {p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]}, w[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
    double x[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}, dot = 0;
    for (int k = 0; k < 3; k++)
        dot += x[k] * (m->n[3 * a + k] + m->n[3 * b + k] + m->n[3 * c + k]);
    int *f = &m->f[3 * m->nf++];
    f[0] = a, f[1] = dot < 0 ? c : b, f[2] = dot < 0 ? b : c;
}

/* The chip's shape: its torn outline (rays from at, angles a), its
 * thickness (t, varied across the chip by tk: two waves of the paint's
 * own unevenness, a brush's ridges and a sag), its cup (z moves by -kappa
 * rho^2, rho from at: the edges rise towards the paint side, as drying
 * paint cups), its twist (by -tw s p more, s along the unit way cd, p
 * across it: old chips warp, they do not cup round like a dish) and its
 * curl (by -curl s^2 more: a chip that broke off a curl keeps its roll).
 * Its faces' inner ring lies on every ring-th ray (0: none, a fan). */
typedef struct {
    PeelVec2 at, cd;
    double a[OUTLINE], r[OUTLINE];
    double kappa, curl, tw, t;
    double tk, kw[2][2], kph[2]; /* thickness: t (1 + tk (0.6 sin w0 + 0.4 sin w1)) */
    int n;                       /* rays, at most OUTLINE (a crumb's few) */
    int ring;
} Shape;

/* how far the shape's faces lie towards -z at (x, y), beyond its middle,
 * and its gradient */
static double shape_rise(const Shape *sh, double x, double y, double g[2])
{
    double dx = x - sh->at.x, dy = y - sh->at.y, s = dx * sh->cd.x + dy * sh->cd.y, p = dy * sh->cd.x - dx * sh->cd.y;
    if (g) {
        /* d s = cd, d p = (-cd.y, cd.x) */
        g[0] = 2 * sh->kappa * dx + 2 * sh->curl * s * sh->cd.x + sh->tw * (p * sh->cd.x - s * sh->cd.y);
        g[1] = 2 * sh->kappa * dy + 2 * sh->curl * s * sh->cd.y + sh->tw * (p * sh->cd.y + s * sh->cd.x);
    }
    return sh->kappa * (dx * dx + dy * dy) + sh->curl * s * s + sh->tw * s * p;
}

/* the chip's thickness at (x, y), and its gradient */
static double shape_thickness(const Shape *sh, double x, double y, double g[2])
{
    double dx = x - sh->at.x, dy = y - sh->at.y, v = 1;
    static const double w[2] = {0.6, 0.4};
    if (g)
        g[0] = g[1] = 0;
    for (int k = 0; k < 2; k++) {
        double ph = sh->kw[k][0] * dx + sh->kw[k][1] * dy + sh->kph[k];
        v += sh->tk * w[k] * sin(ph);
        if (g)
            g[0] += sh->t * sh->tk * w[k] * cos(ph) * sh->kw[k][0], g[1] += sh->t * sh->tk * w[k] * cos(ph) * sh->kw[k][1];
    }
    return sh->t * v;
}

/* A face's point over (x, y): the paint's (side -1, facing -z, at z =
 * -thickness - rise) or the underside's (side 1, at -rise); its normal. */
static double face_at(const Shape *sh, double x, double y, double side, double n[3])
{
    double gr[2], gt[2];
    double z = -shape_rise(sh, x, y, gr);
    if (side < 0) {
        z -= shape_thickness(sh, x, y, gt);
        gr[0] += gt[0], gr[1] += gt[1];
    }
    double l = sqrt(gr[0] * gr[0] + gr[1] * gr[1] + 1);
    n[0] = side * gr[0] / l, n[1] = side * gr[1] / l, n[2] = side / l;
    return z;
}

/* One face, the paint's (side -1) or the underside's (side 1): a fan
 * round the middle to a ring a third of the way out (0.35) on every
 * ring-th ray, then out
 * to the outline (every ray), each ring point to the outline's points
 * nearest its ray (half a ring's step either side: a point farther round
 * seen from the ring could lie behind a tooth, the face folded); or, with
 * no ring, a fan to the outline. */
static int chip_face(PeelMesh *m, const Shape *sh, double side)
{
    const int nr = sh->n, st = sh->ring, ni = st ? nr / st : 0;
    if (mesh_reserve(m, 1 + ni + nr, ni ? ni + nr + ni : nr))
        return -1;
    double n[3], z = face_at(sh, sh->at.x, sh->at.y, side, n);
    mesh_vertex(m, sh->at.x, sh->at.y, z, n);
    for (int k = 0; k < ni; k++) {
        double rho = 0.35 * sh->r[k * st];
        double x = sh->at.x + rho * cos(sh->a[k * st]), y = sh->at.y + rho * sin(sh->a[k * st]);
        z = face_at(sh, x, y, side, n);
        mesh_vertex(m, x, y, z, n);
    }
    for (int k = 0; k < nr; k++) {
        double x = sh->at.x + sh->r[k] * cos(sh->a[k]), y = sh->at.y + sh->r[k] * sin(sh->a[k]);
        z = face_at(sh, x, y, side, n);
        mesh_vertex(m, x, y, z, n);
    }
    const int o = 1 + ni;
    if (!ni) {
        for (int k = 0; k < nr; k++)
            mesh_tri(m, 0, o + k, o + (k + 1) % nr);
        return 0;
    }
    for (int k = 0; k < ni; k++) {
        int r1 = 1 + k, r1n = 1 + (k + 1) % ni, h = st / 2;
        mesh_tri(m, 0, r1, r1n);
        /* the ring's point k to the outline from half a step before its
         * ray to half a step after, then on to the next ring point */
        for (int q = -h; q < st - h; q++)
            mesh_tri(m, r1, o + (k * st + q + nr) % nr, o + (k * st + q + 1 + nr) % nr);
        mesh_tri(m, r1, o + (k * st + st - h) % nr, r1n);
    }
    return 0;
}

/* The rim: the band between the two faces' outlines, its normals outward
 * in the surface's plane (across each outline vertex's neighbours). */
static int chip_edge(PeelMesh *m, const Shape *sh, PeelVec2 *o)
{
    const int n = sh->n;
    if (mesh_reserve(m, 2 * n, 2 * n))
        return -1;
    for (int k = 0; k < n; k++) {
        PeelVec2 d = peel_v2_sub(o[(k + 1) % n], o[(k + n - 1) % n]);
        double l = sqrt(d.x * d.x + d.y * d.y), n[3] = {d.y / l, -d.x / l, 0};
        double z = -shape_rise(sh, o[k].x, o[k].y, NULL);
        mesh_vertex(m, o[k].x, o[k].y, z - shape_thickness(sh, o[k].x, o[k].y, NULL), n);
        mesh_vertex(m, o[k].x, o[k].y, z, n);
    }
    for (int k = 0; k < n; k++) {
        int k1 = (k + 1) % n;
        mesh_tri(m, 2 * k, 2 * k + 1, 2 * k1 + 1);
        mesh_tri(m, 2 * k, 2 * k1 + 1, 2 * k1);
    }
    return 0;
}

/* The radius of the straight line from (a1, r1) to (a2, r2) (polar, a1 <
 * a < a2 within half a turn) at angle a. */
static double chord_radius(double a1, double r1, double a2, double r2, double a)
{
    double d = r1 * sin(a - a1) + r2 * sin(a2 - a);
    return d > 1e-12 ? r1 * r2 * sin(a2 - a1) / d : fmin(r1, r2);
}

/* The chip of seeds[k]: its torn outline, area and meshes. Returns 1 made,
 * 0 too small (crumbs: under a fifth of the size across), -1 no memory.
 * The outline: RAYS rays torn (each pulled in by a random share, the
 * whole wobbled), and between each two a point of the break's finer
 * teeth: off the straight line between them by up to TOOTH of its length
 * in or out, now and then a deeper notch (OUTLINE points in all). */
static int chip_make(const Region *r, const PeelVec2 *seeds, int ns, int k, double s, double t, uint64_t key,
                     PeelPiece *p)
{
    /* the paint's thickness varies from chip to chip (runs, sags, coats
     * built up in places): 0.6 to 1.4 of it; and across the chip by 15 to
     * 35 % (keys clear of the rays' and the landing's) */
    Shape sh = {.at = seeds[k], .cd = {1, 0}, .t = t * (0.6 + 0.8 * hash_unit(key + 150)), .n = OUTLINE,
                .ring = 4, .tk = 0.15 + 0.2 * hash_unit(key + 154)};
    double ph1 = 2 * M_PI * hash_unit(key + 3), ph2 = 2 * M_PI * hash_unit(key + 4), rmax = 0;
    double ta[RAYS], tr[RAYS];
    for (int q = 0; q < RAYS; q++) {
        double a = 2 * M_PI * (q + 0.35 * (hash_unit(key + 10 + q) - 0.5)) / RAYS;
        double tear = 1 - TEAR * hash_unit(key + 100 + q);
        double wob = 1 + WOBBLE * (sin(2 * a + ph1) + 0.6 * sin(3 * a + ph2));
        ta[q] = a;
        tr[q] = fmax(ray_length(r, seeds, ns, k, a, s) * tear * wob, 0.02 * s);
    }
    for (int q = 0; q < RAYS; q++) {
        double a1 = ta[q], a2 = q + 1 < RAYS ? ta[q + 1] : ta[0] + 2 * M_PI;
        uint64_t kq = key + 400 + 4 * (uint64_t)q;
        double a = a1 + (a2 - a1) * (0.5 + 0.3 * (hash_unit(kq) - 0.5));
        double tooth = TOOTH * (2 * hash_unit(kq + 1) - 1) - (hash_unit(kq + 2) < 0.15 ? 2 * TOOTH : 0);
        double chord = hypot(tr[q] * cos(a1) - tr[(q + 1) % RAYS] * cos(a2), tr[q] * sin(a1) - tr[(q + 1) % RAYS] * sin(a2));
        double rm = chord_radius(a1, tr[q], a2, tr[(q + 1) % RAYS], a) + tooth * chord;
        sh.a[2 * q] = a1, sh.r[2 * q] = tr[q];
        sh.a[2 * q + 1] = a, sh.r[2 * q + 1] = fmax(rm, 0.75 * fmin(tr[q], tr[(q + 1) % RAYS]));
    }
    for (int q = 0; q < sh.n; q++)
        rmax = fmax(rmax, sh.r[q]);
    p->outline = malloc(sizeof *p->outline * (size_t)sh.n);
    if (!p->outline)
        return -1;
    p->n = sh.n;
    p->area = 0;
    for (int q = 0; q < sh.n; q++)
        p->outline[q] = peel_v2_add(sh.at, peel_v2_scale(peel_v2(cos(sh.a[q]), sin(sh.a[q])), sh.r[q]));
    for (int q = 0; q < sh.n; q++) {
        PeelVec2 a = p->outline[q], b = p->outline[(q + 1) % sh.n];
        p->area += 0.5 * (a.x * b.y - b.x * a.y);
    }
    if (p->area < 0.04 * s * s) {
        free(p->outline);
        p->outline = NULL;
        return 0;
    }
    /* cupped: the edge rises 3 to 10 % of the chip's radius */
    sh.kappa = (0.03 + 0.07 * hash_unit(key + 5)) / rmax;
    /* warped: twisted by up to 0.8 of the cup either way along a way of
     * its own (the rim then rises and falls round the chip, never below
     * its middle); one in four curled, its ends rising 15 to 40 % of the
     * radius more along that way */
    double phi = M_PI * hash_unit(key + 153);
    sh.cd = peel_v2(cos(phi), sin(phi));
    sh.tw = sh.kappa * 0.8 * (2 * hash_unit(key + 155) - 1);
    if (hash_unit(key + 151) < 0.25)
        sh.curl = (0.15 + 0.25 * hash_unit(key + 152)) / rmax;
    /* the thickness's two waves, 1.5 to 3 radii long, each its own way */
    for (int q = 0; q < 2; q++) {
        double wa = 2 * M_PI * hash_unit(key + 156 + 3 * (uint64_t)q);
        double kl = 2 * M_PI / (rmax * (1.5 + 1.5 * hash_unit(key + 157 + 3 * (uint64_t)q)));
        sh.kw[q][0] = kl * cos(wa), sh.kw[q][1] = kl * sin(wa);
        sh.kph[q] = 2 * M_PI * hash_unit(key + 158 + 3 * (uint64_t)q);
    }
    p->at = sh.at;
    if (chip_face(&p->paint, &sh, -1) || chip_face(&p->under, &sh, 1) || chip_edge(&p->edge, &sh, p->outline))
        return -1;
    return 1;
}

/* c = a b, 3 x 3 row-major */
static void mat_mul(const double a[9], const double b[9], double c[9])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}

/* The chip's turn from the surface's frame to the ground's: paint side up
 * (the surface's -z to y) or turned over, about the vertical by a random
 * angle, tilted up to 6 degrees about a random level axis (resting on a
 * grain of grit or on its own cup's rim). Row-major into R. */
static void chip_turn(uint64_t key, int paint_up, double R[9])
{
    static const double lay[9] = {1, 0, 0, 0, 0, -1, 0, 1, 0}, over[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
    double phi = 2 * M_PI * hash_unit(key + 20), c = cos(phi), s = sin(phi);
    double turn[9] = {c, 0, s, 0, 1, 0, -s, 0, c}, a[9], b[9];
    double al = 6 * M_PI / 180 * hash_unit(key + 21), psi = 2 * M_PI * hash_unit(key + 22);
    double kx = cos(psi), kz = sin(psi), ca = cos(al), sa = sin(al);
    /* Rodrigues about (kx, 0, kz) */
    double tilt[9] = {ca + (1 - ca) * kx * kx, -sa * kz, (1 - ca) * kx * kz,
                      sa * kz, ca, -sa * kx,
                      (1 - ca) * kx * kz, sa * kx, ca + (1 - ca) * kz * kz};
    if (paint_up)
        memcpy(a, lay, sizeof a);
    else
        mat_mul(over, lay, a);
    mat_mul(turn, a, b);
    mat_mul(tilt, b, R);
}

/* The lowest height of p's vertices turned by R about its middle. */
static double chip_low(const PeelPiece *p, const double R[9])
{
    double low = INFINITY;
    const PeelMesh *ms[3] = {&p->paint, &p->under, &p->edge};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < ms[k]->nv; i++) {
            const double *v = &ms[k]->v[3 * i];
            low = fmin(low, R[3] * (v[0] - p->at.x) + R[4] * (v[1] - p->at.y) + R[5] * v[2]);
        }
    return low;
}

static double chip_radius(const PeelPiece *p)
{
    double r = 0;
    for (int q = 0; q < p->n; q++)
        r = fmax(r, peel_v2_len(peel_v2_sub(p->outline[q], p->at)));
    return r;
}

/* About normal, mean 0 and deviation 1: three uniforms summed. */
static double hash_normal(uint64_t k)
{
    return 2 * (hash_unit(k) + hash_unit(k + 1) + hash_unit(k + 2) - 1.5);
}

/* World height of chip j's highest point. */
static double chip_high(const PeelPiece *p)
{
    double high = -INFINITY;
    const PeelMesh *ms[3] = {&p->paint, &p->under, &p->edge};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < ms[k]->nv; i++) {
            const double *v = &ms[k]->v[3 * i];
            high = fmax(high, p->m[1] * v[0] + p->m[4] * v[1] + p->m[7] * v[2] + p->m[10]);
        }
    return high;
}

/* Whether chip k landing with its middle at (x, z) meets chip j's circle. */
static int chip_meets(const PeelPieces *out, const double *rad, int k, int j, double x, double z)
{
    const double *m = out->p[j].m;
    double dx = x - m[9] - (m[0] * out->p[j].at.x + m[3] * out->p[j].at.y);
    double dz = z - m[11] - (m[2] * out->p[j].at.x + m[5] * out->p[j].at.y);
    double d = rad[k] + rad[j] + 0.0005;
    return dx * dx + dz * dz < d * d;
}

/* The height chip k landing at (x, z) rests on: the ground, or the highest
 * of the earlier chips it meets (*clear 0 when it meets any). */
static double landing_on(const PeelPieces *out, const double *rad, int k, double ground, double x, double z,
                         int *clear)
{
    double on = ground;
    *clear = 1;
    for (int j = 0; j < k; j++)
        if (chip_meets(out, rad, k, j, x, z)) {
            *clear = 0;
            on = fmax(on, chip_high(&out->p[j]));
        }
    return on;
}

/* The heap lies in clumps along the foot, with gaps between: the foot in
 * stretches of CLUMP metres, each with a middle, a fullness, a tightness
 * and a reach out from the foot of its own (a chip bounces off the one
 * before it, a gust sweeps some together). Of up to four drifts across
 * (spread about from x, keys from key on), the first that a stretch's
 * fullness takes, its stretch's middle into *mid, its tightness into
 * *tight and its reach into *reach (0.25 to 0.95). */
#define CLUMP 0.14
static double clump_draw(uint64_t seed, double x, double spread, uint64_t key, double *mid, double *tight,
                         double *reach)
{
    double at = x;
    uint64_t c = 0;
    for (int d = 0; d < 4; d++) {
        at = x + spread * hash_normal(key + 8 * (uint64_t)d);
        c = lattice_key(seed, (long long)floor(at / CLUMP), 0, 11);
        if (hash_unit(key + 8 * (uint64_t)d + 3) < 0.15 + 0.85 * hash_unit(c))
            break;
    }
    *mid = (floor(at / CLUMP) + 0.3 + 0.4 * hash_unit(c + 1)) * CLUMP, *tight = 0.5 + 0.4 * hash_unit(c + 2);
    *reach = 0.25 + 0.7 * hash_unit(c + 3);
    return at;
}

/* Where chip k lands (x, z) and the height it rests on. A chip flutters
 * as it falls: it drifts across by a spread that grows with the fall (a
 * deviation of 0.35 of it) but out from the foot little (an exponential
 * of mean 0.04 of it), so the chips heap at the foot and thin out in
 * front; one in eight skitters on when it lands, two to three times as
 * far. A chip that meets earlier ones tries again, up to 8 spots, and
 * lies on the highest it meets at the last (the heap: where the foot is
 * full the chips pile up, no steeper than a heap's slope); one in five
 * lies where it first falls, on top of any it meets. */
static double chip_land(const PeelPieces *out, const double *rad, int k, double ground, uint64_t seed,
                        uint64_t key, double *x, double *z)
{
    const PeelPiece *p = &out->p[k];
    double fall = p->at.y - ground, r = rad[k], on = ground;
    int stack = hash_unit(key + 200) < 0.2, clear = 0;
    double far = hash_unit(key + 201) < 0.125 ? 2 + hash_unit(key + 202) : 1;
    for (int attempt = 0; attempt < 8 && !clear; attempt++) {
        /* keys clear of chip_make's (key + 3 ... key + 153) */
        uint64_t a = key + 210 + 8 * (uint64_t)attempt;
        double out_by = -log(1 - 0.999 * hash_unit(a + 3)), mid, tight, reach;
        *x = clump_draw(seed, p->at.x, far * 0.35 * fall, key + 300 + 32 * (uint64_t)attempt, &mid, &tight, &reach);
        *z = -(r + 0.002 + far * fall * (0.003 + 0.028 * out_by * reach));
        /* drawn together at the foot, less so farther out, not at all from
         * 6 cm (drawn at every distance, a clump ran out from the foot as a
         * finger of chips, a comb of them from afar) */
        *x = mid + (*x - mid) * (tight + (1 - tight) * fmin(1, -*z / 0.06));
        on = landing_on(out, rad, k, ground, *x, *z, &clear);
        if (stack)
            break;
    }
    /* a heap stands no higher than its slope: 1 cm at the foot, a chip or
     * two 5 cm out; a chip landing higher slides out down its side */
    while (on - ground > 0.002 + fmax(0, 0.012 - 0.2 * -*z)) {
        *z -= 0.5 * r;
        on = landing_on(out, rad, k, ground, *x, *z, &clear);
    }
    return on;
}

/* p's matrix: world = R (v - (at, 0)) + (x, y, z) */
static void piece_matrix(PeelPiece *p, const double R[9], double x, double y, double z)
{
    for (int c = 0; c < 3; c++)
        p->m[3 * c] = R[c], p->m[3 * c + 1] = R[3 + c], p->m[3 * c + 2] = R[6 + c];
    p->m[9] = x - (R[0] * p->at.x + R[1] * p->at.y);
    p->m[10] = y - (R[3] * p->at.x + R[4] * p->at.y);
    p->m[11] = z - (R[6] * p->at.x + R[7] * p->at.y);
}

/* Chip k turned, landed and lifted onto the ground, or onto the chips it
 * fell on: its matrix. */
static void chip_place(PeelPieces *out, const double *rad, int k, double ground, uint64_t seed, uint64_t key)
{
    PeelPiece *p = &out->p[k];
    double R[9], x = 0, z = 0; /* chip_land sets both (gcc -O1 with ASan cannot tell) */
    p->paint_up = hash_unit(key + 8) < 0.5;
    chip_turn(key, p->paint_up, R);
    double y = chip_land(out, rad, k, ground, seed, key, &x, &z) - chip_low(p, R);
    piece_matrix(p, R, x, y, z);
}

static void piece_free(PeelPiece *p)
{
    free(p->outline);
    peel_mesh_free(&p->paint);
    peel_mesh_free(&p->under);
    peel_mesh_free(&p->edge);
}

void peel_pieces_free(PeelPieces *p)
{
    for (int i = 0; i < p->n; i++)
        piece_free(&p->p[i]);
    for (int i = 0; i < p->n_crumbs; i++)
        piece_free(&p->crumbs[i]);
    free(p->p);
    free(p->crumbs);
    memset(p, 0, sizeof *p);
}

/* The crumbs: as a chip broke off and struck the ground it shed bits of
 * paint of 1 to 5 mm (most small), 0 to 4 a chip, strewn within a couple
 * of centimetres round where it lies (never behind the foot), either side
 * up, on the ground or on the chips beneath. A crumb is a slab of CRUMB_RAYS
 * rays, its paint where its chip's lay (its texture the chip's). */
enum { CRUMB_RAYS = 7 };
static int crumb_make(PeelPieces *out, int k, double ground, double t, uint64_t key, PeelPiece *c)
{
    const PeelPiece *p = &out->p[k];
    const double *m = p->m;
    double across = 0.001 + 0.004 * pow(hash_unit(key), 2), cx = 0.012 * hash_normal(key + 1);
    Shape sh = {.at = peel_v2_add(p->at, peel_v2(cx, 0.004 * hash_normal(key + 4))), .cd = {1, 0},
                .t = t * (0.6 + 0.8 * hash_unit(key + 7)), .n = CRUMB_RAYS, .ring = 0};
    memset(c, 0, sizeof *c);
    if (!(c->outline = malloc(sizeof *c->outline * CRUMB_RAYS)))
        return -1;
    c->n = CRUMB_RAYS, c->at = sh.at;
    for (int q = 0; q < CRUMB_RAYS; q++) {
        sh.a[q] = 2 * M_PI * (q + 0.4 * (hash_unit(key + 10 + q) - 0.5)) / CRUMB_RAYS;
        sh.r[q] = 0.5 * across * (0.5 + 0.5 * hash_unit(key + 20 + q));
        c->outline[q] = peel_v2_add(sh.at, peel_v2_scale(peel_v2(cos(sh.a[q]), sin(sh.a[q])), sh.r[q]));
        c->area += 0.5 * sh.r[q] * sh.r[q] * sin(2 * M_PI / CRUMB_RAYS);
    }
    if (chip_face(&c->paint, &sh, -1) || chip_face(&c->under, &sh, 1) || chip_edge(&c->edge, &sh, c->outline))
        return -1;
    c->paint_up = hash_unit(key + 8) < 0.5;
    double R[9], x = m[9] + m[0] * p->at.x + m[3] * p->at.y + cx, on = ground;
    double z = fmin(m[11] + m[2] * p->at.x + m[5] * p->at.y + 0.01 * hash_normal(key + 30), -0.5 * across);
    chip_turn(key + 40, c->paint_up, R);
    for (int j = 0; j < out->n; j++) {
        const double *mj = out->p[j].m;
        double dx = x - mj[9] - (mj[0] * out->p[j].at.x + mj[3] * out->p[j].at.y);
        double dz = z - mj[11] - (mj[2] * out->p[j].at.x + mj[5] * out->p[j].at.y), d = chip_radius(&out->p[j]);
        if (dx * dx + dz * dz < d * d)
            on = fmax(on, chip_high(&out->p[j]));
    }
    piece_matrix(c, R, x, on - chip_low(c, R), z);
    return 0;
}

/* Every chip's crumbs onto out->crumbs. */
static int pieces_crumbs(PeelPieces *out, double ground, double t, uint64_t seed)
{
    int cap = 0;
    for (int k = 0; k < out->n; k++) {
        uint64_t key = lattice_key(seed ^ 0x5c4b5, k, 0, 13);
        int shed = (int)floor(5 * hash_unit(key) * hash_unit(key + 1) * 1.2);
        for (int q = 0; q < shed && q < 4; q++) {
            if (peel_array_reserve(&out->crumbs, &cap, out->n_crumbs + 1, sizeof *out->crumbs))
                return -1;
            PeelPiece *c = &out->crumbs[out->n_crumbs++];
            if (crumb_make(out, k, ground, t, key + 64 * (uint64_t)(q + 1), c))
                return -1;
            out->nf += c->paint.nf + c->under.nf + c->edge.nf;
        }
    }
    return 0;
}

/* A flake with no seed inside (smaller than a chip) is one chip round its
 * cells' middle, or its first cell's when the middle is outside. */
static PeelVec2 flake_middle(const PeelFlake *fl, const Region *r)
{
    PeelVec2 m = peel_v2(0, 0);
    for (int c = 0; c < fl->n_cells; c++)
        m.x += fl->cells[2 * c] + 0.5, m.y += fl->cells[2 * c + 1] + 0.5;
    m = peel_v2_scale(m, r->h / fl->n_cells);
    return region_at(r, m) >= 0.5 ? m : peel_v2((fl->cells[0] + 0.5) * r->h, (fl->cells[1] + 0.5) * r->h);
}

/* Flake fl's chips onto out (their radii into *rad). */
static int flake_chips(const PeelFlakes *f, const PeelFlake *fl, const PeelFlakeDef *def, double t, uint64_t seed,
                       PeelPieces *out, int *cap, double **rad, int *rcap)
{
    Region r;
    if (region_make(f, fl, &r))
        return -1;
    PeelVec2 *seeds;
    int ns = region_seeds(&r, def->size, seed, &seeds), rc = ns < 0 ? -1 : 0;
    if (ns == 0 && (seeds = malloc(sizeof *seeds)) != NULL)
        seeds[0] = flake_middle(fl, &r), ns = 1;
    else if (ns == 0)
        rc = -1;
    for (int k = 0; k < ns && !rc; k++) {
        uint64_t key = lattice_key(seed ^ 0xc41b5, llround(seeds[k].x * 1e6), llround(seeds[k].y * 1e6), 7);
        if (hash_unit(key + 7) >= def->fallen)
            continue;
        if (peel_array_reserve(&out->p, cap, out->n + 1, sizeof *out->p) ||
            peel_array_reserve(rad, rcap, out->n + 1, sizeof **rad)) {
            rc = -1;
            break;
        }
        PeelPiece *p = &out->p[out->n];
        memset(p, 0, sizeof *p);
        int made = chip_make(&r, seeds, ns, k, def->size, t, key, p);
        out->n++; /* counted, so that peel_pieces_free frees it */
        if (made < 0) {
            rc = -1;
        } else if (made == 0) {
            out->n--;
        } else {
            (*rad)[out->n - 1] = chip_radius(p);
            chip_place(out, *rad, out->n - 1, def->ground, seed, key);
            out->nf += p->paint.nf + p->under.nf + p->edge.nf;
        }
    }
    free(seeds);
    free(r.b);
    return rc;
}

int peel_flakes_pieces(const PeelFlakes *f, const PeelFlakeDef *def, double thickness, uint64_t seed,
                       PeelPieces *out)
{
    memset(out, 0, sizeof *out);
    int cap = 0, rcap = 0, rc = 0;
    double *rad = NULL;
    uint64_t s = peel_hash64(seed ^ 0xf1a4e5);
    for (int k = 0; k < f->n && !rc; k++)
        if (f->f[k].n_cells > 0)
            rc = flake_chips(f, &f->f[k], def, thickness, s, out, &cap, &rad, &rcap);
    if (!rc)
        rc = pieces_crumbs(out, def->ground, thickness, s);
    free(rad);
    if (rc)
        peel_pieces_free(out);
    return rc;
}
