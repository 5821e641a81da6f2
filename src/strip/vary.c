/* Curls like paint chips (docs/model.md, "Curls like paint chips"; not the
 * paper's). The simulation gives each crack side one adhesion width per
 * coarse vertex and the curls one theta per surface, so every sheet along
 * a crack was the same sheet again: as wide, as high, its free edge the
 * crack's edge. Real peeling paint lifts a lot in places and stays stuck
 * in others, and its free edge is torn. Each side of a crack gets its own
 * seeded profiles of arc length in metres (the same on any cell size and
 * in every frame), value noise with no period:
 *   - the loose strip's width, times 1 - 2 vary ... 1 + vary / 3 (slow:
 *     wavelengths of curl.vary_scale and half of it; at vary 0.5 a sixth
 *     or so of a crack keeps its paint);
 *     and with it the lift: a strip narrower than its roll rolls part of
 *     the way, at the paint's radius (curl.c), so it lifts less;
 *   - the tear of the free edge, 0 ... 1 of curl.tear: four octaves from
 *     vary_scale / 4 down to about vary_scale / 40 (or to curl.tear_fine:
 *     none shorter), and sharp V notches here and there (at least
 *     tear_fine wide each way; the curls take it off the paint's free
 *     end). */
#include "strip/vary.h"

#include "core/rng.h"

#include <stdlib.h>

/* A uniform number in [0, 1) from a seed and two keys. */
static double unit(uint64_t seed, uint64_t a, int64_t b) { return peel_hash_unit(seed, a, (uint64_t)b); }

double peel_vary_noise(uint64_t seed, double x)
{
    double fl = floor(x), t = x - fl;
    double v0 = 2 * unit(seed, 1, (int64_t)fl) - 1, v1 = 2 * unit(seed, 1, (int64_t)fl + 1) - 1;
    double f = t * t * t * (t * (6 * t - 15) + 10); /* quintic: no kink at the lattice */
    return v0 + (v1 - v0) * f;
}

/* How much of an octave of wavelength lambda is kept under a cut-off lo
 * (same units): all of it from lo up, none from lo / 2 down, smoothly
 * between; all of it when lo is 0. */
static double band_pass(double lambda, double lo)
{
    if (!(lo > 0) || lambda >= lo)
        return 1;
    return peel_smoothstep(2 * lambda / lo - 1);
}

/* octaves of the noise of x from wavelength 1 down, each 2.13 times finer
 * and half as strong (an irrational-ish ratio: no lattice lines up),
 * those shorter than lo faded out (band_pass; the spread is still the
 * whole sum's, so cutting fine octaves never strengthens the coarse),
 * spread to about [-1, 1] and clipped there */
static double fbm(uint64_t seed, double x, int octaves, double lo)
{
    double sum = 0, norm = 0, amp = 1, f = 1;
    for (int o = 0; o < octaves; o++) {
        double g = band_pass(1 / f, lo);
        if (g > 0)
            sum += g * amp * peel_vary_noise(peel_hash64(seed + (uint64_t)o), x * f + 0.37 * o);
        norm += amp;
        amp *= 0.5;
        f *= 2.13;
    }
    double v = 2 * sum / norm;
    return v < -1 ? -1 : (v > 1 ? 1 : v);
}

/* The notches at x (in units of their stretch): in about two stretches in
 * five, a V notch 0.05 ... 0.15 of a stretch wide each way (at least
 * least of it, under 1: the stretches beside are all the loop looks at),
 * 0.6 ... 1 deep; the deepest one there. */
static double notch(uint64_t seed, double x, double least)
{
    int64_t k = (int64_t)floor(x);
    double d = 0;
    for (int64_t j = k - 1; j <= k + 1; j++) {
        if (unit(seed, 2, j) >= 0.4)
            continue;
        double c = j + unit(seed, 3, j), w = fmax(0.05 + 0.1 * unit(seed, 4, j), least);
        double q = 1 - fabs(x - c) / w;
        if (q > 0)
            d = fmax(d, q * (0.6 + 0.4 * unit(seed, 5, j)));
    }
    return d;
}

/* How fast the variation may narrow a strip along its crack: 0.5 (27
 * degrees). The curls' columns are as many across a sheet's narrow parts
 * as across its wide ones, so a hinge that narrowed at the owners' 45
 * degrees sheared those columns' cells into slivers (the wall: 2.4 % of
 * its triangles under 5 degrees). */
#define VARY_SLOPE 0.5

int peel_vary_apply(const PeelSurfaceDef *def, const PeelCrack *f, PeelStations *s)
{
    const PeelCurlDef *c = &def->curl;
    double L = c->vary_scale;
    if (!(L > 0) || (c->vary <= 0 && c->tear <= 0) || s->n < 1)
        return 0; /* as the simulation left them, to the bit */
    /* the tear's finest wavelength (0: vary_scale / 40, as the octaves
     * go); the rows of the curls sample it max_poly apart at most, and a
     * wavelength near that aliased into a saw of one tooth every two rows */
    double fine = c->tear_fine, least = fmin(0.95, 3 * fine / L);
    double *t = malloc(sizeof *t * (size_t)s->n); /* one side's strips as varied */
    if (!t)
        return -1;
    for (int sd = 0; sd < 2; sd++) {
        uint64_t seed = peel_hash64(peel_hash64((uint64_t)def->seed ^ 0x7661727963756cull) ^
                                    ((uint64_t)f->id << 1 | (uint64_t)sd));
        for (int j = 0; j < s->n; j++) {
            PeelStation *w = &s->st[j];
            double x = w->s / L;
            /* the width: two octaves, wavelength L and L / 2.13 */
            double nw = fbm(seed, x, 2, 0);
            t[j] = fmax(0, w->wa[sd] - w->wc[sd]) * fmax(0, 1 + c->vary * (nw < 0 ? 2 * nw : nw / 3));
            /* the torn edge: four octaves from L / 4 down to tear_fine,
             * and notches at least tear_fine wide each way */
            double nt = 0.5 + 0.5 * fbm(seed ^ 0x74, 4 * x, 4, 4 * fine / L);
            w->tear[sd] = c->tear * fmax(nt * nt, notch(seed ^ 0x6e, 3 * x, least));
        }
        /* no narrower along the crack than VARY_SLOPE allows from the
         * stations beside, nor wider than the simulation made it there */
        for (int pass = 0; pass < 2; pass++)
            for (int q = 1; q < s->n; q++) {
                int j = pass ? s->n - 1 - q : q, o = pass ? j + 1 : j - 1;
                double lim = fmin(fmax(0, s->st[j].wa[sd] - s->st[j].wc[sd]),
                                  t[o] - VARY_SLOPE * fabs(s->st[j].s - s->st[o].s));
                t[j] = fmax(t[j], lim);
            }
        for (int j = 0; j < s->n; j++)
            s->st[j].wa[sd] = s->st[j].wc[sd] + t[j];
    }
    free(t);
    return 0;
}
