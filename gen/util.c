/* Messages and atomic output; see util.h. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "spec.h"
#include "util.h"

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

int
read_text(const char *path, size_t max, char **text)
{
	FILE *f = fopen(path, "rb");
	char *buf;
	size_t n;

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
		locf(path, 0, 0, "expected at most %zu bytes, found more", max);
		free(buf);
		return ZAP_EINPUT;
	}
	buf[n] = '\0';
	if (strlen(buf) != n) {
		locf(path, 0, 0, "expected a text file, found a NUL byte at offset %zu", strlen(buf));
		free(buf);
		return ZAP_EINPUT;
	}
	*text = buf;
	return ZAP_OK;
}

static void
chmod_like_umask(const char *path)
{
	mode_t mask = umask(0);

	umask(mask);
	chmod(path, 0666 & ~mask);
}

int
out_open(Out *o, const char *path)
{
	int fd;

	memset(o, 0, sizeof *o);
	if (!strcmp(path, "-")) {
		o->f = stdout;
		return ZAP_OK;
	}
	o->path = strdup(path);
	o->tmp = malloc(strlen(path) + 16);
	if (!o->path || !o->tmp) {
		warnf("out of memory");
		out_abandon(o);
		return ZAP_EIO;
	}
	sprintf(o->tmp, "%s.tmp.XXXXXX", path);
	fd = mkstemp(o->tmp);
	if (fd < 0) {
		warnf("cannot create %s:", o->tmp);
		free(o->tmp);
		o->tmp = NULL;
		out_abandon(o);
		return ZAP_EIO;
	}
	o->f = fdopen(fd, "w");
	if (!o->f) {
		warnf("cannot open %s:", o->tmp);
		close(fd);
		out_abandon(o);
		return ZAP_EIO;
	}
	return ZAP_OK;
}

int
out_close(Out *o)
{
	int bad;

	if (o->f == stdout) {
		if (fflush(stdout) != 0 || ferror(stdout)) {
			warnf("cannot write standard output:");
			return ZAP_EIO;
		}
		return ZAP_OK;
	}
	bad = ferror(o->f);
	if (fclose(o->f) != 0)
		bad = 1;
	o->f = NULL;
	if (bad) {
		warnf("cannot write %s:", o->tmp);
		out_abandon(o);
		return ZAP_EIO;
	}
	/* mkstemp makes the file 0600; an include is ordinary output */
	chmod_like_umask(o->tmp);
	if (rename(o->tmp, o->path) != 0) {
		warnf("cannot rename %s to %s:", o->tmp, o->path);
		out_abandon(o);
		return ZAP_EIO;
	}
	free(o->tmp);
	free(o->path);
	o->tmp = o->path = NULL;
	return ZAP_OK;
}

void
out_abandon(Out *o)
{
	if (o->f && o->f != stdout)
		fclose(o->f);
	if (o->tmp)
		remove(o->tmp);
	free(o->tmp);
	free(o->path);
	memset(o, 0, sizeof *o);
}
