/* libFuzzer harness: the mesh shape's OBJ reader (any bytes as an OBJ),
 * then the chart's point location and mapping over what was read. `make
 * fuzz FUZZ_SECONDS=N`. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "shape/chart.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    snprintf(path, sizeof path, "/tmp/peel-fuzz-%ld.obj", (long)getpid());
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    PeelChart c;
    PeelError err = {{0}};
    if (peel_chart_read_obj(path, 1, &c, &err) == 0) {
        /* a few points on and off the chart, round a seam too */
        for (int i = -1; i <= 5; i++) {
            double u = c.width * i / 4, v = c.height * (4 - i) / 4, b[3], p[3], e[3][3];
            peel_chart_locate(&c, u, v, 1, b);
            peel_chart_point(&c, (double[3]){u, v, 0.01}, p);
            peel_chart_frame(&c, u, v, e[0], e[1], e[2]);
            (void)peel_chart_scale_at(&c, u, v);
        }
        peel_chart_free(&c);
    }
    unlink(path);
    return 0;
}
