/* The buffered writer and the all-or-nothing output set. */
#include <sys/stat.h>

#include "io/writer.h"
#include "support.h"

static int exists(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0;
}

/* Closes w (freeing it) and reads back the first line of what it wrote. */
static void close_and_read(PeelWriter *w, const char *path, char *buf, int n)
{
    PeelError err = {{0}};
    cr_assert_eq(peel_writer_close(w, path, &err), 0);
    free(w);
    FILE *f = fopen(path, "r");
    cr_assert(f && fgets(buf, n, f));
    fclose(f);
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
    char buf[64] = {0};
    close_and_read(w, path, buf, sizeof buf);
    cr_expect_str_eq(buf, "0.000 1.235 -2.5");
}

Test(writer, lengths_in_a_unit_are_the_metres_digits_with_the_point_moved)
{
    char path[512];
    snprintf(path, sizeof path, "%s/len.txt", tmp_dir());
    PeelWriter *w = malloc(sizeof *w);
    PeelError err = {{0}};
    PeelUnit mm, cm, in, m = peel_unit_metres();
    cr_assert(peel_unit_of("mm", &mm) && peel_unit_of("cm", &cm) && peel_unit_of("in", &in));
    PeelUnit ft;
    cr_assert(!peel_unit_of("ft", &ft));
    cr_assert_eq(peel_writer_open(w, path, &err), 0);
    double v[] = {0.123456, 0.0000125, -1.5, 0.6};
    for (int i = 0; i < 4; i++) {
        peel_writer_len(w, v[i], 6, &m);
        peel_writer_puts(w, " ");
        peel_writer_len(w, v[i], 6, &mm);
        peel_writer_puts(w, " ");
        peel_writer_len(w, v[i], 6, &cm);
        peel_writer_puts(w, "|");
    }
    peel_writer_len(w, 0.0254, 6, &in);
    char buf[256] = {0};
    close_and_read(w, path, buf, sizeof buf);
    cr_expect_str_eq(buf, "0.123456 123.456 12.3456|0.000013 0.013 0.0013|-1.500000 -1500.000 -150.0000|"
                          "0.600000 600.000 60.0000|1.00000");
    /* and the way in: typed values give the metres' doubles */
    cr_expect_eq(peel_unit_to_metres(&mm, 0.08), 0.00008);
    cr_expect_eq(peel_unit_to_metres(&mm, 600.0), 0.6);
    cr_expect_eq(peel_unit_to_metres(&cm, 0.3), 0.003);
    cr_expect_eq(peel_unit_from_metres(&mm, 0.00008), 0.08);
}

Test(writer, outputs_appear_together_or_not_at_all)
{
    char a[512], b[512], ta[4096], tb[4096];
    snprintf(a, sizeof a, "%s/a.txt", tmp_dir());
    snprintf(b, sizeof b, "%s/b.txt", tmp_dir());
    FILE *f = fopen(a, "w");
    fputs("old", f);
    fclose(f);
    PeelOutputs o;
    peel_outputs_init(&o);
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

static int entries(const char *dir)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "test $(ls -A %s | wc -l) -eq 0", dir);
    return system(cmd) != 0;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    cr_assert(f);
    fputs(text, f);
    fclose(f);
}

Test(writer, files_removed_by_a_commit_go_with_it_or_stay)
{
    char dir[512], stale[600], keep[600], out[600], tmp[4096];
    snprintf(dir, sizeof dir, "%s/stale", tmp_dir());
    cr_assert_eq(mkdir(dir, 0777), 0);
    snprintf(stale, sizeof stale, "%s/old.txt", dir);
    snprintf(keep, sizeof keep, "%s/mine.txt", dir);
    snprintf(out, sizeof out, "%s/out.txt", tmp_dir());
    write_text(stale, "stale");
    PeelOutputs o;
    peel_outputs_init(&o);
    PeelError err = {{0}};

    /* a commit that fails (a folder in an output's place) removes nothing */
    char blocked[600], blocked_tmp[4096];
    snprintf(blocked, sizeof blocked, "%s/blocked", tmp_dir());
    cr_assert_eq(mkdir(blocked, 0777), 0);
    cr_assert_eq(peel_outputs_add(&o, out, tmp, sizeof tmp), 0);
    write_text(tmp, "new");
    cr_assert_eq(peel_outputs_add(&o, blocked, blocked_tmp, sizeof blocked_tmp), 0);
    write_text(blocked_tmp, "new");
    cr_expect_eq(peel_outputs_bytes(&o), 0, "the bytes are counted by peel_outputs_write and _picture");
    cr_assert_eq(peel_outputs_remove(&o, stale), 0);
    cr_assert_eq(peel_outputs_remove_dir(&o, dir), 0);
    cr_expect_neq(peel_outputs_commit(&o, &err), 0);
    cr_expect(exists(stale) && exists(dir) && !exists(out) && !exists(tmp) && !exists(blocked_tmp));
    cr_expect_eq(entries(dir), 1, "the stale file stays in its folder");

    /* one that works removes the file, and the folder where it is empty */
    cr_assert_eq(peel_outputs_add(&o, out, tmp, sizeof tmp), 0);
    write_text(tmp, "new");
    write_text(keep, "mine");
    cr_assert_eq(peel_outputs_remove(&o, stale), 0);
    cr_assert_eq(peel_outputs_remove_dir(&o, dir), 0);
    cr_assert_eq(peel_outputs_commit(&o, &err), 0, "%s", err.msg);
    cr_expect(exists(out) && !exists(stale) && exists(keep), "the file goes, the folder holding another stays");
    cr_expect_eq(entries(dir), 1);
    unlink(keep);
    cr_assert_eq(peel_outputs_add(&o, out, tmp, sizeof tmp), 0);
    write_text(tmp, "newer");
    cr_assert_eq(peel_outputs_remove_dir(&o, dir), 0);
    cr_assert_eq(peel_outputs_commit(&o, &err), 0, "%s", err.msg);
    cr_expect(!exists(dir), "an empty folder goes");
    peel_outputs_destroy(&o);
}

static int write_hello(PeelWriter *w, const void *ctx, PeelError *err)
{
    (void)ctx, (void)err;
    peel_writer_puts(w, "hello\n");
    return 0;
}

Test(writer, the_outputs_bytes_are_counted_as_written)
{
    char a[512], b[512];
    snprintf(a, sizeof a, "%s/a.txt", tmp_dir());
    snprintf(b, sizeof b, "%s/b.png", tmp_dir());
    PeelOutputs o;
    peel_outputs_init(&o);
    PeelError err = {{0}};
    cr_assert_eq(peel_outputs_write(&o, a, write_hello, NULL, &err), 0, "%s", err.msg);
    cr_expect_eq(peel_outputs_bytes(&o), 6);
    uint16_t px[4] = {0, 65535, 0, 65535};
    cr_assert_eq(peel_outputs_picture(&o, b, 2, 2, 1, px, &err), 0, "%s", err.msg);
    cr_expect_gt(peel_outputs_bytes(&o), 6 + 8, "the picture's file, header and all");
    peel_outputs_abort(&o);
    peel_outputs_destroy(&o);
}

/* Fills a scratch writer with n digits, i % 10 for i = 0..n-1. */
static void digits(PeelWriter *s, int n)
{
    for (int i = 0; i < n; i++)
        peel_writer_int(s, i % 10);
}

static char *read_all(const char *path, size_t *n)
{
    FILE *f = fopen(path, "r");
    cr_assert(f);
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    rewind(f);
    char *text = malloc((size_t)len + 1);
    *n = fread(text, 1, (size_t)len, f);
    text[*n] = 0;
    fclose(f);
    return text;
}

/* head:, the scratch text, :mid:, 42 written to the scratch after the first
 * append (copied by the second), :tail */
static void append_twice(int n, const char *dir)
{
    PeelWriter *s = malloc(sizeof *s), *w = malloc(sizeof *w);
    PeelError err = {{0}};
    char path[600];
    PeelScratch *store = peel_scratch_create(dir);
    cr_assert(store);
    cr_assert_eq(peel_writer_open_scratch(s, store, &err), 0, "%s", err.msg);
    digits(s, n);
    cr_expect(!entries(dir), "a scratch file is never seen in its folder");
    snprintf(path, sizeof path, "%s/out.txt", tmp_dir());
    cr_assert_eq(peel_writer_open(w, path, &err), 0);
    peel_writer_puts(w, "head:");
    cr_assert_eq(peel_writer_append(w, s, &err), 0, "%s", err.msg);
    peel_writer_puts(w, ":mid:");
    peel_writer_int(s, 42);
    cr_assert_eq(peel_writer_append(w, s, &err), 0, "%s", err.msg);
    peel_writer_puts(w, ":tail");
    cr_assert_eq(peel_writer_close(w, path, &err), 0);
    peel_writer_discard(s);
    size_t len;
    char *got = read_all(path, &len);
    cr_assert_eq(len, 5 + (size_t)n + 5 + (size_t)n + 2 + 5);
    cr_expect(!strncmp(got, "head:0123456789", 15));
    cr_expect(!strncmp(got + 5 + n, ":mid:0123", 9));
    cr_expect(got[5 + n + 5 + n - 1] == '0' + (n - 1) % 10);
    cr_expect_str_eq(got + len - 7, "42:tail");
    free(got);
    free(s);
    free(w);
    peel_scratch_destroy(store);
}

Test(writer, scratch_text_in_memory_appends_in_order)
{
    char dir[512];
    snprintf(dir, sizeof dir, "%s/scratch-mem", tmp_dir());
    mkdir(dir, 0777);
    append_twice(30000, dir); /* beyond one buffer, within the memory */
}

Test(writer, scratch_text_past_the_memory_goes_to_an_unseen_file)
{
    char dir[512];
    snprintf(dir, sizeof dir, "%s/scratch-file", tmp_dir());
    mkdir(dir, 0777);
    append_twice((int)PEEL_SCRATCH_MEMORY + 300000, dir);
}

Test(writer, a_scratch_file_that_cannot_be_made_is_said_at_append)
{
    PeelWriter *s = malloc(sizeof *s), *w = malloc(sizeof *w);
    PeelError err = {{0}};
    char path[600];
    PeelScratch *store = peel_scratch_create("/nonexistent/dir");
    cr_assert_eq(peel_writer_open_scratch(s, store, &err), 0);
    digits(s, (int)PEEL_SCRATCH_MEMORY + 10);
    snprintf(path, sizeof path, "%s/never.txt", tmp_dir());
    cr_assert_eq(peel_writer_open(w, path, &err), 0);
    cr_expect_eq(peel_writer_append(w, s, &err), -1);
    cr_expect(strstr(err.msg, "/nonexistent/dir") && strstr(err.msg, "No such file"), "%s", err.msg);
    peel_writer_discard(s);
    peel_writer_close(w, path, &err);
    free(s);
    free(w);
    peel_scratch_destroy(store);
}

Test(writer, append_copies_through_the_buffer_where_the_kernel_cannot)
{
    /* a memory stream has no descriptor: copy_file_range fails and the
     * copy goes through user memory */
    char *mem = NULL;
    size_t len = 0;
    int n = (int)PEEL_SCRATCH_MEMORY + 100000;
    PeelWriter *s = malloc(sizeof *s), *w = malloc(sizeof *w);
    PeelError err = {{0}};
    PeelScratch *store = peel_scratch_create(tmp_dir());
    cr_assert_eq(peel_writer_open_scratch(s, store, &err), 0, "%s", err.msg);
    digits(s, n);
    memset(w, 0, sizeof *w);
    w->f = open_memstream(&mem, &len);
    w->buf = malloc(PEEL_WRITER_BUF);
    cr_assert(w->f && w->buf);
    peel_writer_puts(w, "<");
    cr_assert_eq(peel_writer_append(w, s, &err), 0, "%s", err.msg);
    peel_writer_puts(w, ">");
    cr_assert_eq(peel_writer_close(w, "memory", &err), 0);
    peel_writer_discard(s);
    cr_assert_eq(len, (size_t)n + 2);
    cr_expect_eq(mem[0], '<');
    cr_expect_eq(mem[n], '0' + (n - 1) % 10);
    cr_expect_eq(mem[n + 1], '>');
    free(mem);
    free(s);
    free(w);
    peel_scratch_destroy(store);
}

Test(writer, many_scratch_writers_share_one_budget_and_one_file)
{
    /* 100 writers of almost a writer's share each: 100 MB, past the
     * store's 64 MB budget; the rest goes to the store's one file */
    enum { N = 100 };
    int n = (int)PEEL_SCRATCH_MEMORY - 1000;
    char dir[512];
    snprintf(dir, sizeof dir, "%s/scratch-many", tmp_dir());
    mkdir(dir, 0777);
    PeelScratch *store = peel_scratch_create(dir);
    PeelWriter *s = calloc(N, sizeof *s);
    PeelError err = {{0}};
    for (int k = 0; k < N; k++) {
        cr_assert_eq(peel_writer_open_scratch(&s[k], store, &err), 0, "%s", err.msg);
        digits(&s[k], n);
        peel_writer_int(&s[k], k);
        peel_writer_settle(&s[k]);
        cr_assert_leq(peel_scratch_held(store), PEEL_SCRATCH_BUDGET, "writer %d: %zu bytes held", k,
                      peel_scratch_held(store));
    }
    cr_expect(!entries(dir), "the store's file is never seen in its folder");
    char path[600];
    snprintf(path, sizeof path, "%s/many.txt", tmp_dir());
    PeelWriter *w = malloc(sizeof *w);
    cr_assert_eq(peel_writer_open(w, path, &err), 0);
    for (int k = 0; k < N; k++)
        cr_assert_eq(peel_writer_append(w, &s[k], &err), 0, "%s", err.msg);
    cr_assert_eq(peel_writer_close(w, path, &err), 0, "%s", err.msg);
    size_t len;
    char *got = read_all(path, &len);
    size_t at = 0;
    for (int k = 0; k < N; k++) {
        char tail[16];
        int t = snprintf(tail, sizeof tail, "%d", k);
        cr_assert_leq(at + (size_t)n + (size_t)t, len);
        cr_expect(got[at] == '0' && got[at + (size_t)n - 1] == '0' + (n - 1) % 10, "writer %d's text", k);
        cr_expect(!memcmp(got + at + n, tail, (size_t)t), "writer %d's text ends with its number", k);
        at += (size_t)n + (size_t)t;
        peel_writer_discard(&s[k]);
    }
    cr_expect_eq(at, len);
    cr_expect_eq(peel_scratch_held(store), 0, "all given back");
    free(got);
    free(w);
    free(s);
    peel_scratch_destroy(store);
}

