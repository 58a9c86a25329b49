/* PCG32 random streams; see rng.h. */
#include <math.h>

#include "rng.h"

void
rng_init(Rng *r, uint64_t seed, uint64_t stream)
{
	r->state = 0;
	r->inc = (stream << 1) | 1;
	rng_u32(r);
	r->state += seed;
	rng_u32(r);
}

uint32_t
rng_u32(Rng *r)
{
	uint64_t old = r->state;
	uint32_t xorshifted, rot;

	r->state = old * 6364136223846793005ULL + r->inc;
	xorshifted = (uint32_t)(((old >> 18) ^ old) >> 27);
	rot = (uint32_t)(old >> 59);
	return (xorshifted >> rot) | (xorshifted << ((32 - rot) & 31));
}

double
rng_uniform(Rng *r)
{
	uint64_t hi = rng_u32(r) >> 5, lo = rng_u32(r) >> 6;

	return (double)(hi * 67108864 + lo) / 9007199254740992.0;
}

double
rng_range(Rng *r, double lo, double hi)
{
	return lo + (hi - lo) * rng_uniform(r);
}

/* Rejection as in OpenBSD arc4random_uniform: every value equally likely. */
long
rng_int(Rng *r, long lo, long hi)
{
	uint32_t span = (uint32_t)(hi - lo) + 1, x, limit;

	if (span == 0)
		return lo + (long)rng_u32(r);
	limit = -span % span;
	do
		x = rng_u32(r);
	while (x < limit);
	return lo + (long)(x % span);
}

/* Box-Muller; one value per call keeps the stream's use easy to follow. */
double
rng_normal(Rng *r, double mean, double sd)
{
	double u = 1.0 - rng_uniform(r), v = rng_uniform(r);

	return mean + sd * sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

int
rng_sign(Rng *r)
{
	return (rng_u32(r) >> 31) ? 1 : -1;
}
