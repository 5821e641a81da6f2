/* The --export list (peel_export_parse, peel/peel.h): which of the
 * exports (out/obj.h, out/maps.h) a run adds to its outputs. */
#include "peel/peel.h"

#include <stdio.h>
#include <string.h>

int peel_export_parse(const char *list, int *out, char *msg, size_t n)
{
    static const char *names[] = {"obj", "height", "normal", "distance", "state", "cover", "crevice", "layer", "lines"};
    char buf[256];
    snprintf(buf, sizeof buf, "%s", list);
    *out = 0;
    char *save = NULL;
    for (char *it = strtok_r(buf, ",", &save); it; it = strtok_r(NULL, ",", &save)) {
        int k = 0;
        if (!strcmp(it, "all")) {
            *out = PEEL_EXPORT_OBJ | PEEL_EXPORT_HEIGHT | PEEL_EXPORT_NORMAL | PEEL_EXPORT_DISTANCE | PEEL_EXPORT_STATE |
                   PEEL_EXPORT_COVER | PEEL_EXPORT_CREVICE | PEEL_EXPORT_LAYER | PEEL_EXPORT_LINES;
            continue;
        }
        while (k < 9 && strcmp(it, names[k]))
            k++;
        if (k == 9) {
            char shown[64];
            peel_printable(it, shown, sizeof shown);
            snprintf(msg, n, "--export: '%s' is none of obj, height, normal, distance, state, cover, crevice, layer, lines, all", shown);
            return 0;
        }
        *out |= 1 << k;
    }
    if (!*out) {
        snprintf(msg, n, "--export wants a list like obj,height,normal");
        return 0;
    }
    return 1;
}
