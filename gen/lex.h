/*
** The lexer and values the text formats share (the lightning spec, the
** implicit models): tokens with line and column, "--" comments, values
** written as numbers, words or CTOR{n, ...}, and fields with ranges.
*/
#ifndef ZAP_LEX_H
#define ZAP_LEX_H

#include <math.h>
#include <stddef.h>

#include "vec.h"

enum { TK_EOF, TK_IDENT, TK_NUM, TK_PUNCT, TK_STRING, TK_BAD };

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
	Token word;          /* T_WORD's word, T_STRING's string with its quotes */
	Affine xf;           /* T_TRANSFORM's steps, composed */
} Value;

enum { T_POINT, T_VECTOR, T_COLOUR, T_NORMAL, T_UNIFORM, T_DISC, T_REAL, T_INT, T_WORD, T_STRING, T_TRANSFORM, T_SHAPE };
/* a T_STRING holds at most this many bytes, its end included */
#define LEX_STRING_MAX 1024
enum { LO_OPEN = 1, HI_OPEN = 2 };

typedef struct {
	const char *name;
	int type;
	size_t off;
	double lo, hi;
	int open;
	const char *what;    /* for --help */
	const char *const *words;  /* T_WORD: the words, NULL-terminated */
} Field;

#define INF HUGE_VAL
/* A real number other than 0 is accepted only between these magnitudes, so
 * that no product, square or reciprocal zap forms overflows or underflows;
 * a field's own range may be narrower. */
#define LEX_TINY 1e-9
#define LEX_BIG 1e9

extern const char *const lex_ctor_names[];

/* "zap: file:line:col: fmt" */
void lex_error(const Lexer *lx, int line, int col, const char *fmt, ...);
/* The token as written, quoted, for "found ..." (a static buffer). */
const char *lex_found(const Token *t);
void lex_next(Lexer *lx);
int lex_is_punct(const Token *t, int c);
int lex_is_word(const Token *t, const char *w);
/* Skip the punctuation c, or say what was expected; -1 on error. */
int lex_expect_punct(Lexer *lx, int c, const char *what);
/* After an item of a list in parentheses: skip a ',', or stay at the ')';
 * -1 after the error for anything else. */
int lex_item_end(Lexer *lx);
/* At the list's ')': skip it; the file must end there. -1 on error. */
int lex_close(Lexer *lx);
/* A value of f's type; lex_store checks its range and stores it at
 * base + f->off. Both -1 after printing the error. */
int lex_value(Lexer *lx, const Field *f, Value *v);
int lex_store(Lexer *lx, const Field *f, const Value *v, void *base);

#endif
