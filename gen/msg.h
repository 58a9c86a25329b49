/*
** Messages and reading: compiler-style diagnostics ("zap: file:line:col:
** ..."), whole-file reads, and names beside a file.
*/
#ifndef ZAP_MSG_H
#define ZAP_MSG_H

#include <stdarg.h>
#include <stddef.h>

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

#endif
