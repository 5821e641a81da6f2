/* The buffered writer and the all-or-nothing output set. */
#include <sys/stat.h>

#include "peel/writer.h"
#include "support.h"

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

Test(writer, numbers_have_one_format)
{
    char path[512];
    snprintf(path, sizeof path, "%s/n.txt", tmp_dir());
    PeelWriter *w = malloc(sizeof *w);
    PeelError err = {{0}};
    cr_assert_eq(peel_writer_open(w, path, &err), 0);
    peel_writer_num(w, -0.0000001, 3);
    peel_writer_puts(w, " ");
    peel_writer_num(w, 1.23456, 3);
    peel_writer_puts(w, " ");
    peel_writer_num(w, -2.5, 1);
    for (int i = 0; i < 20000; i++)
        peel_writer_printf(w, "%s", ""); /* many small writes, one buffer */
    cr_assert_eq(peel_writer_close(w, path, &err), 0);
    free(w);
    FILE *f = fopen(path, "r");
    char buf[64] = {0};
    cr_assert(fgets(buf, sizeof buf, f));
    fclose(f);
    cr_expect_str_eq(buf, "0.000 1.235 -2.5");
}

Test(writer, outputs_appear_together_or_not_at_all)
{
    char a[512], b[512], ta[4096], tb[4096];
    snprintf(a, sizeof a, "%s/a.txt", tmp_dir());
    snprintf(b, sizeof b, "%s/b.txt", tmp_dir());
    FILE *f = fopen(a, "w");
    fputs("old", f);
    fclose(f);
    PeelOutputs o = {0};
    cr_assert_eq(peel_outputs_add(&o, a, ta, sizeof ta), 0);
    cr_assert_eq(peel_outputs_add(&o, b, tb, sizeof tb), 0);
    cr_expect_str_neq(ta, a);
    f = fopen(ta, "w");
    fputs("new", f);
    fclose(f);
    peel_outputs_abort(&o);
    cr_expect(!exists(ta) && !exists(b));
    f = fopen(a, "r");
    char buf[8] = {0};
    cr_assert(fgets(buf, sizeof buf, f));
    fclose(f);
    cr_expect_str_eq(buf, "old", "an aborted run leaves the earlier output");

    cr_assert_eq(peel_outputs_add(&o, a, ta, sizeof ta), 0);
    cr_assert_eq(peel_outputs_add(&o, b, tb, sizeof tb), 0);
    fclose(fopen(ta, "w"));
    fclose(fopen(tb, "w"));
    PeelError err = {{0}};
    cr_assert_eq(peel_outputs_commit(&o, &err), 0, "%s", err.msg);
    cr_expect(exists(a) && exists(b) && !exists(ta) && !exists(tb));
}
