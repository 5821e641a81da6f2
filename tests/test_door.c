/* The shipped door's wear (scenes/door.scene, textures/door_wear.png;
 * docs/model.md, "Exposure"): the damage gathers low on the door, at its
 * foot where the rain splashes, round the handle the hands wear and under
 * the hinges' straps, not evenly over its six panels (issue 30, item 3). */
#include "support.h"

/* Where povray/door.pov places the panels p1 ... p6 on the 2.4 x 2.1 door
 * (their bottom-left corners, metres) */
static const double PANEL_X[6] = {0.10, 0.85, 1.60, 0.10, 0.85, 1.60};
static const double PANEL_Y[6] = {0.10, 0.10, 0.10, 1.10, 1.10, 1.10};
/* the handle's middle, the hinges' straps (from x 0 to 0.72, at these y) */
static const double HANDLE[2] = {2.35, 1.05};
static const double STRAP_Y[3] = {0.05, 1.05, 2.05};

/* Detached cells and all cells: the door's bottom third, top third, within
 * 15 cm of the handle, within 10 cm of a strap, the panels next to the
 * handle (p3, p6), those next to the straps (p1, p4), the whole door. */
enum { LOW, TOP, NEAR_HANDLE, NEAR_STRAP, HANDLE_PANELS, STRAP_PANELS, ALL, ZONES };

static void door_zones(double det[ZONES], double cells[ZONES])
{
    Run r;
    load_seeded("scenes/door.scene", 0, &r);
    PeelScene scene = r.scene;
    for (int k = 0; k < ZONES; k++)
        det[k] = cells[k] = 0;
    for (int s = 0; s < scene.n_surfaces && s < 6; s++) {
        Run one = {0};
        one.scene = scene;
        run_def(&scene.surfaces[s], &one);
        int nx, ny, p = scene.surfaces[s].name[1] - '1';
        cr_assert(p >= 0 && p < 6, "the door's surfaces are p1 ... p6");
        peel_grid_dims(one.grid, &nx, &ny);
        double h = peel_grid_cell_size(one.grid);
        for (int j = 0; j < ny; j++)
            for (int i = 0; i < nx; i++) {
                double x = PANEL_X[p] + (i + 0.5) * h, y = PANEL_Y[p] + (j + 0.5) * h;
                double d = peel_grid_adhesion(one.grid, j * nx + i) == PEEL_DETACHED, strap = INFINITY;
                for (int q = 0; q < 3; q++)
                    strap = fmin(strap, fabs(y - STRAP_Y[q]));
                int in[ZONES] = {y < 0.7, y > 1.4, hypot(x - HANDLE[0], y - HANDLE[1]) < 0.15,
                                 x < 0.72 && strap < 0.1, p == 2 || p == 5, p == 0 || p == 3, 1};
                for (int k = 0; k < ZONES; k++)
                    if (in[k])
                        det[k] += d, cells[k] += 1;
            }
        one.scene.surfaces = NULL; /* the scene is freed once, below */
        run_free(&one);
    }
    run_free(&r);
}

Test(door, wears_low_by_the_handle_and_under_the_hinges)
{
    double det[ZONES], cells[ZONES], share[ZONES];
    door_zones(det, cells);
    for (int k = 0; k < ZONES; k++) {
        cr_assert_gt(cells[k], 0);
        share[k] = det[k] / cells[k];
    }
    cr_log_info("door: low %.3f top %.3f handle %.3f (panels %.3f) straps %.3f (panels %.3f) all %.3f", share[LOW],
                share[TOP], share[NEAR_HANDLE], share[HANDLE_PANELS], share[NEAR_STRAP], share[STRAP_PANELS], share[ALL]);
    /* (the panels' gravity alone: 2.2, 1.3 and 1.3) */
    cr_expect_gt(share[LOW], 3 * share[TOP], "detached: the bottom third %.3f, the top third %.3f", share[LOW],
                 share[TOP]);
    cr_expect_gt(share[NEAR_HANDLE], 1.6 * share[HANDLE_PANELS], "detached within 15 cm of the handle %.3f, its panels %.3f",
                 share[NEAR_HANDLE], share[HANDLE_PANELS]);
    cr_expect_gt(share[NEAR_STRAP], 1.4 * share[STRAP_PANELS], "detached within 10 cm of a strap %.3f, its panels %.3f",
                 share[NEAR_STRAP], share[STRAP_PANELS]);
}
