#include "core/rng.h"
#include "core/alloc.h"

uint64_t peel_hash64(uint64_t x)
{
    /* splitmix64 finaliser */
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

double peel_hash_unit(uint64_t seed, uint64_t a, uint64_t b)
{
    uint64_t x = peel_hash64(seed ^ peel_hash64(a * 0x9e3779b97f4a7c15ull ^ b));
    return (double)(x >> 11) * (1.0 / 9007199254740992.0);
}

void peel_rng_seed(PeelRng *rng, uint64_t seed)
{
    uint64_t x = seed;
    for (int i = 0; i < 4; i++) {
        x = peel_hash64(x);
        rng->s[i] = x;
    }
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t peel_rng_next(PeelRng *rng)
{
    uint64_t *s = rng->s;
    uint64_t result = rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double peel_rng_unit(PeelRng *rng)
{
    return (double)(peel_rng_next(rng) >> 11) * (1.0 / 9007199254740992.0);
}

double peel_rng_uniform(PeelRng *rng, double a, double b)
{
    return a + (b - a) * peel_rng_unit(rng);
}
