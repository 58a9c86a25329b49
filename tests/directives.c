/*
** The directives of a POV-Ray file in order, one a line with the word
** after each ("#declare Zap_Count"), as POV-Ray's tokenizer sees them:
** outside comments (a line comment ends at '\n' or '\r', block comments
** nest) and outside strings (a backslash escapes the next byte). The
** injection tests compare this list for hostile inputs.
*/
#include <stdio.h>

static int
word(int c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

int
main(int argc, char **argv)
{
	FILE *f = argc == 2 ? fopen(argv[1], "rb") : NULL;
	int c, depth = 0;

	if (!f) {
		fprintf(stderr, "usage: directives FILE.inc\n");
		return 2;
	}
	while ((c = getc(f)) != EOF) {
		if (depth > 0) {  /* in a block comment */
			int next = c == '*' || c == '/' ? getc(f) : 0;

			if (c == '*' && next == '/')
				depth--;
			else if (c == '/' && next == '*')
				depth++;
			else if (next != 0 && next != EOF)
				ungetc(next, f);
		} else if (c == '/') {
			c = getc(f);
			if (c == '/')
				while ((c = getc(f)) != EOF && c != '\n' && c != '\r')
					;
			else if (c == '*')
				depth = 1;
			else if (c != EOF)
				ungetc(c, f);
		} else if (c == '"') {
			while ((c = getc(f)) != EOF && c != '"')
				if (c == '\\')
					getc(f);
		} else if (c == '#') {
			while ((c = getc(f)) == ' ' || c == '\t')
				;
			putchar('#');
			while (word(c))
				putchar(c), c = getc(f);
			while (c == ' ' || c == '\t' || c == '(')
				c = getc(f);
			if (word(c)) {
				putchar(' ');
				while (word(c) || (c >= '0' && c <= '9'))
					putchar(c), c = getc(f);
			}
			putchar('\n');
			if (c != EOF)
				ungetc(c, f);
		}
	}
	fclose(f);
	return 0;
}
