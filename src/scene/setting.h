/* One libconfig setting read as the schema wants it, for the parts of the
 * scene reader (read.c, shape.c, set.c). */
#ifndef PEEL_SETTING_H
#define PEEL_SETTING_H

#include <libconfig.h>

#include "scene/scene.h"

/* How many of a scene's errors are told (the rest are counted). */
#define PEEL_SCENE_MAX_ERRORS 10

/* What the scene reader carries from setting to setting. Its errors are
 * collected, one a line in err->msg, up to PEEL_SCENE_MAX_ERRORS of them
 * (and as many as fit): a reader goes on after an error where what
 * follows does not depend on it (the next key, the next surface), so that
 * one run tells every error of a scene. */
typedef struct PeelReader {
    const char *file;   /* the scene path, for messages */
    PeelError *err;
    PeelUnit unit;      /* the scene's units */
    const char *dir;    /* the scene's folder: textures and meshes are found from it */
    int errors;         /* the errors so far */
    int shown;          /* of them, the ones in err->msg */
    PeelScene *scene;   /* where the names of @include'd files are kept */
    double max_mb;      /* --max-memory: what the meshes read may take */
} PeelReader;

/* s's line in the scene file (or an included one); 0 for none (NULL) or
 * a setting a --set option made. */
int peel_setting_line(const config_setting_t *s);
/* Where s came from (peel_scene_fail): its line in the file, PEEL_AT_SET
 * for a setting a --set option made, PEEL_AT_FILE for none (NULL). */
int peel_setting_at(const config_setting_t *s);
/* The @include'd file setting s is in (found in the scene's folder, as
 * libconfig finds it; kept by c->scene while it lives), or NULL for the
 * scene's own (and when out of memory): what a def keeps beside a line,
 * so that the same text gives the same def bytes. */
const char *peel_setting_source(PeelReader *c, const config_setting_t *s);
/* The same, the scene's path (c->file) for NULL: where a message points. */
const char *peel_setting_file(PeelReader *c, const config_setting_t *s);
/* A message about setting s (NULL: the file as a whole) at its file
 * (peel_setting_file) and peel_setting_at(s), added to the reader's
 * errors; returns -1. */
int peel_reader_fail(PeelReader *c, const config_setting_t *s, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* One more error, msg a whole message (as peel_error_set writes it). */
void peel_reader_add(PeelReader *c, const char *msg);
/* After the last error: when more were found than told, a line saying how
 * many there were. */
void peel_reader_finish(PeelReader *c);
/* A setting's key as --set and --print-scene name it: its path within the
 * surface or the defaults group (paint.stress.value), or from the top for
 * the scene's own keys (name). The FILE:LINE before it says which. */
void peel_setting_path(const config_setting_t *s, char *buf, size_t n);
/* A finite number in [min, max]; max >= 1e9 stands for "no upper bound"
 * (the message says "at least"). Returns 0 or -1 with a message. */
int peel_setting_get_ranged(PeelReader *c, const config_setting_t *s, double min, double max, double *out);
/* A length: read in the scene's units (its range too), kept in metres. */
int peel_setting_get_length(PeelReader *c, const config_setting_t *s, double min_m, double max_m, double *out);
/* A list of n numbers in [min, max], or of n lengths (length: 1). */
int peel_setting_get_vec(PeelReader *c, const config_setting_t *s, int n, double min, double max, int length,
                         double *out);
/* " (did you mean 'X'?)" in buf for the nearest of the names, when it is
 * near: within 2 edits, 1 for words of 4 letters or fewer; "" otherwise. */
void peel_setting_suggest(const char *word, const char *const *names, int n, char *buf, size_t size);
/* Every member of group g is one of the n names, or -1 with a message
 * ("unknown key 'x' in WHAT", and a hint). */
int peel_setting_check_known(PeelReader *c, const config_setting_t *g, const char **names, int n, const char *what);

#endif
