/* The generated files' numbers and text; see fmt.h. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "fmt.h"

/* Powers of ten that doubles hold exactly. */
static const double p10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* v times 10^k with one rounding where 10^k is exact. */
static double
scale10(double v, int k)
{
	while (k > 22)
		v *= 1e22, k -= 22;
	while (k < -22)
		v /= 1e22, k += 22;
	return k >= 0 ? v * p10[k] : v / p10[-k];
}

/* "00" to "99" */
static const char pairs[] =
	"00010203040506070809101112131415161718192021222324252627282930313233343536373839"
	"40414243444546474849505152535455565758596061626364656667686970717273747576777879"
	"8081828384858687888990919293949596979899";

/* the 5 digits of n < 100000 into d[0..4] */
static void
digits5(char *d, unsigned n)
{
	d[0] = (char)('0' + n / 10000);
	n %= 10000;
	memcpy(d + 1, pairs + 2 * (n / 100), 2);
	memcpy(d + 3, pairs + 2 * (n % 100), 2);
}

char *
fmt_g(char *p, double v)
{
	char d[12];
	double x;
	long long m;
	int e, nd, i;

	if (!isfinite(v))
		return p + sprintf(p, "%.10g", v);
	if (signbit(v))
		*p++ = '-', v = -v;
	if (v == 0) {
		*p++ = '0';
		*p = 0;
		return p;
	}
	/* m: the 10 significant digits, v = m 10^(e - 9); e starts from the
	 * binary exponent (2^(k-1) <= v < 2^k), at most one too low, which
	 * the loop mends */
	frexp(v, &e);
	e = (int)floor((e - 1) * 0.30102999566398120);
	for (;;) {
		x = nearbyint(scale10(v, 9 - e));
		if (x >= 1e10)
			e++;
		else if (x < 1e9)
			e--;
		else
			break;
	}
	m = (long long)x;
	digits5(d, (unsigned)(m / 100000));
	digits5(d + 5, (unsigned)(m % 100000));
	for (nd = 10; nd > 1 && d[nd - 1] == '0'; nd--)
		;
	if (e < -4 || e >= 10) {
		*p++ = d[0];
		if (nd > 1)
			*p++ = '.';
		for (i = 1; i < nd; i++)
			*p++ = d[i];
		p += sprintf(p, "e%c%02d", e < 0 ? '-' : '+', e < 0 ? -e : e);
		return p;
	}
	if (e < 0) {
		*p++ = '0', *p++ = '.';
		for (i = -1; i > e; i--)
			*p++ = '0';
		for (i = 0; i < nd; i++)
			*p++ = d[i];
	} else {
		for (i = 0; i <= e; i++)
			*p++ = i < nd ? d[i] : '0';
		if (nd > e + 1)
			*p++ = '.';
		for (; i < nd; i++)
			*p++ = d[i];
	}
	*p = 0;
	return p;
}

char *
fmt_d(char *p, int n)
{
	unsigned u = n < 0 ? 0u - (unsigned)n : (unsigned)n, v;
	char *end;

	if (n < 0)
		*p++ = '-';
	for (end = p + 1, v = u; v >= 10; v /= 10)
		end++;
	/* backwards from the end, two digits at a time as fmt_g makes them:
	 * no memcpy of a length known only here */
	for (p = end; u >= 100; u /= 100)
		p -= 2, memcpy(p, pairs + 2 * (u % 100), 2);
	if (u >= 10)
		memcpy(p - 2, pairs + 2 * u, 2);
	else
		p[-1] = (char)('0' + u);
	return end;
}

char *
fmt_elem(char *p, const char *P, const char *name, int k)
{
	size_t np = strlen(P), nn = strlen(name);

	memcpy(p, P, np);
	p[np] = '_';
	memcpy(p + np + 1, name, nn);
	p += np + 1 + nn;
	*p++ = '[';
	p = fmt_d(p, k);
	*p++ = ']';
	return p;
}

char *
fmt_vec(char *buf, Vec v)
{
	char *p = buf;

	*p++ = '<';
	p = fmt_g(p, v.x);
	*p++ = ',';
	p = fmt_g(p, v.y);
	*p++ = ',';
	p = fmt_g(p, v.z);
	*p++ = '>';
	*p = 0;
	return p;
}

/* Where some coordinate is off by more than 1e-6 of the other, far more
 * than the 10 digits' 1e-9, they print apart without printing. */
int
vec_prints_alike(Vec a, Vec b)
{
	char ta[64], tb[64];

	if (fabs(a.x - b.x) > 1e-6 * fmax(fabs(a.x), fabs(b.x)) || fabs(a.y - b.y) > 1e-6 * fmax(fabs(a.y), fabs(b.y)) ||
	    fabs(a.z - b.z) > 1e-6 * fmax(fabs(a.z), fabs(b.z)))
		return 0;
	fmt_vec(ta, a);
	fmt_vec(tb, b);
	return strcmp(ta, tb) == 0;
}

/* zprintf's formats are short: their literal text fits in the room its
 * buffer keeps past the bound, which it checks at conversions only, not
 * at every character. */
#define ZP_FMT 512

void
zprintf(FILE *f, const char *fmt, ...)
{
	char buf[4096], *p = buf, *const lim = buf + sizeof buf - ZP_FMT - 64;
	const char *s;
	size_t n;
	va_list ap;
	int c;

	if (strlen(fmt) >= ZP_FMT)
		abort();
	va_start(ap, fmt);
	for (;;) {
		while ((c = *fmt++) != '%') {
			if (c == 0)
				goto done;
			*p++ = (char)c;
		}
		if (p > lim) {
			fwrite(buf, 1, (size_t)(p - buf), f);
			p = buf;
		}
		switch (*fmt++) {
		case 'g':
			p = fmt_g(p, va_arg(ap, double));
			break;
		case 'd':
			p = fmt_d(p, va_arg(ap, int));
			break;
		case 'c':
			*p++ = (char)va_arg(ap, int);
			break;
		case 's':
			/* byte by byte: the strings are short names, where strlen
			 * and memcpy cost more in calls than in copying */
			s = va_arg(ap, const char *);
			for (n = 0; s[n] && n < 64; n++)
				p[n] = s[n];
			if (s[n]) {
				fwrite(buf, 1, (size_t)(p - buf), f);
				fputs(s, f);
				p = buf;
			} else {
				p += n;
			}
			break;
		case '%':
			*p++ = '%';
			break;
		default:
			abort();
		}
	}
done:
	fwrite(buf, 1, (size_t)(p - buf), f);
	va_end(ap);
}
