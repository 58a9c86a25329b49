/*
** Messages and files: compiler-style diagnostics ("zap: file:line:col: ..."),
** whole-file reads, output written under a temporary name then renamed,
** its numbers, and a huge-page hint for large arrays.
*/
#ifndef ZAP_UTIL_H
#define ZAP_UTIL_H

#include <stdarg.h>
#include <stdio.h>
#include <stddef.h>

#include "vec.h"

/* "zap: fmt"; a format ending in ':' adds the errno text. */
void warnf(const char *fmt, ...);
/* "zap: file:line:col: fmt"; line 0 leaves out line and column. */
void locf(const char *file, int line, int col, const char *fmt, ...);
void vlocf(const char *file, int line, int col, const char *fmt, va_list ap);

/* The whole file as a NUL-terminated string; a NUL byte in it, or more
 * than max bytes, is bad input. */
int read_text(const char *path, size_t max, char **text);
/* name as a path beside file: a relative name is file's folder's. Returns
 * snprintf's count, so n or more means it did not fit. */
int path_beside(char *out, size_t n, const char *file, const char *name);

/* Output that appears whole or not at all: out_open writes to a temporary
 * file beside path ("-" is standard output), out_close renames it into
 * place, out_abandon removes it. */
typedef struct {
	FILE *f;
	char *path;
	char *tmp;
	char *buf;  /* stdio's */
} Out;

int out_open(Out *o, const char *path);
int out_close(Out *o);
void out_abandon(Out *o);

/* Ask for huge pages under the n bytes at p, where the system has them:
 * growing a large array then faults a page in per 2 MiB, not per 4 KiB. */
void mem_huge(void *p, size_t n);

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
