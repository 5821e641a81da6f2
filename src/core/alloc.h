/* Private: in the allocation-failure test build (-DPEEL_FAIL_ALLOC), every
 * allocation of peel's own code goes through a counter, and the n-th one
 * fails when PEEL_FAIL_ALLOC=n is set (tests/failalloc.sh tries every n);
 * so does the n-th rename with PEEL_FAIL_RENAME=n.
 * In other builds this header changes nothing. */
#ifndef PEEL_ALLOC_H
#define PEEL_ALLOC_H

#ifdef PEEL_FAIL_ALLOC
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#ifdef __cplusplus
extern "C" {
#endif
void *peel_test_malloc(size_t n);
void *peel_test_calloc(size_t n, size_t m);
void *peel_test_realloc(void *p, size_t n);
char *peel_test_strdup(const char *s);
int peel_test_rename(const char *from, const char *to);
#ifdef __cplusplus
}
#endif
#define malloc(n) peel_test_malloc(n)
#define calloc(n, m) peel_test_calloc(n, m)
#define realloc(p, n) peel_test_realloc(p, n)
#define strdup(s) peel_test_strdup(s)
#define rename(a, b) peel_test_rename(a, b)
#endif

#endif
