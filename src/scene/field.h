/* A paint property over the surface: a constant, optionally times a
 * texture and/or seeded fractal noise, with directional factors. */
#ifndef PEEL_FIELD_H
#define PEEL_FIELD_H

#include "core/base.h"
#include "io/image.h"

#define PEEL_DIRS 4 /* samples at 0, 45, 90, 135 degrees */

typedef struct PeelTextureDef {
    char *file;        /* NULL: no texture */
    int channel;       /* which channel; -1 = luminance of the first three */
    double min, max;   /* texture value 0 maps to min, 1 to max */
    double scale[2];   /* size of one texture copy on the surface; 0 = whole surface */
    double offset[2];  /* where the texture's bottom-left corner lies */
    int repeat;        /* tile instead of clamping at the edges */
    PeelImage image;   /* loaded pixels */
    int borrowed;      /* image is another texture's (peel_field_share) */
    int line;          /* of 'file' in the scene, for messages (0: none) */
    const char *line_file; /* the @include'd file that line is in (NULL: the scene's) */
} PeelTextureDef;

typedef struct PeelNoiseDef {
    int enabled;
    double scale;      /* feature size in scene units */
    int octaves;
    double amplitude;  /* 1 + amplitude * noise, noise in [-1, 1] */
    uint64_t seed;     /* mixed with the surface seed */
} PeelNoiseDef;

typedef struct PeelFieldDef {
    double value;
    double dir[PEEL_DIRS];
    PeelTextureDef texture;
    PeelNoiseDef noise;
    /* the response to the surface's exposure F (scene.h, PeelExposureDef):
     * the field is times F to this power (0: none; the key's default,
     * docs/model.md, "Exposure") */
    double exposure;
} PeelFieldDef;

PeelFieldDef peel_field_def_constant(double value);
/* Loads the texture named by def (path relative to base_dir unless
 * absolute), within max_mb MB of float pixels (its header's size checked
 * before it is decoded, io/image.h). Returns 0, or -1 with a message
 * naming the file. */
int peel_field_load(PeelFieldDef *def, const char *base_dir, double max_mb, PeelError *err);
/* Gives def the pixels owner loaded (the same file): surfaces that name one
 * texture share it. Checks the channel as peel_field_load does. */
int peel_field_share(PeelFieldDef *def, const PeelFieldDef *owner, const char *base_dir, PeelError *err);
/* Bytes of a loaded texture's pixels (0: none, or borrowed). */
double peel_field_texture_bytes(const PeelFieldDef *def);
void peel_field_release(PeelFieldDef *def);
/* The isotropic part at (x, y) on a surface of size w x h. Along an axis
 * that wraps (wrap NULL: none) the noise repeats with the surface, so the
 * paint has no seam there: its scale is rounded so that a whole number of
 * its cells goes round. */
double peel_field_eval(const PeelFieldDef *def, double x, double y, double w,
                       double h, const int wrap[2], uint64_t surface_seed);
/* The factor a cell of exposure F (> 0; 1: as the scene says) gives the
 * field: F to the field's exposure response (1 where it has none). */
double peel_field_exposed(const PeelFieldDef *def, double F);
/* Fractal value noise in [-1, 1]. */
double peel_noise_fbm(double x, double y, int octaves, uint64_t seed);

#endif
