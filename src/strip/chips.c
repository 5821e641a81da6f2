/* Chips (docs/model.md, "Chips"; not the paper's): a real crack's edge is
 * not a smooth offset of its path; flakes of a millimetre or two broke
 * out of it here and there, and its width wanders. Each side of a crack
 * gets its own seeded profile of arc length in metres (so the same on any
 * cell size, and the same in every frame): a slow wander of the width and,
 * in about one stretch of 2 rough.fine in three, a chip, a smooth bite
 * half to one and a half rough.fine long whose depth is up to rough.chips
 * times the opening there. Only the opening widens (the paint's edge):
 * the path, the peel directions and the hinges stay. */
#include "strip/chips.h"

#include "core/rng.h"

/* A uniform number in [0, 1) from a seed and two keys. */
static double unit(uint64_t seed, uint64_t a, int64_t b) { return peel_hash_unit(seed, a, (uint64_t)b); }

int peel_chips_on(const PeelSurfaceDef *def) { return def->rough.chips > 0; }

/* The chip of stretch k (of length L) at s: its bite, 0 ... 1. */
static double chip(uint64_t seed, int64_t k, double L, double s)
{
    if (unit(seed, 1, k) >= 1.0 / 3)
        return 0;
    double c = (k + unit(seed, 2, k)) * L, w = L * (0.25 + 0.5 * unit(seed, 3, k));
    double x = (s - c) / w;
    if (x <= -1 || x >= 1)
        return 0;
    double b = 1 - x * x;
    return b * b * (0.3 + 0.7 * unit(seed, 4, k));
}

double peel_chips_factor(const PeelSurfaceDef *def, int id, int sd, double s)
{
    double A = def->rough.chips, L = 2 * def->rough.fine;
    if (A <= 0 || L <= 0)
        return 1;
    uint64_t seed = peel_hash64(peel_hash64((uint64_t)def->seed ^ 0x63686970ull) ^ ((uint64_t)id << 1 | (uint64_t)sd));
    int64_t k = (int64_t)floor(s / L);
    double bite = 0;
    /* a chip reaches at most its stretch's neighbours (w <= 3 L / 4) */
    for (int64_t j = k - 1; j <= k + 1; j++)
        bite = fmax(bite, chip(seed, j, L, s));
    /* the wander: value noise over 4 L, +-15 % of the chips' depth */
    double x = s / (4 * L), fl = floor(x), t = x - fl;
    double v0 = unit(seed, 5, (int64_t)fl), v1 = unit(seed, 5, (int64_t)fl + 1);
    double wander = 0.3 * (v0 + (v1 - v0) * t * t * (3 - 2 * t) - 0.5);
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
