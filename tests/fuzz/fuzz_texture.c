/* libFuzzer harness: texture loading (any bytes as an image file) and field
 * sampling over what loaded. `make fuzz FUZZ_SECONDS=N`. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "scene/field.h"
#include "io/image.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* the first byte picks the extension OpenImageIO goes by (a PNG is
     * known by its signature and read by libpng, whatever its name) */
    static const char *ext[] = {"png", "tif", "jpg", "exr", "bmp", "tga", "hdr", "ppm"};
    if (size < 1)
        return 0;
    char path[64];
    snprintf(path, sizeof path, "/tmp/peel-fuzz-%ld.%s", (long)getpid(), ext[data[0] % 8]);
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data + 1, 1, size - 1, f);
    fclose(f);
    PeelFieldDef fd = peel_field_def_constant(1.0);
    fd.texture.file = strdup(path);
    fd.texture.channel = data[0] % 3 == 0 ? -1 : 0;
    fd.texture.repeat = data[0] & 1;
    const int wrap[2] = {(data[0] >> 1) & 1, (data[0] >> 2) & 1}; /* a tile, a cylinder */
    PeelError err = {{0}};
    if (peel_field_load(&fd, NULL, PEEL_IMAGE_MAX_MB, &err) == 0) {
        for (int j = -2; j <= 12; j++)
            for (int i = -2; i <= 12; i++) {
                double v = peel_field_eval(&fd, i * 0.1, j * 0.1, 1.0, 1.0, wrap, 7);
                if (v != v)
                    abort(); /* NaN pixels must not reach the simulation */
            }
    }
    peel_field_release(&fd);
    unlink(path);
    return 0;
}
