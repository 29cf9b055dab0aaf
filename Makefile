# Missing Mesh — one Makefile for both builds.
#
#   make            dev build (build/missing-mesh-dev) and packed release (build/missing-mesh)
#   make release    packed release only, with the size report; fails above 65,536 bytes
#   make test       every unit and integration test; ends with "N passed, N failed"
#   make bench      benchmarks (generators, textures, rendering)
#   make play       the same as tools/play.sh: install what is missing, build, play
#   make web        the browser release in build/web/ (Emscripten), size-checked
#
# Conventions that let a module add files without touching this Makefile:
#   src/**/*.c          library code, compiled twice (MM_DEV=1 and MM_DEV=0)
#   src/main/*.c        the two entry points: main_dev.c and main_release.c
#   src/**/*_test.c     unit test, one per module, linked with the dev library
#   tests/*_test.c      integration tests that run the built programs
#   tools/NAME/*.c      build-time program build/tools/NAME (main in main.c);
#                       tools/NAME/*_test.c tests it, linked with its other files
#   bench/*.c           benchmark programs, run by `make bench`
#   src/gfx/shaders/*.glsl  embedded by tools/text2c into build/gen/shaders.h
#   assets/gradients/*.ggr  -> build/gen/gradients.h  (tools/ggr2c)
#   assets/font/font.pbm    -> build/gen/font_data.h  (tools/font2c, checks captions)
#   assets/music/*.song     -> build/gen/song_data.h  (tools/song2c)

CC      ?= cc
BUILD   := build
SIZE_LIMIT := 65536

PKGS      := sdl2 egl
PKG_CFLAGS := $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
STB_CFLAGS := -I/usr/include/stb

WARN    := -Wall -Wextra -Wshadow -Wno-unused-parameter -Werror
STD     := -std=c11 -D_POSIX_C_SOURCE=200809L
INCLUDE := -Isrc -I$(BUILD)/gen

DEV_CFLAGS := $(STD) $(WARN) $(INCLUDE) $(PKG_CFLAGS) $(STB_CFLAGS) -O2 -g -DMM_DEV=1 -MMD -MP
DEV_LIBS   := -lSDL2 -lEGL -lstb -lm

# Release: every flag here removes bytes the intro does not need.
REL_CFLAGS := $(STD) $(WARN) $(INCLUDE) $(PKG_CFLAGS) -Os -DMM_DEV=0 -MMD -MP \
	-ffunction-sections -fdata-sections -fno-asynchronous-unwind-tables \
	-fno-unwind-tables -fno-stack-protector -fno-ident -fomit-frame-pointer \
	-fno-pie -fvisibility=hidden -fmerge-all-constants -fno-plt -fno-math-errno
REL_LDFLAGS := -no-pie -Wl,--gc-sections -Wl,--build-id=none -Wl,-z,norelro \
	-Wl,-z,noseparate-code -Wl,--hash-style=gnu -Wl,--as-needed -Wl,-O1 \
	-Wl,-Map,$(BUILD)/rel/missing-mesh.map
REL_LIBS   := -lSDL2 -lm

# ---------------------------------------------------------------- sources
# The platform backend: src/sys/$(PLATFORM)/ implements sys/sys.h (sdl on
# Linux; win32 and web join later). The dev build's headless GL and its OS
# services (sys/dev.h) are in src/sys/headless/ and src/sys/posix/.
PLATFORM ?= sdl
SYS_DIRS  := $(PLATFORM) headless posix
ALL_SRC   := $(shell find src -name '*.c' | sort)
LIB_SRC   := $(filter-out %_test.c src/main/% src/sys/%,$(ALL_SRC)) \
	$(foreach d,$(SYS_DIRS),$(filter-out %_test.c,$(wildcard src/sys/$(d)/*.c)))
UNIT_TESTS := $(filter %_test.c,$(ALL_SRC)) $(wildcard tests/*_test.c)
TOOL_NAMES := $(notdir $(wildcard tools/*))
TOOL_DIRS  := $(patsubst %/main.c,%,$(wildcard tools/*/main.c))
TOOLS      := $(patsubst tools/%,$(BUILD)/tools/%,$(TOOL_DIRS))
TOOL_TESTS := $(wildcard tools/*/*_test.c)
BENCH_SRC  := $(wildcard bench/*.c)

SHADERS   := $(sort $(wildcard src/gfx/shaders/*.glsl))
GRADIENTS := $(sort $(wildcard assets/gradients/*.ggr))
FONT_SRC  := $(wildcard assets/font/font.pbm)
# Narration sources checked against the font's character set at build time.
TEXT_SRC  := $(wildcard src/story/*text*.h)

GEN := $(BUILD)/gen/shaders.h
ifneq ($(GRADIENTS),)
ifneq ($(wildcard tools/ggr2c/main.c),)
GEN += $(BUILD)/gen/gradients.h
endif
endif
SONG_SRC := $(wildcard assets/music/missing_mesh.song)
ifneq ($(SONG_SRC),)
ifneq ($(wildcard tools/song2c/main.c),)
GEN += $(BUILD)/gen/song_data.h
endif
endif
ifneq ($(FONT_SRC),)
ifneq ($(wildcard tools/font2c/main.c),)
GEN += $(BUILD)/gen/font_data.h
endif
endif

DEV_OBJ := $(patsubst %.c,$(BUILD)/dev/%.o,$(LIB_SRC))
REL_OBJ := $(patsubst %.c,$(BUILD)/rel/%.o,$(LIB_SRC))

.PHONY: all dev release test bench play clean size
.DELETE_ON_ERROR:
.SECONDARY:

all: dev release
dev: $(BUILD)/missing-mesh-dev

# ---------------------------------------------------------------- generated data
$(BUILD)/gen/shaders.h: $(BUILD)/tools/text2c $(SHADERS)
	@mkdir -p $(dir $@)
	$(BUILD)/tools/text2c --glsl -o $@ $(SHADERS)

$(BUILD)/gen/gradients.h: $(BUILD)/tools/ggr2c $(GRADIENTS)
	@mkdir -p $(dir $@)
	$(BUILD)/tools/ggr2c -o $@ $(GRADIENTS)

$(BUILD)/gen/song_data.h: $(BUILD)/tools/song2c $(SONG_SRC)
	@mkdir -p $(dir $@)
	$(BUILD)/tools/song2c -o $@ $(SONG_SRC)

$(BUILD)/gen/font_data.h: $(BUILD)/tools/font2c $(FONT_SRC) assets/font/charset.txt $(TEXT_SRC)
	@mkdir -p $(dir $@)
	$(BUILD)/tools/font2c -o $@ --charset assets/font/charset.txt $(FONT_SRC) $(if $(TEXT_SRC),--check $(TEXT_SRC))

# ---------------------------------------------------------------- tools (host programs)
# tools/common/ is what the converters share (a line reader, FILE:LINE
# errors); every tool links it.
TOOL_COMMON := $(filter-out %_test.c,$(wildcard tools/common/*.c))
define TOOL_RULE
$(BUILD)/tools/$(1): $(filter-out %_test.c,$(wildcard tools/$(1)/*.c)) $(wildcard tools/$(1)/*.h) $(TOOL_COMMON) $(wildcard tools/common/*.h)
	@mkdir -p $$(dir $$@)
	$$(CC) $$(STD) $$(WARN) -O2 -g -Itools/$(1) -Itools/common -Isrc -o $$@ $$(filter %.c,$$^) -lm
endef
$(foreach t,$(notdir $(TOOL_DIRS)),$(eval $(call TOOL_RULE,$(t))))

# ---------------------------------------------------------------- library objects
$(BUILD)/dev/%.o: %.c | $(GEN)
	@mkdir -p $(dir $@)
	$(CC) $(DEV_CFLAGS) -c -o $@ $<

$(BUILD)/rel/%.o: %.c | $(GEN)
	@mkdir -p $(dir $@)
	$(CC) $(REL_CFLAGS) -c -o $@ $<

$(BUILD)/dev/libmm.a: $(DEV_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/rel/libmm.a: $(REL_OBJ)
	@rm -f $@
	ar rcs $@ $^

# ---------------------------------------------------------------- programs
$(BUILD)/missing-mesh-dev: $(BUILD)/dev/src/main/main_dev.o $(BUILD)/dev/libmm.a
	$(CC) -o $@ $^ $(DEV_LIBS)

# The raw release ELF, stripped of everything the loader does not read.
$(BUILD)/rel/missing-mesh.elf: $(BUILD)/rel/src/main/main_release.o $(BUILD)/rel/libmm.a
	$(CC) $(REL_LDFLAGS) -o $@.full $^ $(REL_LIBS)
	strip -s -R .comment -R .note -R .note.ABI-tag -R .note.gnu.property \
		-R .gnu.hash.unused -R .eh_frame -R .eh_frame_hdr -o $@ $@.full

# The packed release: a POSIX sh stub followed by the LZMA stream.
$(BUILD)/missing-mesh: $(BUILD)/rel/missing-mesh.elf tools/pack/stub.sh tools/pack/pack.sh tools/pack/size_report.sh
	sh tools/pack/pack.sh $< $@
	sh tools/pack/size_report.sh $@ $< $(BUILD)/rel/missing-mesh.map $(SIZE_LIMIT)

release: $(BUILD)/missing-mesh

# ---------------------------------------------------------------- web
# make web: the browser release in build/web/ (index.html and one gzipped
# data file; size-checked against size_budget.txt's web line); make web-dev:
# build/web-dev/, the same film with ?t=SECONDS stills for the tests. One
# emcc call each compiles everything with src/sys/web/ as the platform
# (the release's defines, MM_DEV=0). Debian's emscripten finds its
# optimiser's node modules only through NODE_PATH.
EMCC      ?= emcc
WEB_SRC   := $(filter-out %_test.c src/main/% src/sys/%,$(ALL_SRC)) \
	$(filter-out %_test.c,$(wildcard src/sys/web/*.c))
WEB_DEPS  := $(WEB_SRC) $(shell find src -name '*.h') $(GEN)
WEB_FLAGS := -std=c11 $(WARN) $(INCLUDE) -DMM_DEV=0 -Oz -flto -sENVIRONMENT=web -sFILESYSTEM=0 \
	-sMODULARIZE=1 -sEXPORT_NAME=MissingMesh -sALLOW_MEMORY_GROWTH=1 -sMALLOC=emmalloc \
	-sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sASSERTIONS=0 -sSUPPORT_ERRNO=0 -sTEXTDECODER=2
WEB_PACK  := tools/pack/pack_web.sh web/page.html

$(BUILD)/web-build/release/mm.js: src/main/main_release.c $(WEB_DEPS)
$(BUILD)/web-build/dev/mm.js: src/main/main_web_dev.c $(WEB_DEPS)
$(BUILD)/web-build/%/mm.js:
	@mkdir -p $(dir $@)
	NODE_PATH=/usr/share/nodejs $(EMCC) $(WEB_FLAGS) -o $@ $(filter %.c,$^)

$(BUILD)/web/index.html: $(BUILD)/web-build/release/mm.js $(WEB_PACK) tools/pack/size_report_web.sh size_budget.txt
	rm -rf $(BUILD)/web
	sh tools/pack/pack_web.sh $< $(<:.js=.wasm) web/page.html $(BUILD)/web missing-mesh.dat
	sh tools/pack/size_report_web.sh $(BUILD)/web size_budget.txt

$(BUILD)/web-dev/index.html: $(BUILD)/web-build/dev/mm.js $(WEB_PACK)
	rm -rf $(BUILD)/web-dev
	sh tools/pack/pack_web.sh $< $(<:.js=.wasm) web/page.html $(BUILD)/web-dev missing-mesh-dev.dat

.PHONY: web web-dev
web: $(BUILD)/web/index.html
web-dev: $(BUILD)/web-dev/index.html
# The web dev page's entry point, compiled natively too, so the layering
# test reads its symbols like the other entry points'; the tests play both
# pages.
all: $(BUILD)/rel/src/main/main_web_dev.o
test: web web-dev

# ---------------------------------------------------------------- tests
TEST_BINS := $(patsubst %.c,$(BUILD)/tests/%,$(UNIT_TESTS)) \
	$(patsubst %.c,$(BUILD)/tests/%,$(TOOL_TESTS))

$(BUILD)/tests/src/%: src/%.c $(BUILD)/dev/libmm.a
	@mkdir -p $(dir $@)
	$(CC) $(DEV_CFLAGS) -o $@ $< $(BUILD)/dev/libmm.a -lcmocka $(DEV_LIBS)

$(BUILD)/tests/tests/%: tests/%.c tests/test_util.h $(BUILD)/dev/libmm.a
	@mkdir -p $(dir $@)
	$(CC) $(DEV_CFLAGS) -Itests -o $@ $< $(BUILD)/dev/libmm.a -lcmocka $(DEV_LIBS)

# A tool's test links with the tool's files except main.c.
$(BUILD)/tests/tools/%: tools/%.c $(BUILD)/dev/libmm.a $(TOOL_COMMON)
	@mkdir -p $(dir $@)
	$(CC) $(DEV_CFLAGS) -I$(dir $<) -Itools/common -o $@ $< \
		$(sort $(filter-out %_test.c %/main.c,$(wildcard $(dir $<)*.c)) $(TOOL_COMMON)) \
		$(BUILD)/dev/libmm.a -lcmocka $(DEV_LIBS)

test: all $(TEST_BINS) $(TOOLS)
	@sh tests/run.sh $(TEST_BINS)

# ---------------------------------------------------------------- benchmarks
BENCH_BINS := $(patsubst bench/%.c,$(BUILD)/bench/%,$(BENCH_SRC))
$(BUILD)/bench/%: bench/%.c $(BUILD)/dev/libmm.a
	@mkdir -p $(dir $@)
	$(CC) $(DEV_CFLAGS) -o $@ $< $(BUILD)/dev/libmm.a $(DEV_LIBS)

bench: all $(BENCH_BINS)
	@for b in $(BENCH_BINS); do echo "== $$b"; $$b || exit 1; done

size: release

# ---------------------------------------------------------------- playing
play:
	@sh tools/play.sh

clean:
	rm -rf $(BUILD)

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
