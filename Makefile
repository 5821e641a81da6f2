# peel: simulate paint cracking and peeling, render with POV-Ray.
# `make help` lists the targets and variables.

CC ?= cc
CXX ?= c++
ifeq ($(origin CC),default)
CC = cc
endif
# The render variables come from the command line or these defaults, never
# from the environment, and are checked before they reach a shell or
# POV-Ray (below).
$(foreach v,WIDTH HEIGHT QUALITY PAINT BASE AGE FRAMES FPS HOSTS,$(if $(filter environment,$(origin $(v))),$(eval override undefine $(v))))
WIDTH ?= 800
HEIGHT ?= 600
QUALITY ?= final
FRAMES ?= 48
FPS ?= 12
FUZZ_SECONDS ?= 30
RUNS ?= 5
SCALE_MAX ?= 12800000

# The user's CFLAGS, CXXFLAGS, CPPFLAGS and LDFLAGS are honoured (CFLAGS
# replaces the optimisation, -O2 -g; DEBUG=1 makes it -O0 -g). WERROR=1 makes
# warnings errors: the project's own builds and CI use it, users need not.
ifeq ($(DEBUG),1)
CFLAGS ?= -O0 -g
else
CFLAGS ?= -O2 -g
endif
CXXFLAGS ?= $(CFLAGS)
WERROR ?=
$(if $(filter-out 0 1,$(WERROR)),$(error peel: WERROR must be 1 or 0, not '$(WERROR)'))
WARN = -Wall -Wextra -pedantic -Wmissing-prototypes -Wno-format-truncation $(if $(filter 1,$(WERROR)),-Werror)
PEEL_CPPFLAGS = -Iinclude -Isrc -D_POSIX_C_SOURCE=200809L
CFLAGS_ALL = -std=c11 $(WARN) $(PEEL_CPPFLAGS) $(CPPFLAGS) -MMD -MP
CXXFLAGS_ALL = -std=c++17 -Wall -Wextra $(if $(filter 1,$(WERROR)),-Werror) $(PEEL_CPPFLAGS) $(CPPFLAGS) -MMD -MP
OPT = $(CFLAGS)
ifeq ($(FAILALLOC),1)
OPT += -DPEEL_FAIL_ALLOC -fsanitize=address -fno-omit-frame-pointer
LDSAN = -fsanitize=address
B = build/failalloc
else ifeq ($(SANITIZE),1)
OPT += -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
LDSAN = -fsanitize=address,undefined
B = build/san
else
B = build
endif
LIBS = -lconfig -lpng -lm -lpthread
# OpenImageIO is loaded only for textures that are not PNG (src/io/image.h)
OIIO_LIBS = -lOpenImageIO -lOpenImageIO_Util

LIB_SRC = $(wildcard src/*/*.c)
LIB_OBJ = $(LIB_SRC:src/%.c=$(B)/obj/%.o)
TEST_SRC = $(wildcard tests/test_*.c)

.DELETE_ON_ERROR:
.SECONDEXPANSION:
.PHONY: all deps test check stages test-alloc help figures farm-pictures table2 textures meshes bench fuzz clean refresh-references install uninstall FORCE

all: $(B)/peel

# ---- dependencies: Debian packages, installed when missing and root ----
build/.deps-ok: tools/deps.sh
	@mkdir -p build
	@sh tools/deps.sh
	@touch $@
deps: build/.deps-ok

# ---- the simulator ----
$(B)/obj/%.o: src/%.c | build/.deps-ok
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(OPT) -c $< -o $@
$(B)/peel_oiio.so: src/io/image_oiio.cpp | build/.deps-ok
	@mkdir -p $(@D) $(B)/obj/io
	$(CXX) $(CXXFLAGS_ALL) $(CXXFLAGS) $(filter -fsanitize% -fno-omit% -D%,$(OPT)) -fPIC -shared -MF $(B)/obj/io/peel_oiio.d -o $@ $< $(LDFLAGS) $(OIIO_LIBS) $(LDSAN)
$(B)/libpeel.a: $(LIB_OBJ)
	rm -f $@ && ar rcs $@ $^
APP_OBJ = $(patsubst app/%.c,$(B)/obj/app/%.o,$(wildcard app/*.c))
$(B)/obj/app/%.o: app/%.c | build/.deps-ok
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(OPT) -c $< -o $@
$(B)/peel: $(APP_OBJ) $(B)/libpeel.a | $(B)/peel_oiio.so
	$(CC) $(OPT) $(LDFLAGS) $(LDSAN) -o $@ $^ $(LIBS)

# ---- strength textures (committed; `make textures` makes them again) ----
$(B)/mktexture: tools/mktexture.c $(B)/libpeel.a
	$(CC) $(CFLAGS_ALL) $(OPT) $(LDFLAGS) -o $@ $< $(B)/libpeel.a $(LIBS) $(LDSAN)
textures: $(B)/mktexture
	$(B)/mktexture grain 512 512 7 textures/door_strength.png
	$(B)/mktexture weather 256 512 3 textures/shutters_strength.png
	$(B)/mktexture blotch 512 384 5 textures/wall_strength.png
	$(B)/mktexture doorwear 480 420 9 textures/door_wear.png

# ---- meshes of the mesh shape's figures (committed; `make meshes` makes them again) ----
$(B)/lathe: tools/lathe.c | build/.deps-ok
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(OPT) $(LDFLAGS) -o $@ $< -lm $(LDSAN)
LATHE_ARGS = 48 40
meshes: $(B)/lathe
	$(B)/lathe $(LATHE_ARGS) scenes/vase.obj

# ---- simulate, then render ----
# Anti-aliased renders use one thread a process: with two, POV-Ray's
# adaptive sampling now and then differs by a pixel or two between runs, and
# the same inputs must give the same bytes. A still is two processes, a
# band of rows each (tools/render.sh); an animation two processes, half the
# frames each (tools/animate.sh). A frame is anti-aliased as a still is
# (tools/render.sh: +A0.2 +AM2 +R2), so it looks like the still and costs
# what one does.
ifeq ($(QUALITY),draft)
POVQ = +Q9 -A +WT2
else
POVQ = +Q9 +A0.2 +AM2 +R2 +WT1
endif
# Materials per figure, unless PAINT= or BASE= is given.
FIGURES = door door_close shutters shutters_close wall wall_close
paint_door = chalkgreen
base_door = oldwood
paint_shutters = chalkblue
base_shutters = oldwood
paint_wall = rollerpaint
base_wall = limeplaster
paint_primer = gloss
base_primer = wood
paint_wallpaper = weathered
base_wallpaper = plaster
given = $(filter command line override,$(origin $(1)))
# A scene of one's own without PAINT=/BASE= keeps its .pov's own defaults
# (nothing is declared for it; the message says "the .pov's").
paint_of = $(if $(call given,PAINT),$(PAINT),$(paint_$(patsubst %_close,%,$(1))))
base_of = $(if $(call given,BASE),$(BASE),$(base_$(patsubst %_close,%,$(1))))
shown_of = $(or $(call $(1),$(2)),the .pov's)

# Checked with make's own functions, so no value reaches a shell unchecked:
# sizes are 1 to 16384 (plain digits, tested by the shell only once they
# are), QUALITY draft or final, materials
# names of letters, digits, _ and -.
digits := 0 1 2 3 4 5 6 7 8 9
name_chars := $(digits) a b c d e f g h i j k l m n o p q r s t u v w x y z A B C D E F G H I J K L M N O P Q R S T U V W X Y Z _ -
strip_chars = $(if $(2),$(call strip_chars,$(subst $(firstword $(2)),,$(1)),$(wordlist 2,$(words $(2)),$(2))),$(1))
one_word = $(filter 1,$(words $(1)))
is_name = $(and $(call one_word,$(1)),$(if $(call strip_chars,$(1),$(name_chars)),,y))
is_size = $(and $(call one_word,$(1)),$(if $(call strip_chars,$(1),$(digits)),,y),$(filter-out 0%,$(1)),$(shell test $(1) -le 16384 2>/dev/null && echo y))
$(if $(call is_size,$(WIDTH)),,$(error peel: WIDTH must be a whole number of pixels from 1 to 16384, not '$(WIDTH)'))
$(if $(call is_size,$(HEIGHT)),,$(error peel: HEIGHT must be a whole number of pixels from 1 to 16384, not '$(HEIGHT)'))
$(if $(filter draft final,$(QUALITY)),$(if $(call one_word,$(QUALITY)),,$(error peel: QUALITY must be draft or final)),$(error peel: QUALITY must be draft or final, not '$(QUALITY)'))
# AGE a number from 0 to 1 (0, 1, 0.3, .25, 1.0), FRAMES 1 to 9999, FPS 1 to 120
age_rest = $(call strip_chars,$(1),$(digits))
is_age = $(and $(call one_word,$(1)),$(filter-out .,$(1)),$(if $(call age_rest,$(1)),$(filter .,$(call age_rest,$(1))),y),$(or $(filter 0 1 0.% .%,$(1)),$(and $(filter 1.%,$(1)),$(if $(call strip_chars,$(patsubst 1.%,%,$(1)),0),,y))))
$(if $(call given,AGE),$(if $(call is_age,$(AGE)),,$(error peel: AGE must be a number from 0 to 1 (like 0.3), not '$(AGE)')))
is_count = $(and $(call is_size,$(1)),$(shell test $(1) -le $(2) 2>/dev/null && echo y))
$(if $(call is_count,$(FRAMES),9999),,$(error peel: FRAMES must be a whole number from 1 to 9999, not '$(FRAMES)'))
$(if $(call is_count,$(FPS),120),,$(error peel: FPS must be a whole number from 1 to 120, not '$(FPS)'))
$(if $(call given,PAINT),$(if $(call is_name,$(PAINT)),,$(error peel: PAINT must name a material of povray/materials/ (letters, digits, _ and -))))
$(if $(call given,BASE),$(if $(call is_name,$(BASE)),,$(error peel: BASE must name a material of povray/materials/ (letters, digits, _ and -))))

# door.png and door_close.png both come from scenes/door.scene; with AGE=
# from its own folder, build/door_ageAGE.
scene_of = $(patsubst %_close,%,$(1))
age_part = $(if $(call given,AGE),_age$(AGE))
sim_of = build/$(call scene_of,$(1))$(age_part)/stats.json
TEXTURES = $(wildcard textures/*) $(wildcard scenes/*.obj)
# kept: it is the simulation's stamp, not a by-product to clean up
.PRECIOUS: build/%/stats.json build/%/frames.inc
# Two makes of one simulation at once (make door.png twice): the second
# waits for the first (flock on build/.FOLDER.lock, at most
# PEEL_LOCK_WAIT seconds), then makes the target again under the lock, in
# a make of its own that finds it up to date (without flock, util-linux's,
# the second is refused by peel's own lock). $(call locked,FOLDER,COMMAND)
PEEL_LOCK_WAIT = 600
have_flock := $(shell command -v flock 2>/dev/null)
locked = $(if $(or $(PEEL_LOCKED),$(if $(have_flock),,none)),$(2),@mkdir -p build && flock -E 75 -w $(PEEL_LOCK_WAIT) build/.$(1).lock \
  $(MAKE) --no-print-directory PEEL_LOCKED=1 $@ || { rc=$$?; [ $$rc -ne 75 ] || echo "peel: another make has \
  simulated into build/$(1) for $(PEEL_LOCK_WAIT) s (build/.$(1).lock); try again when it is done" >&2; exit $$rc; })
# the distance maps too (Peel_Grime in peel.inc), the cover maps the
# figures' flat paint is shaded from (peel.inc, "Cover") and the crevice
# maps their cracks are darkened from ("Crevices"), and the layer maps
# the close views' paint layer is a height field of ("Thickness"), and the
# lines maps the thin cracks are drawn from ("Lines"); a comma
# in $(call) would split its arguments, so it is a variable
comma := ,
SIM_EXPORTS = distance$(comma)cover$(comma)crevice$(comma)layer$(comma)lines
build/%/stats.json: scenes/%.scene build/peel $(TEXTURES)
	$(call locked,$*,build/peel $< --out build/$* --export $(SIM_EXPORTS) --quiet)
.PRECIOUS: build/%_age$(AGE)/stats.json
build/%_age$(AGE)/stats.json: scenes/%.scene build/peel $(TEXTURES)
	$(call locked,$*_age$(AGE),build/peel $< --out build/$*_age$(AGE) --set age=$(AGE) --export $(SIM_EXPORTS) --quiet)
# the frames of an animation: build/door_framesN (or ..._framesN_ageAGE)
frames_of = build/$(call scene_of,$(1))_frames$(2)$(age_part)/frames.inc
build/%/frames.inc: scenes/$$(firstword $$(subst _frames, ,$$*)).scene build/peel $(TEXTURES)
	$(call locked,$*,build/peel $< --out build/$* --frames $(word 1,$(subst _, ,$(word 2,$(subst _frames, ,$*)))) \
	  $(if $(call given,AGE),--set age=$(AGE)) --quiet)

# ---- install: make install prefix=... (default /usr/local; PREFIX= too) ----
# bindir/peel, bindir/peel-render (tools/render.sh: a .pov of one's own on
# both cores, with datadir/peel/povray on the library path), bindir/peel-film
# (tools/film.sh: the film of a --frames simulation, rendered by
# datadir/peel/animate.sh as make NAME.mp4 renders it), the plugin in
# libdir/peel/ and the POV-Ray side in datadir/peel/povray/ (peel.inc,
# materials/): for povray itself, put that folder on its library path (+L)
# or in its povray.ini. The installed tools find the plugin and the POV-Ray
# side from their own folder, so bindir, libdir and datadir stay bin, lib
# and share of one folder. DESTDIR= stages the whole tree elsewhere.
PREFIX ?= /usr/local
prefix ?= $(PREFIX)
exec_prefix ?= $(prefix)
bindir ?= $(exec_prefix)/bin
libdir ?= $(exec_prefix)/lib
datadir ?= $(prefix)/share
# a folder name reaches the shell only in single quotes, so none may hold
# a quote, $ or a backquote (or a space: make would split it)
bad_dir_chars = $(findstring ',$(1))$(findstring ",$(1))$(findstring $$,$(1))$(findstring `,$(1))$(findstring \,$(1))
# HOSTS=FILE: a render farm, GNU parallel's --sshloginfile (docs/make.md,
# "A render farm"); it reaches the shell in single quotes too
$(if $(HOSTS),$(if $(and $(call one_word,$(HOSTS)),$(if $(call bad_dir_chars,$(HOSTS)),,y)),,$(error peel: HOSTS must be one file name, without spaces, quotes, $$, backquotes or backslashes))$(if $(wildcard $(HOSTS)),,$(error peel: HOSTS=$(HOSTS) is not a file (GNU parallel's --sshloginfile: one host a line))))
$(foreach v,prefix bindir libdir datadir,$(if $(call one_word,$($(v))),,$(error peel: $(v) must be one folder name, without spaces))$(if $(call bad_dir_chars,$($(v))),$(error peel: $(v) must be a folder name without quotes, $$, backquotes or backslashes)))
$(if $(DESTDIR),$(if $(call one_word,$(DESTDIR)),,$(error peel: DESTDIR must be one folder name, without spaces))$(if $(call bad_dir_chars,$(DESTDIR)),$(error peel: DESTDIR must be a folder name without quotes, $$, backquotes or backslashes)))
$(if $(and $(filter %/bin,$(bindir)),$(filter $(patsubst %/bin,%/lib,$(bindir)),$(libdir)),$(filter $(patsubst %/bin,%/share,$(bindir)),$(datadir))),,$(error peel: bindir, libdir and datadir must be bin, lib and share of one folder (the installed peel finds its plugin from its own folder): $(bindir) $(libdir) $(datadir)))
install: $(B)/peel $(B)/peel_oiio.so
	install -d '$(DESTDIR)$(bindir)' '$(DESTDIR)$(libdir)/peel' '$(DESTDIR)$(datadir)/peel/povray/materials'
	install -m 755 $(B)/peel '$(DESTDIR)$(bindir)/peel'
	install -m 755 tools/render.sh '$(DESTDIR)$(bindir)/peel-render'
	install -m 755 tools/film.sh '$(DESTDIR)$(bindir)/peel-film'
	install -m 644 tools/animate.sh '$(DESTDIR)$(datadir)/peel/animate.sh'
	install -m 644 tools/povlog.sh '$(DESTDIR)$(datadir)/peel/povlog.sh'
	install -m 644 tools/farm.sh '$(DESTDIR)$(datadir)/peel/farm.sh'
	install -m 644 $(B)/peel_oiio.so '$(DESTDIR)$(libdir)/peel/peel_oiio.so'
	install -m 644 povray/peel.inc povray/peel_flat.inc povray/peel_curls.inc povray/peel_layered.inc povray/peel_round.inc '$(DESTDIR)$(datadir)/peel/povray/'
	install -m 644 povray/daylight.inc '$(DESTDIR)$(datadir)/peel/povray/daylight.inc'
	install -m 644 povray/hardware.inc povray/crazed.inc povray/edges.inc povray/panels.inc povray/weather.inc povray/paintface.inc '$(DESTDIR)$(datadir)/peel/povray/'
	install -m 644 povray/materials/*.inc '$(DESTDIR)$(datadir)/peel/povray/materials/'
	install -m 644 LICENSE '$(DESTDIR)$(datadir)/peel/LICENSE'
	@echo "peel: installed into $(DESTDIR)$(prefix): render with +L$(datadir)/peel/povray"
uninstall:
	rm -f '$(DESTDIR)$(bindir)/peel' '$(DESTDIR)$(bindir)/peel-render' '$(DESTDIR)$(bindir)/peel-film' '$(DESTDIR)$(libdir)/peel/peel_oiio.so'
	rm -rf '$(DESTDIR)$(datadir)/peel'
	-rmdir '$(DESTDIR)$(libdir)/peel' 2>/dev/null

# The materials reach POV-Ray as strings through a header per picture. Its
# rule always runs but replaces the file only when a setting changed, so
# PAINT=, BASE=, WIDTH=, HEIGHT= and QUALITY= re-render (and never
# re-simulate) exactly when they change; reading the Makefile writes nothing.
hash := \#
settings_text = \#version 3.7;\n// $(call paint_of,$(1)) $(call base_of,$(1)) $(WIDTH)x$(HEIGHT) $(QUALITY) age $(or $(AGE),scene)\n$(if $(call paint_of,$(1)),$(hash)declare Peel_Paint_File = "materials/$(call paint_of,$(1)).inc";\n)$(if $(call base_of,$(1)),$(hash)declare Peel_Base_File = "materials/$(call base_of,$(1)).inc";\n)$(if $(call given,AGE),$(hash)declare Peel_Age = $(AGE);\n)
build/render/%.settings.inc: FORCE
	@mkdir -p $(@D) && printf '$(call settings_text,$*)' > $@.new
	@cmp -s $@.new $@ && rm -f $@.new || mv -f $@.new $@
FORCE:
.PRECIOUS: build/render/%.settings.inc

check_materials = $(if $(call paint_of,$(1)),test -f povray/materials/$(call paint_of,$(1)).inc || { echo "peel: no paint povray/materials/$(call paint_of,$(1)).inc"; exit 1; };) \
  $(if $(call base_of,$(1)),test -f povray/materials/$(call base_of,$(1)).inc || { echo "peel: no base povray/materials/$(call base_of,$(1)).inc"; exit 1; };) true

# a close view includes its far view's .pov (wall_close.pov: wall.pov)
far_pov_of = $(if $(filter %_close,$(1)),$(wildcard povray/$(patsubst %_close,%,$(1)).pov))
%.png: povray/%.pov $$(call sim_of,$$*) $$(call far_pov_of,$$*) $(wildcard povray/*.inc) $(wildcard povray/materials/*.inc) \
       build/render/%.settings.inc tools/render.sh
	@$(call check_materials,$*)
	@$(if $(FARM_QUEUE),echo '$* $(dir $(call sim_of,$*))' >> '$(FARM_QUEUE)/jobs' && exit 0;) \
	  echo "povray: rendering $@ ($(WIDTH)x$(HEIGHT), $(QUALITY), $(call shown_of,paint_of,$*) on $(call shown_of,base_of,$*))"
	@$(if $(FARM_QUEUE),exit 0;) start=$$(date +%s.%N); sh tools/render.sh -W $(WIDTH) -H $(HEIGHT) -q $(QUALITY) -L povray \
	  -L $(dir $(call sim_of,$*)) -I build/render/$*.settings.inc -l build/render/$*.log -s build/render/$*.split $< $@ >/dev/null && \
	  echo "$$(date +%s.%N) $$start" | awk '{printf "%.2f\n", $$1 - $$2}' > build/render/$*.seconds

# ---- aging: NAME.mp4, NAME.gif (FRAMES=, FPS=) and NAME_aging.png ----
# One simulation through the frames (build/peel --frames), the frames
# rendered two at a time and joined by tools/animate.sh. The stamp below
# re-renders when FRAMES or FPS change, as the settings header does for the
# rest.
build/render/%.anim: FORCE
	@mkdir -p $(@D) && printf '$(FRAMES) $(FPS)\n' > $@.new
	@cmp -s $@.new $@ && rm -f $@.new || mv -f $@.new $@
.PRECIOUS: build/render/%.anim
AGING_FRAMES = 5
aging_size = $(if $(call given,WIDTH),$(WIDTH),400) $(if $(call given,HEIGHT),$(HEIGHT),300)
ANIM_DEPS = $(wildcard povray/peel*.inc) $(wildcard povray/materials/*.inc) tools/animate.sh
animate = $(call check_materials,$(1)) && POV=povray/$(1).pov SIM=$(dir $(call frames_of,$(1),$(2))) \
  FRAMES=$(2) FPS=$(FPS) OUT=$(3) WIDTH=$(word 1,$(4)) HEIGHT=$(word 2,$(4)) POVQ='$(POVQ)' \
  SETTINGS=build/render/$(1).settings.inc LOG=build/render/$(notdir $(3)).log HOSTS='$(HOSTS)' sh tools/animate.sh
%.mp4: povray/%.pov $$(call frames_of,$$*,$(FRAMES)) $(ANIM_DEPS) build/render/%.settings.inc build/render/%.anim
	@PEEL_EXTRA_PACKAGES=ffmpeg sh tools/deps.sh
	@$(call animate,$*,$(FRAMES),$@,$(WIDTH) $(HEIGHT))
%.gif: povray/%.pov $$(call frames_of,$$*,$(FRAMES)) $(ANIM_DEPS) build/render/%.settings.inc build/render/%.anim
	@PEEL_EXTRA_PACKAGES=ffmpeg sh tools/deps.sh
	@$(call animate,$*,$(FRAMES),$@,$(WIDTH) $(HEIGHT))
%_aging.png: povray/%.pov $$(call frames_of,$$*,$(AGING_FRAMES)) $(ANIM_DEPS) build/render/%.settings.inc
	@$(call animate,$*,$(AGING_FRAMES),$@,$(aging_size))

# ---- the paper's figure set ----
# figures.png: one row a scene, the strength texture beside its far and
# close views, as in the paper's Figures 8 to 10.
FIGURE_PNGS = $(addsuffix .png,$(FIGURES))
SHEET_H = 300
figures.png: $(FIGURE_PNGS) textures/door_strength.png textures/shutters_strength.png textures/wall_strength.png
	oiiotool textures/door_strength.png --ch Y,Y,Y --fit:pad=1 400x$(SHEET_H) door.png --resize 0x$(SHEET_H) door_close.png --resize 0x$(SHEET_H) \
	  textures/shutters_strength.png --ch Y,Y,Y --fit:pad=1 400x$(SHEET_H) shutters.png --resize 0x$(SHEET_H) shutters_close.png --resize 0x$(SHEET_H) \
	  textures/wall_strength.png --ch Y,Y,Y --fit:pad=1 400x$(SHEET_H) wall.png --resize 0x$(SHEET_H) wall_close.png --resize 0x$(SHEET_H) \
	  --mosaic:pad=6 3x3 -d uint8 --eraseattrib ".*" --nosoftwareattrib -o build/render/figures.tmp.png
	mv -f build/render/figures.tmp.png $@
FIGURE_SET = $(FIGURE_PNGS) pipe.png vase.png crate.png ball.png flakes.png flakes_close.png primer.png primer_close.png wallpaper.png wallpaper_close.png
ifeq ($(HOSTS),)
figures: figures.png $(FIGURE_SET)
else
# on a render farm (docs/make.md, "A render farm"): the pictures one a job
# on the hosts, then the sheet here
figures:
	@$(MAKE) --no-print-directory farm-pictures PICTURES='$(FIGURE_SET)'
	@$(MAKE) --no-print-directory figures HOSTS=
endif
# farm-pictures PICTURES='a.png b.png' HOSTS=FILE: the pictures that are
# out of date simulated here, then rendered one a job on the hosts
# (tools/figures.sh): a sub-make with FARM_QUEUE= lists them instead of
# rendering them.
FARM_QUEUE ?=
$(if $(FARM_QUEUE),$(if $(and $(call one_word,$(FARM_QUEUE)),$(if $(call bad_dir_chars,$(FARM_QUEUE)),,y)),,$(error peel: FARM_QUEUE must be one folder name without quotes)))
farm-pictures:
	$(if $(HOSTS),,$(error peel: farm-pictures needs HOSTS=FILE (docs/make.md, "A render farm")))
	$(foreach p,$(PICTURES),$(if $(and $(filter %.png,$(p)),$(call is_name,$(p:.png=))),,$(error peel: PICTURES are pictures NAME.png (letters, digits, _ and -), not '$(p)')))
	@rm -rf build/render/farm && mkdir -p build/render/farm && : > build/render/farm/jobs
	@$(MAKE) --no-print-directory FARM_QUEUE=build/render/farm HOSTS= $(PICTURES)
	@HOSTS='$(HOSTS)' WIDTH=$(WIDTH) HEIGHT=$(HEIGHT) QUALITY=$(QUALITY) sh tools/figures.sh build/render/farm

$(B)/bench_writers: tools/bench_writers.c $(B)/libpeel.a
	$(CC) $(CFLAGS_ALL) $(OPT) $(LDFLAGS) -o $@ $< $(B)/libpeel.a $(LIBS) $(LDSAN)
bench: $(B)/peel $(B)/bench_writers
	@PEEL_EXTRA_PACKAGES=gmic sh tools/deps.sh || echo "peel: without gmic, the G'MIC case is not measured"
	@B=$(B) RUNS=$(RUNS) SCALE_MAX=$(SCALE_MAX) sh tools/bench.sh

table2: build/door/stats.json build/shutters/stats.json build/wall/stats.json
	@sh tools/table2.sh

# ---- fuzzing: tests/fuzz/fuzz.mk ----
include tests/fuzz/fuzz.mk

# ---- tests ----
TEST_BIN = $(B)/tests/unit
$(TEST_BIN): $(TEST_SRC) $(wildcard tests/*.h) $(B)/libpeel.a
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(OPT) $(LDFLAGS) -Itests -o $@ $(TEST_SRC) $(B)/libpeel.a $(LIBS) -lcriterion -lcjson $(LDSAN)
test: $(TEST_BIN) $(B)/peel stages
	@B=$(B) sh tests/run.sh
check: test

# every include follows the stages' order (tools/stages.sh)
stages:
	@sh tools/stages.sh

# every allocation failing in turn (tests/failalloc.sh)
test-alloc:
	@$(MAKE) -s FAILALLOC=1 build/failalloc/peel
	@sh tests/failalloc.sh

help:
	@echo "targets:"
	@echo "  make               build the simulator, build/peel (and build/peel_oiio.so, for non-PNG textures)"
	@echo "  make door.png      simulate scenes/door.scene (when it changed) and render povray/door.pov"
	@echo "  make door_close.png  the close view (also shutters.png, wall.png and their _close)"
	@echo "  make door.png AGE=0.3   the door younger: 0 fresh paint ... 1 the whole run (build/door_age0.3)"
	@echo "  make door.mp4      the door aging: FRAMES=$(FRAMES) frames of one simulation, FPS=$(FPS) (ffmpeg; door.gif too)"
	@echo "  make door_aging.png  five frames of the aging side by side (400x300 each unless WIDTH/HEIGHT)"
	@echo "  make plain.png     scenes/plain.scene: a board of nothing but a size, the defaults' look"
	@echo "  make pipe.png      scenes/pipe.scene: a painted pipe, a surface of shape cylinder"
	@echo "  make vase.png      scenes/vase.scene: a painted vase, a surface of shape mesh (scenes/vase.obj)"
	@echo "  make crate.png     scenes/crate.scene: a painted crate, a surface of shape box"
	@echo "  make ball.png      scenes/ball.scene: a painted ball, a surface of shape sphere"
	@echo "  make flakes.png    scenes/flakes.scene: brittle paint breaking off, the chips on the ground (and flakes_close.png)"
	@echo "  make primer.png    scenes/primer.scene: the door, a top coat over a primer over wood (and primer_close.png)"
	@echo "  make wallpaper.png  scenes/wallpaper.scene: paint over wallpaper over plaster (and wallpaper_close.png)"
	@echo "  make figures       the paper's figure set: six pictures and figures.png (HOSTS=FILE: on a render farm)"
	@echo "  make table2        the paper's Table 2 beside our figures"
	@echo "  make textures      make the strength textures of textures/ again"
	@echo "  make meshes        make the vase's mesh, scenes/vase.obj, again (tools/lathe.c)"
	@echo "  make bench         the performance benchmark (build/bench.json; RUNS=$(RUNS) runs a case, SCALE_MAX=$(SCALE_MAX) cells)"
	@echo "  make fuzz          libFuzzer over scene parsing, texture loading and OBJ reading (FUZZ_SECONDS=$(FUZZ_SECONDS) each)"
	@echo "  make test          every test; ends with 'N passed, N failed' (make check: the same)"
	@echo "  make stages        check that every include follows the stages' order (src/core ... src/run)"
	@echo "  make test-alloc    the allocation-failure test (every allocation failing in turn)"
	@echo "  make install       prefix=$(prefix) (or PREFIX=; DESTDIR= to stage): bin/peel, bin/peel-render,"
	@echo "                     bin/peel-film, lib/peel/peel_oiio.so, share/peel/povray/ (make uninstall)"
	@echo "  make refresh-references  new golden files and reference images after a deliberate change"
	@echo "  make deps          install the Debian packages peel needs (as root)"
	@echo "  make clean         remove build/ and the rendered pictures"
	@echo "variables:"
	@echo "  PAINT= BASE=   materials from povray/materials/ (each figure has its own default)"
	@echo "                 (render variables are read from the command line only, and checked)"
	@echo "  WIDTH=$(WIDTH) HEIGHT=$(HEIGHT) QUALITY=$(QUALITY) (draft|final)"
	@echo "  AGE=0..1 (the scene's own age when not given)  FRAMES=$(FRAMES) FPS=$(FPS) (NAME.mp4, NAME.gif)"
	@echo "  HOSTS=FILE     a render farm (GNU parallel's --sshloginfile) for NAME.mp4 and figures (docs/make.md)"
	@echo "  DEBUG=1 (no optimisation)  SANITIZE=1 (AddressSanitizer + UBSan, in build/san)"
	@echo "  CFLAGS= CPPFLAGS= LDFLAGS= CXXFLAGS= (honoured; CFLAGS replaces -O2 -g)  WERROR=1 (warnings are errors: CI)"

clean:
	rm -rf build door.png door_close.png shutters.png shutters_close.png wall.png wall_close.png figures.png plain.png pipe.png vase.png crate.png ball.png flakes.png flakes_close.png primer.png primer_close.png wallpaper.png wallpaper_close.png \
	  $(wildcard *_aging.png *.mp4 *.gif)

-include $(wildcard $(B)/obj/*/*.d) $(wildcard $(B)/tests/*.d)

# After a deliberate change of the model or the writers: new golden files
# and reference images for the end-to-end checks (tests/e2e/) (look at the picture before committing).
include tests/ref/povray.mk
refresh-references: $(B)/peel
	rm -rf build/refresh && $(B)/peel tests/scenes/tiny.scene --out build/refresh --quiet
	cp build/refresh/tiny.inc tests/golden/tiny.inc
	cp build/refresh/tiny_curls.inc tests/golden/tiny_curls.inc
	cp build/refresh/cracks.json tests/golden/tiny_cracks.json
	cd build/refresh && cat tiny.inc tiny_curls.inc cracks.json tiny_a_mask.png tiny_b_mask.png | sha256sum | cut -c1-64 > ../../tests/golden/tiny.sha256
	cd build/refresh && povray -D +I../../tests/scenes/tiny.pov +Otiny_raw.png $(REF_TINY_POV) \
	  +L../../povray +L. > pov.log 2>&1
	oiiotool build/refresh/tiny_raw.png --eraseattrib ".*" --nosoftwareattrib -o tests/ref/tiny.png
	printf '#version 3.7;\n' > build/refresh/none.inc
	for fig in door shutters wall; do \
	  $(B)/peel scenes/$$fig.scene --out build/refresh/$$fig --export $(SIM_EXPORTS) --quiet && \
	  povray -D +Ipovray/$$fig.pov +Obuild/refresh/$${fig}_raw.png $(REF_FIGURE_POV) +Lpovray +Lbuild/refresh/$$fig \
	    +HIbuild/refresh/none.inc > build/refresh/$$fig.log 2>&1 && \
	  oiiotool build/refresh/$${fig}_raw.png --eraseattrib ".*" --nosoftwareattrib -o tests/ref/$${fig}_small.png || exit 1; \
	done
	@echo "refreshed tests/golden/ and tests/ref/ (tiny, door_small, shutters_small, wall_small)"
