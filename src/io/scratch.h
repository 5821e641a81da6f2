/* A run's scratch store: where its scratch writers keep text until it is
 * copied into an output. Each writer's text stays in memory up to
 * PEEL_SCRATCH_MEMORY while the store's budget allows, and goes on in the
 * store's one file beyond: a scene of many small surfaces stays in memory,
 * a large one uses one file. */
#ifndef PEEL_SCRATCH_H
#define PEEL_SCRATCH_H

#include <stddef.h>

/* The shared file (made in the output folder on the first spill and
 * unlinked at once, so it is gone however the run ends) and the memory
 * budget. Thread-safe. */
typedef struct PeelScratch PeelScratch;

/* Bytes one text holds in memory before it spills to the store's file,
 * and bytes all the texts of a store hold at most. */
#define PEEL_SCRATCH_MEMORY ((size_t)1 << 20)
#define PEEL_SCRATCH_BUDGET ((size_t)64 << 20)

/* A store whose file (if one is needed) goes into dir, which must outlive
 * it. NULL: no memory. */
PeelScratch *peel_scratch_create(const char *dir);
void peel_scratch_destroy(PeelScratch *s);
/* Bytes its texts hold in memory now. */
size_t peel_scratch_held(const PeelScratch *s);
/* Bytes written to it so far: in memory and in its file. */
double peel_scratch_bytes(const PeelScratch *s);
/* The folder its file goes into (for messages). */
const char *peel_scratch_dir(const PeelScratch *s);

/* A run of bytes of the store's file. */
typedef struct PeelExtent {
    long long off;
    size_t len;
} PeelExtent;

/* One writer's text in a store: mem while it is in memory; once spilled,
 * all of it is in ext, in order (mem is then empty). */
typedef struct PeelScratchText {
    PeelScratch *store;
    char *mem;
    size_t mem_len, mem_cap;
    PeelExtent *ext;
    int n_ext, cap_ext;
} PeelScratchText;

/* Appends len bytes to t. Returns 0, or -1 with errno set. */
int peel_scratch_text_add(PeelScratchText *t, const char *s, size_t len);
/* No more will be added: the memory held is trimmed to the text. */
void peel_scratch_text_trim(PeelScratchText *t);
/* Gives t's memory back to its store and frees it (t keeps its store). */
void peel_scratch_text_free(PeelScratchText *t);
/* Copies bytes [*off, end) of the store's file to the end of descriptor
 * out, in the kernel, as far as the kernel will: *off is where it stopped
 * (end when all went). */
void peel_scratch_copy(const PeelScratch *s, long long *off, long long end, int out);
/* Up to len bytes of the store's file at off into buf: the count read, or
 * <= 0 when reading fails (errno set). */
long peel_scratch_read(const PeelScratch *s, void *buf, size_t len, long long off);

#endif
