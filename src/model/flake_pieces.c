/* The flakes as pieces lying on the ground in front of the surface
 * (flake.h, peel_flakes_pieces): each piece its cells, paint side up, with
 * a rim, turned and dropped clear of the others. */
#include "model/flake.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/rng.h"

/* Room for nv more vertices and one more face. */
static int piece_reserve(PeelMesh *m, int nv)
{
    if (m->nv + nv > m->capv) {
        int cap = m->capv ? 2 * m->capv : 256;
        double *v = realloc(m->v, sizeof *v * 3 * (size_t)cap);
        if (v)
            m->v = v;
        double *n = v ? realloc(m->n, sizeof *n * 3 * (size_t)cap) : NULL;
        if (n)
            m->n = n;
        double *uv = n ? realloc(m->uv, sizeof *uv * 2 * (size_t)cap) : NULL;
        if (!uv)
            return -1;
        m->uv = uv;
        m->capv = cap;
    }
    return peel_array_reserve(&m->f, &m->capf, 3 * (m->nf + 1), sizeof *m->f);
}

/* Appends triangle p1 p2 p3 (3D) with uvs, wound so that POV-Ray's flat
 * normal (P3 - P1) x (P2 - P1) is `up`; the vertex normals are `up`. */
static int piece_tri(PeelMesh *m, double p[3][3], double uv[3][2], const double up[3])
{
    double a[3], b[3], c[3];
    for (int k = 0; k < 3; k++)
        a[k] = p[2][k] - p[0][k], b[k] = p[1][k] - p[0][k];
    c[0] = a[1] * b[2] - a[2] * b[1], c[1] = a[2] * b[0] - a[0] * b[2], c[2] = a[0] * b[1] - a[1] * b[0];
    int flip = c[0] * up[0] + c[1] * up[1] + c[2] * up[2] < 0;
    if (piece_reserve(m, 3))
        return -1;
    for (int k = 0; k < 3; k++) {
        int s = flip && k ? 3 - k : k, v = m->nv + k;
        for (int d = 0; d < 3; d++)
            m->v[3 * v + d] = p[s][d], m->n[3 * v + d] = up[d];
        m->uv[2 * v] = uv[s][0], m->uv[2 * v + 1] = uv[s][1];
        m->f[3 * m->nf + k] = v;
    }
    m->nv += 3;
    m->nf++;
    return 0;
}

typedef struct {
    double cx, cy;   /* the piece's centre on the surface */
    double r;        /* the largest distance of a corner from it */
    double at[2];    /* where it lies: x, z */
    double c, s;     /* its turn about the vertical */
} Placed;

static double unit_rand(uint64_t *st)
{
    *st = peel_hash64(*st + 0x9e3779b97f4a7c15ull);
    return (double)(*st >> 11) / 9007199254740992.0;
}

/* Where each flake's piece lies (pl[k] for flake k): its centre and
 * radius on the surface, a random turn, in front of where it was and clear
 * of every piece before it. */
static void place_pieces(const PeelFlakes *f, uint64_t seed, Placed *pl)
{
    double h = f->h;
    uint64_t st = peel_hash64(seed ^ 0xf1a4e5);
    for (int k = 0; k < f->n; k++) {
        const PeelFlake *fl = &f->f[k];
        Placed *p = &pl[k];
        for (int c = 0; c < fl->n_cells; c++)
            p->cx += (fl->cells[2 * c] + 0.5) * h, p->cy += (fl->cells[2 * c + 1] + 0.5) * h;
        p->cx /= fl->n_cells > 0 ? fl->n_cells : 1;
        p->cy /= fl->n_cells > 0 ? fl->n_cells : 1;
        for (int c = 0; c < fl->n_cells; c++) {
            double dx = fabs((fl->cells[2 * c] + 0.5) * h - p->cx) + 0.5 * h;
            double dy = fabs((fl->cells[2 * c + 1] + 0.5) * h - p->cy) + 0.5 * h;
            p->r = fmax(p->r, sqrt(dx * dx + dy * dy));
        }
        double turn = 2 * M_PI * unit_rand(&st);
        p->c = cos(turn), p->s = sin(turn);
        /* in front of where it was, a little way out; then further out
         * until it lies clear of every piece before it */
        p->at[0] = p->cx + (unit_rand(&st) - 0.5) * p->r;
        p->at[1] = -(p->r + h + 0.05 * f->height * (0.2 + unit_rand(&st)));
        for (int clear = 0; !clear;) {
            clear = 1;
            for (int j = 0; j < k && clear; j++) {
                double dx = p->at[0] - pl[j].at[0], dz = p->at[1] - pl[j].at[1];
                if (dx * dx + dz * dz < (p->r + pl[j].r + 0.5 * h) * (p->r + pl[j].r + 0.5 * h))
                    clear = 0;
            }
            if (!clear)
                p->at[1] -= p->r + h;
        }
    }
}

/* A piece's cells in a bitmap of their box with a margin of one, for its
 * rim. */
typedef struct {
    uint8_t *in;
    int i0, j0, bw;
} PieceMap;

static int piece_map(const PeelFlake *fl, PieceMap *pm)
{
    int i0 = fl->cells[0], i1 = i0, j0 = fl->cells[1], j1 = j0;
    for (int c = 0; c < fl->n_cells; c++) {
        int i = fl->cells[2 * c], j = fl->cells[2 * c + 1];
        i0 = i < i0 ? i : i0, i1 = i > i1 ? i : i1, j0 = j < j0 ? j : j0, j1 = j > j1 ? j : j1;
    }
    int bw = i1 - i0 + 3, bh = j1 - j0 + 3;
    *pm = (PieceMap){calloc((size_t)bw * bh, 1), i0, j0, bw};
    if (!pm->in)
        return -1;
    for (int c = 0; c < fl->n_cells; c++)
        pm->in[(size_t)(fl->cells[2 * c + 1] - j0 + 1) * bw + (fl->cells[2 * c] - i0 + 1)] = 1;
    return 0;
}

static int piece_has(const PieceMap *pm, int i, int j)
{
    return pm->in[(size_t)(j - pm->j0 + 1) * pm->bw + (i - pm->i0 + 1)];
}

/* piece_tri of corners a, b, c with uvs ua, ub, uc. */
static int piece_tri_of(PeelMesh *m, const double *a, const double *b, const double *c, const double *ua,
                        const double *ub, const double *uc, const double up[3])
{
    double p[3][3], uv[3][2];
    for (int d = 0; d < 3; d++)
        p[0][d] = a[d], p[1][d] = b[d], p[2][d] = c[d];
    for (int d = 0; d < 2; d++)
        uv[0][d] = ua[d], uv[1][d] = ub[d], uv[2][d] = uc[d];
    return piece_tri(m, p, uv, up);
}

/* The rim of a cell of piece p along side q, from corner q to corner
 * q + 1, facing outwards: across the side, away from the cell's middle. */
static int piece_rim(PeelMesh *out, const Placed *p, double top[4][3], double bot[4][3], double uv[4][2], int q)
{
    int a = q, b = (q + 1) % 4;
    double mx = 0.5 * (top[a][0] + top[b][0]) - p->at[0], mz = 0.5 * (top[a][2] + top[b][2]) - p->at[1];
    double cxm = 0.25 * (top[0][0] + top[1][0] + top[2][0] + top[3][0]) - p->at[0];
    double czm = 0.25 * (top[0][2] + top[1][2] + top[2][2] + top[3][2]) - p->at[1];
    double o[3] = {mx - cxm, 0, mz - czm}, l = sqrt(o[0] * o[0] + o[2] * o[2]);
    o[0] /= l, o[2] /= l;
    return piece_tri_of(out, bot[a], bot[b], top[b], uv[a], uv[b], uv[b], o) ||
           piece_tri_of(out, bot[a], top[b], top[a], uv[a], uv[b], uv[a], o);
}

/* Cell (i, j) of piece p: its top, and its rim where no cell of the piece
 * lies beyond a side. */
static int piece_cell(PeelMesh *out, const Placed *p, const PieceMap *pm, int i, int j, double h, double thickness)
{
    static const int di[4] = {0, 1, 0, -1}, dj[4] = {-1, 0, 1, 0};
    static const double up[3] = {0, 1, 0};
    /* corners counter-clockwise on the surface: where the paint lay */
    double uv[4][2] = {{i * h, j * h}, {(i + 1) * h, j * h}, {(i + 1) * h, (j + 1) * h}, {i * h, (j + 1) * h}};
    double top[4][3], bot[4][3];
    for (int q = 0; q < 4; q++) {
        double du = uv[q][0] - p->cx, dv = uv[q][1] - p->cy;
        double x = p->at[0] + p->c * du - p->s * dv, z = p->at[1] + p->s * du + p->c * dv;
        top[q][0] = bot[q][0] = x, top[q][2] = bot[q][2] = z;
        top[q][1] = thickness, bot[q][1] = 0;
    }
    int rc = piece_tri_of(out, top[0], top[1], top[2], uv[0], uv[1], uv[2], up) ||
             piece_tri_of(out, top[0], top[2], top[3], uv[0], uv[2], uv[3], up);
    for (int q = 0; q < 4 && !rc && thickness > 0; q++)
        if (!piece_has(pm, i + di[q], j + dj[q]))
            rc = piece_rim(out, p, top, bot, uv, q);
    return rc;
}

int peel_flakes_pieces(const PeelFlakes *f, double thickness, uint64_t seed, PeelMesh *out)
{
    memset(out, 0, sizeof *out);
    Placed *pl = calloc((size_t)(f->n > 0 ? f->n : 1), sizeof *pl);
    if (!pl)
        return -1;
    place_pieces(f, seed, pl);
    int rc = 0;
    for (int k = 0; k < f->n && !rc; k++) {
        const PeelFlake *fl = &f->f[k];
        PieceMap pm;
        if (piece_map(fl, &pm)) {
            rc = -1;
            break;
        }
        for (int c = 0; c < fl->n_cells && !rc; c++)
            rc = piece_cell(out, &pl[k], &pm, fl->cells[2 * c], fl->cells[2 * c + 1], f->h, thickness);
        free(pm.in);
    }
    free(pl);
    if (rc)
        peel_mesh_free(out);
    return rc ? -1 : 0;
}
