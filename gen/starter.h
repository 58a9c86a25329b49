/* zap new: a folder for a scene of one's own; where zap's files are. */
#ifndef ZAP_STARTER_H
#define ZAP_STARTER_H

#include <stddef.h>

/* The folder of zap.inc, zap.mk and the starter (PREFIX/share/zap beside
 * an installed PREFIX/bin/zap, templates/ beside the repository's
 * build/zap) into buf; an exit status. */
int starter_library(char *buf, size_t n);

/* Write NAME.zap, NAME.pov, NAME.ini and a Makefile into dir (made if
 * missing), none if any is there already; an exit status. */
int starter_new(const char *name, const char *dir);

#endif
