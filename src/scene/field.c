#include "scene/field.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/rng.h"
#include "core/alloc.h"

PeelFieldDef peel_field_def_constant(double value)
{
    PeelFieldDef d;
    memset(&d, 0, sizeof d);
    d.value = value;
    for (int k = 0; k < PEEL_DIRS; k++)
        d.dir[k] = 1.0;
    d.texture.channel = 0;
    d.texture.min = 0.0;
    d.texture.max = 1.0;
    d.noise.scale = 0.1;
    d.noise.octaves = 4;
    d.noise.amplitude = 0.5;
    return d;
}

static void texture_path(const PeelTextureDef *t, const char *base_dir, char *path, size_t n)
{
    if (t->file[0] == '/' || !base_dir || !base_dir[0])
        snprintf(path, n, "%s", t->file);
    else
        snprintf(path, n, "%s/%s", base_dir, t->file);
}

static int check_channel(PeelTextureDef *t, const char *path, PeelError *err)
{
    if (t->channel < t->image.channels)
        return 0;
    peel_error_set(err, path, 0, "texture has %d channel(s), channel %d asked for", t->image.channels,
                   t->channel);
    if (!t->borrowed)
        peel_image_free(&t->image);
    memset(&t->image, 0, sizeof t->image);
    t->borrowed = 0;
    return -1;
}

int peel_field_load(PeelFieldDef *def, const char *base_dir, double max_mb, PeelError *err)
{
    PeelTextureDef *t = &def->texture;
    if (!t->file || t->image.pixels)
        return 0;
    char path[4096], msg[512];
    texture_path(t, base_dir, path, sizeof path);
    if (peel_image_load_within(path, max_mb, &t->image, msg, sizeof msg) != 0) {
        peel_error_set(err, path, 0, "%s", msg);
        return -1;
    }
    return check_channel(t, path, err);
}

int peel_field_share(PeelFieldDef *def, const PeelFieldDef *owner, const char *base_dir, PeelError *err)
{
    PeelTextureDef *t = &def->texture;
    char path[4096];
    texture_path(t, base_dir, path, sizeof path);
    t->image = owner->texture.image;
    t->borrowed = 1;
    return check_channel(t, path, err);
}

double peel_field_texture_bytes(const PeelFieldDef *def)
{
    const PeelImage *im = &def->texture.image;
    return def->texture.borrowed || !im->pixels ? 0 : (double)im->width * im->height * im->channels * sizeof(float);
}

void peel_field_release(PeelFieldDef *def)
{
    if (!def->texture.borrowed)
        peel_image_free(&def->texture.image);
    memset(&def->texture.image, 0, sizeof def->texture.image);
    def->texture.borrowed = 0;
    free(def->texture.file);
    def->texture.file = NULL;
}

static double texel(const PeelTextureDef *t, int i, int j)
{
    const PeelImage *im = &t->image;
    if (t->repeat) {
        i %= im->width;
        j %= im->height;
        if (i < 0)
            i += im->width;
        if (j < 0)
            j += im->height;
    } else {
        i = i < 0 ? 0 : (i >= im->width ? im->width - 1 : i);
        j = j < 0 ? 0 : (j >= im->height ? im->height - 1 : j);
    }
    const float *p = im->pixels + ((size_t)j * im->width + i) * im->channels;
    if (t->channel >= 0)
        return p[t->channel];
    if (im->channels >= 3)
        return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    return p[0];
}

/* Bilinear over texel centres; v = 0 is the bottom row of the surface,
 * which is the last row of the image. */
static double texture_eval(const PeelTextureDef *t, double u, double v)
{
    const PeelImage *im = &t->image;
    double fx = u * im->width - 0.5;
    double fy = (1.0 - v) * im->height - 0.5;
    double x0 = floor(fx), y0 = floor(fy);
    double ax = fx - x0, ay = fy - y0;
    int i = (int)x0, j = (int)y0;
    double a = texel(t, i, j), b = texel(t, i + 1, j);
    double c = texel(t, i, j + 1), d = texel(t, i + 1, j + 1);
    double s = (a * (1 - ax) + b * ax) * (1 - ay) + (c * (1 - ax) + d * ax) * ay;
    return t->min + (t->max - t->min) * s;
}

static double lattice(int64_t i, int64_t j, uint64_t seed)
{
    uint64_t h = peel_hash64(seed ^ peel_hash64((uint64_t)i * 0x9E3779B1u + peel_hash64((uint64_t)j)));
    return (double)(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* A lattice index i of a noise repeating every p cells (p 0: not). */
static int64_t lattice_wrap(int64_t i, int64_t p) { return p > 0 ? ((i % p) + p) % p : i; }

static double value_noise(double x, double y, uint64_t seed, int64_t px, int64_t py)
{
    double x0 = floor(x), y0 = floor(y);
    double ax = x - x0, ay = y - y0;
    ax = ax * ax * (3 - 2 * ax);
    ay = ay * ay * (3 - 2 * ay);
    int64_t i = (int64_t)x0, j = (int64_t)y0;
    int64_t i0 = lattice_wrap(i, px), i1 = lattice_wrap(i + 1, px);
    int64_t j0 = lattice_wrap(j, py), j1 = lattice_wrap(j + 1, py);
    double a = lattice(i0, j0, seed), b = lattice(i1, j0, seed);
    double c = lattice(i0, j1, seed), d = lattice(i1, j1, seed);
    return (a * (1 - ax) + b * ax) * (1 - ay) + (c * (1 - ax) + d * ax) * ay;
}

/* Fractal value noise repeating every px in x and every py in y (whole
 * numbers of lattice cells at the first octave; 0: not repeating that way). */
static double fbm_periodic(double x, double y, int octaves, uint64_t seed, int px, int py)
{
    double sum = 0, amp = 1, norm = 0, f = 1;
    for (int o = 0; o < octaves; o++) {
        /* an octave f times as fine repeats every f times as many cells */
        sum += amp * value_noise(x * f, y * f, seed + (uint64_t)o * 7919u, (int64_t)px << o, (int64_t)py << o);
        norm += amp;
        amp *= 0.5;
        f *= 2.0;
    }
    return norm > 0 ? sum / norm : 0;
}

double peel_noise_fbm(double x, double y, int octaves, uint64_t seed)
{
    return fbm_periodic(x, y, octaves, seed, 0, 0);
}

double peel_field_eval(const PeelFieldDef *def, double x, double y, double w,
                       double h, const int wrap[2], uint64_t surface_seed)
{
    double v = def->value;
    const PeelTextureDef *t = &def->texture;
    if (t->image.pixels) {
        double sx = t->scale[0] > 0 ? t->scale[0] : w;
        double sy = t->scale[1] > 0 ? t->scale[1] : h;
        v *= texture_eval(t, (x - t->offset[0]) / sx, (y - t->offset[1]) / sy);
    }
    if (def->noise.enabled) {
        const PeelNoiseDef *n = &def->noise;
        double s = n->scale > 0 ? n->scale : 1;
        /* along a wrapped axis a whole number of noise cells round */
        int px = wrap && wrap[0] ? (int)fmax(1, floor(w / s + 0.5)) : 0;
        int py = wrap && wrap[1] ? (int)fmax(1, floor(h / s + 0.5)) : 0;
        double f = 1 + n->amplitude *
                           fbm_periodic(px ? x * px / w : x / s, py ? y * py / h : y / s, n->octaves,
                                        peel_hash64(n->seed) ^ surface_seed, px, py);
        v *= f > 0 ? f : 0;
    }
    return v;
}

double peel_field_exposed(const PeelFieldDef *def, double F)
{
    return def->exposure == 0 || F == 1 ? 1 : pow(F, def->exposure);
}
