/*
** libFuzzer target for the lightning spec parser (make fuzz): any bytes
** must parse or be rejected with a message, never crash, leak or hang. A
** spec that parses is grown (up to 3,000 segments), and its include and
** timeline are written, so the generator sees whatever numbers got through.
*/
#include "fuzz.h"

#include "../../gen/anim.h"
#include "../../gen/bolt.h"
#include "../../gen/pov.h"
#include "../../gen/spec.h"

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = fuzz_text(data, size);
	static const Pixel no_pixel;
	Spec s;
	Bolt b, fr;

	if (!text)
		return 0;
	if (spec_parse(&s, "fuzz", text) == 0) {
		if (s.max_segments > 3000)
			s.max_segments = 3000;
		if (bolt_grow(&b, &s) == 0) {
			FUZZ_WRITE(pov_write_bolt(f, &b, &s, "Zap", 0, &no_pixel));
			FUZZ_WRITE(anim_timeline(f, &b, &s));
			if (anim_frame(&b, &s, (int)(s.frames + 1) / 2, &fr) == 0) {
				FUZZ_WRITE(pov_write_bolt(f, &fr, &s, "Zap", (int)(s.frames + 1) / 2, &no_pixel));
				bolt_free(&fr);
			}
			bolt_free(&b);
		}
		spec_free(&s);
	}
	free(text);
	return 0;
}
