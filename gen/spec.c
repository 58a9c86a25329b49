/* Lightning spec parser; see spec.h and the README's field table. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spec.h"
#include "util.h"

#define PI 3.14159265358979323846
#define MAX_SPEC_BYTES (16 << 20)

enum { TK_EOF, TK_IDENT, TK_NUM, TK_PUNCT, TK_BAD };

typedef struct {
	int kind;
	const char *p;       /* start in the text */
	int len;
	int line, col;
	double num;
} Token;

typedef struct {
	const char *file;
	const char *p;       /* next character */
	int line, col;
	Token tok;           /* current token */
} Lexer;

/* A value as written: up to three numbers and where each one stood. */
typedef struct {
	const char *ctor;    /* constructor name, NULL for a bare number or word */
	double v[3];
	Token num[3];        /* each number as written, for messages */
	int n;
	Token word;
} Value;

enum { T_POINT, T_VECTOR, T_COLOUR, T_NORMAL, T_UNIFORM, T_DISC, T_REAL, T_INT, T_WORD };
enum { LO_OPEN = 1, HI_OPEN = 2 };

typedef struct {
	const char *name;
	int type;
	size_t off;
	double lo, hi;
	int open;
	const char *what;    /* for --help */
} Field;

#define F(name, type, member, lo, hi, open, what) \
	{name, type, offsetof(Spec, member), lo, hi, open, what}
#define INF HUGE_VAL

static const Field fields[] = {
	/* the paper's Figure 4, in order */
	F("seed_point", T_POINT, seed_point, -INF, INF, 0, "where the leader starts"),
	F("seed", T_INT, seed, 0, 9007199254740991.0, 0, "random number generator seed"),
	F("ground", T_REAL, ground, -INF, INF, 0, "ground elevation (y)"),
	F("w", T_VECTOR, w, 0, INF, LO_OPEN, "channel half-width per r, g, b"),
	F("m", T_VECTOR, m, 0, INF, 0, "channel peak brightness per r, g, b"),
	F("n", T_VECTOR, n, 1, INF, 0, "channel contrast exponent per r, g, b"),
	F("glow_colour", T_COLOUR, glow_colour, 0, INF, 0, "glow peak g per r, g, b"),
	F("glow_width", T_REAL, glow_width, 0, INF, LO_OPEN, "glow half-width W"),
	F("twist", T_NORMAL, twist_mean, 0, PI / 2, HI_OPEN, "turn angle alpha, radians"),
	F("segment_length", T_UNIFORM, segment_length, 0, INF, LO_OPEN, "segment length"),
	F("branch_segments", T_DISC, branch_segments, 1, 100000, 0, "segments per branch"),
	F("branch_angle", T_UNIFORM, branch_angle, 0, PI, 0, "branch angle to parent, radians"),
	F("branch_width", T_UNIFORM, branch_width, 0, 1, LO_OPEN, "branch width factor c"),
	F("branch_probability", T_REAL, branch_probability, 0, 1, 0, "branch probability p0"),
	/* named extensions */
	F("target", T_POINT, target, -INF, INF, 0, "ground zero (default: below seed_point)"),
	F("branching", T_WORD, branching, 0, 1, 0, "random | controlled"),
	F("branch_growth", T_REAL, branch_growth, 0, 100, 0, "p = p0 (1 + growth t)"),
	F("max_depth", T_INT, max_depth, 0, 16, 0, "deepest branch level"),
	F("max_segments", T_INT, max_segments, 1, 10000000, 0, "limit on segments"),
	F("frames", T_INT, frames, 1, 100000, 0, "animation frames"),
	F("fps", T_REAL, fps, 0, 1000, LO_OPEN, "frames per second"),
	F("leader_frames", T_INT, leader_frames, 1, 100000, 0, "frame the leader reaches ground zero"),
	F("leader_brightness", T_REAL, leader_brightness, 0, 1, LO_OPEN, "intensity of the leader's channel"),
	F("return_strokes", T_WORD, return_strokes, 0, 1, 0, "sinusoid | strokes"),
	F("strokes", T_INT, strokes, 1, 100, 0, "return strokes (peaks of the flicker)"),
	F("stroke_interval", T_REAL, stroke_interval, 0, 10, LO_OPEN, "seconds between strokes"),
	F("slow_motion", T_REAL, slow_motion, 0, 1000, LO_OPEN, "how much slower than life"),
	F("later_strokes", T_REAL, later_strokes, 0, 1, LO_OPEN, "later strokes' peak, first = 1"),
	F("lights", T_INT, lights, 0, 10000, 0, "line lights K; 0: one per segment"),
	F("fade_distance", T_REAL, fade_distance, 0, INF, LO_OPEN, "light falloff distance (default 4 glow_width)"),
	F("light_colour", T_COLOUR, light_colour, 0, INF, 0, "light at fade_distance (default: the channel's)"),
	F("flat", T_INT, flat, 0, 1, 0, "1: grow in the plane z = seed_point.z"),
};
#define NFIELDS (int)(sizeof fields / sizeof fields[0])
#define NPAPER 14
#define F_TARGET 14

static const char *const ctor_names[] = {
	[T_POINT] = "POINT{x, y, z}", [T_VECTOR] = "VECTOR{x, y, z}",
	[T_COLOUR] = "COLOUR{r, g, b}", [T_NORMAL] = "NORMAL{mean, sd}",
	[T_UNIFORM] = "UNIFORM{lo, hi}", [T_DISC] = "DISC_UNIFORM{lo, hi}",
	[T_REAL] = "a number", [T_INT] = "an integer", [T_WORD] = "a word",
};

static const char *const branching_words[] = {"random", "controlled", NULL};
static const char *const stroke_words[] = {"sinusoid", "strokes", NULL};

static void
error_at(const Lexer *lx, int line, int col, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vlocf(lx->file, line, col, fmt, ap);
	va_end(ap);
}

/* The token as the user wrote it, quoted, for "found ..." */
static const char *
found(const Token *t)
{
	static char buf[48];

	if (t->kind == TK_EOF)
		return "end of file";
	snprintf(buf, sizeof buf, "'%.*s%s'", t->len > 32 ? 32 : t->len, t->p,
	         t->len > 32 ? "..." : "");
	return buf;
}

static int
is_ident(int c, int first)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
	       (!first && c >= '0' && c <= '9');
}

static int
is_digit(int c)
{
	return c >= '0' && c <= '9';
}

static void
advance(Lexer *lx, int n)
{
	while (n-- > 0) {
		if (*lx->p == '\n') {
			lx->line++;
			lx->col = 1;
		} else {
			lx->col++;
		}
		lx->p++;
	}
}

/* Length of a number at s (sign, digits, fraction, exponent), 0 if none. */
static int
number_len(const char *s)
{
	int i = 0, digits = 0;

	if (s[i] == '+' || s[i] == '-')
		i++;
	for (; is_digit(s[i]); i++)
		digits++;
	if (s[i] == '.')
		for (i++; is_digit(s[i]); i++)
			digits++;
	if (!digits)
		return 0;
	if (s[i] == 'e' || s[i] == 'E') {
		int j = i + 1;
		if (s[j] == '+' || s[j] == '-')
			j++;
		if (is_digit(s[j])) {
			for (; is_digit(s[j]); j++)
				;
			i = j;
		}
	}
	return i;
}

static void
next(Lexer *lx)
{
	Token *t = &lx->tok;
	int n;

	for (;;) {
		if (*lx->p == ' ' || *lx->p == '\t' || *lx->p == '\r' || *lx->p == '\n')
			advance(lx, 1);
		else if (lx->p[0] == '-' && lx->p[1] == '-')
			while (*lx->p && *lx->p != '\n')
				advance(lx, 1);
		else
			break;
	}
	t->p = lx->p;
	t->line = lx->line;
	t->col = lx->col;
	if (!*lx->p) {
		t->kind = TK_EOF;
		t->len = 0;
		return;
	}
	if (is_ident((unsigned char)*lx->p, 1)) {
		for (n = 1; is_ident((unsigned char)lx->p[n], 0); n++)
			;
		t->kind = TK_IDENT;
	} else if ((n = number_len(lx->p)) > 0) {
		t->kind = TK_NUM;
		errno = 0;
		t->num = strtod(lx->p, NULL);
		/* overflow (HUGE_VAL) and underflow (a denormal or 0) are both
		 * numbers the user did not write */
		if (errno == ERANGE || !isfinite(t->num))
			t->kind = TK_BAD;
	} else if (strchr("(){},=", *lx->p)) {
		n = 1;
		t->kind = TK_PUNCT;
	} else {
		n = 1;
		t->kind = TK_BAD;
	}
	t->len = n;
	advance(lx, n);
}

static int
is_punct(const Token *t, int c)
{
	return t->kind == TK_PUNCT && *t->p == c;
}

static int
is_word(const Token *t, const char *w)
{
	return t->kind == TK_IDENT && (int)strlen(w) == t->len && !strncmp(t->p, w, t->len);
}

static int
expect_punct(Lexer *lx, int c, const char *what)
{
	if (!is_punct(&lx->tok, c)) {
		error_at(lx, lx->tok.line, lx->tok.col, "expected %s, found %s", what, found(&lx->tok));
		return -1;
	}
	next(lx);
	return 0;
}

static int
expect_number(Lexer *lx, Value *v, const char *what)
{
	Token *t = &lx->tok;

	if (t->kind != TK_NUM) {
		if (t->kind == TK_BAD && t->len > 1)
			error_at(lx, t->line, t->col, "expected %s, found %s (out of range for a double)",
			         what, found(t));
		else
			error_at(lx, t->line, t->col, "expected %s, found %s", what, found(t));
		return -1;
	}
	v->v[v->n] = t->num;
	v->num[v->n] = *t;
	v->n++;
	next(lx);
	return 0;
}

static int
ctor_arity(int type)
{
	return type == T_POINT || type == T_VECTOR || type == T_COLOUR ? 3 : 2;
}

static int
ctor_matches(int type, const Token *t)
{
	switch (type) {
	case T_POINT: return is_word(t, "POINT");
	case T_VECTOR: return is_word(t, "VECTOR");
	case T_COLOUR: return is_word(t, "COLOUR") || is_word(t, "COLOR");
	case T_NORMAL: return is_word(t, "NORMAL");
	case T_UNIFORM: return is_word(t, "UNIFORM");
	case T_DISC: return is_word(t, "DISC_UNIFORM");
	}
	return 0;
}

/* value := NUMBER | WORD | CTOR '{' NUMBER (',' NUMBER)* '}' */
static int
parse_value(Lexer *lx, const Field *f, Value *v)
{
	const char *what = ctor_names[f->type];
	int i, k;

	memset(v, 0, sizeof *v);
	if (f->type == T_REAL || f->type == T_INT)
		return expect_number(lx, v, what);
	if (f->type == T_WORD) {
		if (lx->tok.kind != TK_IDENT) {
			error_at(lx, lx->tok.line, lx->tok.col, "expected %s %s, found %s", f->name, f->what,
			         found(&lx->tok));
			return -1;
		}
		v->word = lx->tok;
		next(lx);
		return 0;
	}
	if (!ctor_matches(f->type, &lx->tok)) {
		error_at(lx, lx->tok.line, lx->tok.col, "expected %s, found %s", what, found(&lx->tok));
		return -1;
	}
	v->ctor = what;
	next(lx);
	if (expect_punct(lx, '{', "'{'") < 0)
		return -1;
	k = ctor_arity(f->type);
	for (i = 0; i < k; i++) {
		if (i > 0 && expect_punct(lx, ',', i == 1 && k == 3 ? "',' and two more numbers"
		                                  : "',' and one more number") < 0)
			return -1;
		if (expect_number(lx, v, "a number") < 0)
			return -1;
	}
	return expect_punct(lx, '}', "'}'");
}

static const char *
bounds(const Field *f)
{
	static char buf[64];

	if (f->hi == INF)
		snprintf(buf, sizeof buf, "%s %.6g", f->open & LO_OPEN ? ">" : ">=", f->lo);
	else
		snprintf(buf, sizeof buf, "in %c%.6g, %.6g%c", f->open & LO_OPEN ? '(' : '[',
		         f->lo, f->hi, f->open & HI_OPEN ? ')' : ']');
	return buf;
}

static int
in_bounds(const Field *f, double x)
{
	if (f->open & LO_OPEN ? !(x > f->lo) : !(x >= f->lo))
		return 0;
	return f->open & HI_OPEN ? x < f->hi : x <= f->hi;
}

/* Check a value against its field's range and store it in the spec. */
static int
store(Lexer *lx, const Field *f, const Value *v, Spec *s)
{
	char *dst = (char *)s + f->off;
	int i;

	if (f->type == T_WORD) {
		const char *const *w = f->off == offsetof(Spec, branching) ? branching_words : stroke_words;
		for (i = 0; w[i]; i++)
			if (is_word(&v->word, w[i])) {
				*(int *)dst = i;
				return 0;
			}
		error_at(lx, v->word.line, v->word.col, "expected %s %s or %s, found %s", f->name, w[0], w[1],
		         found(&v->word));
		return -1;
	}
	for (i = 0; i < v->n; i++) {
		const Token *t = &v->num[i];
		if (!in_bounds(f, v->v[i])) {
			error_at(lx, t->line, t->col, "expected %s%s %s, found %.*s", f->name,
			         v->n > 1 ? " values" : "", bounds(f), t->len, t->p);
			return -1;
		}
		if ((f->type == T_INT || f->type == T_DISC) && v->v[i] != floor(v->v[i])) {
			error_at(lx, t->line, t->col, "expected %s as an integer, found %.*s", f->name,
			         t->len, t->p);
			return -1;
		}
	}
	if ((f->type == T_UNIFORM || f->type == T_DISC) && v->v[0] > v->v[1]) {
		error_at(lx, v->num[1].line, v->num[1].col, "expected %s with lo <= hi, found hi %.*s < lo %.*s",
		         ctor_names[f->type], v->num[1].len, v->num[1].p, v->num[0].len, v->num[0].p);
		return -1;
	}
	memcpy(dst, v->v, (size_t)v->n * sizeof(double));
	return 0;
}

static const Field *
field_named(const Token *t)
{
	int i;

	for (i = 0; i < NFIELDS; i++)
		if (is_word(t, fields[i].name))
			return &fields[i];
	return NULL;
}

/* NAME '=' starts a named field; the lexer is copied to look ahead. */
static int
is_named(const Lexer *lx, const Field **f)
{
	Lexer ahead = *lx;

	if (lx->tok.kind != TK_IDENT || (*f = field_named(&lx->tok)) == NULL)
		return 0;
	next(&ahead);
	return is_punct(&ahead.tok, '=');
}

static int
is_unknown_name(const Lexer *lx)
{
	Lexer ahead = *lx;

	if (lx->tok.kind != TK_IDENT || field_named(&lx->tok))
		return 0;
	next(&ahead);
	return is_punct(&ahead.tok, '=');
}

/* Figure 4's values, so that a spec needs only what it changes. */
static void
defaults(Spec *s)
{
	memset(s, 0, sizeof *s);
	s->seed_point = vec(830.0, 1150.0, 3800.0);
	s->seed = 2;
	s->ground = 1055.0;
	s->w = vec(0.4, 0.4, 0.64);
	s->m = vec(0.7, 1.0, 0.7);
	s->n = vec(10.0, 10.0, 4.0);
	s->glow_colour = vec(0.1, 0.05, 0.07);
	s->glow_width = 3.84;
	s->twist_mean = 0.179;
	s->twist_sd = 0.1;
	s->segment_length = (Range){0.1, 0.25};
	s->branch_segments = (Range){10, 20};
	s->branch_angle = (Range){0.18, 0.75};
	s->branch_width = (Range){0.45, 0.6};
	s->branch_probability = 0.025;
	s->branching = BRANCH_RANDOM;
	s->branch_growth = 1;
	s->max_depth = 4;
	s->max_segments = 1000000;
	s->frames = 30;
	s->fps = 30;
	s->leader_frames = 8;
	s->leader_brightness = 0.5;
	s->strokes = 4;
	s->stroke_interval = 0.06;
	s->slow_motion = 2;
	s->later_strokes = 0.5;
	s->lights = 16;
	s->light_colour = vec(-1, -1, -1);   /* unset: the channel's colour */
}

/* The colour of the channel's light: eq. (1) integrated across the channel,
 * m w 2 Gamma(1 + 1/n) per r, g, b, scaled so that its largest part is 4,
 * a flash that lights the ground of scenes/strike.pov well. */
Vec
spec_channel_colour(const Spec *s)
{
	Vec c = vec(s->m.x * s->w.x * tgamma(1 + 1 / s->n.x), s->m.y * s->w.y * tgamma(1 + 1 / s->n.y),
	            s->m.z * s->w.z * tgamma(1 + 1 / s->n.z));
	double top = fmax(c.x, fmax(c.y, c.z));

	return top > 0 ? vec_scale(c, 4 / top) : vec(4, 4, 4);
}

/* Relations between fields, checked once all are known. */
static int
check_spec(Lexer *lx, Spec *s, const int *line, const int *col, int target_given)
{
	int sp = 0, tg = F_TARGET, lf = 0;

	while (fields[lf].off != offsetof(Spec, leader_frames))
		lf++;
	if (!line[lf] && s->leader_frames > s->frames)
		s->leader_frames = s->frames;
	if (s->leader_frames > s->frames) {
		error_at(lx, line[lf], col[lf], "expected leader_frames at most frames (%.0f), found %.0f",
		         s->frames, s->leader_frames);
		return -1;
	}

	if (!target_given)
		s->target = vec(s->seed_point.x, s->ground, s->seed_point.z);
	s->aim = target_given;
	if (s->fade_distance == 0)
		s->fade_distance = 4 * s->glow_width;
	if (s->light_colour.x < 0)
		s->light_colour = spec_channel_colour(s);
	if (!(s->seed_point.y > s->ground)) {
		error_at(lx, line[sp], col[sp], "expected seed_point above the ground (y > %g), found y = %g",
		         s->ground, s->seed_point.y);
		return -1;
	}
	if (s->flat && s->target.z != s->seed_point.z) {
		error_at(lx, line[tg], col[tg], "expected target in the plane of a flat bolt (z = %g), found z = %g",
		         s->seed_point.z, s->target.z);
		return -1;
	}
	if (target_given && !(s->target.y >= s->ground && s->target.y < s->seed_point.y)) {
		error_at(lx, line[tg], col[tg],
		         "expected target between the ground and seed_point (%g <= y < %g), found y = %g",
		         s->ground, s->seed_point.y, s->target.y);
		return -1;
	}
	return 0;
}

/* spec := 'LIGHTNING' '(' [item (',' item)* [',']] ')' EOF
 * item := value | NAME '=' value; positional items come first, in the
 * paper's order. */
int
spec_parse(Spec *s, const char *file, const char *text)
{
	Lexer lx = {file, text, 1, 1, {0}};
	int line[NFIELDS] = {0}, col[NFIELDS] = {0};
	int npos = 0, named = 0, i;
	Value v;

	defaults(s);
	s->file = file;
	next(&lx);
	if (!is_word(&lx.tok, "LIGHTNING")) {
		error_at(&lx, lx.tok.line, lx.tok.col, "expected LIGHTNING(, found %s", found(&lx.tok));
		return ZAP_EINPUT;
	}
	next(&lx);
	if (expect_punct(&lx, '(', "'(' after LIGHTNING") < 0)
		return ZAP_EINPUT;
	while (!is_punct(&lx.tok, ')')) {
		const Field *f;
		Token at = lx.tok;

		if (is_named(&lx, &f)) {
			next(&lx);
			next(&lx);
			named = 1;
		} else if (is_unknown_name(&lx)) {
			error_at(&lx, at.line, at.col, "expected a field name (zap --help lists them), found %s",
			         found(&at));
			return ZAP_EINPUT;
		} else if (!named && npos < NPAPER) {
			f = &fields[npos++];
		} else if (lx.tok.kind == TK_IDENT) {
			error_at(&lx, at.line, at.col, "expected a field name (zap --help lists them), found %s",
			         found(&at));
			return ZAP_EINPUT;
		} else {
			error_at(&lx, at.line, at.col, "expected a named field (name = value) or ')', found %s",
			         found(&at));
			return ZAP_EINPUT;
		}
		i = (int)(f - fields);
		if (line[i]) {
			error_at(&lx, at.line, at.col, "expected each field once, found %s again (first at %d:%d)",
			         f->name, line[i], col[i]);
			return ZAP_EINPUT;
		}
		line[i] = lx.tok.line;
		col[i] = lx.tok.col;
		if (parse_value(&lx, f, &v) < 0 || store(&lx, f, &v, s) < 0)
			return ZAP_EINPUT;
		if (is_punct(&lx.tok, ','))
			next(&lx);
		else if (!is_punct(&lx.tok, ')')) {
			error_at(&lx, lx.tok.line, lx.tok.col, "expected ',' or ')', found %s", found(&lx.tok));
			return ZAP_EINPUT;
		}
	}
	next(&lx);
	if (lx.tok.kind != TK_EOF) {
		error_at(&lx, lx.tok.line, lx.tok.col, "expected end of file after ')', found %s",
		         found(&lx.tok));
		return ZAP_EINPUT;
	}
	if (check_spec(&lx, s, line, col, line[F_TARGET] != 0) < 0)
		return ZAP_EINPUT;
	return ZAP_OK;
}

int
spec_load(Spec *s, const char *path)
{
	char *text;
	size_t len;
	int rc;

	rc = read_file(path, MAX_SPEC_BYTES, &text, &len);
	if (rc != ZAP_OK)
		return rc;
	if (strlen(text) != len) {
		locf(path, 0, 0, "expected a text file, found a NUL byte at offset %zu", strlen(text));
		free(text);
		return ZAP_EINPUT;
	}
	rc = spec_parse(s, path, text);
	free(text);
	return rc;
}

void
spec_fields_help(void)
{
	int i;

	for (i = 0; i < NFIELDS; i++) {
		if (i == 0)
			printf("spec fields, positional in this order (Figure 4), then name = value:\n");
		if (i == NPAPER)
			printf("named only:\n");
		printf("  %-19s %-21s %s\n", fields[i].name, ctor_names[fields[i].type], fields[i].what);
	}
}
