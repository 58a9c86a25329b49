/*
** The generated files' numbers and text: %.10g without printf's cost, and
** zprintf, the fprintf every writer of POV-Ray text uses.
*/
#ifndef ZAP_FMT_H
#define ZAP_FMT_H

#include <stdio.h>

#include "vec.h"

/* The generated files' numbers: v as printf's "%.10g" writes it, 10
 * significant digits without trailing zeros (the last digit may differ
 * where v is within a rounding error of a tie), at p; returns the end. */
char *fmt_g(char *p, double v);
/* n in decimal, as printf's %d, at p (no NUL); returns the end. */
char *fmt_d(char *p, int n);
/* "P_name[k]", element k of the include's array P_name, at p (no NUL);
 * returns the end. */
char *fmt_elem(char *p, const char *P, const char *name, int k);
/* "<x,y,z>" in fmt_g's numbers, at most 56 characters with the NUL, at
 * buf; returns the end (the NUL). */
char *fmt_vec(char *buf, Vec v);
/* Whether fmt_vec writes a and b alike: then POV-Ray reads them as one
 * point. */
int vec_prints_alike(Vec a, Vec b);
/* fprintf for the generated files, several times faster: %g is fmt_g,
 * and %s, %d, %c and %% are as printf's; a write error shows in ferror.
 * A format of 512 characters or more aborts (they are literals here).
 * The compiler checks the arguments against printf's reading of it. */
void zprintf(FILE *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#endif
