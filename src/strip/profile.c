/* Width profile (docs/model.md, "Width along a crack"; not the paper's):
 * the simulated opening is the relaxation's mean, smoothed twice along
 * the crack, so a crack is much the same width from end to end, and the
 * cracks much the same as one another: even strokes of a pen. A real
 * crack is widest where it formed first and where the paint relaxed most,
 * narrows away from there, and thins to a hairline where it runs into an
 * older crack; cracks born early are wider than late ones. With
 * rough.width_vary V above 0, each crack's opening is, along its arc
 * length in metres (the same on any cell size and in every frame):
 *   - the simulation's own variation made stronger: each side's opening
 *     w over its mean m becomes m (w / m)^(1 + V) (where it relaxed most
 *     it opens most);
 *   - times a bulge about where it began (f->origin), 1 + V (0.9 b -
 *     0.45), b = exp(-x^2 / 2), x the distance over a third of the length;
 *   - times a slow wander, exp(0.7 V n), n two octaves of seeded noise
 *     over 5 and 2.2 rough.scale;
 *   - scaled back to its own mean opening (the calibration of
 *     sim.width_scale holds), then by 1 + 0.5 V (0.5 - born) (older wider);
 *   - within 2 rough.scale of a junction end narrowing smoothly to 1 -
 *     0.8 V of itself there.
 * The path and the hinges stay; the adhesion width is never below the
 * opening. */
#include "strip/profile.h"

#include "core/rng.h"
#include "strip/vary.h"

static uint64_t crack_seed(const PeelSurfaceDef *def, const PeelCrack *f)
{
    return peel_hash64(peel_hash64((uint64_t)def->seed ^ 0x70726f66ull) ^ (uint64_t)f->id);
}

double peel_profile_factor(const PeelSurfaceDef *def, const PeelCrack *f, double s, double total)
{
    double V = def->rough.width_vary, L = def->rough.scale;
    if (V <= 0 || total <= 0)
        return 1;
    double o = fmin(fmax(f->origin, 0), total), x = (s - o) / fmax(total / 3, 1e-9);
    double bulge = 1 + V * (0.9 * exp(-0.5 * x * x) - 0.45);
    uint64_t seed = crack_seed(def, f);
    double n = peel_vary_noise(seed, s / (5 * L)) + 0.5 * peel_vary_noise(seed ^ 0x9e37ull, s / (2.2 * L));
    return fmax(bulge, 0.05) * exp(0.7 * V * n);
}

/* The narrowing towards a junction end: 1, falling smoothly to 1 - 0.8 V
 * at the end that joined an older crack. */
static double junction_taper(const PeelSurfaceDef *def, const PeelCrack *f, double s, double total)
{
    double V = def->rough.width_vary, reach = 2 * def->rough.scale, t = 1;
    for (int e = 0; e < 2; e++) {
        if (f->ends[e].kind != PEEL_END_JUNCTION)
            continue;
        t = fmin(t, 1 - 0.8 * V * (1 - peel_smoothstep((e ? total - s : s) / reach)));
    }
    return t;
}

void peel_profile_apply(const PeelSurfaceDef *def, const PeelCrack *f, PeelStations *s)
{
    double V = def->rough.width_vary;
    if (V <= 0 || s->n < 3)
        return;
    PeelStation *st = s->st;
    double total = st[s->n - 1].s;
    for (int sd = 0; sd < 2; sd++) {
        double mean = 0, after = 0;
        for (int j = 0; j < s->n; j++)
            mean += st[j].wc[sd] / s->n;
        if (mean <= 0)
            continue;
        for (int j = 0; j < s->n; j++) {
            double w = st[j].wc[sd];
            w = mean * pow(w / mean, 1 + V) * peel_profile_factor(def, f, st[j].s, total);
            st[j].wc[sd] = w; /* the profile before its mean is restored */
            after += w / s->n;
        }
        double k = (after > 0 ? mean / after : 1) * (1 + 0.5 * V * (0.5 - f->born));
        for (int j = 0; j < s->n; j++) {
            PeelStation *w = &st[j];
            w->wc[sd] *= k * junction_taper(def, f, w->s, total);
            w->wa[sd] = fmax(w->wa[sd], w->wc[sd]);
        }
    }
}
