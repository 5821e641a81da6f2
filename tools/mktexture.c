/* mktexture: the strength textures of the shipped scenes, made from peel's
 * own seeded noise so that they can be made again byte for byte.
 *   mktexture grain|blotch|weather|doorwear WIDTH HEIGHT SEED OUT.png
 * grain: streaks along y (wood grain under paint), blotch: soft weak
 * patches (damp plaster), weather: weaker towards the bottom and the edges
 * (rain on shutter slats), doorwear: the weather over the shipped garage
 * door's face, 2.4 x 2.1 m (scenes/door.scene's exposure map: dark at its
 * foot where the rain splashes, round the handle the hands wear, along the
 * hinges' straps where water stands under the iron). Dark is weak (or
 * exposed), light is strong. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/field.h"
#include "io/image.h"

static double clamp01(double v) { return v < 0 ? 0 : (v > 1 ? 1 : v); }

/* The door's exposure, 0 to 1, at (x, y) metres on its face (povray/
 * door_setting.inc's layout: the handle's middle at (2.35, 1.05), the
 * straps from x 0 to 0.72 at y 0.05, 1.05, 2.05), n a noise in [-1, 1]. */
static double door_wear(double x, double y, double n)
{
    double foot = exp(-y / 0.3);
    double dh = hypot(x - 2.35, y - 1.05) / 0.15, handle = exp(-dh * dh);
    double strap = 0;
    for (int k = 0; k < 3; k++) {
        double dy = fmax(0, fabs(y - (0.05 + k)) - 0.025) / 0.06;
        strap = fmax(strap, exp(-dy * dy) * clamp01((0.8 - x) / 0.1));
    }
    return clamp01(0.1 + 0.3 * (1 - y / 2.1) + 0.8 * foot + 0.9 * handle + 0.7 * strap + 0.1 * n);
}

int main(int argc, char **argv)
{
    if (argc != 6) {
        fprintf(stderr, "usage: mktexture grain|blotch|weather|doorwear WIDTH HEIGHT SEED OUT.png\n");
        return 2;
    }
    const char *kind = argv[1];
    int w = atoi(argv[2]), h = atoi(argv[3]);
    uint64_t seed = strtoull(argv[4], NULL, 10);
    if (w < 1 || h < 1 || w > 8192 || h > 8192) {
        fprintf(stderr, "mktexture: size out of range\n");
        return 2;
    }
    uint16_t *px = malloc(sizeof *px * (size_t)w * h);
    if (!px)
        return 1;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            double u = (i + 0.5) / w, v = (j + 0.5) / h, t;
            if (!strcmp(kind, "grain")) {
                /* stretched 40 times along y: streaks */
                double n = peel_noise_fbm(u * 60, v * 1.5, 4, seed);
                double fine = peel_noise_fbm(u * 240, v * 6, 2, seed + 1);
                t = 0.6 + 0.5 * n + 0.15 * fine;
            } else if (!strcmp(kind, "blotch")) {
                double n = peel_noise_fbm(u * 4, v * 3, 5, seed);
                t = 0.75 + 0.9 * n;
            } else if (!strcmp(kind, "weather")) {
                double n = peel_noise_fbm(u * 10, v * 10, 4, seed);
                double edge = fmin(fmin(u, 1 - u), fmin(v, 1 - v));
                t = 0.35 + 0.55 * v + 0.25 * n + 0.3 * clamp01(edge * 8) - 0.15;
            } else if (!strcmp(kind, "doorwear")) {
                t = 1 - door_wear(u * 2.4, v * 2.1, peel_noise_fbm(u * 12, v * 10, 3, seed));
            } else {
                fprintf(stderr, "mktexture: unknown kind '%s'\n", kind);
                free(px);
                return 2;
            }
            /* image row 0 is the top (v = 1) */
            px[(size_t)(h - 1 - j) * w + i] = (uint16_t)(65535 * clamp01(t) + 0.5);
        }
    char msg[512];
    int rc = peel_image_write_gray16(argv[5], w, h, px, msg, sizeof msg);
    free(px);
    if (rc) {
        fprintf(stderr, "mktexture: %s: %s\n", argv[5], msg);
        return 1;
    }
    return 0;
}
