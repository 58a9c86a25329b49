/*
** Random streams: PCG32 (O'Neill 2014, pcg-random.org, "pcg32_random_r"),
** one independent sequence per stream id, so one part of the bolt can change
** without shifting the numbers another part draws.
*/
#ifndef ZAP_RNG_H
#define ZAP_RNG_H

#include <stdint.h>

typedef struct {
	uint64_t state;
	uint64_t inc;
} Rng;

void rng_init(Rng *r, uint64_t seed, uint64_t stream);
uint32_t rng_u32(Rng *r);
double rng_uniform(Rng *r);                  /* [0, 1), 53 bits */
double rng_range(Rng *r, double lo, double hi); /* [lo, hi) */
long rng_int(Rng *r, long lo, long hi);      /* lo..hi inclusive */
double rng_normal(Rng *r, double mean, double sd);
int rng_sign(Rng *r);                        /* -1 or +1 */

#endif
