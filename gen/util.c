/* Messages and atomic output; see util.h. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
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

static void
chmod_like_umask(const char *path)
{
	mode_t mask = umask(0);

	umask(mask);
	chmod(path, 0666 & ~mask);
}

/* The temporary being written, removed if zap is interrupted or killed by
 * SIGTERM or SIGHUP, so that nothing half written is left behind. */
static char *volatile pending_tmp;

static void
on_signal(int sig)
{
	if (pending_tmp)
		unlink(pending_tmp);
	signal(sig, SIG_DFL);
	raise(sig);
}

static void
watch_signals(void)
{
	static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
	struct sigaction sa;
	size_t i;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
		struct sigaction old;
		/* a signal the caller ignores (nohup, a background job) stays ignored */
		if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
			sigaction(sigs[i], &sa, NULL);
	}
}

/* A regular file (or a new name) is written to a temporary beside it and
 * renamed over it only when complete; a device or pipe, such as /dev/null,
 * is written in place, since renaming would replace the device itself. */
int
out_open(Out *o, const char *path)
{
	struct stat st;
	int fd, exists;

	memset(o, 0, sizeof *o);
	if (!strcmp(path, "-")) {
		o->f = stdout;
		return ZAP_OK;
	}
	exists = stat(path, &st) == 0;
	if (exists && S_ISDIR(st.st_mode)) {
		warnf("cannot write %s: it is a directory; give a file name after -o", path);
		return ZAP_EIO;
	}
	o->path = strdup(path);
	if (!o->path) {
		warnf("out of memory");
		return ZAP_EIO;
	}
	if (exists && !S_ISREG(st.st_mode)) {
		o->f = fopen(path, "w");
		if (!o->f) {
			warnf("cannot write %s: %s", path, strerror(errno));
			out_abandon(o);
			return ZAP_EIO;
		}
		return ZAP_OK;
	}
	o->tmp = malloc(strlen(path) + 16);
	if (!o->tmp) {
		warnf("out of memory");
		out_abandon(o);
		return ZAP_EIO;
	}
	sprintf(o->tmp, "%s.tmp.XXXXXX", path);
	fd = mkstemp(o->tmp);
	if (fd < 0) {
		warnf("cannot write %s: cannot create %s: %s; check that the directory exists and is writable",
		      path, o->tmp, strerror(errno));
		free(o->tmp);
		o->tmp = NULL;
		out_abandon(o);
		return ZAP_EIO;
	}
	watch_signals();
	pending_tmp = o->tmp;
	o->f = fdopen(fd, "w");
	if (!o->f) {
		warnf("cannot write %s: %s", o->tmp, strerror(errno));
		close(fd);
		out_abandon(o);
		return ZAP_EIO;
	}
	return ZAP_OK;
}

int
out_close(Out *o)
{
	int bad, err;

	if (o->f == stdout) {
		if (fflush(stdout) != 0 || ferror(stdout)) {
			warnf("cannot write standard output:");
			return ZAP_EIO;
		}
		return ZAP_OK;
	}
	errno = 0;
	bad = ferror(o->f);
	err = errno;
	if (fclose(o->f) != 0) {
		bad = 1;
		err = errno;
	}
	o->f = NULL;
	if (bad) {
		warnf("cannot write %s: %s%s", o->path, err ? strerror(err) : "write error",
		      o->tmp ? "; the file is left as it was" : "");
		out_abandon(o);
		return ZAP_EIO;
	}
	if (o->tmp) {
		/* mkstemp makes the file 0600; an include is ordinary output */
		chmod_like_umask(o->tmp);
		if (rename(o->tmp, o->path) != 0) {
			warnf("cannot write %s: cannot rename %s to it: %s", o->path, o->tmp, strerror(errno));
			out_abandon(o);
			return ZAP_EIO;
		}
	}
	pending_tmp = NULL;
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
	pending_tmp = NULL;
	free(o->tmp);
	free(o->path);
	memset(o, 0, sizeof *o);
}
