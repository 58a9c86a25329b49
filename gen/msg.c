/* Messages and reading; see msg.h. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "exit.h"
#include "msg.h"

static void
vwarnf(const char *fmt, va_list ap)
{
	int saved = errno;

	fputs("zap: ", stderr);
	vfprintf(stderr, fmt, ap);
	if (fmt[0] && fmt[strlen(fmt) - 1] == ':')
		fprintf(stderr, " %s", strerror(saved));
	fputc('\n', stderr);
}

void
warnf(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vwarnf(fmt, ap);
	va_end(ap);
}

void
vlocf(const char *file, int line, int col, const char *fmt, va_list ap)
{
	if (line > 0)
		fprintf(stderr, "zap: %s:%d:%d: ", file, line, col);
	else
		fprintf(stderr, "zap: %s: ", file);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
}

void
locf(const char *file, int line, int col, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vlocf(file, line, col, fmt, ap);
	va_end(ap);
}

/* The line and column of byte off of buf, as the lexer counts them. */
static void
at_offset(const char *buf, size_t off, int *line, int *col)
{
	size_t i;

	*line = *col = 1;
	for (i = 0; i < off; i++) {
		if (buf[i] == '\n') {
			++*line;
			*col = 1;
		} else {
			++*col;
		}
	}
}

int
path_beside(char *out, size_t n, const char *file, const char *name)
{
	const char *slash = strrchr(file, '/');

	if (name[0] != '/' && slash)
		return snprintf(out, n, "%.*s/%s", (int)(slash - file), file, name);
	return snprintf(out, n, "%s", name);
}

int
read_text(const char *path, size_t max, char **text)
{
	FILE *f = fopen(path, "rb");
	char *buf;
	size_t n;
	int line, col;

	if (!f) {
		warnf("cannot open %s:", path);
		return ZAP_EIO;
	}
	buf = malloc(max + 1);
	if (!buf) {
		fclose(f);
		warnf("out of memory reading %s", path);
		return ZAP_EIO;
	}
	n = fread(buf, 1, max + 1, f);
	if (ferror(f)) {
		warnf("cannot read %s:", path);
		fclose(f);
		free(buf);
		return ZAP_EIO;
	}
	fclose(f);
	if (n > max) {
		at_offset(buf, max, &line, &col);
		locf(path, line, col, "expected at most %zu bytes, found more: split the file or make it smaller",
		     max);
		free(buf);
		return ZAP_EINPUT;
	}
	buf[n] = '\0';
	if (strlen(buf) != n) {
		at_offset(buf, strlen(buf), &line, &col);
		locf(path, line, col, "expected a text file, found a NUL byte (byte %zu)", strlen(buf) + 1);
		free(buf);
		return ZAP_EINPUT;
	}
	*text = buf;
	return ZAP_OK;
}

