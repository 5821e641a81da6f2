/* Chips (docs/model.md, "Chips"; not the paper's): a real crack's edge is
 * not a smooth offset of its path; flakes of a millimetre or two broke
 * out of it here and there, and its width wanders. Each side of a crack
 * gets its own seeded profile of arc length in metres (so the same on any
 * cell size, and the same in every frame): a slow wander of the width and
 * bites out of the edge, a few in a row where the paint is weak and none
 * for a while elsewhere, most of them small and a few large, each steeper
 * on one side than on the other (the old chips, one smooth symmetric bump
 * of much the same size in one stretch of 2 rough.fine in three, read as
 * a string of beads). Only the opening widens (the paint's edge): the
 * path, the peel directions and the hinges stay. */
#include "strip/chips.h"

#include "core/rng.h"

/* A uniform number in [0, 1) from a seed and two keys. */
static double unit(uint64_t seed, uint64_t a, int64_t b) { return peel_hash_unit(seed, a, (uint64_t)b); }

int peel_chips_on(const PeelSurfaceDef *def) { return def->rough.chips > 0; }

/* Smooth value noise of x (lattice steps) in [0, 1), keyed by a. */
static double slow(uint64_t seed, uint64_t a, double x)
{
    double fl = floor(x), t = x - fl;
    double v0 = unit(seed, a, (int64_t)fl), v1 = unit(seed, a, (int64_t)fl + 1);
    return v0 + (v1 - v0) * t * t * (3 - 2 * t);
}

/* The chip of stretch k (of length F, rough.fine) at s: its bite, 0 ... 1.
 * A stretch holds one with a chance of 0.05 ... 0.45, from a slow noise
 * over 6 stretches (clusters and gaps: the spacing is irregular, no
 * lattice shows); its size z from 0.15 to 1, most small (z = 0.15^sqrt(u):
 * a median of 0.26, one in eight over a half), its depth 0.3 + 0.7 z of
 * the deepest and each flank (0.3 + 0.9 z) (0.6 ... 1.4) F long on its
 * own, so one side is steeper; a parabola with a sharp break at its ends
 * (a bite, where the old (1 - x^2)^2 eased in and out like a bead). */
static double chip(uint64_t seed, int64_t k, double F, double s)
{
    double p = 0.05 + 0.4 * slow(seed, 6, k / 6.0);
    if (unit(seed, 1, k) >= p)
        return 0;
    double z = pow(0.15, sqrt(unit(seed, 3, k)));
    double c = (k + unit(seed, 2, k)) * F, x = s - c;
    double flank = (0.3 + 0.9 * z) * F * (0.6 + 0.8 * unit(seed, x < 0 ? 4 : 7, k));
    double q = fabs(x) / flank;
    if (q >= 1)
        return 0;
    return (1 - q * q) * z;
}

double peel_chips_factor(const PeelSurfaceDef *def, int id, int sd, double s)
{
    double A = def->rough.chips, F = def->rough.fine;
    if (A <= 0 || F <= 0)
        return 1;
    uint64_t seed = peel_hash64(peel_hash64((uint64_t)def->seed ^ 0x63686970ull) ^ ((uint64_t)id << 1 | (uint64_t)sd));
    int64_t k = (int64_t)floor(s / F);
    double bite = 0;
    /* a flank is at most (0.3 + 0.9) 1.4 = 1.68 stretches long: no chip
     * from further than two stretches reaches s */
    for (int64_t j = k - 2; j <= k + 2; j++)
        bite = fmax(bite, chip(seed, j, F, s));
    /* the wander: value noise over 8 F, +-15 % of the chips' depth */
    double wander = 0.3 * (slow(seed, 5, s / (8 * F)) - 0.5);
    return fmax(0.5, 1 + A * (bite + wander));
}

void peel_chips_apply(const PeelSurfaceDef *def, const PeelCrack *f, PeelStations *s)
{
    for (int j = 0; j < s->n; j++) {
        PeelStation *w = &s->st[j];
        for (int sd = 0; sd < 2; sd++) {
            w->wc[sd] *= peel_chips_factor(def, f->id, sd, w->s);
            w->wa[sd] = fmax(w->wa[sd], w->wc[sd]);
        }
    }
}
