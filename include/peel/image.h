/* Images in and out. PNG is read and written by libpng (image.c); a texture
 * in any other format is read through OpenImageIO, in a plugin
 * (peel_oiio.so, image_oiio.cpp) loaded only when such a file is met. */
#ifndef PEEL_IMAGE_H
#define PEEL_IMAGE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The largest width or height read. */
#define PEEL_IMAGE_MAX_SIDE 65536

/* Pixels as floats in [0,1], row 0 at the top, channels interleaved. */
typedef struct PeelImage {
    int width, height, channels;
    float *pixels;
} PeelImage;

/* Returns 0 and fills img, or -1 with a message in msg. A PNG keeps its
 * channels (grey, grey+alpha, RGB, RGBA; a palette becomes RGB or RGBA) and
 * its values as stored, without gamma. Not thread-safe for the first
 * non-PNG file (the plugin is loaded then). The plugin is the file named by
 * the environment variable PEEL_OIIO_PLUGIN, or else peel_oiio.so beside
 * the running program. */
int peel_image_load(const char *path, PeelImage *img, char *msg, int msg_size);
void peel_image_free(PeelImage *img);

/* Write a PNG (the path must end in .png): 16-bit grey or 8-bit RGB, rows
 * from the top, with no time or software chunk, so the same pixels give the
 * same bytes. Returns 0, or -1 with a message. */
int peel_image_write_gray16(const char *path, int width, int height,
                            const uint16_t *pixels, char *msg, int msg_size);
int peel_image_write_rgb8(const char *path, int width, int height,
                          const uint8_t *pixels, char *msg, int msg_size);

#ifdef __cplusplus
}
#endif

#endif
