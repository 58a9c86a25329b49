/* The text formats' lexer and values; see lex.h. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lex.h"
#include "msg.h"

const char *const lex_ctor_names[] = {
	[T_POINT] = "POINT{x, y, z}", [T_VECTOR] = "VECTOR{x, y, z}",
	[T_COLOUR] = "COLOUR{r, g, b}", [T_NORMAL] = "NORMAL{mean, sd}",
	[T_UNIFORM] = "UNIFORM{lo, hi}", [T_DISC] = "DISC_UNIFORM{lo, hi}",
	[T_REAL] = "a number", [T_INT] = "an integer", [T_WORD] = "a word",
	[T_STRING] = "a \"file name\"", [T_TRANSFORM] = "TRANSFORM{scale VECTOR{...}, ...}",
	[T_SHAPE] = "MAST{}|SPHERE{}|BOX{}|MODEL{}",
};

void
lex_error(const Lexer *lx, int line, int col, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vlocf(lx->file, line, col, fmt, ap);
	va_end(ap);
}

/* The token as the user wrote it, quoted, for "found ..." */
const char *
lex_found(const Token *t)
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

void
lex_next(Lexer *lx)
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
	} else if (*lx->p == '"') {
		/* a string: one line of printable characters, no quote inside */
		for (n = 1; (unsigned char)lx->p[n] >= ' ' && lx->p[n] != '"' && lx->p[n] != 127; n++)
			;
		t->kind = lx->p[n] == '"' ? TK_STRING : TK_BAD;
		n += lx->p[n] == '"';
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

int
lex_is_punct(const Token *t, int c)
{
	return t->kind == TK_PUNCT && *t->p == c;
}

int
lex_is_word(const Token *t, const char *w)
{
	return t->kind == TK_IDENT && (int)strlen(w) == t->len && !strncmp(t->p, w, t->len);
}

int
lex_expect_punct(Lexer *lx, int c, const char *what)
{
	if (!lex_is_punct(&lx->tok, c)) {
		lex_error(lx, lx->tok.line, lx->tok.col, "expected %s, found %s", what, lex_found(&lx->tok));
		return -1;
	}
	lex_next(lx);
	return 0;
}

int
lex_item_end(Lexer *lx)
{
	if (lex_is_punct(&lx->tok, ',')) {
		lex_next(lx);
		return 0;
	}
	if (lex_is_punct(&lx->tok, ')'))
		return 0;
	lex_error(lx, lx->tok.line, lx->tok.col, "expected ',' or ')', found %s", lex_found(&lx->tok));
	return -1;
}

int
lex_close(Lexer *lx)
{
	lex_next(lx);
	if (lx->tok.kind == TK_EOF)
		return 0;
	lex_error(lx, lx->tok.line, lx->tok.col, "expected end of file after ')', found %s", lex_found(&lx->tok));
	return -1;
}

/* A number for field f, "what" describing it: "a number", "an integer". */
static int
lex_number(Lexer *lx, const Field *f, Value *v, const char *what)
{
	Token *t = &lx->tok;

	if (t->kind != TK_NUM) {
		if (t->kind == TK_BAD && t->len > 1)
			lex_error(lx, t->line, t->col, "expected %s for %s, found %s (out of range for a double)",
			         what, f->name, lex_found(t));
		else
			lex_error(lx, t->line, t->col, "expected %s for %s, found %s", what, f->name, lex_found(t));
		return -1;
	}
	v->v[v->n] = t->num;
	v->num[v->n] = *t;
	v->n++;
	lex_next(lx);
	return 0;
}

/* Skip c inside f's value, or say what was expected for f. */
static int
expect_in(Lexer *lx, const Field *f, int c, const char *what)
{
	if (!lex_is_punct(&lx->tok, c)) {
		lex_error(lx, lx->tok.line, lx->tok.col, "expected %s for %s, found %s", what, f->name,
		         lex_found(&lx->tok));
		return -1;
	}
	lex_next(lx);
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
	case T_POINT: return lex_is_word(t, "POINT");
	case T_VECTOR: return lex_is_word(t, "VECTOR");
	case T_COLOUR: return lex_is_word(t, "COLOUR") || lex_is_word(t, "COLOR");
	case T_NORMAL: return lex_is_word(t, "NORMAL");
	case T_UNIFORM: return lex_is_word(t, "UNIFORM");
	case T_DISC: return lex_is_word(t, "DISC_UNIFORM");
	}
	return 0;
}

/* One step of a TRANSFORM, POV-Ray's: rotate about x, then y, then z, in
 * degrees (matrices.cpp's Compute_Rotation_Transform). */
static Affine
step(const char *kind, Vec v)
{
	Affine a = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}}, r;
	double ang[3] = {v.x, v.y, v.z};
	int i;

	if (*kind == 's') {
		a.x.x = v.x, a.y.y = v.y, a.z.z = v.z;
		return a;
	}
	if (*kind == 't') {
		a.o = v;
		return a;
	}
	for (i = 0; i < 3; i++) {
		double c = cos(ang[i] * PI / 180), s = sin(ang[i] * PI / 180);
		Affine k = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
		if (i == 0)
			k.y = vec(0, c, s), k.z = vec(0, -s, c);
		else if (i == 1)
			k.x = vec(c, 0, -s), k.z = vec(s, 0, c);
		else
			k.x = vec(c, s, 0), k.y = vec(-s, c, 0);
		r = affine_then(&a, &k);
		a = r;
	}
	return a;
}

/* TRANSFORM '{' [KIND VECTOR{x, y, z} (',' KIND VECTOR{x, y, z})*] '}',
 * KIND scale, rotate or translate, applied in order */
static int
lex_transform(Lexer *lx, const Field *f, Value *v)
{
	static const Field part = {"a step of TRANSFORM", T_VECTOR, 0, -INF, INF, 0, "", NULL};
	Affine id = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};

	v->xf = id;
	if (!lex_is_word(&lx->tok, "TRANSFORM")) {
		lex_error(lx, lx->tok.line, lx->tok.col, "expected %s for %s, found %s", lex_ctor_names[T_TRANSFORM],
		         f->name, lex_found(&lx->tok));
		return -1;
	}
	lex_next(lx);
	if (expect_in(lx, f, '{', "'{'") < 0)
		return -1;
	while (!lex_is_punct(&lx->tok, '}')) {
		Token kind = lx->tok;
		Value s;
		double xyz[3];
		Affine a;
		if (!lex_is_word(&kind, "scale") && !lex_is_word(&kind, "rotate") && !lex_is_word(&kind, "translate")) {
			lex_error(lx, kind.line, kind.col, "expected scale, rotate or translate in %s, found %s",
			         f->name, lex_found(&kind));
			return -1;
		}
		lex_next(lx);
		if (lex_value(lx, &part, &s) < 0 || lex_store(lx, &part, &s, xyz) < 0)
			return -1;
		if (*kind.p == 's' && (s.v[0] == 0 || s.v[1] == 0 || s.v[2] == 0)) {
			lex_error(lx, kind.line, kind.col, "expected a scale without a 0 in %s, found VECTOR{%g, %g, %g}",
			         f->name, s.v[0], s.v[1], s.v[2]);
			return -1;
		}
		a = step(kind.p, vec(xyz[0], xyz[1], xyz[2]));
		v->xf = affine_then(&v->xf, &a);
		if (lex_is_punct(&lx->tok, ','))
			lex_next(lx);
		else if (!lex_is_punct(&lx->tok, '}')) {
			lex_error(lx, lx->tok.line, lx->tok.col, "expected ',' or '}' in %s, found %s", f->name,
			         lex_found(&lx->tok));
			return -1;
		}
	}
	lex_next(lx);
	return 0;
}

/* value := NUMBER | WORD | STRING | TRANSFORM | CTOR '{' NUMBER (',' NUMBER)* '}' */
int
lex_value(Lexer *lx, const Field *f, Value *v)
{
	const char *what = lex_ctor_names[f->type];
	int i, k;

	memset(v, 0, sizeof *v);
	if (f->type == T_REAL || f->type == T_INT)
		return lex_number(lx, f, v, what);
	if (f->type == T_TRANSFORM)
		return lex_transform(lx, f, v);
	if (f->type == T_STRING) {
		if (lx->tok.kind != TK_STRING) {
			lex_error(lx, lx->tok.line, lx->tok.col, "expected %s for %s, found %s%s", what, f->name,
			         lex_found(&lx->tok), *lx->tok.p == '"' ? " (a string ends on its line)" : "");
			return -1;
		}
		if (lx->tok.len - 2 < 1 || lx->tok.len - 2 >= LEX_STRING_MAX) {
			lex_error(lx, lx->tok.line, lx->tok.col, "expected %s of 1 to %d characters, found %d",
			         f->name, LEX_STRING_MAX - 1, lx->tok.len - 2);
			return -1;
		}
		v->word = lx->tok;
		lex_next(lx);
		return 0;
	}
	if (f->type == T_WORD) {
		if (lx->tok.kind != TK_IDENT) {
			lex_error(lx, lx->tok.line, lx->tok.col, "expected %s %s, found %s", f->name, f->what,
			         lex_found(&lx->tok));
			return -1;
		}
		v->word = lx->tok;
		lex_next(lx);
		return 0;
	}
	if (!ctor_matches(f->type, &lx->tok)) {
		lex_error(lx, lx->tok.line, lx->tok.col, "expected %s for %s, found %s", what, f->name,
		         lex_found(&lx->tok));
		return -1;
	}
	v->ctor = what;
	lex_next(lx);
	if (expect_in(lx, f, '{', "'{'") < 0)
		return -1;
	k = ctor_arity(f->type);
	for (i = 0; i < k; i++) {
		if (i > 0 && expect_in(lx, f, ',', i == 1 && k == 3 ? "',' and two more numbers"
		                                   : "',' and one more number") < 0)
			return -1;
		if (lex_number(lx, f, v, "a number") < 0)
			return -1;
	}
	return expect_in(lx, f, '}', "'}'");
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

/* Check a value against its field's range and store it at base + f->off. */
int
lex_store(Lexer *lx, const Field *f, const Value *v, void *base)
{
	char *dst = (char *)base + f->off;
	int i;

	if (f->type == T_STRING) {
		snprintf(dst, LEX_STRING_MAX, "%.*s", v->word.len - 2, v->word.p + 1);
		return 0;
	}
	if (f->type == T_TRANSFORM) {
		memcpy(dst, &v->xf, sizeof v->xf);
		return 0;
	}
	if (f->type == T_WORD) {
		const char *const *w = f->words;
		for (i = 0; w[i]; i++)
			if (lex_is_word(&v->word, w[i])) {
				*(int *)dst = i;
				return 0;
			}
		{
			/* "a or b", "a, b or c", ... */
			char all[256] = "";
			size_t n = 0;
			for (i = 0; w[i] && n < sizeof all; i++)
				n += (size_t)snprintf(all + n, sizeof all - n, "%s%s", i == 0 ? "" : w[i + 1] ? ", " : " or ",
				                      w[i]);
			lex_error(lx, v->word.line, v->word.col, "expected %s %s, found %s", f->name, all,
			         lex_found(&v->word));
		}
		return -1;
	}
	for (i = 0; i < v->n; i++) {
		const Token *t = &v->num[i];
		if (!in_bounds(f, v->v[i])) {
			lex_error(lx, t->line, t->col, "expected %s%s %s, found %.*s", f->name,
			         v->n > 1 ? " values" : "", bounds(f), t->len, t->p);
			return -1;
		}
		if (f->type != T_INT && f->type != T_DISC && v->v[i] != 0 &&
		    !(fabs(v->v[i]) >= LEX_TINY && fabs(v->v[i]) <= LEX_BIG)) {
			lex_error(lx, t->line, t->col, "expected %s%s of magnitude 0 or %g to %g, found %.*s",
			         f->name, v->n > 1 ? " values" : "", LEX_TINY, LEX_BIG, t->len, t->p);
			return -1;
		}
		if ((f->type == T_INT || f->type == T_DISC) && v->v[i] != floor(v->v[i])) {
			lex_error(lx, t->line, t->col, "expected %s as an integer, found %.*s", f->name,
			         t->len, t->p);
			return -1;
		}
	}
	if ((f->type == T_UNIFORM || f->type == T_DISC) && v->v[0] > v->v[1]) {
		lex_error(lx, v->num[1].line, v->num[1].col, "expected %s with lo <= hi, found hi %.*s < lo %.*s",
		         lex_ctor_names[f->type], v->num[1].len, v->num[1].p, v->num[0].len, v->num[0].p);
		return -1;
	}
	memcpy(dst, v->v, (size_t)v->n * sizeof(double));
	return 0;
}

