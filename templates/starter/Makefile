# @NAME@: a lightning scene made by `zap new` (zap's README, "Your own
# scene").
#   make          build/@NAME@.png (FORMAT=exr: the bolt alone, to composite)
#   make anim     build/anim/@NAME@.gif and .mp4, frame by frame (make -j)
#   make golden   keep build/@NAME@.png as golden/@NAME@.png
#   make check    hold build/@NAME@.png against golden/@NAME@.png (idiff)
# A new size, camera or flags renders again what depends on it, and only
# that. The rules are zap's own (zap.mk, in zap --library).
NAME   = @NAME@
ZAP    = @ZAP@
ZAPLIB = @ZAPLIB@
POVRAY = povray
POVENV = GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1
WIDTH  = 640
HEIGHT = 480
FORMAT = png
ANIM_WIDTH  = 320
ANIM_HEIGHT = 240
# The camera of @NAME@.pov, as zap bolt's options: the bolt is prefiltered
# for it, to the pixels of each size (change both together).
CAMERA = --location -150,15,-800 --look-at 0,200,0 --angle 50
# POV-Ray's flags: a prefiltered bolt needs no anti-aliasing, the scene's
# objects a little (objects); the others as zap's own Makefile has them.
FLAGS_objects = +Q9 +A0.1 +AM2 +R1 -J -D +WT2
FLAGS_full    = +Q9 +A0.0 +AM1 +R3 -J -D +WT2
FLAGS_fast    = +Q9 -A -J -D +WT2
# make check fails where more than FAILPERCENT % of the pixels differ by
# more than FAIL (of 1), or any by more than HARDFAIL.
FAIL        = 0.02
FAILPERCENT = 0.1
HARDFAIL    = 0.25
ANIM_POV    = $(NAME).pov
ANIM_SPEC   = $(NAME).zap
ANIM_DIR    = build/anim
ANIM_CAMERA = $(CAMERA)
CHECK_NAMES = NAME ZAP ZAPLIB WIDTH HEIGHT FORMAT ANIM_POV ANIM_SPEC ANIM_WIDTH ANIM_HEIGHT ANIM_DIR FAIL FAILPERCENT \
	HARDFAIL
CHECK_WORDS = CAMERA ANIM_CAMERA FLAGS_objects FLAGS_full FLAGS_fast
.DEFAULT_GOAL := all
include $(ZAPLIB)/zap.mk
.PHONY: all golden check clean

all: build/$(NAME).$(FORMAT)
	@echo "zap: rendered build/$(NAME).$(FORMAT)"

# the still's bolt, prefiltered for CAMERA at the still's size, made again
# for a new CAMERA (build/camera holds the last)
build/camera: FORCE
	$(call write_changed,$(CAMERA))
build/still/%/$(NAME).inc: $(NAME).zap $(ZAP) build/camera
	@mkdir -p $(dir $@)
	$(ZAP) bolt $(NAME).zap $(CAMERA) $(call size_options,$*) -o $@

build/$(NAME).$(FORMAT): FLAGSET = objects
build/$(NAME).$(FORMAT): $(NAME).pov build/still/$(WIDTH)x$(HEIGHT)/$(NAME).inc build/size build/flags/objects $(ZAPLIB)/zap.inc
	$(call render,$(NAME).pov,$@,$(WIDTH),$(HEIGHT),build/still/$(WIDTH)x$(HEIGHT),$(if $(filter exr,$(FORMAT)),Declare=Zap_Bolt_Only=1))

golden: build/$(NAME).png
	@mkdir -p golden
	cp build/$(NAME).png golden/$(NAME).png
	@echo "zap: golden/$(NAME).png is the golden image now: look at it"

check: build/$(NAME).png
	@[ -f golden/$(NAME).png ] || { echo "zap: no golden/$(NAME).png to check against: make golden first"; exit 1; }
	@st=0; idiff -fail $(FAIL) -failpercent $(FAILPERCENT) -hardfail $(HARDFAIL) golden/$(NAME).png build/$(NAME).png \
		>build/check.log 2>&1 || st=$$?; \
	if [ $$st -gt 1 ]; then cat build/check.log; \
		idiff -abs -scale 10 -od -o build/$(NAME)-diff.png golden/$(NAME).png build/$(NAME).png >/dev/null 2>&1; \
		echo "zap: build/$(NAME).png differs from golden/$(NAME).png; the difference, 10 times: build/$(NAME)-diff.png"; \
		exit 1; fi
	@echo "zap: build/$(NAME).png matches golden/$(NAME).png"

clean:
	rm -rf build
