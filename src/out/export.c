/* The --export list (peel_export_parse, peel/peel.h): which of the
 * exports (out/obj.h, out/maps.h) a run adds to its outputs. */
#include "peel/peel.h"

#include <stdio.h>
#include <string.h>

int peel_export_parse(const char *list, int *out, char *msg, size_t n)
{
    /* name k is the export bit 1 << k (PEEL_EXPORT_*, peel/types.h) */
    static const char *names[] = {"obj", "height", "normal", "distance", "state", "cover", "crevice", "layer", "lines"};
    enum { N = sizeof names / sizeof *names };
    char buf[256];
    snprintf(buf, sizeof buf, "%s", list);
    *out = 0;
    char *save = NULL;
    for (char *it = strtok_r(buf, ",", &save); it; it = strtok_r(NULL, ",", &save)) {
        int k = 0;
        if (!strcmp(it, "all")) {
            *out = (1 << N) - 1;
            continue;
        }
        while (k < N && strcmp(it, names[k]))
            k++;
        if (k == N) {
            char shown[64], known[128] = "";
            peel_printable(it, shown, sizeof shown);
            for (int j = 0; j < N; j++)
                snprintf(known + strlen(known), sizeof known - strlen(known), "%s, ", names[j]);
            snprintf(msg, n, "--export: '%s' is none of %sall", shown, known);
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
