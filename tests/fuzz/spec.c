/*
** libFuzzer target for the lightning spec parser (make fuzz): any bytes
** must parse or be rejected with a message, never crash, leak or hang.
*/
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../../gen/spec.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = malloc(size + 1);
	Spec s;

	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = '\0';
	spec_parse(&s, "fuzz", text);
	free(text);
	return 0;
}
