/*
** The channel's profiles as numbers: the inverse Abel transform of eq.
** (1)'s exp(-x^n), and any profile fitted as a density map, which the
** shading writes and the reference renderer and the tests read.
*/
#ifndef ZAP_PROFILE_H
#define ZAP_PROFILE_H

#define PROFILE_TABLE 256      /* entries in a density map: POV-Ray's most */
#define PROFILE_EPS 1e-4       /* profile value at a container's edge */
#define PROFILE_TOL 1e-4       /* a density map's most error between entries, of its peak */
#define PROFILE_GRID 4096      /* a map's entries stand at multiples of 1/PROFILE_GRID */

/* A profile as a density map: n entries, at u[0] = 0 < ... < u[n-1] = 1
 * (multiples of 1/PROFILE_GRID), v[k] the profile there over its largest
 * value; linear between them to PROFILE_TOL of it (the entries are few
 * where the profile is nearly straight, which shortens POV-Ray's linear
 * search of a map), 0 at u = 1. */
typedef struct {
	int n;
	double u[PROFILE_TABLE], v[PROFILE_TABLE];
} ProfileTable;

/* How far out, in half-widths, exp(-x^n) is PROFILE_EPS. */
double profile_extent(double n);

/* The inverse Abel transform of exp(-x^n) (unit half-width): the radial
 * density whose line integrals through a straight segment give eq. (1),
 * over r = u * extent, divided by its largest value *peak. */
void profile_abel_table(double n, ProfileTable *t, double *extent, double *peak);

/* f(u, arg) over [0, 1] (its largest value at u = 0 or above) into t,
 * at most max entries; returns its largest value, by which t is divided. */
double profile_table(double (*f)(double u, const void *arg), const void *arg, ProfileTable *t, int max);

#endif
