/*
** libFuzzer target for the implicit-model parser (make fuzz); a model that
** parses is also written out, to exercise the ellipsoid matrices and the
** writer on whatever numbers got through.
*/
#include "fuzz.h"

#include "../../gen/model.h"

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = fuzz_text(data, size);
	Model m;

	if (!text)
		return 0;
	if (model_parse(&m, "fuzz", text) == 0) {
		FUZZ_WRITE(model_write(f, &m, "Model", "Zap"));
		model_free(&m);
	}
	free(text);
	return 0;
}
