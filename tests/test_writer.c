/* The buffered writer, the scratch store, the all-or-nothing output set,
 * and the folders, lock and names of a run's outputs. */
#include <fcntl.h>
#include <math.h>
#include <sys/stat.h>

#include "core/rng.h"
#include "io/dirs.h"
#include "io/image.h"
#include "io/lock.h"
#include "io/newfile.h"
#include "io/output_path.h"
#include "io/outputs.h"
#include "io/scratch.h"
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

/* The mesh2's short numbers: no trailing zeros, no point with no
 * decimals left, no zero before the point. */
Test(writer, short_numbers_drop_what_reads_back_the_same)
{
    char path[512];
    snprintf(path, sizeof path, "%s/short.txt", tmp_dir());
    PeelWriter *w = malloc(sizeof *w);
    PeelError err = {{0}};
    PeelUnit mm, m = peel_unit_metres();
    cr_assert(peel_unit_of("mm", &mm));
    cr_assert_eq(peel_writer_open(w, path, &err), 0);
    double v[] = {0.25, -0.5, 2.0, 0.0, -0.0000001, 1.23456, -12.00010, 0.61397587};
    for (int i = 0; i < 8; i++) {
        peel_writer_short(w, v[i], 5);
        peel_writer_puts(w, " ");
    }
    peel_writer_len_short(w, 0.61, 8, &m);
    peel_writer_puts(w, " ");
    peel_writer_len_short(w, 0.61, 8, &mm);
    peel_writer_puts(w, " ");
    peel_writer_len_short(w, -0.00024, 8, &mm);
    char buf[256] = {0};
    close_and_read(w, path, buf, sizeof buf);
    cr_expect_str_eq(buf, ".25 -.5 2 0 0 1.23456 -12.0001 .61398 .61 610 -.24");
}

/* Read back (strtod, as POV-Ray reads them), short numbers are within half
 * a unit of their last decimal, as the fixed ones; and never longer. */
Test(writer, short_numbers_read_back_within_half_their_last_decimal)
{
    char path[512];
    snprintf(path, sizeof path, "%s/short_rt.txt", tmp_dir());
    for (int decimals = 0; decimals <= 9; decimals++) {
        PeelWriter *w = malloc(sizeof *w);
        PeelError err = {{0}};
        cr_assert_eq(peel_writer_open(w, path, &err), 0);
        PeelRng rng;
        peel_rng_seed(&rng, 7u + (unsigned)decimals);
        double v[400];
        for (int i = 0; i < 400; i++) {
            /* magnitudes from 1e-10 to 10, both signs, some exact */
            double x = pow(10.0, -10.0 + 11.0 * peel_rng_unit(&rng));
            v[i] = (i % 2 ? -x : x);
            if (i % 17 == 0)
                v[i] = (double)(i / 17) / 8.0;
            peel_writer_short(w, v[i], decimals);
            peel_writer_puts(w, " ");
            peel_writer_num(w, v[i], decimals);
            peel_writer_puts(w, "\n");
        }
        cr_assert_eq(peel_writer_close(w, path, &err), 0);
        free(w);
        FILE *f = fopen(path, "r");
        cr_assert(f);
        char a[64], b[64];
        double half = 0.5 / pow(10.0, decimals) * (1 + 1e-9);
        for (int i = 0; i < 400; i++) {
            cr_assert_eq(fscanf(f, "%63s %63s", a, b), 2);
            cr_expect(fabs(strtod(a, NULL) - v[i]) <= half + 1e-12 * fabs(v[i]), "%s for %.17g at %d decimals", a,
                      v[i], decimals);
            cr_expect_eq(strtod(a, NULL), strtod(b, NULL), "%s and %s", a, b);
            cr_expect_leq(strlen(a), strlen(b));
            size_t n = strlen(a);
            cr_expect(strchr(a, '.') == NULL || a[n - 1] != '0', "%s: a trailing zero", a);
            cr_expect(strncmp(a, "0.", 2) && strncmp(a, "-0", 2), "%s: a zero before the point", a);
        }
        fclose(f);
    }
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


/* A PeelWriteFn: two numbers in their fixed formats. */
static int numbers_fn(PeelWriter *w, const void *ctx, PeelError *err)
{
    (void)ctx, (void)err;
    peel_writer_num(w, 1.5, 2);
    peel_writer_puts(w, " ");
    peel_writer_int(w, -7);
    return 0;
}

Test(scratch, a_text_spills_to_the_file_past_its_share_and_gives_its_memory_back)
{
    char dir[512];
    snprintf(dir, sizeof dir, "%s/scratch-text", tmp_dir());
    mkdir(dir, 0777);
    PeelScratch *store = peel_scratch_create(dir);
    cr_assert(store);
    PeelScratchText t = {store, NULL, 0, 0, NULL, 0, 0};
    char chunk[4096];
    memset(chunk, 'x', sizeof chunk);
    size_t n = 0;
    while (n + sizeof chunk <= PEEL_SCRATCH_MEMORY) {
        cr_assert_eq(peel_scratch_text_add(&t, chunk, sizeof chunk), 0);
        n += sizeof chunk;
    }
    cr_expect_eq(t.n_ext, 0, "within its share: in memory");
    cr_expect_geq(peel_scratch_held(store), n);
    cr_assert_eq(peel_scratch_text_add(&t, chunk, sizeof chunk), 0);
    n += sizeof chunk;
    cr_expect(t.n_ext == 1 && t.mem_len == 0, "past it: all of it in one extent of the file");
    cr_expect_eq(peel_scratch_held(store), 0);
    cr_expect_eq(peel_scratch_bytes(store), (double)n);
    char back[16];
    cr_assert_eq(peel_scratch_read(store, back, sizeof back, (long long)n - 16), 16);
    cr_expect(!memcmp(back, chunk, sizeof back));
    peel_scratch_text_free(&t);
    peel_scratch_destroy(store);
}

Test(outputs, a_picture_and_a_written_file_appear_at_commit)
{
    char png[512], txt[512];
    snprintf(png, sizeof png, "%s/pic.png", tmp_dir());
    snprintf(txt, sizeof txt, "%s/pic.txt", tmp_dir());
    unlink(png);
    unlink(txt);
    uint16_t px[6] = {0, 1000, 20000, 30000, 40000, 65535};
    PeelOutputs o;
    peel_outputs_init(&o);
    PeelError err = {{0}};
    cr_assert_eq(peel_outputs_picture(&o, png, 3, 2, 1, px, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_outputs_write(&o, txt, numbers_fn, NULL, &err), 0, "%s", err.msg);
    cr_expect(!exists(png) && !exists(txt), "nothing in place before the commit");
    cr_assert_eq(peel_outputs_commit(&o, &err), 0, "%s", err.msg);
    peel_outputs_destroy(&o);
    PeelImage img;
    char msg[256];
    cr_assert_eq(peel_image_load(png, &img, msg, sizeof msg), 0, "%s", msg);
    cr_expect(img.width == 3 && img.height == 2 && img.channels == 1);
    cr_expect_eq(lrintf(img.pixels[2] * 65535.0f), 20000);
    peel_image_free(&img);
    char buf[64] = {0};
    FILE *f = fopen(txt, "r");
    cr_assert(f && fgets(buf, sizeof buf, f));
    fclose(f);
    cr_expect_str_eq(buf, "1.50 -7");
}

Test(outputs, a_picture_that_cannot_be_written_names_the_output)
{
    char bad[512];
    snprintf(bad, sizeof bad, "%s/no-such-folder/pic.png", tmp_dir());
    uint8_t px[3] = {1, 2, 3};
    PeelOutputs o;
    peel_outputs_init(&o);
    PeelError err = {{0}};
    cr_expect_eq(peel_outputs_picture(&o, bad, 1, 1, 3, px, &err), -1);
    cr_expect(strstr(err.msg, "no-such-folder/pic.png") && !strstr(err.msg, ".tmp-"), "%s", err.msg);
    peel_outputs_abort(&o);
    peel_outputs_destroy(&o);
}

Test(output_path, every_output_name_is_made_in_one_place)
{
    char b[256], k[32];
    peel_output_path(b, sizeof b, "out", "door", "front", "mask");
    cr_expect_str_eq(b, "out/door_front_mask.png");
    peel_output_path(b, sizeof b, "out", "door", "front", "curls.obj");
    cr_expect_str_eq(b, "out/door_front_curls.obj");
    peel_output_path(b, sizeof b, NULL, "door", NULL, "inc");
    cr_expect_str_eq(b, "door.inc");
    peel_output_path(b, sizeof b, "out", "door", NULL, "_curls.inc");
    cr_expect_str_eq(b, "out/door_curls.inc");
    peel_output_path(b, sizeof b, "out", NULL, NULL, "stats.json");
    cr_expect_str_eq(b, "out/stats.json");
    peel_mask_kind(k, sizeof k, 1);
    cr_expect_str_eq(k, "mask");
    peel_mask_kind(k, sizeof k, 3);
    cr_expect_str_eq(k, "mask_3");
}

Test(lock, a_folder_is_written_by_one_run_at_a_time)
{
    PeelError err = {{0}};
    int fd = peel_dir_lock(tmp_dir(), &err);
    cr_assert_geq(fd, 0, "%s", err.msg);
    cr_expect_eq(peel_dir_lock(tmp_dir(), &err), -1, "a second lock of the same folder");
    cr_expect(strstr(err.msg, "another run"), "%s", err.msg);
    close(fd);
    fd = peel_dir_lock(tmp_dir(), &err);
    cr_expect_geq(fd, 0, "free again once closed: %s", err.msg);
    close(fd);
    char none[512];
    snprintf(none, sizeof none, "%s/not-there", tmp_dir());
    cr_expect_eq(peel_dir_lock(none, &err), -1);
    cr_expect(strstr(err.msg, "cannot open folder"), "%s", err.msg);
}

Test(dirs, the_folders_made_are_taken_back_and_only_those)
{
    char top[512], deep[600], made[600];
    snprintf(top, sizeof top, "%s/made", tmp_dir());
    snprintf(deep, sizeof deep, "%s/a/b", top);
    mkdir(top, 0777);
    PeelError err = {{0}};
    cr_assert_eq(peel_make_dirs(deep, made, sizeof made, &err), 0, "%s", err.msg);
    char want[600];
    snprintf(want, sizeof want, "%s/a", top);
    cr_expect_str_eq(made, want, "the shallowest folder made");
    cr_assert_eq(peel_make_dirs(deep, made, sizeof made, &err), 0);
    cr_expect_str_eq(made, "", "nothing made the second time");
    peel_remove_made_dirs(deep, want);
    cr_expect(!exists(want) && exists(top), "what was made goes, what was there stays");
    /* a file in the way */
    char file[600], under[700];
    snprintf(file, sizeof file, "%s/file", top);
    fclose(fopen(file, "w"));
    snprintf(under, sizeof under, "%s/x", file);
    cr_expect_eq(peel_make_dirs(under, made, sizeof made, &err), -1);
    cr_expect(strstr(err.msg, "file/x"), "%s", err.msg);
}

Test(newfile, a_link_at_the_name_is_replaced_not_written_through)
{
    char target[512], link_path[512];
    snprintf(target, sizeof target, "%s/kept.txt", tmp_dir());
    snprintf(link_path, sizeof link_path, "%s/planted.txt", tmp_dir());
    FILE *f = fopen(target, "w");
    fputs("kept", f);
    fclose(f);
    unlink(link_path);
    cr_assert_eq(symlink(target, link_path), 0);
    f = peel_open_new(link_path);
    cr_assert(f);
    fputs("new", f);
    fclose(f);
    struct stat st;
    cr_assert_eq(lstat(link_path, &st), 0);
    cr_expect(S_ISREG(st.st_mode), "the link is gone, a new file in its place");
    char buf[8] = {0};
    f = fopen(target, "r");
    cr_assert(f && fgets(buf, sizeof buf, f));
    fclose(f);
    cr_expect_str_eq(buf, "kept");
}
