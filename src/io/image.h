/* Images in and out. PNG is read and written by libpng (image.c); a texture
 * in any other format is read through OpenImageIO, in a plugin
 * (peel_oiio.so, image_oiio.cpp) loaded only when such a file is met. */
#ifndef PEEL_IMAGE_H
#define PEEL_IMAGE_H

#include <stdint.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The largest width or height read, and the most memory an image's float
 * pixels may take (1 GiB: 16384 x 16384 grey, 9459 x 9459 RGB); a larger
 * one is refused before it is decoded, as is a small file whose header
 * claims a huge image. */
#define PEEL_IMAGE_MAX_SIDE 65536
#ifndef PEEL_IMAGE_MAX_MB
#define PEEL_IMAGE_MAX_MB 1024
#endif

/* Pixels as floats in [0,1], row 0 at the top, channels interleaved. */
typedef struct PeelImage {
    int width, height, channels;
    float *pixels;
} PeelImage;

/* Returns 0 and fills img, or -1 with a message in msg. A PNG keeps its
 * channels (grey, grey+alpha, RGB, RGBA; a palette becomes RGB or RGBA) and
 * its values as stored, without gamma. Another format goes to the plugin,
 * loaded once, under a lock, when the first such file is met: the file
 * named by the environment variable PEEL_OIIO_PLUGIN, or else peel_oiio.so
 * beside the running program. The plugin silences the process's stderr
 * while it reads (the format libraries print there), so textures are read
 * before any thread starts. */
int peel_image_load(const char *path, PeelImage *img, char *msg, int msg_size);
/* The same within max_mb MB of float pixels (the run's memory left, under
 * --max-memory; PEEL_IMAGE_MAX_MB at most): the size is read from the
 * file's header (a PNG's IHDR, OpenImageIO's spec) and checked before
 * anything is decoded. */
int peel_image_load_within(const char *path, double max_mb, PeelImage *img, char *msg, int msg_size);
void peel_image_free(PeelImage *img);
/* 1 with a message when a header's w x h x c float pixels cannot be
 * read: no pixel, a side over PEEL_IMAGE_MAX_SIDE, or more than max_mb
 * MB (PEEL_IMAGE_MAX_MB at most; below it, the run's memory left under
 * --max-memory). Inline: the OpenImageIO plugin checks with it too. */
static inline int peel_image_too_large(long long w, long long h, long long c, double max_mb, char *msg,
                                       int msg_size)
{
    double mb = (double)w * h * c * sizeof(float) / (1024.0 * 1024.0);
    int run = max_mb < PEEL_IMAGE_MAX_MB;
    if (w < 1 || h < 1 || c < 1 || c > 64) {
        snprintf(msg, (size_t)msg_size, "%lld x %lld pixels, %lld channel(s): not an image peel can read", w, h, c);
        return 1;
    }
    if (w > PEEL_IMAGE_MAX_SIDE || h > PEEL_IMAGE_MAX_SIDE) {
        snprintf(msg, (size_t)msg_size,
                 "%lld x %lld pixels: peel reads images of at most %d pixels a side (make it smaller, e.g. "
                 "oiiotool --resize)", w, h, PEEL_IMAGE_MAX_SIDE);
        return 1;
    }
    if (mb <= (run ? max_mb : PEEL_IMAGE_MAX_MB))
        return 0;
    if (run)
        snprintf(msg, (size_t)msg_size,
                 "%lld x %lld pixels, %lld channel(s), would take %.0f MB as floats; the run has %.0f MB "
                 "left for it (--max-memory)", w, h, c, mb, max_mb > 0 ? max_mb : 0);
    else
        snprintf(msg, (size_t)msg_size,
                 "%lld x %lld pixels, %lld channel(s), would take %.0f MB as floats; peel reads "
                 "images up to %d MB (make it smaller, e.g. oiiotool --resize)",
                 w, h, c, mb, PEEL_IMAGE_MAX_MB);
    return 1;
}

/* Write a PNG (the path must end in .png): 16-bit grey or 8-bit RGB, rows
 * from the top, with no time or software chunk, so the same pixels give the
 * same bytes. Returns 0, or -1 with a message (without the path: the
 * caller names the file, which may be written under a temporary name). */
int peel_image_write_gray16(const char *path, int width, int height,
                            const uint16_t *pixels, char *msg, int msg_size);
int peel_image_write_rgb8(const char *path, int width, int height,
                          const uint8_t *pixels, char *msg, int msg_size);

#ifdef __cplusplus
}
#endif

#endif
