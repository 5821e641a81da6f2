/* libFuzzer harness: scene parsing and validation, then a small
 * simulation of what was accepted. `make fuzz FUZZ_SECONDS=N`. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "peel/curl.h"
#include "peel/mask.h"
#include "peel/merge.h"
#include "peel/scene.h"
#include "peel/sim.h"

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
    if (peel_scene_load(path, &opt, &scene, &err) == 0) {
        FILE *null = fopen("/dev/null", "w");
        if (null) {
            peel_scene_print(&scene, null);
            fclose(null);
        }
        PeelSurfaceDef *d = &scene.surfaces[0];
        double cells = ceil(d->width / d->cell_size) * ceil(d->height / d->cell_size);
        if (cells <= 20000 && (double)d->mask_width * d->mask_height <= 256 * 256) {
            if (d->max_cracks > 10)
                d->max_cracks = 10;
            PeelGrid *g;
            if (peel_grid_create(d, path, &g, &err) == 0) {
                PeelNetwork net;
                PeelSimStats st;
                peel_network_init(&net);
                if (peel_sim_run(g, d, &net, &st, NULL, NULL, &err) == 0) {
                    PeelMerged m;
                    if (peel_merge(&net, g, d, &m, &err) == 0) {
                        PeelMesh mesh;
                        if (peel_curl_build(&net, &m, d, &mesh, &err) == 0)
                            peel_mesh_free(&mesh);
                        uint16_t *px = malloc(sizeof *px * (size_t)d->mask_width * d->mask_height);
                        if (px)
                            peel_mask_render(&net, &m, d, px, &err);
                        free(px);
                        peel_merged_free(&m);
                    }
                }
                peel_network_free(&net);
                peel_grid_destroy(g);
            }
        }
        peel_scene_free(&scene);
    }
    unlink(path);
    return 0;
}
