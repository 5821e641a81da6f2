/* libFuzzer harness: scene parsing and validation, then a small
 * simulation of what was accepted. `make fuzz FUZZ_SECONDS=N`. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "out/curl.h"
#include "strip/merge.h"
#include "scene/scene.h"
#include "run/load.h"
#include "model/sim.h"
#include "strip/surface.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    snprintf(path, sizeof path, "/tmp/peel-fuzz-%ld.scene", (long)getpid());
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    PeelSceneOptions opt = peel_scene_options_default();
    opt.load_textures = 0;
    opt.max_memory_mb = 16;
    PeelScene scene;
    PeelError err = {{0}};
    if (peel_scene_read(path, &opt, &scene, &err) == 0) {
        FILE *null = fopen("/dev/null", "w");
        if (null) {
            peel_scene_print(&scene, null);
            fclose(null);
        }
        PeelSurfaceDef *d = &scene.surfaces[0];
        double cells = ceil(d->width / d->cell_size) * ceil(d->height / d->cell_size);
        if (cells <= 20000 && (double)d->mask.width * d->mask.height <= 256 * 256) {
            /* a small simulation: ten cracks of each generation at most
             * (a hairline's site search scans the grid; the shipped
             * scenes' hundreds of them under the sanitizers took over
             * libFuzzer's 10 s) */
            if (d->sim.max_cracks > 10)
                d->sim.max_cracks = 10;
            if (d->sim.cross_cracks > 10)
                d->sim.cross_cracks = 10;
            if (d->sim.fine_cracks > 10)
                d->sim.fine_cracks = 10;
            PeelSurface *surf;
            PeelSnapshot snap;
            if (peel_surface_create(d, &surf, &err) == 0) {
                if (peel_surface_step(surf, (PeelBudget){0}, &err) == 1 &&
                    peel_surface_snapshot(surf, &snap, &err) == 0) {
                    PeelMesh mesh;
                    if (peel_curl_build(&snap, &d->curl, &mesh, &err) == 0)
                        peel_mesh_free(&mesh);
                    uint16_t *px = malloc(sizeof *px * (size_t)d->mask.width * d->mask.height);
                    if (px)
                        peel_mask_render_rows(&snap, &d->mask, px, 0, d->mask.height);
                    free(px);
                    peel_snapshot_free(&snap);
                }
                peel_surface_destroy(surf);
            }
        }
        peel_scene_clear(&scene);
    }
    unlink(path);
    return 0;
}
