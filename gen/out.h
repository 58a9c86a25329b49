/*
** Output that appears whole or not at all: written under a temporary name
** beside the file, then renamed; and a huge-page hint for large arrays.
*/
#ifndef ZAP_OUT_H
#define ZAP_OUT_H

#include <stddef.h>
#include <stdio.h>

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

#endif
