/* The public API alone (peel/peel.h): a program that embeds peel loads a
 * scene, steps a surface, snapshots it and reads its curls and mask, with
 * nothing but the public headers. */
#include <criterion/criterion.h>
#include <stdlib.h>
#include <string.h>

#include "peel/peel.h"

static PeelScene *load(long long seed)
{
    PeelSceneOptions opt = peel_scene_options_default();
    opt.seed = seed;
    opt.has_seed = 1;
    PeelScene *scene = NULL;
    PeelError err = {{0}};
    cr_assert_eq(peel_scene_load("tests/scenes/tiny.scene", &opt, &scene, &err), 0, "%s", err.msg);
    return scene;
}

/* Steps surface 0 to the end, ten cracks a step; the final snapshot. */
static PeelSnapshot *run(const PeelScene *scene, int *steps)
{
    PeelError err = {{0}};
    PeelSurface *s = NULL;
    cr_assert_eq(peel_surface_create(peel_scene_surface(scene, 0), &s, &err), 0, "%s", err.msg);
    int rc;
    *steps = 0;
    while ((rc = peel_surface_step(s, (PeelBudget){.cracks = 2}, &err)) == 0)
        (*steps)++;
    cr_assert_eq(rc, 1, "%s", err.msg);
    PeelSnapshot *snap = peel_snapshot_create();
    cr_assert(snap);
    cr_assert_eq(peel_surface_finish(s, snap, &err), 0, "%s", err.msg);
    peel_surface_destroy(s);
    return snap;
}

static int count_faces(void *ctx, const PeelMesh *chunk, PeelError *err)
{
    (void)err;
    for (int i = 0; i < 3 * chunk->nf; i++)
        cr_assert(chunk->f[i] >= 0 && chunk->f[i] < chunk->nv);
    *(long long *)ctx += chunk->nf;
    return 0;
}

Test(api, a_surface_stepped_and_snapshot_through_the_public_headers)
{
    PeelScene *scene = load(0);
    cr_assert_str_eq(peel_scene_name(scene), "tiny");
    cr_assert_eq(peel_scene_surfaces(scene), 2);
    cr_assert_null(peel_scene_surface(scene, 2));
    const PeelSurfaceDef *def = peel_scene_surface(scene, 0);
    cr_assert_str_eq(peel_surface_def_name(def), "a");
    int steps;
    PeelSnapshot *snap = run(scene, &steps);
    cr_assert(peel_snapshot_done(snap));
    cr_assert_gt(peel_snapshot_cracks(snap), 2, "the tiny scene's surface a makes several cracks");
    cr_assert_geq(steps, peel_snapshot_cracks(snap) / 2 - 1, "two cracks a step at most");
    cr_assert_gt(peel_snapshot_segments(snap), peel_snapshot_cracks(snap));
    int n;
    const PeelVec2 *p = peel_snapshot_crack_points(snap, 0, &n);
    cr_assert(p && n >= 2);
    cr_assert_null(peel_snapshot_crack_points(snap, peel_snapshot_cracks(snap), &n));

    long long faces = 0, counted = 0;
    PeelError err = {{0}};
    cr_assert_eq(peel_curl_stream(snap, peel_surface_def_curl(def), count_faces, &counted, &faces, &err), 0,
                 "%s", err.msg);
    cr_assert_gt(faces, 0);
    cr_assert_eq(faces, counted);

    int w, h;
    peel_surface_def_mask_size(def, &w, &h);
    uint16_t *mask = malloc((size_t)w * h * sizeof *mask);
    cr_assert(mask);
    for (int i = 0; i < w * h; i++)
        mask[i] = 65535;
    peel_mask_render_rows(snap, peel_surface_def_mask(def), mask, 0, h);
    long open = 0;
    for (int i = 0; i < w * h; i++)
        open += mask[i] < 32768;
    cr_assert(open > 0 && open < (long)w * h / 2, "some base shows, most is paint (%ld of %d)", open, w * h);
    free(mask);
    peel_snapshot_destroy(snap);
    peel_scene_destroy(scene);
}

Test(api, the_snapshot_hash_is_the_same_for_the_same_seed_and_differs_for_another)
{
    PeelScene *a = load(0), *b = load(9);
    int steps;
    PeelSnapshot *s1 = run(a, &steps), *s2 = run(a, &steps), *s3 = run(b, &steps);
    cr_assert_eq(peel_snapshot_hash(s1), peel_snapshot_hash(s2));
    cr_assert_neq(peel_snapshot_hash(s1), peel_snapshot_hash(s3));
    peel_snapshot_destroy(s1);
    peel_snapshot_destroy(s2);
    peel_snapshot_destroy(s3);
    peel_scene_destroy(a);
    peel_scene_destroy(b);
}

Test(api, a_missing_scene_is_an_error_with_nothing_to_free)
{
    PeelSceneOptions opt = peel_scene_options_default();
    PeelScene *scene = (PeelScene *)&opt;
    PeelError err = {{0}};
    cr_assert_eq(peel_scene_load("tests/scenes/no-such.scene", &opt, &scene, &err), -1);
    cr_assert_null(scene);
    cr_assert(strstr(err.msg, "no-such.scene"), "%s", err.msg);
    cr_assert_str_eq(peel_version(), PEEL_VERSION);
}
