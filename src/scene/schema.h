/* The scene schema: one table gives every key of a surface its type,
 * default, range and place in PeelSurfaceDef, so that reading, validation,
 * --set and --print-scene all follow the same list. */
#ifndef PEEL_SCHEMA_H
#define PEEL_SCHEMA_H

#include <string.h>

#include "scene/scene.h"

typedef enum { PEEL_KEY_FLOAT, PEEL_KEY_INT, PEEL_KEY_BOOL, PEEL_KEY_FIELD, PEEL_KEY_VEC3 } PeelKeyKind;

typedef struct PeelKey {
    const char *path;     /* as the scene file, --set and --print-scene name it */
    PeelKeyKind kind;
    size_t off;           /* of the member in PeelSurfaceDef */
    double def, min, max; /* in metres for a length; max 1e9: no upper bound */
    int length;           /* read and printed in the scene's units */
    /* a field's default when the scene does not name it: def times
     * (1 + noise_amp x noise of this scale, in metres); 0: constant */
    double noise_amp, noise_scale;
    double exposure;      /* a paint field's response to exposure (PeelFieldDef.exposure) */
    double vec[3];        /* a PEEL_KEY_VEC3's default: a direction (made unit when read) */
} PeelKey;

/* The keys, in the order of --print-scene. */
#define PEEL_SCHEMA_KEYS 76
extern const PeelKey peel_schema[];

/* The paint fields of a def at the most: every layer's. */
#define PEEL_MAX_FIELDS (8 * PEEL_MAX_LAYERS)

/* Where a key's value lives in a def. */
static inline void *peel_key_member(PeelSurfaceDef *s, const PeelKey *key) { return (char *)s + key->off; }
/* A paint key (paint.*): its member in paint p (the top layer's or one
 * below), the schema's offsets being the surface's. */
static inline int peel_key_is_paint(const PeelKey *key) { return strncmp(key->path, "paint.", 6) == 0; }
static inline void *peel_key_paint_member(PeelPaintDef *p, const PeelKey *key)
{
    return (char *)p + (key->off - offsetof(PeelSurfaceDef, paint));
}

/* The keys of the group `exposure`, printed only where it is on. */
static inline int peel_key_is_exposure(const PeelKey *key) { return strncmp(key->path, "exposure.", 9) == 0; }

/* Stores a number for a PEEL_KEY_INT, _FLOAT or _BOOL key (already
 * range-checked). */
void peel_key_set_number(PeelSurfaceDef *s, const PeelKey *key, double v);
/* Stores a PEEL_KEY_VEC3 direction, made unit: 0, or -1 when v has no length. */
int peel_key_set_direction(PeelSurfaceDef *s, const PeelKey *key, const double v[3]);
/* A field key's default (the schema's, when the scene does not name it). */
PeelFieldDef peel_key_default_field(const PeelKey *k);
/* The schema path of field f of s (paint.stress), "?" for none. */
const char *peel_schema_field_path(const PeelSurfaceDef *s, const PeelFieldDef *f);
/* The paint fields of s, in schema order, then those of the layers below
 * (at most PEEL_MAX_FIELDS): their number. */
int peel_surface_def_fields(PeelSurfaceDef *s, PeelFieldDef **out);

#endif
