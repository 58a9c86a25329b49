/*
** libFuzzer target for the implicit-model parser (make fuzz); a model that
** parses is also written out, to exercise the ellipsoid matrices and the
** writer on whatever numbers got through.
*/
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../gen/model.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = malloc(size + 1);
	Model m;

	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = '\0';
	if (model_parse(&m, "fuzz", text) == 0) {
		FILE *f = fopen("/dev/null", "w");
		if (f) {
			model_write(f, &m, "Model", "Zap");
			fclose(f);
		}
		model_free(&m);
	}
	free(text);
	return 0;
}
