/* Pass 1, rough: the path wanders below the cell (docs/model.md, "Rough
 * paths"; not the paper's). Each fine segment is cut into pieces no longer
 * than min(h / 4, rough.fine / 3), every other field interpolated, and
 * each station moves along its peel direction by a seeded 1D profile of
 * arc length in metres (smooth curves through seeded knots, no corners):
 * the peel directions and the merging keep the smooth simulated path. The profile fades to nothing over rough.scale at every
 * end (the last piece has none), and moves a station no more than half
 * its distance from the older cracks' rough paths, so that no two cracks
 * cross. A joining end then goes exactly to the rough point of the crack
 * it meets (older: done already), the difference blended over
 * rough.scale, and ends where that approach first meets the path. With
 * rough.jag, the jag (below) adds to the profile, and the path is also
 * cut at each knot of its finest band. */
#include "strip/rough.h"

#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"
#include "core/rng.h"

static double lerp(double a, double b, double t) { return a + (b - a) * t; }

/* f kept within +-cap without a corner: as it is up to ROUGH_KNEE cap,
 * then bending smoothly (tanh, its slope continuous) towards cap; a hard
 * clip would leave a kink where the curve meets it. */
#define ROUGH_KNEE 0.6
static double soft_cap(double f, double cap)
{
    double a = fabs(f), k = ROUGH_KNEE * cap;
    if (a <= k)
        return f;
    double r = cap - k;
    return copysign(k + (r > 0 ? r * tanh((a - k) / r) : 0), f);
}

/* A uniform number in [0, 1) of knot k, draw q. */
static double unit(uint64_t seed, int64_t k, int q) { return peel_hash_unit(seed, (uint64_t)k, (uint64_t)q); }

/* The profile is a sum of bands (docs/model.md, "Rough paths"):
 * self-affine, rough at every scale, the finer wander the smaller. Band
 * b's knots lie log-uniformly lo_b ... 2 lo_b apart, lo_b = rough.fine
 * times 2^b, up to spacings of 2 rough.scale; from knot to knot it climbs
 * or falls at theta_b / 2 ... theta_b off the simulated path, tan theta_b
 * = tan(rough.angle) (lo_b / lo_0)^(H - 1) and at most A_b / lo_b, the way
 * back towards it the likelier the farther it has wandered, and a knot
 * that would pass the band's amplitude A_b = A_0 (lo_b / lo_0)^H lies in
 * its outer half, flatter; the A_b's root sum of squares is
 * rough.amplitude, and the sum never passes it. The knots are joined by
 * a cubic Hermite curve, its slope at a knot the chord's between its
 * neighbours (Catmull-Rom): the path bends smoothly through every knot,
 * never a corner, so up close it curves and meanders where straight runs
 * made a staircase. Bends of varied size at varied distances, not a
 * period: drawn in order from the crack's first point, in metres,
 * so the same on any cell size. */
#define ROUGH_BANDS 8
/* the points between the finest band's nearest knots (rough.fine apart):
 * three, so a bend through a knot turns over several points, not at one */
#define ROUGH_POINTS 3
/* the Hurst exponent of the bands' amplitudes: fracture paths in many
 * materials are self-affine with H about 0.7 to 0.8 */
#define ROUGH_HURST 0.7

typedef struct {
    int64_t k;   /* knot k is at s[2]: the curve's piece [s[1], s[2]) */
    double s[4], f[4];
    double lo, hi, tan_a, A;
    int jag;     /* a band of the jag (below): knots drawn apart, straight between */
} RoughBand;

/* The jag (rough.jag; docs/model.md, "Jagged fine paths"): under the
 * bends, a few bands of knots rough.jag_fine ... 2 jag_fine apart,
 * doubling, each knot drawn anywhere in its band's +-A_b on its own (not
 * a walk: no wave builds up), joined by straight pieces, so the path
 * kinks irregularly at the scale of the paint's grain while the bends
 * keep it straight-ish over the cell. A_b is (its spacing)^JAG_HURST:
 * nearly as strong at the finest spacing as at the coarsest (fracture
 * paths are rougher at small scales than a smooth curve allows); the A_b
 * sum to rough.jag, the most it moves the path. */
#define JAG_BANDS 3
#define JAG_HURST 0.3
/* a knot of the jag's finest band nearer a point than this share of
 * rough.jag_fine takes that point for its corner (no sliver of a piece) */
#define JAG_NEAR 0.2

typedef struct {
    const PeelRoughDef *r;
    uint64_t seed;
    int nb, nj;
    RoughBand b[ROUGH_BANDS];
    RoughBand j[JAG_BANDS];
} RoughWalk;

/* how strongly the next knot heads back towards the simulated path, by
 * how far the band has wandered (0.5: always back from the band's edge) */
#define ROUGH_PULL 0.35

/* Knot k of band w, after the one at (s0, f0): its place in *s1, *f1. */
static void walk_knot(uint64_t seed, const RoughBand *w, int64_t k, double s0, double f0, double *s1, double *f1)
{
    double lo = w->lo, hi = w->hi, A = w->A;
    double L = lo * exp(unit(seed, k, 0) * log(hi / lo));
    if (w->jag) {
        *s1 = s0 + L;
        *f1 = A * (2 * unit(seed, k, 1) - 1);
        return;
    }
    double up = unit(seed, k, 1) < 0.5 - ROUGH_PULL * f0 / A ? 1 : -1;
    double ta = w->tan_a * (0.5 + 0.5 * unit(seed, k, 2));
    double to = f0 + up * ta * L;
    if (fabs(to) > A) {
        /* it lies somewhere in the band's outer half: as steep but nearer,
         * or flatter where that would leave it nearer than lo / 2 */
        to = up * A * (0.5 + 0.5 * unit(seed, k, 3));
        L = fmax(fabs(to - f0) / ta, fmin(L, 0.5 * lo));
    }
    *s1 = s0 + L;
    *f1 = to;
}

/* The band's next piece: its knots moved down one, a new one drawn. */
static void band_next(uint64_t seed, RoughBand *w)
{
    memmove(w->s, w->s + 1, 3 * sizeof *w->s);
    memmove(w->f, w->f + 1, 3 * sizeof *w->f);
    w->k++;
    walk_knot(seed, w, w->k + 1, w->s[2], w->f[2], &w->s[3], &w->f[3]);
}

/* Band b's seed: the crack's for the finest. */
static uint64_t band_seed(const RoughWalk *w, int b)
{
    return b ? peel_hash64(w->seed ^ (0x62616e64ull + (uint64_t)b)) : w->seed;
}

/* Jag band b's seed. */
static uint64_t jag_seed(const RoughWalk *w, int b) { return peel_hash64(w->seed ^ (0x6a6167ull + (uint64_t)b)); }

/* Band n's first knots: -1 and 0 on the simulated path, at -lo and 0. */
static void band_start(RoughBand *n, uint64_t seed)
{
    n->k = 0;
    n->s[1] = -n->lo;
    if (n->A > 0) {
        walk_knot(seed, n, 1, 0, 0, &n->s[3], &n->f[3]);
        band_next(seed, n);
    }
}

/* The jag's bands (none at rough.jag 0). */
static void jag_init(RoughWalk *w, const PeelRoughDef *r)
{
    double sum = 0;
    for (int b = 0; r->jag > 0 && b < JAG_BANDS; b++) {
        RoughBand *n = &w->j[w->nj++];
        n->jag = 1;
        n->lo = r->jag_fine * pow(2, b);
        n->hi = 2 * n->lo;
        n->A = pow(2, b * JAG_HURST);
        sum += n->A;
    }
    for (int b = 0; b < w->nj; b++) {
        w->j[b].A *= r->jag / sum;
        band_start(&w->j[b], jag_seed(w, b));
    }
}

static void walk_init(RoughWalk *w, const PeelRoughDef *r, uint64_t seed)
{
    memset(w, 0, sizeof *w);
    w->r = r;
    w->seed = seed;
    double lo0 = r->fine, top = fmax(2 * r->scale, lo0), sum2 = 0;
    double tan0 = tan(r->angle * (M_PI / 180));
    for (int b = 0; b < ROUGH_BANDS && (b == 0 || 2 * lo0 * pow(2, b) <= top * (1 + 1e-9)); b++) {
        RoughBand *n = &w->b[w->nb++];
        double x = pow(2, b);
        n->lo = lo0 * x;
        n->hi = fmax(fmin(2 * n->lo, top), n->lo);
        n->tan_a = tan0 * pow(x, ROUGH_HURST - 1);
        n->A = pow(x, ROUGH_HURST);
        sum2 += n->A * n->A;
    }
    for (int b = 0; b < w->nb; b++) {
        RoughBand *n = &w->b[b];
        n->A *= r->amplitude / sqrt(sum2);
        /* a band climbs at most its amplitude over its nearest knots:
         * steeper, every knot would lie at the band's edge, a sawtooth
         * at every scale */
        n->tan_a = fmin(n->tan_a, n->A / n->lo);
        band_start(n, band_seed(w, b));
    }
    jag_init(w, r);
}

/* Band n's curve at s in [s[1], s[2]]: cubic Hermite, Catmull-Rom slopes. */
static double band_at(const RoughBand *n, double s)
{
    double h = n->s[2] - n->s[1];
    if (h <= 0)
        return n->f[1];
    double t = peel_clamp01((s - n->s[1]) / h), t2 = t * t, t3 = t2 * t;
    if (n->jag)
        return lerp(n->f[1], n->f[2], t);
    double m1 = (n->f[2] - n->f[0]) / (n->s[2] - n->s[0]) * h, m2 = (n->f[3] - n->f[1]) / (n->s[3] - n->s[1]) * h;
    return (2 * t3 - 3 * t2 + 1) * n->f[1] + (t3 - 2 * t2 + t) * m1 + (3 * t2 - 2 * t3) * n->f[2] + (t3 - t2) * m2;
}

/* Bands b[0..n) (seeded by seed_of) summed at arc length s (never below
 * the last s asked). */
static double bands_at(RoughWalk *w, RoughBand *b, int n, uint64_t (*seed_of)(const RoughWalk *, int), double s)
{
    double f = 0;
    for (int i = 0; i < n; i++) {
        if (b[i].A <= 0)
            continue;
        while (s > b[i].s[2])
            band_next(seed_of(w, i), &b[i]);
        f += band_at(&b[i], s);
    }
    return f;
}

/* The profile at arc length s (never below the last s asked): the bends,
 * within rough.amplitude, and the jag on them. */
static double rough_profile(RoughWalk *w, double s)
{
    double A = w->r->amplitude, f = 0;
    if (A > 0)
        f = soft_cap(bands_at(w, w->b, w->nb, band_seed, s), A);
    return f + bands_at(w, w->j, w->nj, jag_seed, s);
}

/* The largest spacing of the rough path's points. */
double peel_rough_spacing(const PeelSurfaceDef *def) { return fmin(def->cell_size / 4, def->rough.fine / ROUGH_POINTS); }

int peel_rough_on(const PeelSurfaceDef *def) { return def->rough.amplitude > 0 || def->rough.jag > 0; }

int peel_rough_init(PeelRough *R, const PeelSurfaceDef *def, PeelStations *all, int n)
{
    memset(R, 0, sizeof *R);
    R->def = def;
    R->all = all;
    R->smooth = calloc((size_t)(n > 0 ? n : 1), sizeof *R->smooth);
    double reach = fmax(2 * (def->rough.amplitude + def->rough.jag), 1e-9);
    double size[2] = {def->width, def->height};
    for (int a = 0; a < 2; a++) {
        R->nb[a] = (int)fmin(fmax(floor(size[a] / reach), 1), 512);
        R->bw[a] = size[a] / R->nb[a];
    }
    R->head = malloc(sizeof *R->head * (size_t)R->nb[0] * R->nb[1]);
    if (!R->smooth || !R->head)
        return -1;
    for (int b = 0; b < R->nb[0] * R->nb[1]; b++)
        R->head[b] = -1;
    return 0;
}

void peel_rough_free(PeelRough *R, int n)
{
    for (int i = 0; R->smooth && i < n; i++)
        free(R->smooth[i]);
    free(R->smooth), free(R->head), free(R->next), free(R->crack), free(R->seg);
}

/* Bucket index along axis a of x (wrapped, or clamped to the surface). */
static int bucket(const PeelRough *R, int a, double x)
{
    int b = (int)floor(x / R->bw[a]);
    if (R->def->wrap[a])
        return ((b % R->nb[a]) + R->nb[a]) % R->nb[a];
    return b < 0 ? 0 : (b >= R->nb[a] ? R->nb[a] - 1 : b);
}

/* Crack i's rough segments into the buckets. -1: no memory. */
static int rough_insert(PeelRough *R, int i)
{
    const PeelStations *s = &R->all[i];
    for (int j = 0; j + 1 < s->n; j++) {
        PeelVec2 a = s->st[j].p, b = s->st[j + 1].p;
        int x0 = (int)floor(fmin(a.x, b.x) / R->bw[0]), x1 = (int)floor(fmax(a.x, b.x) / R->bw[0]);
        int y0 = (int)floor(fmin(a.y, b.y) / R->bw[1]), y1 = (int)floor(fmax(a.y, b.y) / R->bw[1]);
        if (x1 - x0 > 2 || y1 - y0 > 2) /* a piece across the seam: its ends' buckets */
            x0 = x1 = (int)floor(a.x / R->bw[0]), y0 = y1 = (int)floor(a.y / R->bw[1]);
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++) {
                if (R->ne == R->cap) {
                    int cap = R->cap ? 2 * R->cap : 1024;
                    int *nx = realloc(R->next, sizeof *nx * cap), *cr = nx ? realloc(R->crack, sizeof *cr * cap) : NULL;
                    if (nx)
                        R->next = nx;
                    if (cr)
                        R->crack = cr;
                    int *sg = cr ? realloc(R->seg, sizeof *sg * cap) : NULL;
                    if (!sg)
                        return -1;
                    R->seg = sg;
                    R->cap = cap;
                }
                int bk = bucket(R, 1, (y + 0.5) * R->bw[1]) * R->nb[0] + bucket(R, 0, (x + 0.5) * R->bw[0]);
                R->crack[R->ne] = i, R->seg[R->ne] = j, R->next[R->ne] = R->head[bk];
                R->head[bk] = R->ne++;
            }
    }
    return 0;
}

/* q moved to the image nearest to a on the wrapped axes. */
static PeelVec2 near_image(const PeelSurfaceDef *def, PeelVec2 q, PeelVec2 a)
{
    if (def->wrap[0])
        q.x -= def->width * floor((q.x - a.x) / def->width + 0.5);
    if (def->wrap[1])
        q.y -= def->height * floor((q.y - a.y) / def->height + 0.5);
    return q;
}

/* The distance from q to the nearest rough segment laid so far (at most
 * the buckets' reach; beyond it 1e300). */
static double rough_clearance(const PeelRough *R, PeelVec2 q)
{
    double d = 1e300;
    int bx = (int)floor(q.x / R->bw[0]), by = (int)floor(q.y / R->bw[1]);
    for (int y = by - 1; y <= by + 1; y++)
        for (int x = bx - 1; x <= bx + 1; x++) {
            if ((!R->def->wrap[0] && (x < 0 || x >= R->nb[0])) || (!R->def->wrap[1] && (y < 0 || y >= R->nb[1])))
                continue;
            int bk = bucket(R, 1, (y + 0.5) * R->bw[1]) * R->nb[0] + bucket(R, 0, (x + 0.5) * R->bw[0]);
            for (int e = R->head[bk]; e >= 0; e = R->next[e]) {
                const PeelStation *st = R->all[R->crack[e]].st;
                PeelVec2 a = st[R->seg[e]].p, b = st[R->seg[e] + 1].p;
                double t;
                d = fmin(d, peel_seg_dist(near_image(R->def, q, a), a, b, &t));
            }
        }
    return d;
}

/* Crack f's stations st[0..k) cut into pieces no longer than sp, every
 * field interpolated: the new array (freed: the old one, with no memory
 * too), its count in *k; NULL with no memory. */
static PeelStation *rough_subdivide(PeelStation *st, int *k, double sp)
{
    int n = 1;
    for (int j = 0; j + 1 < *k; j++)
        n += (int)fmax(1, ceil((st[j + 1].s - st[j].s) / sp - 1e-9));
    PeelStation *out = calloc((size_t)n, sizeof *out);
    if (!out)
        return free(st), NULL;
    int m = 0;
    for (int j = 0; j + 1 < *k; j++) {
        PeelStation *a = &st[j], *b = &st[j + 1];
        int pieces = (int)fmax(1, ceil((b->s - a->s) / sp - 1e-9));
        for (int q = 0; q < pieces; q++) {
            double t = (double)q / pieces;
            PeelStation *w = &out[m++];
            w->p = peel_v2_lerp(a->p, b->p, t);
            w->n = peel_v2_norm(peel_v2_lerp(a->n, b->n, t));
            if (peel_v2_len(w->n) < 0.5)
                w->n = a->n;
            w->s = lerp(a->s, b->s, t);
            for (int sd = 0; sd < 2; sd++) {
                w->wc[sd] = lerp(a->wc[sd], b->wc[sd], t);
                w->wa[sd] = lerp(a->wa[sd], b->wa[sd], t);
            }
        }
    }
    out[m++] = st[*k - 1];
    free(st);
    *k = m;
    return out;
}

/* Crack f's seed of its rough path. */
static uint64_t crack_seed(const PeelSurfaceDef *def, const PeelCrack *f)
{
    return peel_hash64(peel_hash64((uint64_t)def->seed ^ 0x726f756768ull) ^ (uint64_t)f->id);
}

/* The arc lengths of the knots of the jag's finest band in (0, total)
 * along crack f: a new array, its count in *n (NULL: none, or no memory
 * when *n is -1). */
static double *jag_knots(const PeelSurfaceDef *def, const PeelCrack *f, double total, int *n)
{
    RoughWalk w;
    walk_init(&w, &def->rough, crack_seed(def, f));
    *n = 0;
    if (w.nj < 1 || w.j[0].A <= 0)
        return NULL;
    RoughBand b = w.j[0];
    int cap = (int)fmin(ceil(total / b.lo) + 2, 1e8);
    double *at = malloc(sizeof *at * (size_t)cap);
    if (!at)
        return *n = -1, NULL;
    while (b.s[2] < total && *n < cap) {
        if (b.s[2] > 0)
            at[(*n)++] = b.s[2];
        band_next(jag_seed(&w, 0), &b);
    }
    return at;
}

PeelStation *peel_rough_cut(const PeelSurfaceDef *def, const PeelCrack *f, PeelStation *st, int *k)
{
    st = rough_subdivide(st, k, peel_rough_spacing(def));
    if (!st || def->rough.jag <= 0 || *k < 2)
        return st;
    int nk;
    double *at = jag_knots(def, f, st[*k - 1].s, &nk), near = JAG_NEAR * def->rough.jag_fine;
    if (nk < 0)
        return free(st), NULL;
    PeelStation *out = malloc(sizeof *out * (size_t)(*k + nk));
    if (!out)
        return free(at), free(st), NULL;
    int m = 0, q = 0;
    for (int j = 0; j + 1 < *k; j++) {
        out[m++] = st[j];
        for (; q < nk && at[q] < st[j + 1].s; q++)
            if (at[q] - st[j].s > near && st[j + 1].s - at[q] > near)
                out[m++] = peel_station_at(&st[j], &st[j + 1], at[q]);
    }
    out[m++] = st[*k - 1];
    free(at), free(st);
    *k = m;
    return out;
}

/* The point of crack m's rough path where the smooth one passes through
 * at (its image nearest at): *hit, 0; -1 when m has no path there. A
 * crack meeting itself (m == self, end e) looks only farther than 2 h
 * along it from that end. */
static int rough_point_of(const PeelRough *R, int m, PeelVec2 at, int self, int e, PeelVec2 *hit)
{
    const PeelStations *s = &R->all[m];
    const PeelVec2 *o = R->smooth[m];
    if (!o || s->n < 2)
        return -1;
    double best = 1e300, bt = 0, total = s->st[s->n - 1].s, h = R->def->cell_size;
    int bj = -1;
    PeelVec2 bq = at;
    for (int j = 0; j + 1 < s->n; j++) {
        if (m == self && (e == 0 ? s->st[j].s < 2 * h : total - s->st[j + 1].s < 2 * h))
            continue;
        double t;
        PeelVec2 q = near_image(R->def, at, o[j]);
        double d = peel_seg_dist(q, o[j], o[j + 1], &t);
        if (d < best)
            best = d, bj = j, bt = t, bq = q;
    }
    if (bj < 0)
        return -1;
    /* in at's image */
    *hit = peel_v2_add(peel_v2_lerp(s->st[bj].p, s->st[bj + 1].p, bt), peel_v2_sub(at, bq));
    return 0;
}

PeelStation peel_station_at(const PeelStation *a, const PeelStation *b, double at)
{
    double t = b->s > a->s ? peel_clamp01((at - a->s) / (b->s - a->s)) : 0;
    PeelStation w = *a;
    w.p = peel_v2_lerp(a->p, b->p, t);
    w.n = peel_v2_norm(peel_v2_lerp(a->n, b->n, t));
    if (peel_v2_len(w.n) < 0.5)
        w.n = a->n;
    w.s = at;
    w.rough = lerp(a->rough, b->rough, t);
    for (int sd = 0; sd < 2; sd++) {
        w.wc[sd] = lerp(a->wc[sd], b->wc[sd], t);
        w.wa[sd] = lerp(a->wa[sd], b->wa[sd], t);
    }
    return w;
}

/* Whether segments ab and cd cross inside both: *t along ab. */
static int seg_cross(PeelVec2 a, PeelVec2 b, PeelVec2 c, PeelVec2 d, double *t)
{
    PeelVec2 r = peel_v2_sub(b, a), q = peel_v2_sub(d, c), ac = peel_v2_sub(c, a);
    double den = peel_v2_cross(r, q);
    if (fabs(den) < 1e-300)
        return 0;
    double ta = peel_v2_cross(ac, q) / den, tc = peel_v2_cross(ac, r) / den;
    *t = ta;
    return ta > 0 && ta < 1 && tc >= 0 && tc <= 1;
}

/* The joining approach of end e of crack i (its last rough.scale, faded
 * onto crack m's rough path) crosses m's path before it reaches its end
 * there (a shallow junction: the fade is not capped by the clearance):
 * the crack ends where it first meets m's path, coming from its far
 * side, the stations past that point dropped (and their smooth points).
 * Its end then lies exactly on m's path, and the two do not cross. */
static void join_trim(PeelRough *R, int i, int e, int m)
{
    PeelStations *s = &R->all[i], *b = &R->all[m];
    PeelVec2 *o = R->smooth[i];
    double T = R->def->rough.scale, total = s->st[s->n - 1].s, h = R->def->cell_size;
    int cut = -1; /* the crossing nearest the far side: its segment, t */
    double ct = 0;
    PeelVec2 end = s->st[e ? s->n - 1 : 0].p;
    for (int j = 0; j + 1 < s->n; j++) {
        double from = e ? total - s->st[j + 1].s : s->st[j].s;
        if (from > T)
            continue;
        PeelVec2 a = s->st[j].p, c = s->st[j + 1].p;
        for (int k = 0; k + 1 < b->n; k++) {
            if (m == i && fabs(b->st[k].s - s->st[j].s) < 2 * h)
                continue;
            PeelVec2 p0 = near_image(R->def, b->st[k].p, a), p1 = peel_v2_add(p0, peel_v2_sub(b->st[k + 1].p, b->st[k].p));
            double t;
            if (!seg_cross(a, c, p0, p1, &t))
                continue;
            if (peel_v2_len(peel_v2_sub(peel_v2_lerp(a, c, t), end)) < 1e-9)
                continue; /* the end itself, on m's path */
            /* keep the one farthest from the end along the crack */
            if (cut < 0 || (e ? (j < cut || (j == cut && t < ct)) : (j > cut || (j == cut && t > ct))))
                cut = j, ct = t;
        }
    }
    if (cut < 0)
        return;
    PeelStation w = peel_station_at(&s->st[cut], &s->st[cut + 1], lerp(s->st[cut].s, s->st[cut + 1].s, ct));
    w.p = peel_v2_lerp(s->st[cut].p, s->st[cut + 1].p, ct);
    PeelVec2 wo = peel_v2_lerp(o[cut], o[cut + 1], ct);
    if (e) {
        s->n = cut + 2;
        s->st[cut + 1] = w, o[cut + 1] = wo;
    } else {
        int drop = cut;
        memmove(s->st, s->st + drop, sizeof *s->st * (size_t)(s->n - drop));
        memmove(o, o + drop, sizeof *o * (size_t)(s->n - drop));
        s->n -= drop;
        s->st[0] = w, o[0] = wo;
    }
}

/* End e of crack i, a junction, goes exactly to the rough point of the
 * crack it meets; the stations within rough.scale of it move with it,
 * fading, and it ends where it first meets that path (join_trim). */
void peel_rough_join(PeelRough *R, const PeelCrack *f, int i, int e)
{
    PeelStations *s = &R->all[i];
    const PeelEnd *en = &f->ends[e];
    if (en->kind != PEEL_END_JUNCTION || en->joins < 0 || s->n < 2)
        return;
    int ie = e ? s->n - 1 : 0;
    PeelVec2 target;
    if (rough_point_of(R, en->joins, s->st[ie].p, i, e, &target))
        return;
    PeelVec2 d = peel_v2_sub(target, s->st[ie].p);
    double T = R->def->rough.scale, total = s->st[s->n - 1].s;
    for (int j = 0; j < s->n; j++) {
        double from = e ? total - s->st[j].s : s->st[j].s;
        if (from < T)
            s->st[j].p = peel_v2_add(s->st[j].p, peel_v2_scale(d, peel_smoothstep(1 - from / T)));
    }
    s->st[ie].p = target;
    if (s->n > 2)
        join_trim(R, i, e, en->joins);
}

/* Crack i's rough pieces longer than lim (a steep run stretches the
 * smooth path's pieces) cut evenly, every field and the smooth points
 * interpolated, so the rough path's points stay no farther apart than
 * the cell's quarter (a piece across a wrapped seam, over 4 cells, is
 * left). -1: no memory. */
static int split_long(PeelRough *R, int i, double lim)
{
    PeelStations *s = &R->all[i];
    double h = R->def->cell_size;
    int n = s->n;
    for (int j = 0; j + 1 < s->n; j++) {
        double l = peel_v2_len(peel_v2_sub(s->st[j + 1].p, s->st[j].p));
        if (l > lim && l < 4 * h)
            n += (int)ceil(l / lim) - 1;
    }
    if (n == s->n)
        return 0;
    PeelStation *st = malloc(sizeof *st * (size_t)n);
    PeelVec2 *o = malloc(sizeof *o * (size_t)n);
    if (!st || !o)
        return free(st), free(o), -1;
    int m = 0;
    for (int j = 0; j + 1 < s->n; j++) {
        PeelStation *a = &s->st[j], *b = &s->st[j + 1];
        double l = peel_v2_len(peel_v2_sub(b->p, a->p));
        int pieces = l > lim && l < 4 * h ? (int)ceil(l / lim) : 1;
        for (int q = 0; q < pieces; q++) {
            double t = (double)q / pieces;
            st[m] = q ? peel_station_at(a, b, lerp(a->s, b->s, t)) : *a;
            st[m].p = peel_v2_lerp(a->p, b->p, t);
            o[m++] = peel_v2_lerp(R->smooth[i][j], R->smooth[i][j + 1], t);
        }
    }
    st[m] = s->st[s->n - 1];
    o[m++] = R->smooth[i][s->n - 1];
    free(s->st), free(R->smooth[i]);
    s->st = st, R->smooth[i] = o, s->n = m;
    return 0;
}

/* Crack i's stations (the smooth path cut already) moved onto its rough
 * path. -1: no memory. */
int peel_rough_crack(PeelRough *R, const PeelCrack *f, int i)
{
    const PeelSurfaceDef *def = R->def;
    PeelStations *s = &R->all[i];
    double sp = peel_rough_spacing(def);
    RoughWalk walk;
    walk_init(&walk, &def->rough, crack_seed(def, f));
    PeelVec2 *o = R->smooth[i] = malloc(sizeof *o * (size_t)(s->n > 0 ? s->n : 1));
    if (!o)
        return -1;
    double T = fmax(def->rough.scale, 2 * sp), total = s->n ? s->st[s->n - 1].s : 0;
    for (int j = 0; j < s->n; j++) {
        PeelStation *w = &s->st[j];
        o[j] = w->p;
        /* no roughness in the last piece, then fading in */
        double from = fmin(w->s, total - w->s);
        double v = peel_smoothstep((from - 1.0001 * sp) / T) * rough_profile(&walk, w->s);
        if (v != 0) {
            double cap = 0.5 * rough_clearance(R, w->p);
            v = soft_cap(v, cap);
        }
        w->p = peel_v2_add(w->p, peel_v2_scale(w->n, v));
        if (!def->wrap[0])
            w->p.x = fmin(fmax(w->p.x, 0), def->width);
        if (!def->wrap[1])
            w->p.y = fmin(fmax(w->p.y, 0), def->height);
    }
    if (split_long(R, i, 1.5 * sp))
        return -1;
    /* a crack meeting itself meets its own rough path; one meeting an
     * older crack, that one's (a younger one's: after all, rough_late) */
    for (int e = 0; e < 2; e++)
        if (f->ends[e].kind == PEEL_END_JUNCTION && f->ends[e].joins <= i)
            peel_rough_join(R, f, i, e);
    return rough_insert(R, i);
}
