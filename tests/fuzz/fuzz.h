/*
** What the fuzz targets share: the input as a C string, and a writer run
** into memory whose output must hold no "nan" or "inf", numbers POV-Ray
** cannot parse; finding one aborts, which libFuzzer reports as a crash.
*/
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char *
fuzz_text(const uint8_t *data, size_t size)
{
	char *text = malloc(size + 1);

	if (text) {
		memcpy(text, data, size);
		text[size] = '\0';
	}
	return text;
}

/* a word "nan" or "inf" standing alone, as printf writes them */
static int
fuzz_bad_number(const char *s, size_t n)
{
	size_t i;

	for (i = 0; i + 3 <= n; i++)
		if ((!strncmp(s + i, "nan", 3) || !strncmp(s + i, "inf", 3)) &&
		    (i == 0 || !(isalnum((unsigned char)s[i - 1]) || s[i - 1] == '_')) &&
		    (i + 3 == n || !(isalnum((unsigned char)s[i + 3]) || s[i + 3] == '_')))
			return 1;
	return 0;
}

#define FUZZ_WRITE(call) do { \
	char *buf_ = NULL; \
	size_t len_ = 0; \
	FILE *f = open_memstream(&buf_, &len_); \
	if (f) { \
		call; \
		fclose(f); \
		if (fuzz_bad_number(buf_, len_)) { \
			fprintf(stderr, "fuzz: a nan or inf in the output of %s\n", #call); \
			abort(); \
		} \
		free(buf_); \
	} \
} while (0)
