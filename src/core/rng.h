/* The one seeded random generator (xoshiro256**), passed explicitly. */
#ifndef PEEL_RNG_H
#define PEEL_RNG_H

#include <stdint.h>

typedef struct PeelRng {
    uint64_t s[4];
} PeelRng;

void peel_rng_seed(PeelRng *rng, uint64_t seed);
uint64_t peel_rng_next(PeelRng *rng);
/* Uniform in [0, 1). */
double peel_rng_unit(PeelRng *rng);
/* Uniform in [a, b). */
double peel_rng_uniform(PeelRng *rng, double a, double b);
/* A well-mixed 64-bit hash, for seeding noise lattices. */
uint64_t peel_hash64(uint64_t x);
/* Uniform in [0, 1), a pure function of a seed and two keys (a lattice
 * point's draw for seeded noise: the same keys, the same number). */
double peel_hash_unit(uint64_t seed, uint64_t a, uint64_t b);

#endif
