# farm.mk: make anim FARM=slurm (README, "Frames on a cluster"), included by
# zap.mk. The frames make would render locally are listed by make itself
# (a dry run), submitted as one Slurm job array whose tasks make those very
# frame targets, then a job after it makes the GIF, the MP4 and the sheet
# (farm.sh). make farm-status reports the frames.
#   FARM        slurm, or nothing: render here
#   FARM_CHUNK  frames per task (short frames amortise POV-Ray's start-up)
#   FARM_ARGS   options for sbatch: partition, account, time
#   FARM_CPUS   cores a task asks for: the threads POV-Ray's flags give it
FARM       =
FARM_CHUNK = 1
FARM_ARGS  =
FARM_CPUS  = $(or $(patsubst +WT%,%,$(filter +WT%,$(FLAGS_$(ANIM_FLAGSET)))),1)
.PHONY: farm-status

$(if $(or $(filter-out slurm,$(call given,FARM)),$(filter-out 0 1,$(words $(call given,FARM)))),\
	$(error zap: expected FARM=slurm or no FARM, found FARM='$(call given,FARM)'))
# check_count VARS: each a whole number above 0, one word of digits
check_count = $(foreach v,$(1),$(if $(or $(call unsafe,$(call given,$(v)),0 1 2 3 4 5 6 7 8 9),\
	$(filter-out 1,$(words $(call given,$(v)))),$(filter 0%,$(call given,$(v)))),\
	$(error zap: expected $(v) a whole number above 0, found '$(call given,$(v))')))
$(call check_count,FARM_CHUNK FARM_CPUS)
$(call check_env,FARM_ARGS)
# The tasks run the folder's own Makefile without make's options: -B
# would list every frame for tasks that then render none.
ifeq ($(FARM),slurm)
ifneq ($(filter anim,$(MAKECMDGOALS)),)
$(if $(shell command -v sbatch),,$(error zap: FARM=slurm needs Slurm's sbatch on the PATH: apt-get install slurm-client \
	(or the cluster's own), or add the folder that holds it to PATH))
$(if $(findstring B,$(filter-out -% %=%,$(firstword $(MAKEFLAGS)))),\
	$(error zap: expected no -B with FARM=slurm, found it: remove the frames to render again instead))
$(if $(filter-out Makefile makefile GNUmakefile,$(notdir $(firstword $(MAKEFILE_LIST)))),\
	$(error zap: expected FARM=slurm from the folder's own Makefile, found -f $(firstword $(MAKEFILE_LIST))))
endif
endif

# The dry run (ZAP_FARM_DRY) takes view and flags as they stand, just
# brought up to date, and prints ": zap-frame N" for each frame it would
# render; only it runs under make -n, so make -n submits nothing. A task
# (ZAP_FARM_TASK) leaves the checks of what is installed to the submitter.
FARM_FORCE = $(if $(ZAP_FARM_DRY),,FORCE)

ifeq ($(FARM),slurm)
anim: $(ZAP) $(ANIM_DIR)/frames.mk $(ANIM_DIR)/view $(ANIM_DIR)/flags $(ANIM_NEEDS) $(ZAPLIB)/zap.inc
	@mkdir -p $(ANIM_DIR)/farm && $(MAKE) -n --no-print-directory FARM= ZAP_FARM_DRY=1 $(ANIM_PNGS) \
		>$(ANIM_DIR)/farm/dry-run || { rm -f $(ANIM_DIR)/farm/dry-run; exit 1; }
	@sh $(ZAPLIB)/farm.sh submit $(ANIM_DIR) $(ANIM_NAME) $(FARM_CHUNK) $(FARM_CPUS) $(FARM_ARGS)
endif

farm-status: $(ANIM_DIR)/frames.mk
	@sh $(ZAPLIB)/farm.sh status $(ANIM_DIR) $(ANIM_FRAMES)
