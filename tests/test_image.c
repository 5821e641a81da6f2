/* Images: PNG read and written by libpng exactly, the PNG kinds textures
 * come in (palette, low-bit grey, interlaced, alpha), other formats through
 * the OpenImageIO plugin, and the errors of each. */
#include <png.h>

#include "io/image.h"
#include "support.h"

static const char *tmp_path(const char *name)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", tmp_dir(), name);
    return path;
}

/* A PNG written by libpng directly, in kinds peel itself never writes. */
static void write_raw_png(const char *path, int w, int h, int depth, int color,
                          int interlace, const png_color *palette, int n_palette,
                          const png_byte *alpha, int n_alpha, const png_byte *data)
{
    FILE *f = fopen(path, "wb");
    cr_assert(f);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    cr_assert(png && info);
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, depth, color, interlace,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (palette)
        png_set_PLTE(png, info, palette, n_palette);
    if (alpha)
        png_set_tRNS(png, info, alpha, n_alpha, NULL);
    png_write_info(png, info);
    int channels = color == PNG_COLOR_TYPE_RGB ? 3 : color == PNG_COLOR_TYPE_GRAY_ALPHA ? 2 : 1;
    size_t stride = ((size_t)w * channels * depth + 7) / 8;
    png_bytep rows[64];
    cr_assert(h <= 64);
    for (int y = 0; y < h; y++)
        rows[y] = (png_bytep)data + stride * y;
    png_write_image(png, rows);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
}

Test(image, gray16_round_trip_is_exact)
{
    uint16_t px[6] = {0, 1, 257, 32768, 65534, 65535};
    char msg[256];
    const char *path = tmp_path("g16.png");
    cr_assert_eq(peel_image_write_gray16(path, 3, 2, px, msg, sizeof msg), 0, "%s", msg);
    PeelImage img;
    cr_assert_eq(peel_image_load(path, &img, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(img.width, 3);
    cr_assert_eq(img.height, 2);
    cr_assert_eq(img.channels, 1);
    for (int i = 0; i < 6; i++)
        cr_expect_eq(img.pixels[i], (float)px[i] / 65535.0f, "pixel %d", i);
    peel_image_free(&img);
}

Test(image, rgb8_round_trip_keeps_channels_and_rows)
{
    uint8_t px[2 * 2 * 3] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30};
    char msg[256];
    const char *path = tmp_path("rgb.png");
    cr_assert_eq(peel_image_write_rgb8(path, 2, 2, px, msg, sizeof msg), 0, "%s", msg);
    PeelImage img;
    cr_assert_eq(peel_image_load(path, &img, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(img.channels, 3);
    for (int i = 0; i < 12; i++)
        cr_expect_eq(img.pixels[i], (float)px[i] / 255.0f, "value %d", i);
    peel_image_free(&img);
}

Test(image, the_same_pixels_give_the_same_bytes)
{
    uint16_t px[64];
    for (int i = 0; i < 64; i++)
        px[i] = (uint16_t)(i * 1000);
    char msg[256], a[512], b[512];
    snprintf(a, sizeof a, "%s", tmp_path("a.png"));
    snprintf(b, sizeof b, "%s", tmp_path("b.png"));
    cr_assert_eq(peel_image_write_gray16(a, 8, 8, px, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(peel_image_write_gray16(b, 8, 8, px, msg, sizeof msg), 0, "%s", msg);
    char cmd[1100];
    snprintf(cmd, sizeof cmd, "cmp -s %s %s", a, b);
    cr_expect_eq(system(cmd), 0);
}

Test(image, palette_with_transparency_reads_as_rgba)
{
    png_color pal[2] = {{255, 0, 0}, {0, 0, 255}};
    png_byte alpha[2] = {255, 128};
    png_byte data[1] = {0x40}; /* 2 pixels of 2 bits: index 1, index 0 */
    const char *path = tmp_path("pal.png");
    write_raw_png(path, 2, 1, 2, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, pal, 2,
                  alpha, 2, data);
    PeelImage img;
    char msg[256];
    cr_assert_eq(peel_image_load(path, &img, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(img.channels, 4);
    float want[8] = {0, 0, 1, 128 / 255.0f, 1, 0, 0, 1};
    for (int i = 0; i < 8; i++)
        cr_expect_eq(img.pixels[i], want[i], "value %d", i);
    peel_image_free(&img);
}

Test(image, one_bit_grey_and_interlaced_sixteen_bit)
{
    png_byte bits[1] = {0xB0}; /* 1 0 1 1 0 0 0 0 */
    const char *path = tmp_path("bits.png");
    write_raw_png(path, 8, 1, 1, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, NULL, 0, NULL, 0, bits);
    PeelImage img;
    char msg[256];
    cr_assert_eq(peel_image_load(path, &img, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(img.channels, 1);
    for (int i = 0; i < 8; i++)
        cr_expect_eq(img.pixels[i], (float)((0xB0 >> (7 - i)) & 1), "bit %d", i);
    peel_image_free(&img);

    /* 9 x 9 so that every Adam7 pass has pixels; big-endian samples */
    png_byte data[9 * 9 * 2];
    for (int i = 0; i < 81; i++) {
        unsigned v = (unsigned)(i * 809);
        data[2 * i] = (png_byte)(v >> 8);
        data[2 * i + 1] = (png_byte)v;
    }
    path = tmp_path("adam7.png");
    write_raw_png(path, 9, 9, 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_ADAM7, NULL, 0, NULL, 0, data);
    cr_assert_eq(peel_image_load(path, &img, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(img.width, 9);
    for (int i = 0; i < 81; i++)
        cr_expect_eq(img.pixels[i], (float)(i * 809) / 65535.0f, "pixel %d", i);
    peel_image_free(&img);
}

Test(image, other_formats_go_through_the_plugin)
{
    /* a binary PGM, which only OpenImageIO reads */
    const char *path = tmp_path("t.pgm");
    FILE *f = fopen(path, "wb");
    cr_assert(f);
    fputs("P5\n3 1\n255\n", f);
    fputc(0, f), fputc(51, f), fputc(255, f);
    fclose(f);
    PeelImage img;
    char msg[512];
    cr_assert(getenv("PEEL_OIIO_PLUGIN"), "tests/run.sh names the plugin");
    cr_assert_eq(peel_image_load(path, &img, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(img.width, 3);
    cr_expect_float_eq(img.pixels[1], 0.2f, 1e-6);
    cr_expect_eq(img.pixels[2], 1.0f);
    peel_image_free(&img);
}

Test(image, a_missing_plugin_is_said_for_other_formats_only)
{
    setenv("PEEL_OIIO_PLUGIN", "/nonexistent/peel_oiio.so", 1);
    const char *path = write_tmp("t.ppm", "P6\n1 1\n255\nabc");
    PeelImage img;
    char msg[512];
    cr_assert_eq(peel_image_load(path, &img, msg, sizeof msg), -1);
    cr_expect(strstr(msg, "not a PNG") && strstr(msg, "/nonexistent/peel_oiio.so"), "%s", msg);
    uint16_t px[1] = {7};
    path = tmp_path("still.png");
    cr_assert_eq(peel_image_write_gray16(path, 1, 1, px, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(peel_image_load(path, &img, msg, sizeof msg), 0, "%s", msg);
    peel_image_free(&img);
}

Test(image, bad_files_and_paths_give_messages)
{
    PeelImage img;
    char msg[512];
    cr_expect_eq(peel_image_load(tmp_path("none.png"), &img, msg, sizeof msg), -1);
    cr_expect(strstr(msg, "No such file"), "%s", msg);
    cr_expect_eq(peel_image_load(write_tmp("empty.png", ""), &img, msg, sizeof msg), -1);
    cr_expect(strstr(msg, "empty"), "%s", msg);
    cr_expect_eq(peel_image_load(tmp_dir(), &img, msg, sizeof msg), -1);
    cr_expect(strstr(msg, "is a folder, not an image"), "%s", msg);
    cr_expect(img.pixels == NULL);

    /* a PNG cut short after its header */
    uint16_t px[256] = {0};
    for (int i = 0; i < 256; i++)
        px[i] = (uint16_t)(i * 97);
    char path[512];
    snprintf(path, sizeof path, "%s", tmp_path("cut.png"));
    cr_assert_eq(peel_image_write_gray16(path, 16, 16, px, msg, sizeof msg), 0, "%s", msg);
    cr_assert_eq(truncate(path, 60), 0);
    cr_expect_eq(peel_image_load(path, &img, msg, sizeof msg), -1);
    cr_expect(strstr(msg, "cannot decode PNG"), "%s", msg);
    cr_expect(img.pixels == NULL);

    /* a header claiming 20000 x 20000 RGBA, then a few rows: refused before
     * anything is decoded (6 GB as floats) */
    snprintf(path, sizeof path, "%s", tmp_path("bomb.png"));
    FILE *f = fopen(path, "wb");
    cr_assert(f);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    png_init_io(png, f);
    png_set_IHDR(png, info, 20000, 20000, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_buffer_size(png, 64); /* IDAT chunks come out at once */
    png_write_info(png, info);
    png_bytep row = calloc(20000, 4);
    for (int i = 0; i < 20000 * 4; i++)
        row[i] = (png_byte)(i * 7919 >> 3);
    for (int y = 0; y < 4; y++)
        png_write_row(png, row);
    png_write_flush(png);
    png_destroy_write_struct(&png, &info);
    fclose(f);
    free(row);
    cr_expect_eq(peel_image_load(path, &img, msg, sizeof msg), -1);
    cr_expect(strstr(msg, "20000 x 20000") && strstr(msg, "up to 1024 MB"), "%s", msg);
    cr_expect(img.pixels == NULL);

    cr_expect_eq(peel_image_write_gray16(tmp_path("m.tif"), 16, 16, px, msg, sizeof msg), -1);
    cr_expect(strstr(msg, "PNG images only"), "%s", msg);
    cr_expect_eq(peel_image_write_gray16("/nonexistent/m.png", 16, 16, px, msg, sizeof msg), -1);
    /* why, without the path: the caller names the output (it may be
     * writing a temporary for it) */
    cr_expect(strstr(msg, "cannot write image: No such file") && !strstr(msg, "/nonexistent"), "%s", msg);
}
