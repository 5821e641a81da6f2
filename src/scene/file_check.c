/* A scene file and its @includes checked before libconfig reads them: a
 * regular file of sane size, no NUL byte, no integer that libconfig would
 * cut to 32 bits, includes relative and not too deep. */
#include "scene/file_check.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "io/infile.h"

/* libconfig keeps only the low 32 bits of a plain integer that does not
 * fit (99999999999999 reads as 276447231), silently; find such literals in
 * the text first, outside strings and comments (and any NUL byte). */
int peel_scene_check_integers(const char *path, FILE *f, PeelError *err)
{
    int line = 1, in_str = 0, c, prev = ' ';
    char num[64];
    int n = 0;
    while ((c = fgetc(f)) != EOF) {
        /* a NUL byte: not text (libconfig would read a string, or an
         * @include path, as cut there) */
        if (c == 0) {
            peel_error_set(err, path, line, "a NUL byte: a scene file is text");
            return -1;
        }
        if (in_str) {
            if (c == '\\') {
                fgetc(f);
                continue;
            }
            if (c == '"')
                in_str = 0;
            if (c == '\n')
                line++;
            prev = c;
            continue;
        }
        if (c == '"') {
            in_str = 1;
            continue;
        }
        if (c == '#' || (c == '/' && prev == '/')) {
            while ((c = fgetc(f)) != EOF && c != '\n')
                ;
            line++;
            prev = ' ';
            n = 0;
            continue;
        }
        if (isdigit(c) && n < 60 && (n > 0 || !(isalnum(prev) || prev == '.' || prev == '_'))) {
            num[n++] = (char)c;
        } else if (n == 1 && num[0] == '0' && (c == 'x' || c == 'X')) {
            /* a hex literal: libconfig keeps only the low 32 bits of one
             * above 0x7fffffff without an L */
            char hex[64];
            int nh = 0;
            while ((c = fgetc(f)) != EOF && isxdigit(c) && nh < 60)
                hex[nh++] = (char)c;
            hex[nh] = 0;
            if (c != 'L' && nh > 0 && strtoull(hex, NULL, 16) > 0x7fffffffULL) {
                peel_error_set(err, path, line, "integer 0x%s is too large for a plain integer (at most 0x7fffffff; larger ones need an L suffix)", hex);
                return -1;
            }
            if (c == '\n')
                line++;
            if (c == EOF)
                break;
            n = 0;
        } else if (n > 0) {
            num[n] = 0;
            int is_float = c == '.' || c == 'e' || c == 'E' || c == 'L' || c == 'x' || c == 'X';
            if (!is_float && n >= 10 && strtod(num, NULL) > 2147483647.0) {
                peel_error_set(err, path, line, "integer %s is too large for a plain integer (at most 2147483647; larger ones need an L suffix)", num);
                return -1;
            }
            n = 0;
        }
        if (c == '\n')
            line++;
        prev = c;
    }
    rewind(f);
    return 0;
}

/* A scene file or an included one is a regular file of sane size
 * (io/infile.h): a folder, a FIFO or a device would hang libconfig or
 * confuse it. */
#define MAX_INCLUDE_DEPTH 10

/* Every @include of file, before libconfig follows it: each is a regular
 * file (found, as libconfig finds it, in the scene's folder unless its
 * path is absolute) with no too-large integer, and so are its own, at
 * most MAX_INCLUDE_DEPTH deep. */
int peel_scene_check_includes(FILE *f, const char *file, const char *dir, int depth, PeelError *err)
{
    char why[200];
    char buf[4096];
    int line = 0, rc = 0;
    while (!rc && fgets(buf, sizeof buf, f)) {
        line++;
        const char *p = buf + strspn(buf, " \t");
        if (strncmp(p, "@include", 8) != 0)
            continue;
        p = strchr(p + 8, '"');
        const char *q = p ? strchr(p + 1, '"') : NULL;
        if (!q)
            continue; /* libconfig reports the syntax */
        char inc[4096], path[8192];
        snprintf(inc, sizeof inc, "%.*s", (int)(q - p - 1), p + 1);
        snprintf(path, sizeof path, "%s/%s", dir, inc);
        if (inc[0] == '/') {
            /* libconfig puts the include folder before any path */
            peel_error_set(err, file, line, "@include \"%s\": give a path relative to the folder of the scene", inc);
            rc = -1;
        } else if (depth >= MAX_INCLUDE_DEPTH) {
            peel_error_set(err, file, line, "@include nested more than %d deep", MAX_INCLUDE_DEPTH);
            rc = -1;
        } else {
            FILE *g = peel_infile_open(path, "a scene file", PEEL_SCENE_MAX_BYTES, why, sizeof why);
            if (!g) {
                peel_error_set(err, file, line, "@include \"%s\": %s", path, why);
                rc = -1;
            } else {
                rc = peel_scene_check_integers(path, g, err) || peel_scene_check_includes(g, path, dir, depth + 1, err);
                fclose(g);
            }
        }
    }
    rewind(f);
    return rc;
}
