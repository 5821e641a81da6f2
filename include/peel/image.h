/* The image library (OpenImageIO, C++) behind a small C interface. */
#ifndef PEEL_IMAGE_H
#define PEEL_IMAGE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Pixels as floats in [0,1], row 0 at the top, channels interleaved. */
typedef struct PeelImage {
    int width, height, channels;
    float *pixels;
} PeelImage;

/* Returns 0 and fills img, or -1 with a message in msg. */
int peel_image_load(const char *path, PeelImage *img, char *msg, int msg_size);
void peel_image_free(PeelImage *img);

/* Writes 16-bit grey (channels 1) or 8-bit RGB (channels 3) by the file's
 * extension's format. Returns 0, or -1 with a message. */
int peel_image_write_gray16(const char *path, int width, int height,
                            const uint16_t *pixels, char *msg, int msg_size);
int peel_image_write_rgb8(const char *path, int width, int height,
                          const uint8_t *pixels, char *msg, int msg_size);

#ifdef __cplusplus
}
#endif

#endif
