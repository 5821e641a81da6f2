/* Images in and out: PNG through libpng, other formats through the
 * OpenImageIO plugin, loaded on first need (image.h says why). */
#include "io/image.h"
#include "io/infile.h"
#include "io/newfile.h"

#include <dlfcn.h>
#include <errno.h>
#include <png.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "core/alloc.h"

/* libpng reports errors through a callback that must not return: the
 * message is kept and the reader or writer jumps back to its setjmp. */
typedef struct PngJob {
    jmp_buf jump;
    char message[200];
} PngJob;

static void png_fail(png_structp png, png_const_charp text)
{
    PngJob *job = png_get_error_ptr(png);
    snprintf(job->message, sizeof job->message, "%s", text ? text : "libpng error");
    longjmp(job->jump, 1);
}

static void png_quiet(png_structp png, png_const_charp text)
{
    (void)png, (void)text; /* warnings (a bad ancillary chunk) change nothing read */
}

/* ---- reading ---- */

typedef struct PngRead {
    png_structp png;
    png_infop info;
    /* volatile: set after setjmp, freed after a longjmp */
    png_bytep volatile data; /* the rows as stored after the expansions */
    png_bytepp volatile rows;
} PngRead;

static int png_load(FILE *f, double max_mb, PeelImage *img, char *msg, int msg_size)
{
    PngJob job = {.message = ""};
    PngRead *r = calloc(1, sizeof *r);
    float *volatile px = NULL;
    if (!r) {
        snprintf(msg, (size_t)msg_size, "out of memory reading image");
        return -1;
    }
    r->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job, png_fail, png_quiet);
    if (r->png)
        r->info = png_create_info_struct(r->png);
    if (!r->png || !r->info) {
        snprintf(job.message, sizeof job.message, "out of memory");
        goto fail;
    }
    if (setjmp(job.jump))
        goto fail;
    /* libpng's own limit would refuse a wide image as "Invalid IHDR
     * data": the sides are checked here, with the size said */
    png_set_user_limits(r->png, 0x7fffffffU, 0x7fffffffU);
    png_init_io(r->png, f);
    png_read_info(r->png, r->info);
    /* a side too long, said before anything is decoded (the memory is
     * checked below, once the expansions fix the channels) */
    png_uint_32 w0 = png_get_image_width(r->png, r->info), h0 = png_get_image_height(r->png, r->info);
    if ((w0 > PEEL_IMAGE_MAX_SIDE || h0 > PEEL_IMAGE_MAX_SIDE) &&
        peel_image_too_large(w0, h0, 1, max_mb, job.message, (int)sizeof job.message))
        goto fail;
    /* palette to RGB, grey below 8 bits to 8, a tRNS chunk to alpha: as
     * OpenImageIO reads a PNG, so a texture reads the same through either */
    png_set_expand(r->png);
    png_set_interlace_handling(r->png);
    png_read_update_info(r->png, r->info);
    png_uint_32 w = png_get_image_width(r->png, r->info);
    png_uint_32 h = png_get_image_height(r->png, r->info);
    int c = png_get_channels(r->png, r->info);
    int depth = png_get_bit_depth(r->png, r->info);
    size_t stride = png_get_rowbytes(r->png, r->info);
    if (w == 0 || h == 0 || c < 1 || c > 4 || (depth != 8 && depth != 16)) {
        snprintf(job.message, sizeof job.message, "unusable size or depth");
        goto fail;
    }
    if (peel_image_too_large(w, h, c, max_mb, job.message, (int)sizeof job.message))
        goto fail;
    r->data = malloc(stride * h);
    r->rows = malloc(sizeof *r->rows * h);
    px = malloc(sizeof(float) * (size_t)w * h * (size_t)c);
    if (!r->data || !r->rows || !px) {
        snprintf(job.message, sizeof job.message, "out of memory");
        goto fail;
    }
    for (png_uint_32 y = 0; y < h; y++)
        r->rows[y] = r->data + stride * y;
    png_read_image(r->png, r->rows);
    size_t n = (size_t)w * c;
    for (png_uint_32 y = 0; y < h; y++) {
        const png_byte *s = r->rows[y];
        float *d = px + n * y;
        if (depth == 8)
            for (size_t i = 0; i < n; i++)
                d[i] = (float)s[i] / 255.0f;
        else
            for (size_t i = 0; i < n; i++)
                d[i] = (float)(s[2 * i] << 8 | s[2 * i + 1]) / 65535.0f;
    }
    png_destroy_read_struct(&r->png, &r->info, NULL);
    free(r->data);
    free(r->rows);
    free(r);
    img->width = (int)w;
    img->height = (int)h;
    img->channels = c;
    img->pixels = px;
    return 0;
fail:
    snprintf(msg, (size_t)msg_size, "cannot decode PNG: %s", job.message);
    png_destroy_read_struct(r->png ? &r->png : NULL, r->info ? &r->info : NULL, NULL);
    free(r->data);
    free(r->rows);
    free(r);
    free(px);
    return -1;
}

/* ---- the OpenImageIO plugin ---- */

typedef int (*OiioLoad)(const char *, double, PeelImage *, char *, int);

static pthread_mutex_t plugin_lock = PTHREAD_MUTEX_INITIALIZER;
static OiioLoad plugin_load;
static char plugin_error[600];

static void plugin_open(void)
{
    char path[4096];
    const char *env = getenv("PEEL_OIIO_PLUGIN");
    if (env && env[0]) {
        snprintf(path, sizeof path, "%s", env);
    } else {
        ssize_t n = readlink("/proc/self/exe", path, sizeof path - 64);
        if (n <= 0) {
            snprintf(plugin_error, sizeof plugin_error, "cannot find the program's folder");
            return;
        }
        path[n] = '\0';
        char *slash = strrchr(path, '/');
        size_t at = slash ? (size_t)(slash + 1 - path) : 0;
        /* beside the program (build/), or installed: PREFIX/bin/peel
         * with PREFIX/lib/peel/peel_oiio.so */
        snprintf(path + at, sizeof path - at, "peel_oiio.so");
        if (access(path, F_OK) != 0)
            snprintf(path + at, sizeof path - at, "../lib/peel/peel_oiio.so");
    }
    /* dlopen reads a FIFO or a device named here for ever */
    char why[200];
    if (peel_infile_check(path, "a plugin", 0, why, sizeof why)) {
        snprintf(plugin_error, sizeof plugin_error, "%s: %s", path, why);
        return;
    }
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    OiioLoad f = h ? (OiioLoad)(uintptr_t)dlsym(h, "peel_oiio_load_within") : NULL;
    if (!f)
        snprintf(plugin_error, sizeof plugin_error, "%s", dlerror());
    plugin_load = f; /* the library stays loaded: OpenImageIO keeps threads */
}

static int other_load(const char *path, double max_mb, PeelImage *img, char *msg, int msg_size)
{
    pthread_mutex_lock(&plugin_lock);
    if (!plugin_load && !plugin_error[0])
        plugin_open();
    OiioLoad f = plugin_load;
    pthread_mutex_unlock(&plugin_lock);
    if (!f) {
        snprintf(msg, (size_t)msg_size,
                 "not a PNG, and the OpenImageIO plugin for other formats did not load (%s)",
                 plugin_error);
        return -1;
    }
    return f(path, max_mb, img, msg, msg_size);
}

int peel_image_load(const char *path, PeelImage *img, char *msg, int msg_size)
{
    return peel_image_load_within(path, PEEL_IMAGE_MAX_MB, img, msg, msg_size);
}

int peel_image_load_within(const char *path, double max_mb, PeelImage *img, char *msg, int msg_size)
{
    img->width = img->height = img->channels = 0;
    img->pixels = NULL;
    char why[200];
    FILE *f = peel_infile_open(path, "an image", 0, why, sizeof why);
    if (!f) {
        snprintf(msg, (size_t)msg_size, "cannot read image: %s", why);
        return -1;
    }
    unsigned char sig[8];
    size_t got = fread(sig, 1, sizeof sig, f);
    if (got < sizeof sig) {
        int e = ferror(f) ? errno : 0;
        fclose(f);
        snprintf(msg, (size_t)msg_size, "cannot read image: %s",
                 e ? strerror(e) : got ? "too short to be an image" : "empty file");
        return -1;
    }
    if (png_sig_cmp(sig, 0, sizeof sig) != 0) {
        fclose(f);
        return other_load(path, max_mb, img, msg, msg_size);
    }
    rewind(f);
    int rc = png_load(f, max_mb, img, msg, msg_size);
    fclose(f);
    return rc;
}

void peel_image_free(PeelImage *img)
{
    free(img->pixels);
    img->pixels = NULL;
}

/* ---- writing ---- */

static int png_write(const char *path, int w, int h, int channels, int depth,
                     const void *pixels, char *msg, int msg_size)
{
    size_t len = strlen(path);
    if (len < 4 || strcasecmp(path + len - 4, ".png") != 0) {
        snprintf(msg, (size_t)msg_size, "peel writes PNG images only");
        return -1;
    }
    if (w <= 0 || h <= 0) {
        snprintf(msg, (size_t)msg_size, "cannot write an empty image");
        return -1;
    }
    FILE *f = peel_open_new(path); /* never an existing name, never through a link */
    if (!f) {
        snprintf(msg, (size_t)msg_size, "cannot write image: %s", strerror(errno));
        return -1;
    }
    PngJob job = {.message = ""};
    size_t n = (size_t)w * channels, row_bytes = n * (size_t)(depth / 8);
    png_bytep volatile row = malloc(row_bytes);
    png_structp volatile png = NULL;
    png_infop volatile info = NULL;
    if (row)
        png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &job, png_fail, png_quiet);
    if (png)
        info = png_create_info_struct(png);
    if (!info) {
        snprintf(job.message, sizeof job.message, "out of memory");
        goto fail;
    }
    if (setjmp(job.jump))
        goto fail;
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth,
                 channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    /* speed over size: the Up filter at zlib level 1, faster than a
     * higher level or libpng's filter search (docs/performance.md) */
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_set_compression_level(png, 1);
    png_write_info(png, info);
    for (int y = 0; y < h; y++) {
        if (depth == 8) {
            memcpy(row, (const uint8_t *)pixels + n * (size_t)y, n);
        } else {
            const uint16_t *s = (const uint16_t *)pixels + n * (size_t)y;
            for (size_t i = 0; i < n; i++) {
                row[2 * i] = (png_byte)(s[i] >> 8);
                row[2 * i + 1] = (png_byte)(s[i] & 0xff);
            }
        }
        png_write_row(png, row);
    }
    png_write_end(png, NULL);
    png_destroy_write_struct((png_structpp)&png, (png_infopp)&info);
    free(row);
    if (fclose(f) != 0) {
        snprintf(msg, (size_t)msg_size, "cannot write image: %s", strerror(errno));
        return -1;
    }
    return 0;
fail:
    snprintf(msg, (size_t)msg_size, "%s: cannot write image: %s", path, job.message);
    if (png)
        png_destroy_write_struct((png_structpp)&png, info ? (png_infopp)&info : NULL);
    free(row);
    fclose(f);
    return -1;
}

int peel_image_write_gray16(const char *path, int width, int height,
                            const uint16_t *pixels, char *msg, int msg_size)
{
    return png_write(path, width, height, 1, 16, pixels, msg, msg_size);
}

int peel_image_write_rgb8(const char *path, int width, int height,
                          const uint8_t *pixels, char *msg, int msg_size)
{
    return png_write(path, width, height, 3, 8, pixels, msg, msg_size);
}
