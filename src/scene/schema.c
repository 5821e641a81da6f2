/* The scene schema's table, and what follows from it alone: a def at its
 * defaults, and the values that depend on others resolved. */
#include "scene/schema.h"

#include <stdio.h>

#include "shape/chart.h"

#define F(path, member, def, min, max) \
    {path, PEEL_KEY_FLOAT, offsetof(PeelSurfaceDef, member), def, min, max, 0, 0, 0, 0, {0, 0, 0}}
#define L(path, member, def, min, max) \
    {path, PEEL_KEY_FLOAT, offsetof(PeelSurfaceDef, member), def, min, max, 1, 0, 0, 0, {0, 0, 0}}
#define I(path, member, def, min, max) \
    {path, PEEL_KEY_INT, offsetof(PeelSurfaceDef, member), def, min, max, 0, 0, 0, 0, {0, 0, 0}}
#define B(path, member, def) \
    {path, PEEL_KEY_BOOL, offsetof(PeelSurfaceDef, member), def, 0, 1, 0, 0, 0, 0, {0, 0, 0}}
#define FLD(path, member, def, min, max) \
    {path, PEEL_KEY_FIELD, offsetof(PeelSurfaceDef, member), def, min, max, 0, 0, 0, 0, {0, 0, 0}}
#define FLDL(path, member, def, min, max) \
    {path, PEEL_KEY_FIELD, offsetof(PeelSurfaceDef, member), def, min, max, 1, 0, 0, 0, {0, 0, 0}}
/* a paint field whose default varies (amp, the noise's feature size in
 * metres; 0: constant) and that responds to exposure (expo: its default
 * response, docs/model.md, "Exposure") */
#define FLDX(path, member, def, min, max, amp, scale, expo) \
    {path, PEEL_KEY_FIELD, offsetof(PeelSurfaceDef, member), def, min, max, 0, amp, scale, expo, {0, 0, 0}}
/* a direction, [x, y, z] */
#define V(path, member, x, y, z) \
    {path, PEEL_KEY_VEC3, offsetof(PeelSurfaceDef, member), 0, -1e6, 1e6, 0, 0, 0, 0, {x, y, z}}

/* The order here is the order of --print-scene. */
const PeelKey peel_schema[] = {
    L("width", width, 1.0, 1e-6, 1e6),
    L("height", height, 1.0, 1e-6, 1e6),
    L("cell_size", cell_size, 0.0, 0.0, 1e6),
    I("cells", cells, 200, 0, 1000000),
    I("seed", seed, 1, 0, 4294967295.0),
    F("age", age, 1.0, 0.0, 1.0),
    F("coverage", coverage, 0.5, 0.0, 1.0),
    B("tile", tile, 0),
    FLDX("paint.stress", paint.stress, 1.0, 0.0, 1e9, 0, 0, 0.2),
    /* the defaults make lightly cracked paint (docs/reference.md, "Defaults"): a
     * gently varying strength, so that the first cracks are spread over
     * the surface, an adhesion a little below the stress, and a cap */
    FLDX("paint.strength_break", paint.strength_break, 0.8, 1e-9, 1e9, 0.2, 0.15, -0.4),
    FLD("paint.strength_crack", paint.strength_crack, 0.0, 1e-9, 1e9),
    F("paint.strength_crack_factor", paint.strength_crack_factor, 2.0 / 3.0, 1e-3, 1.0),
    FLDL("paint.relax_dist", paint.relax_dist, 0.04, 1e-9, 1e6),
    FLDX("paint.adhesion", paint.adhesion, 0.95, 0.0, 1e9, 0, 0, -0.2),
    FLD("paint.brittleness", paint.brittleness, 0.0, 0.0, 1.0),
    /* the first cracks follow the area (docs/model.md, "New cracks"):
     * so many a square metre at most, or max_cracks when it is set; the
     * defaults' spacing is physical, a few cm as old paint's, with the
     * relaxation above */
    I("sim.max_cracks", sim.max_cracks, 0, 0, 10000000),
    F("sim.crack_density", sim.crack_density, 120.0, 0.0, 1e7),
    F("sim.sharpness", sim.sharpness, 4.0, 0.0, 64.0),
    F("sim.inertia", sim.inertia, 0.7, 0.0, 1.0),
    F("sim.guidance", sim.guidance, 0.0, 0.0, 100.0),
    F("sim.width_scale", sim.width_scale, 0.08, 0.0, 1e6),
    F("sim.relax_reach", sim.relax_reach, 4.0, 1.0, 100.0),
    I("sim.max_steps", sim.max_steps, 100000, 1, 100000000),
    F("sim.grow", sim.grow, 0.25, 0.0, 1.0),
    /* the second generation (docs/model.md, "Cross-cracks"): off by default */
    I("sim.cross_cracks", sim.cross_cracks, 0, 0, 10000000),
    F("sim.cross_strength", sim.cross_strength, 1.0, 0.05, 10.0),
    I("sim.fine_cracks", sim.fine_cracks, 0, 0, 10000000),
    F("sim.fine_strength", sim.fine_strength, 0.3, 0.05, 10.0),
    F("sim.fine_width", sim.fine_width, 0.1, 0.0, 1.0),
    F("sim.fine_grain", sim.fine_grain, 0.0, 0.0, 32.0),
    F("sim.fine_contrast", sim.fine_contrast, 0.0, 0.0, 32.0),
    F("merge.max_turn", merge.max_turn, 35.0, 0.0, 180.0),
    F("merge.adhesion_ratio", merge.adhesion_ratio, 0.5, 0.0, 1e6),
    F("merge.max_deviation", merge.max_deviation, 0.75, 0.0, 1e6),
    I("merge.levels", merge.levels, 4, 0, 64),
    F("curl.theta", curl.theta, 90.0, 0.0, 180.0),
    I("curl.sections", curl.sections, 3, 1, 64),
    L("curl.max_poly", curl.max_poly, 0.0, 0.0, 1e6),
    L("curl.offset", curl.offset, 0.0, 0.0, 1e6),
    L("curl.taper", curl.taper, 0.0, 0.0, 1e6),
    L("curl.min_width", curl.min_width, 0.0, 0.0, 1e6),
    L("curl.radius", curl.radius, 0.004, 1e-9, 1e6),
    L("curl.thickness", curl.thickness, 0.0003, 0.0, 1e6),
    F("curl.vary", curl.vary, 0.5, 0.0, 1.0),
    L("curl.vary_scale", curl.vary_scale, 0.04, 1e-6, 1e6),
    F("curl.tear", curl.tear, 0.35, 0.0, 0.9),
    L("curl.tear_fine", curl.tear_fine, 0.0, 0.0, 1e6),
    F("curl.cup", curl.cup, 8.0, 0.0, 45.0),
    F("curl.shell", curl.shell, 0.0, 0.0, 1.0),
    F("curl.square", curl.square, 0.0, 0.0, 1.0),
    L("curl.max_strip", curl.max_strip, 0.0, 0.0, 1e6),
    L("curl.lift_length", curl.lift_length, 0.0, 0.0, 1e6),
    F("curl.lift_vary", curl.lift_vary, 0.0, 0.0, 1.0),
    /* gentle arcs with chips by default (the shutters' wander; 0: the
     * paper's smooth paths) */
    L("rough.amplitude", rough.amplitude, 0.0015, 0.0, 1e6),
    L("rough.scale", rough.scale, 0.008, 1e-6, 1e6),
    L("rough.fine", rough.fine, 0.006, 1e-6, 1e6),
    F("rough.angle", rough.angle, 70.0, 0.0, 85.0),
    F("rough.chips", rough.chips, 1.0, 0.0, 10.0),
    L("rough.jag", rough.jag, 0.0, 0.0, 1e6),
    L("rough.jag_fine", rough.jag_fine, 0.001, 1e-4, 1e6),
    F("rough.width_vary", rough.width_vary, 0.0, 0.0, 1.0),
    L("flake.size", flake.size, 0.012, 1e-6, 1e6),
    L("flake.ground", flake.ground, 0.0, -1e6, 0.0),
    F("flake.fallen", flake.fallen, 0.6, 0.0, 1.0),
    I("flake.min_cells", flake.min_cells, 0, 0, 1000000),
    I("mask.width", mask.width, 1024, 1, 65536),
    /* weather (docs/model.md, "Exposure"): all off by default */
    F("exposure.gravity", exposure.gravity, 0.0, 0.0, 100.0),
    V("exposure.down", exposure.down, 0.0, -1.0, 0.0),
    F("exposure.run_off", exposure.run_off, 0.0, 0.0, 100.0),
    L("exposure.reach", exposure.reach, 0.1, 1e-6, 1e6),
    F("exposure.sun", exposure.sun, 0.0, 0.0, 100.0),
    V("exposure.sun_dir", exposure.sun_dir, 0.0, 1.0, -1.0),
    F("exposure.edges", exposure.edges, 0.0, 0.0, 100.0),
    L("exposure.edge_dist", exposure.edge_dist, 0.02, 1e-6, 1e6),
    F("exposure.crease", exposure.crease, 30.0, 0.0, 180.0),
    FLD("exposure.map", exposure.map, 1.0, 0.0, 1e6),
};
_Static_assert(sizeof peel_schema / sizeof peel_schema[0] == PEEL_SCHEMA_KEYS, "PEEL_SCHEMA_KEYS counts the table");

/* A field key's default (the schema's, when the scene does not name it). */
PeelFieldDef peel_key_default_field(const PeelKey *k)
{
    PeelFieldDef f = peel_field_def_constant(k->def);
    f.exposure = k->exposure;
    if (k->noise_amp > 0) {
        f.noise.enabled = 1;
        f.noise.amplitude = k->noise_amp;
        f.noise.scale = k->noise_scale;
    }
    return f;
}

/* A direction made unit (0 when it has no length). */
int peel_key_set_direction(PeelSurfaceDef *s, const PeelKey *key, const double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), *d = peel_key_member(s, key);
    if (!(l > 1e-12))
        return -1;
    for (int k = 0; k < 3; k++)
        d[k] = v[k] / l;
    return 0;
}

/* Stores a number for a PEEL_KEY_INT or PEEL_KEY_FLOAT key (already range-checked). */
void peel_key_set_number(PeelSurfaceDef *s, const PeelKey *key, double v)
{
    if (key->kind == PEEL_KEY_FLOAT)
        *(double *)peel_key_member(s, key) = v;
    else if (key->off == offsetof(PeelSurfaceDef, seed))
        s->seed = (long long)v;
    else
        *(int *)peel_key_member(s, key) = (int)v;
}

/* The schema path of field f of s (paint.stress). */
const char *peel_schema_field_path(const PeelSurfaceDef *s, const PeelFieldDef *f)
{
    for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++)
        if (peel_schema[k].kind == PEEL_KEY_FIELD && (const char *)f == (const char *)s + peel_schema[k].off)
            return peel_schema[k].path;
    return "?";
}

/* The paint fields, in schema order (the table says which keys they are),
 * then those of the layers below. */
int peel_surface_def_fields(PeelSurfaceDef *s, PeelFieldDef **out)
{
    int n = 0;
    for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++)
        if (peel_schema[k].kind == PEEL_KEY_FIELD)
            out[n++] = peel_key_member(s, &peel_schema[k]);
    for (int l = 0; l + 1 < s->layers; l++)
        for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++)
            if (peel_schema[k].kind == PEEL_KEY_FIELD && peel_key_is_paint(&peel_schema[k]))
                out[n++] = peel_key_paint_member(&s->below[l], &peel_schema[k]);
    return n;
}

int peel_surface_def_resolve(PeelSurfaceDef *s)
{
    if (s->cell_size <= 0) {
        if (s->cells <= 0)
            return -1;
        s->cell_size = fmax(s->width, s->height) / s->cells;
    }
    if (!(s->cell_size > 0) || !isfinite(s->cell_size))
        return -1;
    s->cells = 0;
    s->wrap[0] = s->tile || (s->shape == PEEL_SHAPE_CYLINDER && !s->chart) || (s->chart && s->chart->wrap);
    s->wrap[1] = s->tile;
    /* round a cylinder (or a mesh that closes round): a whole number of
     * cells, the nearest to the size asked */
    if (s->wrap[0] && !s->tile) {
        double n = floor(s->width / s->cell_size + 0.5);
        s->cell_size = s->width / (n < 2 ? 2 : n);
    }
    double h = s->cell_size;
    if (s->curl.max_poly <= 0)
        s->curl.max_poly = h * 0.75;
    if (s->curl.offset <= 0)
        s->curl.offset = h * 0.02;
    if (s->curl.taper <= 0)
        s->curl.taper = h * 6;
    if (s->curl.min_width <= 0)
        s->curl.min_width = h;
    s->mask.height = (int)fmax(1, floor(s->mask.width * s->height / s->width + 0.5));
    return 0;
}

int peel_sim_def_first_cracks(const PeelSimDef *sim, double area)
{
    if (sim->max_cracks > 0)
        return sim->max_cracks;
    return (int)fmin(floor(sim->crack_density * fmax(area, 0) + 0.5), 10000000);
}

double peel_surface_def_area(const PeelSurfaceDef *def)
{
    return def->chart ? def->chart->area : def->width * def->height;
}

PeelSurfaceDef peel_surface_def_default(void)
{
    PeelSurfaceDef s;
    memset(&s, 0, sizeof s);
    snprintf(s.name, sizeof s.name, "s1");
    peel_unit_of("m", &s.unit); /* from the table: no stack bytes in its padding */
    for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++) {
        if (peel_schema[k].kind == PEEL_KEY_FIELD)
            *(PeelFieldDef *)peel_key_member(&s, &peel_schema[k]) = peel_key_default_field(&peel_schema[k]);
        else if (peel_schema[k].kind == PEEL_KEY_VEC3)
            peel_key_set_direction(&s, &peel_schema[k], peel_schema[k].vec);
        else
            peel_key_set_number(&s, &peel_schema[k], peel_schema[k].def);
    }
    s.layers = 1;
    peel_surface_def_resolve(&s);
    return s;
}
