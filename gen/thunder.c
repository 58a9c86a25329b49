/* Thunder from the bolt's own segments; see thunder.h and the README's
 * "Thunder". */
#include <math.h>
#include <sndfile.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"
#include "msg.h"
#include "thunder.h"
#include "up.h"

double
thunder_radius(double e)
{
	return sqrt(e / (PI * THUNDER_P0));
}

double
thunder_length(double e)
{
	return 0.66 * thunder_radius(e) / (0.63 * THUNDER_C);
}

int
thunder_strokes(const Spec *s, double *t, double *peak, int most)
{
	int P = anim_period(s), n = 0, k;

	for (k = 0; k < (int)s->strokes && k < most; k++) {
		double f = s->leader_frames + (double)k * P;
		if (f > s->frames)
			break;
		t[n] = (f - 1) / s->fps;
		/* the timeline's peaks: later_strokes^k (the paper's sinusoid), or
		 * later_strokes for each stroke after the first */
		peak[n++] = s->return_strokes == STROKES_SINUSOID ? pow(s->later_strokes, k) : k ? s->later_strokes : 1;
	}
	return n;
}

/* The N-wave of length T from 1 down to -1, as the air smooths it over w
 * seconds (its mean over the w before t), at t after its arrival: the
 * difference of its integral t - t^2 / T over [t - w, t], divided by w. */
static double
nwave(double t, double T, double w)
{
	double a, b;

	if (w < 1e-3 * T)
		return t >= 0 && t < T ? 1 - 2 * t / T : 0;
	a = fmin(fmax(t - w, 0), T), b = fmin(fmax(t, 0), T);
	return (b - b * b / T - (a - a * a / T)) / w;
}

/* One segment's wave from stroke time t0: pieces short enough that the
 * spread of their arrivals resolves the wave (smoothed), each sounding
 * from its point nearest the listener with the pressure of its length
 * over THUNDER_LINE, so that however finely a channel is cut it sounds
 * the same: sqrt(R0 / r) within THUNDER_LINE (a line's cylindrical wave),
 * sqrt(R0 / THUNDER_LINE) THUNDER_LINE / r beyond (a point's). */
static void
sound_segment(const Segment *g, double e, double t0, double mpu, const ThunderOptions *o, Sound *out)
{
	double R0 = thunder_radius(e), T = thunder_length(e), L = vec_len(vec_sub(g->b, g->a)) * mpu;
	double ra = vec_len(vec_sub(g->a, o->listener)) * mpu, rb = vec_len(vec_sub(g->b, o->listener)) * mpu;
	double pieces = ceil(fabs(ra - rb) / THUNDER_C / ((T + THUNDER_SMOOTH * fmin(ra, rb)) / 8));
	int n = pieces < 1 ? 1 : pieces > 4096 ? 4096 : (int)pieces, j, c;

	for (j = 0; j < n; j++) {
		/* the piece's point nearest the listener, so that the first
		 * sound is the nearest point's */
		Vec pa = vec_add(g->a, vec_scale(vec_sub(g->b, g->a), (double)j / n)), e = vec_scale(vec_sub(g->b, g->a), 1.0 / n);
		double u = vec_dot(e, e) > 0 ? fmin(fmax(vec_dot(vec_sub(o->listener, pa), e) / vec_dot(e, e), 0), 1) : 0;
		Vec p = vec_add(pa, vec_scale(e, u)), d = vec_sub(p, o->listener);
		double r = fmax(vec_len(d) * mpu, R0), w = THUNDER_SMOOTH * r, t = t0 + r / THUNDER_C;
		double amp = (r <= THUNDER_LINE ? sqrt(R0 / r) : sqrt(R0 / THUNDER_LINE) * THUNDER_LINE / r) * L /
		             THUNDER_LINE / n;
		double gain[2] = {1, 1};
		long i0 = (long)ceil(t * o->rate), i1 = (long)ceil((t + T + w) * o->rate), i;

		if (out->channels == 2) {
			double pan = vec_len(d) > 0 ? vec_dot(d, o->right) / vec_len(d) : 0;
			gain[0] = sqrt((1 - pan) / 2), gain[1] = sqrt((1 + pan) / 2);
		}
		for (i = i0; i < i1 && i < out->n; i++) {
			double v = amp * nwave((double)i / o->rate - t, T, w);
			for (c = 0; c < out->channels; c++)
				out->s[i * out->channels + c] += (float)(v * gain[c]);
		}
	}
}

/* The strokes of s up to its frame upto: their count, times and peaks. */
static int
strokes_upto(const Spec *s, int upto, double *t, double *peak)
{
	int ns = thunder_strokes(s, t, peak, 100);

	while (ns > 0 && (int)floor(t[ns - 1] * s->fps + 1.5) > upto)
		ns--;
	return ns;
}

/* The seconds from 0 until b's last wave has passed the listener, its
 * frame 1 at t0, its strokes up to its frame upto. */
static double
span(const Bolt *b, const Spec *s, const ThunderOptions *o, double t0, int upto)
{
	double t[100], peak[100], last = 0, mpu = s->metres_per_unit;
	int ns = strokes_upto(s, upto, t, peak), i;

	if (ns == 0)   /* a flash cut before its first stroke: no sound */
		return 0;
	/* long enough for the farthest wave, smoothed, and a quarter second */
	for (i = 0; i < b->nseg; i++) {
		const Segment *g = &b->seg[i];
		double r = fmax(vec_len(vec_sub(g->a, o->listener)), vec_len(vec_sub(g->b, o->listener))) * mpu;
		double e = THUNDER_E0 * g->life;
		last = fmax(last, t0 + (ns ? t[ns - 1] : 0) + r / THUNDER_C + thunder_length(e) + THUNDER_SMOOTH * r + 0.25);
	}
	return last;
}

/* b's thunder into out, its frame 1 at t0 seconds, the strokes up to its
 * frame upto */
static void
add(const Bolt *b, const Spec *s, const ThunderOptions *o, double t0, int upto, Sound *out)
{
	double t[100], peak[100];
	int ns = strokes_upto(s, upto, t, peak), k, i;

	for (k = 0; k < ns; k++) {
		int f = (int)floor(t[k] * s->fps + 1.5);
		for (i = 0; i < b->nseg; i++) {
			const Segment *g = &b->seg[i];
			double I = g->level == 0 ? peak[k] : k == 0 ? 1 : 0;
			if (I > 0 && anim_reached(b, s, i, f))
				sound_segment(g, THUNDER_E0 * g->life * I, t0 + t[k], s->metres_per_unit, o, out);
		}
	}
}

int
thunder_silence(const ThunderOptions *o, double seconds, Sound *out)
{
	memset(out, 0, sizeof *out);
	if (!(seconds <= THUNDER_LONGEST))
		return -2;
	out->channels = vec_len(o->right) > 0 ? 2 : 1;
	out->n = (long)ceil(seconds * o->rate);
	out->s = calloc((size_t)out->n * (size_t)out->channels, sizeof *out->s);
	return out->s ? 0 : -1;
}

/* Whether the listener stands within a segment's relaxation radius,
 * inside the channel's shock, where the N-wave is not yet formed. */
static int
inside(const Bolt *b, const Spec *s, const ThunderOptions *o)
{
	int i;

	for (i = 0; i < b->nseg; i++) {
		double R0 = thunder_radius(THUNDER_E0 * b->seg[i].life) / s->metres_per_unit;
		if (vec_seg_dist2(o->listener, b->seg[i].a, b->seg[i].b) < R0 * R0)
			return 1;
	}
	return 0;
}

int
thunder_render(const Bolt *b, const Spec *s, const ThunderOptions *o, Sound *out, double *seconds)
{
	int rc;

	memset(out, 0, sizeof *out);
	if (inside(b, s, o))
		return THUNDER_INSIDE;
	*seconds = fmax(s->frames / s->fps, span(b, s, o, 0, (int)s->frames));
	if ((rc = thunder_silence(o, *seconds, out)) < 0)
		return rc;
	add(b, s, o, 0, (int)s->frames, out);
	return 0;
}

/* Flash k's whole bolt, turned to the scene's up, and its spec. */
static int
flash(const Storm *st, int k, Spec *s, Bolt *b)
{
	int rc = storm_flash_spec(st, k, s);

	if (rc != ZAP_OK)
		return rc;
	if (!(s->metres_per_unit > 0)) {
		spec_free(s);
		return THUNDER_UNSCALED;
	}
	rc = bolt_grow(b, s);
	spec_free(s);   /* the terrain: the bolt stands on it now */
	if (rc == ZAP_OK)
		up_turn_bolt(b, s);
	return rc;
}

int
thunder_storm(const Storm *st, const ThunderOptions *o, Sound *out, double *seconds)
{
	double last = st->frames / st->fps;
	int k, rc, pass;

	/* twice over the flashes, each grown again: first how long, then the
	 * sound, so that one flash's bolt is held at a time */
	memset(out, 0, sizeof *out);
	for (pass = 0; pass < 2; pass++) {
		if (pass == 1 && (rc = thunder_silence(o, *seconds = last, out)) < 0)
			return rc;
		for (k = 0; k < st->nflash; k++) {
			const Flash *fl = &st->flash[k];
			double t0 = (fl->start - 1) / st->fps;
			Spec s;
			Bolt b;
			if ((rc = flash(st, k, &s, &b)) != ZAP_OK) {
				free(out->s);
				out->s = NULL;
				return rc;
			}
			if (pass == 0 && span(&b, &s, o, t0, st->frames - fl->start + 1) > 0 && inside(&b, &s, o)) {
				bolt_free(&b);
				return THUNDER_INSIDE;
			}
			if (pass == 0)
				last = fmax(last, span(&b, &s, o, t0, st->frames - fl->start + 1));
			else
				add(&b, &s, o, t0, st->frames - fl->start + 1, out);
			bolt_free(&b);
		}
		*seconds = last;
		if (!(last <= THUNDER_LONGEST))
			return -2;
	}
	return 0;
}

/* libsndfile writes into memory (it seeks back to finish the header), so
 * that the file is written whole through zap's own output. */
typedef struct {
	unsigned char *p;
	sf_count_t n, cap, at;
	int full;          /* a write found no memory */
} Mem;

static sf_count_t mem_len(void *u) { return ((Mem *)u)->n; }
static sf_count_t mem_tell(void *u) { return ((Mem *)u)->at; }

static sf_count_t
mem_seek(sf_count_t off, int whence, void *u)
{
	Mem *m = u;

	off = whence == SEEK_SET ? off : whence == SEEK_CUR ? m->at + off : m->n + off;
	if (off < 0)
		return -1;
	return m->at = off;
}

static sf_count_t
mem_read(void *p, sf_count_t n, void *u)
{
	Mem *m = u;

	n = m->at >= m->n ? 0 : m->at + n > m->n ? m->n - m->at : n;
	if (n > 0)
		memcpy(p, m->p + m->at, (size_t)n);
	m->at += n;
	return n;
}

static sf_count_t
mem_write(const void *p, sf_count_t n, void *u)
{
	Mem *m = u;

	if (m->at + n > m->cap) {
		sf_count_t cap = 2 * (m->at + n);
		unsigned char *q = realloc(m->p, (size_t)cap);
		if (!q) {
			m->full = 1;
			return 0;
		}
		m->p = q, m->cap = cap;
	}
	if (m->at > m->n)   /* a seek past the end: zeros between */
		memset(m->p + m->n, 0, (size_t)(m->at - m->n));
	memcpy(m->p + m->at, p, (size_t)n);
	m->at += n;
	m->n = m->at > m->n ? m->at : m->n;
	return n;
}

int
thunder_write_wav(FILE *f, const Sound *out, double rate, double peak)
{
	SF_VIRTUAL_IO io = {mem_len, mem_seek, mem_read, mem_write, mem_tell};
	SF_INFO info = {0};
	Mem m = {0};
	SNDFILE *sf;
	double top = 0;
	long i, n = out->n * out->channels;
	int ok;

	for (i = 0; i < n; i++)
		top = fmax(top, fabs(out->s[i]));
	for (i = 0; i < n && top > 0; i++)
		out->s[i] = (float)(out->s[i] * peak / top);
	info.samplerate = (int)rate;
	info.channels = out->channels;
	info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
	if (!(sf = sf_open_virtual(&io, SFM_WRITE, &info, &m))) {
		warnf("cannot make the WAV: %s", sf_strerror(NULL));
		free(m.p);
		return -1;
	}
	sf_command(sf, SFC_SET_CLIPPING, NULL, SF_TRUE);
	ok = sf_writef_float(sf, out->s, out->n) == out->n;
	if (!ok)
		warnf("cannot make the WAV: %s", m.full ? "out of memory" : sf_strerror(sf));
	ok &= sf_close(sf) == 0;
	/* what reaches f is zap's own output's to report */
	if (ok)
		fwrite(m.p, 1, (size_t)m.n, f);
	free(m.p);
	return ok ? 0 : -1;
}
