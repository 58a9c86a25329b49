# zap.mk: the make rules a scene is rendered by, shared by zap's own
# Makefile and the Makefile `zap new` writes (README, "Your own scene"),
# which includes the installed copy. Set before including it:
#   ZAP, ZAPLIB        the zap program; the folder of zap.inc
#   POVRAY, POVENV     POV-Ray, and the environment it runs in
#   FLAGS_full, FLAGS_fast, FLAGS_objects   POV-Ray's flags, by set
#   WIDTH, HEIGHT      the stills' size
#   ANIM_POV, ANIM_SPEC, ANIM_DIR, ANIM_WIDTH, ANIM_HEIGHT   an animation's
#     scene, its bolt, the folder of its frames, and their size
#   ANIM_CAMERA        zap bolt's camera options to prefilter the frames
#     for (README, "Fast renders"), or nothing
#   ANIM_LISTENER      X,Y,Z where the thunder is heard, or nothing: the
#     camera's --location
#   ANIM_NEEDS, ANIM_LIBS   a frame's other prerequisites, and +L options

.DELETE_ON_ERROR:
.SECONDARY:
.PHONY: anim anim-includes FORCE

# The names and numbers a user sets that reach a recipe's shell command are
# one word of letters, digits and . _ - / + (README, "Files"): a make run
# with any other stops at check_names, before any recipe or include. A
# value from the command line or the environment is checked unexpanded.
SAFE_CHARS = a b c d e f g h i j k l m n o p q r s t u v w x y z \
	A B C D E F G H I J K L M N O P Q R S T U V W X Y Z 0 1 2 3 4 5 6 7 8 9 . _ - / +
comma := ,
# unsafe TEXT,CHARS: what is left of TEXT once CHARS are taken out
unsafe = $(if $(2),$(call unsafe,$(subst $(firstword $(2)),,$(1)),$(wordlist 2,$(words $(2)),$(2))),$(1))
given = $(if $(filter file default,$(origin $(1))),$($(1)),$(value $(1)))
check_names = $(foreach v,$(1),$(if $(or $(call unsafe,$(call given,$(v)),$(SAFE_CHARS)),$(filter-out 1,$(words $(call given,$(v))))),\
	$(error zap: expected $(v) as one word of letters, digits and . _ - / +, found '$(call given,$(v))')))
# check_words VARS: the same for a value of several such words and commas
# (camera options); make splits words at newlines too, so none survives.
check_words = $(foreach v,$(1),$(foreach w,$(call given,$(v)),$(if $(call unsafe,$(w),$(SAFE_CHARS) $(comma)),\
	$(error zap: expected $(v) as words of letters, digits, commas and . _ - / +, found '$(call given,$(v))'))))
# a render's flags: the set FLAGSET names (set per target)
FLAGSET = full
# check_env VARS: words of those and '=' and ':' (an environment for POV-Ray)
check_env = $(foreach v,$(1),$(foreach w,$(call given,$(v)),$(if $(call unsafe,$(w),$(SAFE_CHARS) $(comma) = :),\
	$(error zap: expected $(v) as words of letters, digits and . _ - / + , = :, found '$(call given,$(v))'))))
# The including Makefile lists the variables a user may set, by the names
# the user knows them by, as CHECK_NAMES and CHECK_WORDS (all those above
# that a recipe takes from them); they are checked here, before any rule.
# The lists themselves must be the Makefile's: emptied from the command
# line they would check nothing.
$(foreach v,CHECK_NAMES CHECK_WORDS,$(if $(filter-out file,$(origin $(v))),\
	$(error zap: expected $(v) as the Makefile sets it, found it set from the $(origin $(v)))))
$(call check_names,$(CHECK_NAMES) POVRAY FLAGSET)
$(call check_words,$(CHECK_WORDS) FLAGS_full FLAGS_fast FLAGS_objects ANIM_CAMERA ANIM_NEEDS ANIM_LIBS ANIM_LISTENER)
$(call check_env,POVENV)
include $(ZAPLIB)/farm.mk

# render SCENE, OUTPUT, WIDTH, HEIGHT, LIBRARY-DIR[, MORE-OPTIONS[, FRAME]]:
# POV-Ray with the flags FLAGSET names (full unless a target sets it)
# writes a temporary file that is renamed only when it succeeded; on
# failure make stops with POV-Ray's own log and the scene that failed.
render = $(POVENV) $(POVRAY) +I$(1) +O$(2).tmp$(suffix $(2)) +W$(3) +H$(4) $(FLAGS_$(FLAGSET)) \
	$(if $(filter .exr,$(suffix $(2))),+FE +UA,+FN) +L$(5) +L$(ZAPLIB) $(6) \
	>$(2).log 2>&1 || { cat $(2).log; rm -f $(2).tmp$(suffix $(2)); \
	echo "zap: povray failed rendering $(1) to $(2)$(if $(7), (frame $(7)))"; exit 1; }; \
	mv $(2).tmp$(suffix $(2)) $(2)

# write_changed TEXT: the target holds TEXT (checked names only), its time
# kept when it already did, so what depends on it is remade on a change.
write_changed = @mkdir -p $(dir $@); echo '$(1)' | cmp -s - $@ || echo '$(1)' >$@

# size_options WxH: zap bolt's --width W --height H
size_options = --width $(word 1,$(subst x, ,$(1))) --height $(word 2,$(subst x, ,$(1)))

# The size the stills are rendered at, and each set of POV-Ray's flags,
# rewritten only when it changes, so that a new WIDTH, HEIGHT or flags
# renders again the stills that use them, and only those.
build/size: FORCE
	$(call write_changed,$(WIDTH)x$(HEIGHT))
build/flags/%: FORCE
	$(call write_changed,$(FLAGS_$*))

# Animation (README, "Animation"): ANIM_POV frame by frame, each frame its
# own target with its own include from `zap bolt --frame N`, then the GIF
# and the MP4, named after ANIM_POV, and a contact sheet. The scene
# includes its frames with Zap_Include("NAME"), NAME being ANIM_SPEC's
# name without .zap.
ANIM_INC  = $(basename $(notdir $(ANIM_SPEC)))
ANIM_NAME = $(basename $(notdir $(ANIM_POV)))
ANIM_VIEW = $(if $(strip $(ANIM_CAMERA)),$(strip $(ANIM_CAMERA)) --width $(ANIM_WIDTH) --height $(ANIM_HEIGHT))
ANIM_FLAGSET = $(if $(ANIM_VIEW),objects,full)

# The frame list, the frame rate and the contact sheet's frames (four of
# the leader's, up to the contact, then the trough after it and the next
# three strokes), from the spec's timeline; make rebuilds this file first
# and then reads it.
ifneq ($(filter anim anim-includes farm-status $(ANIM_DIR)/%,$(MAKECMDGOALS)),)
-include $(ANIM_DIR)/frames.mk
endif
$(ANIM_DIR)/frames.mk: $(ANIM_SPEC) $(ZAP)
	@mkdir -p $(ANIM_DIR)
	$(ZAP) timeline $(ANIM_SPEC) >$@.timeline && awk 'NR == 1 { c = $$3; p = $$5; fps = $$9 } \
		/^# sheet/ { for (i = 3; i <= NF; i++) t[++m] = $$i } /^#/ { next } \
		{ f[++n] = sprintf("%03d", $$1) } \
		END { printf "ANIM_FPS = %s\nANIM_FRAMES =", fps; for (i = 1; i <= n; i++) printf " %s", f[i]; \
		      for (k = 1; k <= 4; k++) s[k] = int(k * c / 4 + 0.5); \
		      s[5] = c + int(p / 2); s[6] = c + p; s[7] = c + 2 * p; s[8] = c + 3 * p; \
		      if (m) for (k = 1; k <= 8; k++) s[k] = k <= m ? t[k] : 0; \
		      printf "\nANIM_SHEET ="; \
		      for (k = 1; k <= 8; k++) if (s[k] >= 1 && s[k] <= n && s[k] > last) { printf " %s", f[s[k]]; last = s[k] } \
		      print "" }' $@.timeline >$@.tmp && mv $@.tmp $@; st=$$?; rm -f $@.timeline; exit $$st

# The camera and size the frames' includes were made for, and the flags
# the frames were rendered with, each rewritten only when it changes, so
# that a new view or size makes every frame again and new flags render
# every frame again.
$(ANIM_DIR)/view: $(FARM_FORCE)
	$(call write_changed,$(ANIM_VIEW) $(ANIM_WIDTH)x$(ANIM_HEIGHT))
$(ANIM_DIR)/flags: $(FARM_FORCE)
	$(call write_changed,$(FLAGS_$(ANIM_FLAGSET)))

$(ANIM_DIR)/$(ANIM_INC)-%.inc: $(ANIM_SPEC) $(ANIM_DIR)/view $(ZAP)
	$(ZAP) bolt $(ANIM_SPEC) --frame $* $(ANIM_VIEW) -o $@

# Each frame prints its time and an estimate of the time left: this
# frame's time for each frame not yet written, shared among make's jobs.
ANIM_JOBS = $(or $(patsubst -j%,%,$(filter -j%,$(MAKEFLAGS))),1)
progress = @awk -v t0="$$(cat $@.start)" -v t1="$$(date +%s.%N)" -v done="$$(ls $(ANIM_DIR) | grep -c '^frame-[0-9]*\.png$$')" \
	-v n=$(words $(ANIM_FRAMES)) -v j=$(ANIM_JOBS) 'BEGIN { t = t1 - t0; left = t * (n - done) / j; \
	printf "zap: frame %s in %.1f s, %d of %d done, about %d min %02d s left\n", "$*", t, done, n, left / 60, left % 60 }'; \
	rm -f $@.start

$(ANIM_DIR)/frame-%.png: FLAGSET = $(ANIM_FLAGSET)
$(ANIM_DIR)/frame-%.png: $(ANIM_POV) $(ANIM_DIR)/$(ANIM_INC)-%.inc $(ANIM_DIR)/view $(ANIM_DIR)/flags $(ANIM_NEEDS) \
		$(ZAPLIB)/zap.inc
	$(if $(ZAP_FARM_DRY),@: zap-frame $*)
	@date +%s.%N >$@.start
	$(call render,$(ANIM_POV),$@,$(ANIM_WIDTH),$(ANIM_HEIGHT),$(ANIM_DIR),Declare=Zap_Frame=$* +L$(dir $(ANIM_POV)) $(ANIM_LIBS),$*)
	$(progress)

ANIM_PNGS = $(ANIM_FRAMES:%=$(ANIM_DIR)/frame-%.png)

# Thunder (README, "Thunder"): the bolt's thunder goes into the MP4 (AAC),
# heard at ANIM_LISTENER, else ANIM_CAMERA's --location, in stereo towards
# its --look-at; the last frame is held until the sound ends. A spec
# without metres_per_unit gives silence and a note, no listener no sound
# and a note; THUNDER=1 makes either an error, THUNDER=0 leaves it out.
THUNDER ?=
$(if $(filter-out 0 1,$(call given,THUNDER)),$(error zap: expected THUNDER=1, THUNDER=0 or none, found '$(call given,THUNDER)'))
ANIM_LISTENER ?=
$(if $(filter-out 0 1,$(words $(call given,ANIM_LISTENER))),\
	$(error zap: expected ANIM_LISTENER as one X,Y,Z, found '$(call given,ANIM_LISTENER)'))
anim_hears = $(ANIM_LISTENER)$(filter --location,$(ANIM_CAMERA))
ANIM_SOUND = $(if $(filter 0,$(THUNDER)),,$(if $(anim_hears)$(filter 1,$(THUNDER)),$(ANIM_DIR)/thunder.wav))
$(ANIM_DIR)/sound: FORCE
	$(call write_changed,thunder $(if $(ANIM_SOUND),1,0) $(THUNDER) $(ANIM_LISTENER))
$(ANIM_DIR)/thunder.wav: $(ANIM_SPEC) $(ANIM_DIR)/view $(ANIM_DIR)/sound $(ZAP)
	$(if $(anim_hears),,@echo "zap: expected THUNDER=1 with ANIM_LISTENER=X,Y,Z or a camera's --location in ANIM_CAMERA, found neither" >&2; exit 1)
	$(ZAP) thunder $(ANIM_SPEC) $(ANIM_VIEW) $(if $(ANIM_LISTENER),--listener $(ANIM_LISTENER)) \
		$(if $(filter 1,$(THUNDER)),,--or-silence) -o $@

# the seconds the last frame is held: the sound's length less the frames'
# (the sound first among the MP4's prerequisites, so that a spec it
# cannot be made from stops make before the frames are rendered)
hold = $$(ffprobe -v error -show_entries format=duration -of csv=p=0 $(1) | \
	awk -v n=$(words $(ANIM_FRAMES)) -v fps=$(ANIM_FPS) '{ h = $$1 - n / fps; printf "%.6f", (h > 0 ? h : 0) }')
# (ANIM_SOUND expanded again once every makefile is read, as ANIM_CAMERA may
# be set after this file is included: the shipped scenes' cameras are)
.SECONDEXPANSION:
$(ANIM_DIR)/$(ANIM_NAME).mp4: $$(ANIM_SOUND) $(ANIM_PNGS) $(ANIM_DIR)/sound
	$(if $(ANIM_SOUND)$(filter 0,$(THUNDER)),,@echo "zap: note: the MP4 has no thunder: no ANIM_LISTENER=X,Y,Z nor a --location in ANIM_CAMERA to hear it from (THUNDER=0 leaves it out without this note)" >&2)
	ffmpeg -nostdin -y -loglevel error -framerate $(ANIM_FPS) -start_number 1 -i $(ANIM_DIR)/frame-%03d.png \
		$(if $(ANIM_SOUND),-i $(ANIM_SOUND)) \
		-vf "$(if $(ANIM_SOUND),tpad=stop_mode=clone:stop_duration=$(call hold,$(ANIM_SOUND))$(comma))pad=ceil(iw/2)*2:ceil(ih/2)*2" \
		-c:v libx264 -pix_fmt yuv420p $(if $(ANIM_SOUND),-c:a aac) -movflags +faststart $@.tmp.mp4 && \
		mv $@.tmp.mp4 $@

$(ANIM_DIR)/$(ANIM_NAME).gif: $(ANIM_PNGS)
	ffmpeg -nostdin -y -loglevel error -framerate $(ANIM_FPS) -start_number 1 -i $(ANIM_DIR)/frame-%03d.png \
		-vf "split[a][b];[a]palettegen[p];[b][p]paletteuse" $@.tmp.gif && mv $@.tmp.gif $@

$(ANIM_DIR)/sheet.png: $(ANIM_PNGS)
	oiiotool $(ANIM_SHEET:%=$(ANIM_DIR)/frame-%.png) \
		--mosaic $(if $(filter 8,$(words $(ANIM_SHEET))),4x2,$(words $(ANIM_SHEET))x1) -o $@.tmp.png && mv $@.tmp.png $@

ifneq ($(FARM),slurm)
anim: $$(ANIM_SOUND) $(ANIM_DIR)/$(ANIM_NAME).gif $(ANIM_DIR)/$(ANIM_NAME).mp4 $(ANIM_DIR)/sheet.png
	@echo "zap: wrote $(ANIM_DIR)/$(ANIM_NAME).gif, $(ANIM_NAME).mp4, sheet.png and $(words $(ANIM_FRAMES)) frames"
endif

# The frame includes alone, for POV-Ray's own loop (an .ini of the scene).
anim-includes: $(ANIM_FRAMES:%=$(ANIM_DIR)/$(ANIM_INC)-%.inc)
