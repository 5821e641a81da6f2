# peel: simulate paint cracking and peeling, render with POV-Ray.
# `make help` lists the targets and variables.

CC ?= cc
CXX ?= c++
ifeq ($(origin CC),default)
CC = cc
endif
PAINT ?= gloss
BASE ?= wood
WIDTH ?= 800
HEIGHT ?= 600
QUALITY ?= final
FUZZ_SECONDS ?= 30

WARN = -Wall -Wextra -pedantic -Wmissing-prototypes -Werror -Wno-format-truncation
CFLAGS_ALL = -std=c11 $(WARN) -Iinclude -D_POSIX_C_SOURCE=200809L -MMD -MP
CXXFLAGS_ALL = -std=c++17 -Wall -Wextra -Werror -Iinclude -MMD -MP
ifeq ($(DEBUG),1)
OPT = -O0 -g
else
OPT = -O2 -g
endif
ifeq ($(SANITIZE),1)
OPT += -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
LDSAN = -fsanitize=address,undefined
B = build/san
else
B = build
endif
LIBS = -lconfig -lOpenImageIO -lOpenImageIO_Util -lstdc++ -lm

LIB_SRC = $(filter-out src/main.c,$(wildcard src/*.c))
LIB_OBJ = $(LIB_SRC:src/%.c=$(B)/obj/%.o) $(B)/obj/image.o
TEST_SRC = $(wildcard tests/test_*.c)

.DELETE_ON_ERROR:
.SECONDEXPANSION:
.PHONY: all deps test help figures clean refresh-references

all: $(B)/peel

# ---- dependencies: Debian packages, installed when missing and root ----
DEB_PACKAGES = gcc g++ make pkg-config libconfig-dev libcjson-dev libcriterion-dev \
  libopenimageio-dev openimageio-tools povray povray-includes
build/.deps-ok: Makefile
	@mkdir -p build
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "peel: installing $$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null || exit 1; \
	  else \
	    echo "peel: missing Debian packages; run:"; \
	    echo "  sudo apt-get install -y $$missing"; exit 1; \
	  fi; \
	fi
	@touch $@
deps: build/.deps-ok

# ---- the simulator ----
$(B)/obj/%.o: src/%.c | build/.deps-ok
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(OPT) -c $< -o $@
$(B)/obj/image.o: src/image.cpp | build/.deps-ok
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS_ALL) $(OPT) -c $< -o $@
$(B)/libpeel.a: $(LIB_OBJ)
	rm -f $@ && ar rcs $@ $^
$(B)/peel: $(B)/obj/main.o $(B)/libpeel.a
	$(CC) $(OPT) $(LDSAN) -o $@ $^ $(LIBS)

# ---- simulate, then render ----
# door.png and door_close.png both come from scenes/door.scene.
sim_of = build/$(subst _close,,$(1))/stats.json
TEXTURES = $(wildcard textures/*)
# kept: it is the simulation's stamp, not a by-product to clean up
.PRECIOUS: build/%/stats.json
build/%/stats.json: scenes/%.scene build/peel $(TEXTURES)
	build/peel $< --out build/$* --quiet

ifeq ($(QUALITY),draft)
POVQ = +Q9 -A
else
POVQ = +Q9 +A0.05 +AM2 +R3
endif
# The materials are passed as strings through a header; it is rewritten
# only when a render setting changes, so PAINT=, BASE=, WIDTH=, HEIGHT= and
# QUALITY= re-render (and never re-simulate) exactly when they change.
RENDER_HDR = build/render/settings.inc
RENDER_TEXT = \#version 3.7;\n// $(PAINT) $(BASE) $(WIDTH)x$(HEIGHT) $(QUALITY)\n\#declare Peel_Paint_File = "materials/$(PAINT).inc";\n\#declare Peel_Base_File = "materials/$(BASE).inc";\n
ifeq ($(filter clean help deps,$(MAKECMDGOALS)),)
$(shell mkdir -p build/render && printf '$(RENDER_TEXT)' > $(RENDER_HDR).new && \
  { cmp -s $(RENDER_HDR).new $(RENDER_HDR) && rm -f $(RENDER_HDR).new || mv -f $(RENDER_HDR).new $(RENDER_HDR); })
endif

%.png: povray/%.pov $$(call sim_of,$$*) povray/peel.inc $(wildcard povray/materials/*.inc) \
       $(RENDER_HDR)
	@test -f povray/materials/$(PAINT).inc || { echo "peel: no paint povray/materials/$(PAINT).inc"; exit 1; }
	@test -f povray/materials/$(BASE).inc || { echo "peel: no base povray/materials/$(BASE).inc"; exit 1; }
	@echo "povray: rendering $@ ($(WIDTH)x$(HEIGHT), $(QUALITY))"
	@povray -D +WT2 +I$< +Obuild/render/$*.tmp.png +W$(WIDTH) +H$(HEIGHT) $(POVQ) +FN16 \
	  +Lpovray +L$(dir $(call sim_of,$*)) +HI$(RENDER_HDR) \
	  > build/render/$*.log 2>&1 || { tail -20 build/render/$*.log; rm -f build/render/$*.tmp.png; exit 1; }
	@oiiotool build/render/$*.tmp.png --eraseattrib ".*" --nosoftwareattrib -d uint8 -o build/render/$*.clean.png
	@rm -f build/render/$*.tmp.png
	@mv -f build/render/$*.clean.png $@

# ---- tests ----
TEST_BIN = $(B)/tests/unit
$(TEST_BIN): $(TEST_SRC) tests/support.h $(B)/libpeel.a
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(OPT) -Itests -o $@ $(TEST_SRC) $(B)/libpeel.a $(LIBS) -lcriterion -lcjson $(LDSAN)
test: $(TEST_BIN) $(B)/peel
	@B=$(B) sh tests/run.sh

help:
	@echo "targets:"
	@echo "  make               build the simulator, build/peel"
	@echo "  make door.png      simulate scenes/door.scene (when it changed) and render povray/door.pov"
	@echo "  make door_close.png  the close view"
	@echo "  make test          every test; ends with 'N passed, N failed'"
	@echo "  make deps          install the Debian packages peel needs (as root)"
	@echo "  make clean         remove build/ and the rendered pictures"
	@echo "variables:"
	@echo "  PAINT=$(PAINT) BASE=$(BASE)   materials from povray/materials/"
	@echo "  WIDTH=$(WIDTH) HEIGHT=$(HEIGHT) QUALITY=$(QUALITY) (draft|final)"
	@echo "  DEBUG=1 (no optimisation)  SANITIZE=1 (AddressSanitizer + UBSan, in build/san)"

clean:
	rm -rf build door.png door_close.png shutters.png shutters_close.png wall.png wall_close.png figures.png

-include $(wildcard $(B)/obj/*.d) $(wildcard $(B)/tests/*.d)

# After a deliberate change of the model or the writers: new golden files
# and reference image for tests/e2e.sh (look at the picture before committing).
refresh-references: $(B)/peel
	rm -rf build/refresh && $(B)/peel tests/scenes/tiny.scene --out build/refresh --quiet
	cp build/refresh/tiny.inc tests/golden/tiny.inc
	cp build/refresh/cracks.json tests/golden/tiny_cracks.json
	cd build/refresh && cat tiny.inc cracks.json tiny_a_mask.png tiny_b_mask.png | sha256sum | cut -c1-64 > ../../tests/golden/tiny.sha256
	cd build/refresh && povray -D +WT2 +I../../tests/scenes/tiny.pov +Otiny_raw.png +W240 +H160 +A0.1 +AM2 +R2 \
	  +L../../povray +L. > pov.log 2>&1
	oiiotool build/refresh/tiny_raw.png --eraseattrib ".*" --nosoftwareattrib -o tests/ref/tiny.png
	@echo "refreshed tests/golden/ and tests/ref/tiny.png"
