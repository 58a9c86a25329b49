/* Messages, atomic output and its numbers; see util.h. */
#define _GNU_SOURCE  /* fopencookie, madvise */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio_ext.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "exit.h"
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

/* A writer thread: stdio hands it each full buffer, which it writes to fd
 * while zap fills the next. The kernel's copy into the page cache was a
 * third of the time of writing a million-segment include (perf). */
#define OUT_BUF (1 << 20)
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
	/* a million-segment include is 460 MB in some 20 million writes,
	 * all from zap's own thread: stdio need not lock for each */
	__fsetlocking(o->f, FSETLOCKING_BYCALLER);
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

/* Powers of ten that doubles hold exactly. */
static const double p10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* v times 10^k with one rounding where 10^k is exact. */
static double
scale10(double v, int k)
{
	while (k > 22)
		v *= 1e22, k -= 22;
	while (k < -22)
		v /= 1e22, k += 22;
	return k >= 0 ? v * p10[k] : v / p10[-k];
}

/* "00" to "99" */
static const char pairs[] =
	"00010203040506070809101112131415161718192021222324252627282930313233343536373839"
	"40414243444546474849505152535455565758596061626364656667686970717273747576777879"
	"8081828384858687888990919293949596979899";

/* the 5 digits of n < 100000 into d[0..4] */
static void
digits5(char *d, unsigned n)
{
	d[0] = (char)('0' + n / 10000);
	n %= 10000;
	memcpy(d + 1, pairs + 2 * (n / 100), 2);
	memcpy(d + 3, pairs + 2 * (n % 100), 2);
}

char *
fmt_g(char *p, double v)
{
	char d[12];
	double x;
	long long m;
	int e, nd, i;

	if (!isfinite(v))
		return p + sprintf(p, "%.10g", v);
	if (signbit(v))
		*p++ = '-', v = -v;
	if (v == 0) {
		*p++ = '0';
		*p = 0;
		return p;
	}
	/* m: the 10 significant digits, v = m 10^(e - 9); e starts from the
	 * binary exponent (2^(k-1) <= v < 2^k), at most one too low, which
	 * the loop mends */
	frexp(v, &e);
	e = (int)floor((e - 1) * 0.30102999566398120);
	for (;;) {
		x = nearbyint(scale10(v, 9 - e));
		if (x >= 1e10)
			e++;
		else if (x < 1e9)
			e--;
		else
			break;
	}
	m = (long long)x;
	digits5(d, (unsigned)(m / 100000));
	digits5(d + 5, (unsigned)(m % 100000));
	for (nd = 10; nd > 1 && d[nd - 1] == '0'; nd--)
		;
	if (e < -4 || e >= 10) {
		*p++ = d[0];
		if (nd > 1)
			*p++ = '.';
		for (i = 1; i < nd; i++)
			*p++ = d[i];
		p += sprintf(p, "e%c%02d", e < 0 ? '-' : '+', e < 0 ? -e : e);
		return p;
	}
	if (e < 0) {
		*p++ = '0', *p++ = '.';
		for (i = -1; i > e; i--)
			*p++ = '0';
		for (i = 0; i < nd; i++)
			*p++ = d[i];
	} else {
		for (i = 0; i <= e; i++)
			*p++ = i < nd ? d[i] : '0';
		if (nd > e + 1)
			*p++ = '.';
		for (; i < nd; i++)
			*p++ = d[i];
	}
	*p = 0;
	return p;
}

char *
fmt_d(char *p, int n)
{
	unsigned u = n < 0 ? 0u - (unsigned)n : (unsigned)n, v;
	char *end;

	if (n < 0)
		*p++ = '-';
	for (end = p + 1, v = u; v >= 10; v /= 10)
		end++;
	/* backwards from the end, two digits at a time as fmt_g makes them:
	 * no memcpy of a length known only here */
	for (p = end; u >= 100; u /= 100)
		p -= 2, memcpy(p, pairs + 2 * (u % 100), 2);
	if (u >= 10)
		memcpy(p - 2, pairs + 2 * u, 2);
	else
		p[-1] = (char)('0' + u);
	return end;
}

char *
fmt_elem(char *p, const char *P, const char *name, int k)
{
	size_t np = strlen(P), nn = strlen(name);

	memcpy(p, P, np);
	p[np] = '_';
	memcpy(p + np + 1, name, nn);
	p += np + 1 + nn;
	*p++ = '[';
	p = fmt_d(p, k);
	*p++ = ']';
	return p;
}

char *
fmt_vec(char *buf, Vec v)
{
	char *p = buf;

	*p++ = '<';
	p = fmt_g(p, v.x);
	*p++ = ',';
	p = fmt_g(p, v.y);
	*p++ = ',';
	p = fmt_g(p, v.z);
	*p++ = '>';
	*p = 0;
	return p;
}

/* Where some coordinate is off by more than 1e-6 of the other, far more
 * than the 10 digits' 1e-9, they print apart without printing. */
int
vec_prints_alike(Vec a, Vec b)
{
	char ta[64], tb[64];

	if (fabs(a.x - b.x) > 1e-6 * fmax(fabs(a.x), fabs(b.x)) || fabs(a.y - b.y) > 1e-6 * fmax(fabs(a.y), fabs(b.y)) ||
	    fabs(a.z - b.z) > 1e-6 * fmax(fabs(a.z), fabs(b.z)))
		return 0;
	fmt_vec(ta, a);
	fmt_vec(tb, b);
	return strcmp(ta, tb) == 0;
}

/* zprintf's formats are short: their literal text fits in the room its
 * buffer keeps past the bound, which it checks at conversions only, not
 * at every character. */
#define ZP_FMT 512

void
zprintf(FILE *f, const char *fmt, ...)
{
	char buf[4096], *p = buf, *const lim = buf + sizeof buf - ZP_FMT - 64;
	const char *s;
	size_t n;
	va_list ap;
	int c;

	if (strlen(fmt) >= ZP_FMT)
		abort();
	va_start(ap, fmt);
	for (;;) {
		while ((c = *fmt++) != '%') {
			if (c == 0)
				goto done;
			*p++ = (char)c;
		}
		if (p > lim) {
			fwrite(buf, 1, (size_t)(p - buf), f);
			p = buf;
		}
		switch (*fmt++) {
		case 'g':
			p = fmt_g(p, va_arg(ap, double));
			break;
		case 'd':
			p = fmt_d(p, va_arg(ap, int));
			break;
		case 'c':
			*p++ = (char)va_arg(ap, int);
			break;
		case 's':
			/* byte by byte: the strings are short names, where strlen
			 * and memcpy cost more in calls than in copying */
			s = va_arg(ap, const char *);
			for (n = 0; s[n] && n < 64; n++)
				p[n] = s[n];
			if (s[n]) {
				fwrite(buf, 1, (size_t)(p - buf), f);
				fputs(s, f);
				p = buf;
			} else {
				p += n;
			}
			break;
		case '%':
			*p++ = '%';
			break;
		default:
			abort();
		}
	}
done:
	fwrite(buf, 1, (size_t)(p - buf), f);
	va_end(ap);
}
