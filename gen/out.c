/* Output that appears whole or not at all; see out.h. glibc's stdio gets
 * a writer thread (fopencookie) and no locking; elsewhere, or built with
 * -DZAP_PORTABLE (make test's -O0 build), plain stdio writes the same
 * bytes. */
#define _GNU_SOURCE  /* fopencookie, madvise */
#include <errno.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#if defined(__GLIBC__) && !defined(ZAP_PORTABLE)
#define ZAP_WRITER 1
#include <pthread.h>
#include <stdio_ext.h>
#endif

#include "exit.h"
#include "msg.h"
#include "out.h"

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

#define OUT_BUF (1 << 20)

#if ZAP_WRITER
/* A writer thread: stdio hands it each full buffer, which it writes to fd
 * while zap fills the next, so that the kernel's copy into the page cache
 * overlaps the formatting. */
typedef struct {
	int fd, err, full, stop;
	size_t n;
	char *buf;
	pthread_t th;
	pthread_mutex_t mu;
	pthread_cond_t cv;
} Writer;

/* 0, or the errno of a failed write */
static int
write_all(int fd, const char *p, size_t n)
{
	while (n > 0) {
		ssize_t k = write(fd, p, n);
		if (k > 0)
			p += k, n -= (size_t)k;
		else if (k == 0 || errno != EINTR)
			return k == 0 ? EIO : errno;
	}
	return 0;
}

static void *
writer_run(void *arg)
{
	Writer *w = arg;

	pthread_mutex_lock(&w->mu);
	for (;;) {
		int err;
		while (!w->full && !w->stop)
			pthread_cond_wait(&w->cv, &w->mu);
		if (!w->full)
			break;
		pthread_mutex_unlock(&w->mu);
		err = write_all(w->fd, w->buf, w->n);
		pthread_mutex_lock(&w->mu);
		if (err && !w->err)
			w->err = err;
		w->full = 0;
		pthread_cond_signal(&w->cv);
	}
	pthread_mutex_unlock(&w->mu);
	return NULL;
}

/* stdio's write: wait until the writer has written the last buffer, hand
 * it this one; a failed write is reported at the next. */
static ssize_t
writer_write(void *cookie, const char *data, size_t size)
{
	Writer *w = cookie;
	size_t done = 0;

	pthread_mutex_lock(&w->mu);
	while (done < size) {
		size_t n = size - done < OUT_BUF ? size - done : OUT_BUF;
		while (w->full)
			pthread_cond_wait(&w->cv, &w->mu);
		if (w->err)
			break;
		memcpy(w->buf, data + done, n);
		w->n = n, w->full = 1, done += n;
		pthread_cond_signal(&w->cv);
	}
	if (w->err) {
		errno = w->err;
		pthread_mutex_unlock(&w->mu);
		return -1;
	}
	pthread_mutex_unlock(&w->mu);
	return (ssize_t)size;
}

static void
writer_free(Writer *w)
{
	pthread_mutex_destroy(&w->mu);
	pthread_cond_destroy(&w->cv);
	free(w->buf);
	free(w);
}

/* The last write done, the thread gone; the first write error, or 0 */
static int
writer_stop(Writer *w)
{
	int err;

	pthread_mutex_lock(&w->mu);
	while (w->full)
		pthread_cond_wait(&w->cv, &w->mu);
	w->stop = 1;
	pthread_cond_signal(&w->cv);
	pthread_mutex_unlock(&w->mu);
	pthread_join(w->th, NULL);
	err = w->err;
	writer_free(w);
	return err;
}

/* fclose's: the writer stopped, fd closed */
static int
writer_close(void *cookie)
{
	int fd = ((Writer *)cookie)->fd, err = writer_stop(cookie);

	if (close(fd) != 0 && !err)
		err = errno;
	errno = err;
	return err ? -1 : 0;
}

/* fd as a stream written by a writer thread; NULL (fd still open) where
 * one cannot be had */
static FILE *
writer_open(int fd)
{
	static const cookie_io_functions_t io = {NULL, writer_write, NULL, writer_close};
	Writer *w = calloc(1, sizeof *w);
	sigset_t all, old;
	FILE *f;
	int ok;

	if (!w || !(w->buf = malloc(OUT_BUF))) {
		free(w);
		return NULL;
	}
	w->fd = fd;
	pthread_mutex_init(&w->mu, NULL);
	pthread_cond_init(&w->cv, NULL);
	/* the thread starts with every signal blocked: zap's own takes them,
	 * and removes the temporary */
	sigfillset(&all);
	pthread_sigmask(SIG_BLOCK, &all, &old);
	ok = pthread_create(&w->th, NULL, writer_run, w) == 0;
	pthread_sigmask(SIG_SETMASK, &old, NULL);
	if (!ok) {
		writer_free(w);
		return NULL;
	}
	f = fopencookie(w, "w", io);
	if (!f)
		writer_stop(w);
	return f;
}
#else
static FILE *
writer_open(int fd)
{
	(void)fd;
	return NULL;
}
#endif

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
	o->f = writer_open(fd);
	if (!o->f)
		o->f = fdopen(fd, "w");
	if (!o->f) {
		warnf("cannot write %s: %s", o->tmp, strerror(errno));
		close(fd);
		out_abandon(o);
		return ZAP_EIO;
	}
#if ZAP_WRITER
	/* a large include is some 20 million writes, all from zap's own
	 * thread: stdio need not lock for each */
	__fsetlocking(o->f, FSETLOCKING_BYCALLER);
#endif
	/* glibc ignores the size unless it is given the buffer: it wrote
	 * 4 KiB at a time, a system call for each */
	o->buf = malloc(OUT_BUF);
	if (o->buf)
		setvbuf(o->f, o->buf, _IOFBF, OUT_BUF);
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
	free(o->buf);
	o->tmp = o->path = o->buf = NULL;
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
	free(o->buf);
	memset(o, 0, sizeof *o);
}

void
mem_huge(void *p, size_t n)
{
#ifdef MADV_HUGEPAGE
	const uintptr_t huge = (uintptr_t)2 << 20;
	uintptr_t a = ((uintptr_t)p + huge - 1) & ~(huge - 1), z = ((uintptr_t)p + n) & ~(huge - 1);

	/* a hint: where it fails, the pages are small */
	if (z > a)
		(void)madvise((void *)a, z - a, MADV_HUGEPAGE);
#else
	(void)p, (void)n;
#endif
}

