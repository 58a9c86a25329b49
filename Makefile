# zap: lightning for POV-Ray (Reed & Wyvill, SIGGRAPH '94).
# `make` installs what is missing, builds build/zap and renders the default
# scene; `make test` runs the whole suite. The README lists every target.

CC      = cc
# CFLAGS, CPPFLAGS and LDFLAGS are the user's to set; ZAP_CFLAGS come after
# them whatever they say: C11, and no fused multiply-add, without which
# builds differ in the last bits and so in their output (README,
# "Determinism").
CFLAGS  = -O2 -Wall -Wextra -Wpedantic -Werror
ZAP_CFLAGS = -std=c11 -ffp-contract=off
SANFLAGS = -O1 -g -Wall -Wextra -Wpedantic -Werror -fsanitize=address,undefined -fno-sanitize-recover=all
LDLIBS  = -lm -pthread -lpng -lsndfile
COMPILE = $(CC) $(CPPFLAGS) $(CFLAGS) $(ZAP_CFLAGS) $(LDFLAGS)
SANITIZE = $(CC) $(CPPFLAGS) $(SANFLAGS) $(ZAP_CFLAGS) $(LDFLAGS)
PREFIX  = /usr/local
POVRAY  = povray
# POV-Ray's malloc with huge pages from one arena: its parser otherwise
# faults its memory in a 4 KiB page at a time (make bench measures what
# it saves); images are the same. POVENV= runs POV-Ray as it is.
POVENV  = GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1
# +A0.0: every pixel supersampled, so sub-pixel channels keep their light;
# -J: no jitter, so renders repeat exactly (goldens depend on it).
POVFLAGS = +Q9 +A0.0 +AM1 +R3 -J -D +WT2
# A bolt prefiltered to the camera's pixels (README, "Fast renders") needs
# no anti-aliasing: one ray a pixel, a sixth of the time for the default.
FASTFLAGS = +Q9 -A -J -D +WT2
# A prefiltered bolt in a scene of objects: adaptive anti-aliasing for
# their edges.
OBJECTFLAGS = +Q9 +A0.1 +AM2 +R1 -J -D +WT2
# The flags a render takes: FLAGSET, set per target, names one of these.
FLAGSET = full
FLAGS_full = $(POVFLAGS)
FLAGS_fast = $(FASTFLAGS)
FLAGS_objects = $(OBJECTFLAGS)
WIDTH   = 640
HEIGHT  = 480
# FORMAT=exr writes build/default.exr instead: the bolt alone, linear half
# float with alpha 0 around it, to lay over a photograph (README, "Your
# own scene").
FORMAT  = png
ZAP     = build/zap
ZAPLIB  = templates

# Animation (README, "Animation"): make anim SCENE=name renders
# scenes/name.pov frame by frame (templates/zap.mk has the rules); its
# spec is scenes/$(SPEC_name).zap, else scenes/name.zap. A scene of one's
# own: ANIM_POV=path/land.pov ANIM_SPEC=path/land.zap, the outputs named
# after ANIM_POV (build/anim/land/land.gif).
SCENE       = figure6
SPEC_figure8 = light
SPEC_figure4 = light
# what a shipped scene needs besides its bolt's frames (found through
# +Lbuild)
NEEDS_figure6 = build/coach.inc build/loco.inc
ANIM_POV    = scenes/$(SCENE).pov
ANIM_SPEC   = scenes/$(or $(SPEC_$(SCENE)),$(SCENE)).zap
ANIM_DIR    = build/anim/$(basename $(notdir $(ANIM_POV)))
shipped     = $(filter scenes/$(SCENE).pov,$(ANIM_POV))
ANIM_NEEDS  = $(if $(shipped),$(NEEDS_$(SCENE)))
ANIM_LIBS   = $(if $(ANIM_NEEDS),+Lbuild)
ANIM_WIDTH  = 320
ANIM_HEIGHT = 240
# The frames' bolts are prefiltered for ANIM_CAMERA (zap bolt's camera
# options: CAMERA_name when ANIM_POV is the shipped scenes/name.pov, or a
# user's for their scene) and rendered with OBJECTFLAGS; empty, they are
# drawn for any view.
CAMERA_figure6 = $(FIGURE6_CAMERA)
CAMERA_figure8 = $(FIGURE8_CAMERA)
CAMERA_strike  = $(STRIKE_CAMERA)
CAMERA_storm   = $(STORM_CAMERA)
ANIM_CAMERA = $(if $(shipped),$(CAMERA_$(SCENE)))
CHECK_NAMES = SCENE ANIM_POV ANIM_SPEC ANIM_DIR ANIM_WIDTH ANIM_HEIGHT WIDTH HEIGHT FORMAT ZAP ZAPLIB
CHECK_WORDS = ANIM_CAMERA POVFLAGS FASTFLAGS OBJECTFLAGS
# make alone makes all, though zap.mk's rules come first
.DEFAULT_GOAL := all
include templates/zap.mk

SRC  = gen/bolt.c gen/rng.c gen/spec.c gen/lex.c gen/msg.c gen/out.c gen/fmt.c gen/pov.c gen/shade.c gen/profile.c gen/light.c gen/anim.c gen/model.c gen/glow.c gen/ref.c gen/media.c gen/stats.c gen/pixel.c gen/starter.c gen/up.c gen/terrain.c gen/storm.c gen/solid.c gen/thunder.c
HDR  = gen/bolt.h gen/exit.h gen/rng.h gen/spec.h gen/lex.h gen/msg.h gen/out.h gen/fmt.h gen/pov.h gen/shade.h gen/profile.h gen/light.h gen/anim.h gen/model.h gen/ref.h gen/media.h gen/stats.h gen/pixel.h gen/starter.h gen/up.h gen/terrain.h gen/storm.h gen/solid.h gen/thunder.h gen/vec.h
LIB  = gen/bolt.c gen/rng.c gen/spec.c gen/lex.c gen/msg.c gen/out.c gen/fmt.c gen/pov.c gen/shade.c gen/profile.c gen/light.c gen/anim.c gen/model.c gen/glow.c gen/ref.c gen/media.c gen/pixel.c gen/stats.c gen/up.c gen/terrain.c gen/storm.c gen/solid.c gen/thunder.c
TEMPLATES = templates/zap.inc
PACKAGES  = povray openimageio-tools ffmpeg
SEEDS = 1 2 3 4 5 6 7 8

.DELETE_ON_ERROR:
.SECONDARY:
.PHONY: all deps deps-build deps-test deps-fuzz fuzz fuzz-spec fuzz-model test verify goldens figure2 figure4 figure5 look types figure6 figure7 figure8 strike rods negative pictures install uninstall bench clean preview thunder \
	anim anim-includes FORCE

all: build/default.$(FORMAT)
	@echo "zap: rendered build/default.$(FORMAT)"

# Install missing packages as root; otherwise say exactly what to run.
# Building zap needs a compiler and two libraries (deps-build); a goal
# that renders needs POV-Ray, OpenImageIO's tools and ffmpeg too (deps).
deps deps-build:
	@missing=""; \
	command -v $(CC) >/dev/null 2>&1 || missing="$$missing gcc libc6-dev"; \
	[ -f /usr/include/png.h ] || missing="$$missing libpng-dev"; \
	[ -f /usr/include/sndfile.h ] || missing="$$missing libsndfile1-dev"; \
	if [ $@ = deps ]; then \
	command -v $(POVRAY) >/dev/null 2>&1 || missing="$$missing povray"; \
	{ command -v idiff && command -v oiiotool; } >/dev/null 2>&1 || missing="$$missing openimageio-tools"; \
	command -v ffmpeg >/dev/null 2>&1 || missing="$$missing ffmpeg"; \
	fi; \
	[ -z "$$missing" ] && exit 0; \
	if [ "$$(id -u)" != 0 ]; then \
		echo "zap: missing packages; run: sudo apt-get install -y$$missing"; exit 1; \
	fi; \
	echo "zap: installing$$missing"; \
	export DEBIAN_FRONTEND=noninteractive; \
	apt-get install -y --no-install-recommends $$missing || \
	{ apt-get update && apt-get install -y --no-install-recommends $$missing; }

# need COMMAND,PACKAGE: a tool only some targets use, installed as root
# when missing; otherwise the exact command to run is printed.
need = command -v $(1) >/dev/null 2>&1 && exit 0; \
	if [ "$$(id -u)" != 0 ]; then echo "zap: missing $(1); run: sudo apt-get install -y $(2)"; exit 1; fi; \
	echo "zap: installing $(2)"; \
	DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $(2)

# need_file FILE,PACKAGE: the same for a package of data files
need_file = [ -f $(1) ] && exit 0; \
	if [ "$$(id -u)" != 0 ]; then echo "zap: missing $(1); run: sudo apt-get install -y $(2)"; exit 1; fi; \
	echo "zap: installing $(2)"; \
	DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $(2)

# make test also runs one generation under valgrind's memcheck, and drops
# a bolt into two of Debian's example scenes.
deps-test: deps
	@$(call need,valgrind,valgrind)
	@$(call need_file,/usr/share/povray-3.7/scenes/advanced/landscape.pov,povray-examples)
	@$(call need,slurmctld,slurm-wlm)
	@$(call need,munged,munge)
	@$(call need,man,man-db)

# the packages a goal needs: only deps-build when every goal is one of
# these programs
PROGRAMS = build/zap build/O0/zap build/asan/zap build/unit build/asan/unit build/imgcmp build/directives build/peak
DEPS = $(if $(and $(MAKECMDGOALS),$(filter-out $(PROGRAMS),$(MAKECMDGOALS))),deps,$(if $(MAKECMDGOALS),deps-build,deps))
build/zap: gen/main.c $(SRC) $(HDR) | $(if $(ZAP_FARM_TASK),,$(DEPS))
	@mkdir -p build
	$(COMPILE) -o $@ gen/main.c $(SRC) $(LDLIBS)

# The same sources at -O0 (and with plain stdio's output, the path other
# systems than glibc's take: -DZAP_PORTABLE) and under the sanitizers, for
# the determinism and memory checks in `make test`.
build/O0/zap: gen/main.c $(SRC) $(HDR) | $(DEPS)
	@mkdir -p build/O0
	$(COMPILE) -O0 -DZAP_PORTABLE -o $@ gen/main.c $(SRC) $(LDLIBS)

build/asan/zap: gen/main.c $(SRC) $(HDR) | $(DEPS)
	@mkdir -p build/asan
	$(SANITIZE) -o $@ gen/main.c $(SRC) $(LDLIBS)

build/unit: tests/unit.c $(LIB) $(HDR) | $(DEPS)
	@mkdir -p build
	$(COMPILE) -o $@ tests/unit.c $(LIB) $(LDLIBS)

build/asan/unit: tests/unit.c $(LIB) $(HDR) | $(DEPS)
	@mkdir -p build/asan
	$(SANITIZE) -o $@ tests/unit.c $(LIB) $(LDLIBS)

build/imgcmp: tests/imgcmp.c | $(DEPS)
	@mkdir -p build
	$(COMPILE) -o $@ tests/imgcmp.c $(LDLIBS)

build/directives: tests/directives.c | $(DEPS)
	@mkdir -p build
	$(COMPILE) -o $@ tests/directives.c

build/light.inc: scenes/light.zap build/zap
	build/zap bolt scenes/light.zap -o $@


# The default scene (scenes/default.pov): its bolt (scenes/default.zap,
# placement only, so the photographic defaults) prefiltered for the
# scene's camera at the size it renders, one include per size.
DEFAULT_CAMERA = --location -380,10,-1250 --look-at -40,290,0 --angle 52
build/default/%/default.inc: scenes/default.zap build/zap
	@mkdir -p $(dir $@)
	build/zap bolt scenes/default.zap $(DEFAULT_CAMERA) $(call size_options,$*) -o $@

build/default.$(FORMAT): FLAGSET = fast
build/default.$(FORMAT): scenes/default.pov build/default/$(WIDTH)x$(HEIGHT)/default.inc build/size build/flags/fast \
		$(TEMPLATES)
	$(call render,scenes/default.pov,$@,$(WIDTH),$(HEIGHT),build/default/$(WIDTH)x$(HEIGHT),$(if $(filter exr,$(FORMAT)),Declare=Zap_Bolt_Only=1))

# A preview to iterate with: the default scene at 320x240 with half the
# media samples.
PREVIEW_SAMPLES = Declare=Zap_Channel_Samples=5 Declare=Zap_Glow_Samples=3
build/preview.png: FLAGSET = fast
build/preview.png: scenes/default.pov build/default/320x240/default.inc build/flags/fast $(TEMPLATES)
	$(call render,scenes/default.pov,$@,320,240,build/default/320x240,$(PREVIEW_SAMPLES))
	@echo "zap: wrote $@"

# Figure 4: the paper's spec (scenes/light.zap), framed from its
# bounding box (Zap_Frame_Camera with a margin of 0.06), prefiltered for
# that frame at the size it renders.
build/figure4/%/light.inc: scenes/light.zap build/zap
	@mkdir -p $(dir $@)
	build/zap bolt scenes/light.zap --frame-view $(subst x,$(comma),$*),0.06 -o $@

figure4: build/figure4.png

# The look (README, "The look"): the default spec under seeds 1 to 8, and
# the same placement-only spec at drops of 10 to 10,000 units, each framed
# from its bounding box as Figure 4 is.
LOOK_SEEDS = 1 2 3 4 5 6 7 8
LOOK_DROPS = 10 100 1000 10000
build/look/seed/%/light.inc: scenes/default.zap build/zap
	@mkdir -p $(dir $@)
	build/zap bolt scenes/default.zap --seed $* --frame-view 200,360,0.06 -o $@
build/look/drop/%/light.zap:
	@mkdir -p $(dir $@)
	echo 'LIGHTNING(seed_point = POINT{0, $*, 0}, seed = 3, ground = 0)' >$@
build/look/drop/%/light.inc: build/look/drop/%/light.zap build/zap
	build/zap bolt $< --frame-view 200,360,0.06 -o $@
build/look/%/bolt.png: FLAGSET = fast
build/look/%/bolt.png: scenes/figure4.pov build/look/%/light.inc build/flags/fast $(TEMPLATES)
	$(call render,scenes/figure4.pov,$@,200,360,build/look/$*)
build/look-seeds.png: $(LOOK_SEEDS:%=build/look/seed/%/bolt.png)
	oiiotool $^ --mosaic 8x1 -o $@.tmp.png && mv $@.tmp.png $@
	@echo "zap: wrote $@"
build/look-drops.png: $(LOOK_DROPS:%=build/look/drop/%/bolt.png)
	oiiotool $^ --mosaic 4x1 -o $@.tmp.png && mv $@.tmp.png $@
	@echo "zap: wrote $@"
look: build/look-seeds.png build/look-drops.png

# The storm (scenes/storm.zap, README "Storms"): make anim SCENE=storm
# renders it, each frame's flashes prefiltered for this camera.
STORM_CAMERA = --location 0,15,-80 --look-at 0,75,500 --angle 70

# Kinds of discharge (README, "Kinds of discharge"): one still a kind
# (scenes/types/KIND.zap, Declare=Kind=0 to 4 in scenes/types.pov, in
# TYPES' order), each prefiltered for the scene's camera, side by side.
TYPES = cloud_to_ground ground_to_cloud cloud_to_cloud cloud_to_air intracloud
KIND_cloud_to_ground = 0
KIND_ground_to_cloud = 1
KIND_cloud_to_cloud = 2
KIND_cloud_to_air = 3
KIND_intracloud = 4
TYPES_CAMERA = --location 0,20,-230 --look-at 0,52,0 --angle 50
build/types/%.inc: scenes/types/%.zap build/zap
	@mkdir -p build/types
	build/zap bolt $< $(TYPES_CAMERA) --width 320 --height 240 -o $@
build/types/%.png: FLAGSET = fast
build/types/%.png: scenes/types.pov build/types/%.inc build/flags/fast $(TEMPLATES)
	$(call render,scenes/types.pov,$@,320,240,build/types,Declare=Kind=$(KIND_$*))
build/types.png: $(TYPES:%=build/types/%.png)
	oiiotool $^ --mosaic 5x1 -o $@.tmp.png && mv $@.tmp.png $@
	@echo "zap: wrote $@"
types: build/types.png

# Strike points (README, "Strike points"): scenes/rods.zap's town, seeds
# 1 to 8, each still prefiltered for the scene's camera, on one sheet.
RODS_SEEDS = 1 2 3 4 5 6 7 8
RODS_CAMERA = --location 0,22,-70 --look-at 0,30,0 --angle 72
build/rods/%/rods.inc: scenes/rods.zap scenes/tree.soft build/zap
	@mkdir -p build/rods/$*
	build/zap bolt $< --seed $* $(RODS_CAMERA) --width 240 --height 180 -o $@
build/rods/%.png: FLAGSET = fast
build/rods/%.png: scenes/rods.pov build/rods/%/rods.inc build/tree.inc build/flags/fast $(TEMPLATES)
	$(call render,scenes/rods.pov,$@,240,180,build/rods/$*,+Lbuild)
build/rods.png: $(RODS_SEEDS:%=build/rods/%.png)
	oiiotool $^ --mosaic 4x2 -o $@.tmp.png && mv $@.tmp.png $@
	@echo "zap: wrote $@"
rods: build/rods.png

preview: build/preview.png

# Thunder (README, "Thunder"): the default scene's, heard at its camera,
# and its picture: the pressure against time over its spectrum against
# time (ffmpeg's showwavespic and showspectrumpic; the spectrum's plot is
# 1024 wide, 142 in from its edge, so the two share their time axis).
build/thunder.wav: scenes/default.zap build/zap
	build/zap thunder scenes/default.zap $(DEFAULT_CAMERA) -o $@
build/thunder.png: build/thunder.wav
	ffmpeg -nostdin -y -loglevel error -i $< -filter_complex \
		"[0:a]aformat=channel_layouts=mono,showwavespic=s=1024x160:colors=white[w];color=c=black:s=1024x160[b];[b][w]overlay[o];[o]pad=width=1308:height=184:x=142:y=24:color=black[t];[0:a]showspectrumpic=s=1024x240:legend=1:fscale=log:stop=4000:color=fire[s];[t][s]vstack" \
		-frames:v 1 $@.tmp.png && mv $@.tmp.png $@
	@echo "zap: wrote $@ (and build/thunder.wav)"
thunder: build/thunder.png

# Figure 2: the same spec under several seeds, side by side.
build/figure2/%/light.inc: scenes/figure2.zap build/zap
	@mkdir -p $(dir $@)
	build/zap bolt scenes/figure2.zap --seed $* -o $@

build/figure2/%/skeleton.png: scenes/figure2.pov build/figure2/%/light.inc build/flags/full $(TEMPLATES)
	$(call render,scenes/figure2.pov,$@,200,480,build/figure2/$*)

build/figure2.png: $(SEEDS:%=build/figure2/%/skeleton.png)
	oiiotool $^ --mosaic 8x1 -o $@.tmp.png && mv $@.tmp.png $@
	@echo "zap: wrote $@"

figure2: build/figure2.png

# Figure 5: the bolt without glow, with a blue glow and with a red glow.
FIGURE5 = none blue red
GLOW_none = 0
GLOW_blue = 1
GLOW_red = 2
build/figure5/%.png: scenes/figure5.pov build/light.inc build/flags/full $(TEMPLATES)
	@mkdir -p build/figure5
	$(call render,scenes/figure5.pov,$@,160,320,build,Declare=Glow=$(GLOW_$*))

build/figure5.png: $(FIGURE5:%=build/figure5/%.png)
	oiiotool $^ --mosaic 3x1 -o $@.tmp.png && mv $@.tmp.png $@
	@echo "zap: wrote $@"

figure5: build/figure5.png

# The stills of the strike and of Figures 6 and 8, and their animations'
# frames, have their bolts prefiltered for their scenes' cameras, one
# include per size, and are rendered with adaptive anti-aliasing for their
# objects' edges (README, "Fast renders").
# The strike's camera is Base + <14, 5, -42> looking at Base + <-6, 0.6
# Height, 0>, Base under strike.zap's target: change both together.
STRIKE_CAMERA  = --location 852,1060,3758 --look-at 832,1062.2,3800 --angle 50
FIGURE6_CAMERA = --location 818,1057.8,3774 --look-at 829,1060.5,3800 --angle 56
build/strike/%/strike.inc: scenes/strike.zap build/zap
	@mkdir -p $(dir $@)
	build/zap bolt scenes/strike.zap $(STRIKE_CAMERA) $(call size_options,$*) -o $@

# Figure 8: lightning over water, lit by its own line lights; its camera is
# light.zap's target + <-40, 8, -200> looking at it + <-5, 22, 0>, as
# scenes/figure8.pov makes it. The strike: a bolt aimed at a pole by its
# target, lighting a shed that casts a shadow.
FIGURE8_CAMERA = --location 790,1063,3600 --look-at 825,1077,3800 --angle 52
build/figure8/%/light.inc: scenes/light.zap build/zap
	@mkdir -p $(dir $@)
	build/zap bolt scenes/light.zap $(FIGURE8_CAMERA) $(call size_options,$*) -o $@

figure8: build/figure8.png
strike: build/strike.png

# Glowing objects (README, "Glowing objects"): an implicit model's include
# is named after it and declares under its name, capitalised.
build/%.inc: scenes/%.soft build/zap
	build/zap model $< --prefix $$(echo $* | sed 's/./\U&/') -o $@

# Figure 7: two soft spheres blending, glowing; Figure 6's still: the
# train at the frame the coach is struck.
build/figure7.png: scenes/figure7.pov build/figure7.inc build/size build/flags/full $(TEMPLATES)
	$(call render,scenes/figure7.pov,$@,$(WIDTH),$(HEIGHT),build)
	@echo "zap: wrote $@"

build/figure6/%/figure6.inc: scenes/figure6.zap build/zap
	@mkdir -p $(dir $@)
	build/zap bolt scenes/figure6.zap $(FIGURE6_CAMERA) $(call size_options,$*) -o $@

# The prefiltered stills, one rule: scenes/NAME.pov with its bolt drawn
# for its camera at the size it renders (build/NAME/WxH/SPEC.inc, SPEC
# SPEC_NAME or NAME) and what NEEDS_NAME lists (found through +Lbuild).
STILLS = figure4 figure8 strike figure6
build/figure4.png: FLAGSET = fast
build/figure8.png build/strike.png build/figure6.png: FLAGSET = objects
$(STILLS:%=build/%.png): build/%.png: scenes/%.pov build/%/$(WIDTH)x$(HEIGHT)/$$(or $$(SPEC_$$*),$$*).inc \
		$$(NEEDS_$$*) build/size build/flags/$$(FLAGSET) $(TEMPLATES)
	$(call render,$<,$@,$(WIDTH),$(HEIGHT),build/$*/$(WIDTH)x$(HEIGHT),$(if $(NEEDS_$*),+Lbuild))
	@echo "zap: wrote $@"

build/negative.png: scenes/negative.pov build/negative.inc build/size build/flags/full $(TEMPLATES)
	$(call render,scenes/negative.pov,$@,$(WIDTH),$(HEIGHT),build)
	@echo "zap: wrote $@"

figure6: build/figure6.png
figure7: build/figure7.png
negative: build/negative.png


# The pictures the README shows, rendered afresh.
PICTURES = default figure2 figure4 figure5 figure8 strike look-seeds look-drops types
# (and own.png: the starter of Your own scene, `zap new` in build/own;
# terrain.png: tests/examples/sunset.pov, a bolt grown onto its islands)
pictures: $(PICTURES:%=build/%.png) build/figure7.png build/negative.png
	mkdir -p scenes/pictures
	cp $(PICTURES:%=build/%.png) scenes/pictures/
	oiiotool build/figure7.png build/negative.png --mosaic 2x1 -o scenes/pictures/figure7-negative.png
	rm -rf build/own && build/zap new storm build/own && $(MAKE) -C build/own
	cp build/own/build/storm.png scenes/pictures/own.png
	build/zap bolt tests/examples/sunset.zap -o build/sunset.inc
	$(POVRAY) +Itests/examples/sunset.pov +Oscenes/pictures/terrain.png +W640 +H480 $(FLAGS_full) \
		+Lbuild +L/usr/share/povray-3.7/scenes +Ltemplates
	$(MAKE) anim SCENE=figure8
	cp build/anim/figure8/sheet.png scenes/pictures/anim-figure8.png
	cp build/anim/figure8/figure8.gif scenes/pictures/anim-figure8.gif
	$(MAKE) anim SCENE=figure6
	cp build/anim/figure6/sheet.png scenes/pictures/anim-figure6.png
	cp build/anim/figure6/figure6.gif scenes/pictures/anim-figure6.gif
	$(MAKE) anim SCENE=storm ANIM_WIDTH=160 ANIM_HEIGHT=120
	cp build/anim/storm/sheet.png scenes/pictures/anim-storm.png
	cp build/anim/storm/storm.gif scenes/pictures/anim-storm.gif

test: build/zap build/O0/zap build/asan/zap build/unit build/asan/unit build/imgcmp build/directives | deps-test
	POVFLAGS='$(POVFLAGS)' FASTFLAGS='$(FASTFLAGS)' sh tests/run.sh

# The randomized shading comparison (README, "Shading"): N cases from
# FIRST (by default a new start every run, printed), each spec seen by
# seven cameras, POV-Ray against zap render; make test runs cases 1-20
# and tests/verify/regressions. Then as many random glowing objects
# (tests/glow/verify.sh), each drawn for three cameras.
N     = 200
FIRST := $(shell date +%s)
$(call check_names,N FIRST)
verify: build/zap build/imgcmp | deps
	@echo "zap: verify cases $(FIRST) to $$(($(FIRST) + $(N) - 1))"
	sh tests/verify.sh $(FIRST) $(N)
	sh tests/glow/verify.sh $(FIRST) $(N)

# Rewrite the golden files from the current build; review them (git diff,
# and open the images) before committing.
goldens: build/zap
	POVFLAGS='$(POVFLAGS)' FASTFLAGS='$(FASTFLAGS)' sh tests/run.sh --goldens

# Fuzzing (README, "Make targets"): a libFuzzer target per parser, built with
# clang under AddressSanitizer and UBSan, each run for FUZZ_TIME seconds
# from a corpus seeded with the test cases; crashes land in build/fuzz/.
FUZZ_TIME  = 180
$(call check_names,FUZZ_TIME)
FUZZ_CC    = clang
FUZZFLAGS  = -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
FUZZ_LIB   = $(LIB)
SEEDS_spec = tests/spec/*.zap scenes/*.zap tests/anim/*.zap tests/light/*.zap tests/shade/*.zap
SEEDS_model = tests/model/*.soft tests/glow/*.soft scenes/*.soft

deps-fuzz:
	@$(call need,$(FUZZ_CC),clang)

build/fuzz/%: tests/fuzz/%.c tests/fuzz/fuzz.h $(FUZZ_LIB) $(HDR) | deps-fuzz
	@mkdir -p build/fuzz
	$(FUZZ_CC) $(FUZZFLAGS) -o $@ $< $(FUZZ_LIB) $(LDLIBS)

fuzz: fuzz-spec fuzz-model

fuzz-spec fuzz-model: fuzz-%: build/fuzz/%
	@mkdir -p build/fuzz/$*-corpus
	@cp $(SEEDS_$*) build/fuzz/$*-corpus/
	@echo "zap: fuzzing the $* parser for $(FUZZ_TIME) s"
	@build/fuzz/$* -max_total_time=$(FUZZ_TIME) -close_fd_mask=2 -print_final_stats=1 \
		-artifact_prefix=build/fuzz/$*- build/fuzz/$*-corpus >build/fuzz/$*.log 2>&1 || \
		{ tail -40 build/fuzz/$*.log; echo "zap: the $* fuzzer found a failure (build/fuzz/$*-*)"; exit 1; }
	@echo "zap: $* fuzzer: $$(grep -E '^#[0-9]+.*DONE' build/fuzz/$*.log | tail -1)"

# Everything a folder made by `zap new` needs: zap, zap.inc and zap.mk, the
# starter's templates, and the manual page.
STARTER = templates/starter/Makefile templates/starter/scene.zap templates/starter/scene.pov templates/starter/scene.ini
$(call check_names,PREFIX $(if $(call given,DESTDIR),DESTDIR))
install: build/zap
	mkdir -p $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/zap/starter $(DESTDIR)$(PREFIX)/share/man/man1
	cp build/zap $(DESTDIR)$(PREFIX)/bin/zap
	cp $(TEMPLATES) templates/zap.mk templates/farm.mk templates/farm.sh $(DESTDIR)$(PREFIX)/share/zap/
	cp $(STARTER) $(DESTDIR)$(PREFIX)/share/zap/starter/
	cp gen/zap.1 $(DESTDIR)$(PREFIX)/share/man/man1/zap.1

# what install copied (the prefix's own folders stay)
uninstall:
	rm -f $(DESTDIR)$(PREFIX)/bin/zap $(DESTDIR)$(PREFIX)/share/man/man1/zap.1
	rm -rf $(DESTDIR)$(PREFIX)/share/zap

build/peak: tests/bench/peak.c | $(DEPS)
	@mkdir -p build
	$(COMPILE) -o $@ tests/bench/peak.c

bench: build/zap build/imgcmp build/peak
	POVENV='$(POVENV)' POVFLAGS='$(POVFLAGS)' sh tests/bench.sh

clean:
	rm -rf build
