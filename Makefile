# Missing Mesh — one Makefile for both builds.
#
#   make            dev build (build/missing-mesh-dev) and packed release (build/missing-mesh)
#   make release    the packed Linux and Windows releases only, with their size
#                   reports; fails when either is above its number in size_budget.txt
#   make test       every unit and integration test; ends with "N passed, N failed"
#   make bench      benchmarks (generators, textures, rendering)
#   make mutate     puts deliberate bugs in a scratch copy one at a time and
#                   prints how many the tests catch (tools/mutate/; not in CI)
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
# The size ledger: the most bytes each release may take (one file, read by
# this gate and by the tests).
SIZE_BUDGET := size_budget.txt
SIZE_LIMIT := $(shell awk '$$1 == "linux" { print $$2 }' $(SIZE_BUDGET))

PKGS      := sdl2 egl
PKG_CFLAGS := $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
STB_CFLAGS := -I/usr/include/stb

WARN    := -Wall -Wextra -Wshadow -Wno-unused-parameter -Werror
STD     := -std=c11 -D_POSIX_C_SOURCE=200809L
INCLUDE := -Isrc -I$(BUILD)/gen

DEV_CFLAGS := $(STD) $(WARN) $(INCLUDE) $(PKG_CFLAGS) $(STB_CFLAGS) -O2 -g -DMM_DEV=1 -MMD -MP
DEV_LIBS   := -lSDL2 -lEGL -lstb -lm

# Release: every flag here removes bytes the intro does not need, measured
# after packing (issue 12; the README's Size section). REL_OPT is used to
# compile and to link: link-time optimisation in one partition sees the whole
# program (inlining and dropping across modules, -2,800 bytes packed);
# instructions left in source order repeat better than scheduled ones
# (-fno-schedule-insns2, -1,600); compare chains beat jump tables (-40); -Oz,
# the other -fno- passes and ABI data alignment each make code that packs
# smaller, though not always smaller raw (together -950; measured one at a
# time, then together). -g1 only adds line tables, which strip
# removes: the size report reads them to find each instruction's module.
REL_OPT := -Oz -flto=auto -flto-partition=one -fno-schedule-insns2 -fno-jump-tables \
	-fno-ipa-vrp -fno-code-hoisting -fno-partial-inlining -fno-tree-loop-im -fno-peephole2 \
	-fno-shrink-wrap -fno-caller-saves -fno-expensive-optimizations -fno-tree-forwprop \
	-fno-thread-jumps -fno-tree-dominator-opts -fno-move-loop-invariants \
	-fno-combine-stack-adjustments -fno-ipa-sra -fno-tree-loop-optimize -fno-ssa-phiopt \
	-fno-tree-slsr -malign-data=abi -g1
REL_CFLAGS := $(STD) $(WARN) $(INCLUDE) $(PKG_CFLAGS) $(REL_OPT) -DMM_DEV=0 -MMD -MP \
	-ffunction-sections -fdata-sections -fno-asynchronous-unwind-tables \
	-fno-unwind-tables -fno-stack-protector -fno-ident -fomit-frame-pointer \
	-fno-pie -fvisibility=hidden -fmerge-all-constants -fno-plt -fno-math-errno
# Sections stay in the order link-time optimisation writes them: sorted by
# name they packed 43 bytes smaller when first measured, 39 larger after the
# noise and stub changes (such orderings move by tens of bytes as code
# changes; docs/SIZE.md).
REL_LINK := $(REL_OPT) -no-pie -Wl,--gc-sections -Wl,--build-id=none -Wl,-z,norelro \
	-Wl,-z,noseparate-code -Wl,--hash-style=gnu -Wl,--as-needed -Wl,-O1 \
	-Wl,--no-eh-frame-hdr -Wl,--version-script=tools/pack/no_exports.ver
REL_LDFLAGS := $(REL_LINK) -Wl,-Map,$(BUILD)/rel/missing-mesh.map
# The dev program built with the release's compiler and linker flags: its
# stills and WAV must equal the plain dev build's (tests/release_flags_test).
RELDEV_CFLAGS := $(filter-out -DMM_DEV=0,$(REL_CFLAGS)) $(STB_CFLAGS) -DMM_DEV=1
REL_LIBS   := -lSDL2 -lm
# The release's own entry point (sys/sdl/sys_sdl_start.c, pulled out of the
# library by -u) and its symbol versions (sys/sdl/release_abi.h) keep it
# runnable on glibc 2.17 and later.
REL_CFLAGS  += -include src/sys/sdl/release_abi.h
REL_LDFLAGS += -nostartfiles -Wl,-u,_start

# ---------------------------------------------------------------- sources
# The platform backend: src/sys/$(PLATFORM)/ implements sys/sys.h (sdl on
# Linux; win32 and web join later). The dev build's headless GL and its OS
# services (sys/dev.h) are in src/sys/headless/ and src/sys/posix/ (with
# src/sys/stdio/, the files published whole, which win32 shares).
PLATFORM ?= sdl
SYS_DIRS  := $(PLATFORM) loop headless posix stdio
ALL_SRC   := $(shell find src -name '*.c' | sort)
LIB_SRC   := $(filter-out %_test.c src/main/% src/sys/%,$(ALL_SRC)) \
	$(foreach d,$(SYS_DIRS),$(filter-out %_test.c,$(wildcard src/sys/$(d)/*.c)))
UNIT_TESTS := $(filter %_test.c,$(ALL_SRC)) $(wildcard tests/*_test.c)
TOOL_NAMES := $(notdir $(wildcard tools/*))
TOOL_DIRS  := $(patsubst %/main.c,%,$(wildcard tools/*/main.c))
TOOLS      := $(patsubst tools/%,$(BUILD)/tools/%,$(TOOL_DIRS))
TOOL_TESTS := $(wildcard tools/*/*_test.c)
BENCH_SRC  := $(wildcard bench/*.c)
BENCH_BINS := $(patsubst bench/%.c,$(BUILD)/bench/%,$(BENCH_SRC))

SHADERS   := $(sort $(wildcard src/gfx/shaders/*.glsl))
GRADIENTS := $(sort $(wildcard assets/gradients/*.ggr))
FONT_SRC  := $(wildcard assets/font/font.pbm)
# Narration sources checked against the font's character set at build time;
# the release shows all but the translations (NAME_cs.h), in its ASCII glyphs.
TEXT_SRC  := $(wildcard src/story/*text*.h)
RELEASE_TEXT_SRC := $(filter-out %_cs.h,$(TEXT_SRC))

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
RELDEV_OBJ := $(patsubst %.c,$(BUILD)/reldev/%.o,$(LIB_SRC) src/main/main_dev.c)

.PHONY: all dev release test bench play clean size mutate windows
.DELETE_ON_ERROR:
.SECONDARY:

all: dev $(BUILD)/missing-mesh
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
	$(BUILD)/tools/font2c -o $@ --charset assets/font/charset.txt $(FONT_SRC) $(if $(TEXT_SRC),--check $(TEXT_SRC)) \
		$(if $(RELEASE_TEXT_SRC),--release-check $(RELEASE_TEXT_SRC))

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
# Objects depend on the Makefile too: its flags are part of what they are
# made from (an LTO object and a plain one must never be linked together).
$(BUILD)/dev/%.o: %.c Makefile | $(GEN)
	@mkdir -p $(dir $@)
	$(CC) $(DEV_CFLAGS) -c -o $@ $<

$(BUILD)/rel/%.o: %.c Makefile | $(GEN)
	@mkdir -p $(dir $@)
	$(CC) $(REL_CFLAGS) -c -o $@ $<

$(BUILD)/reldev/%.o: %.c Makefile | $(GEN)
	@mkdir -p $(dir $@)
	$(CC) $(RELDEV_CFLAGS) -c -o $@ $<

$(BUILD)/dev/libmm.a: $(DEV_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/rel/libmm.a: $(REL_OBJ)
	@rm -f $@
	ar rcs $@ $^

# ---------------------------------------------------------------- programs
$(BUILD)/missing-mesh-dev: $(BUILD)/dev/src/main/main_dev.o $(BUILD)/dev/libmm.a
	$(CC) -o $@ $^ $(DEV_LIBS)

$(BUILD)/missing-mesh-reldev: $(RELDEV_OBJ) tools/pack/no_exports.ver
	$(CC) $(REL_LINK) -o $@ $(filter %.o,$^) $(DEV_LIBS)

# The raw release ELF, stripped of everything the loader does not read.
$(BUILD)/rel/missing-mesh.elf: $(BUILD)/rel/src/main/main_release.o $(BUILD)/rel/libmm.a tools/pack/drop_sections.sh \
		tools/pack/no_exports.ver
	$(CC) $(REL_LDFLAGS) -o $@.full $(filter %.o %.a,$^) $(REL_LIBS)
	strip -s -R .comment -R .note -R .note.ABI-tag -R .note.gnu.property \
		-R .gnu.hash.unused -R .eh_frame -R .eh_frame_hdr -o $@ $@.full
	sh tools/pack/drop_sections.sh $@

# The release's packer (tools/pack/cm/): cm_pack runs here; cm_unpack, a
# program without the C library, travels in the release behind the stub
# (small functions kept out of line: -64 bytes).
CM_DIR := tools/pack/cm
$(BUILD)/tools/cm_pack: $(CM_DIR)/cm_pack.c $(CM_DIR)/cm_model.h
	@mkdir -p $(@D)
	$(CC) $(STD) $(WARN) -O2 -o $@ $<
$(BUILD)/rel/cm_unpack: $(CM_DIR)/cm_unpack.c $(CM_DIR)/cm_model.h $(CM_DIR)/cm_unpack.ld tools/pack/drop_sections.sh Makefile
	@mkdir -p $(@D)
	$(CC) $(STD) $(WARN) -Oz -fno-inline-small-functions -static -nostdlib -ffreestanding -fno-pie -no-pie -fno-stack-protector \
		-fno-asynchronous-unwind-tables -fno-ident -Wl,--build-id=none -Wl,-T,$(CM_DIR)/cm_unpack.ld -o $@.full $<
	strip -s -o $@ $@.full
	sh tools/pack/drop_sections.sh $@

# The packed release: a POSIX sh stub, the unpacker and the compressed ELF.
$(BUILD)/missing-mesh: $(BUILD)/rel/missing-mesh.elf $(BUILD)/tools/cm_pack $(BUILD)/rel/cm_unpack tools/pack/stub.sh \
		tools/pack/pack.sh tools/pack/size_report.sh tools/pack/size_modules.sh tools/pack/size_report_start.sh $(SIZE_BUDGET)
	sh tools/pack/pack.sh $(BUILD)/tools/cm_pack $(BUILD)/rel/cm_unpack $< $@
	sh tools/pack/size_report.sh $@ $< $<.full $(SIZE_LIMIT) $(REL_OBJ)

# Both releases: the gate covers both (Windows needs mingw-w64; plain `make`
# and tools/play.sh build only the Linux programs).
release: $(BUILD)/missing-mesh $(BUILD)/missing-mesh.exe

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

# The quit test and benchmark drive the release's window as a user would
# (keys, a close request), through Xlib.
$(BUILD)/tests/tests/quit_test $(BUILD)/bench/bench_quit: DEV_LIBS += -lX11
$(BUILD)/tests/tests/quit_test: tests/release_driver.h

test: all $(BUILD)/missing-mesh-reldev $(TEST_BINS) $(TOOLS) $(BENCH_BINS)
	@sh tests/run.sh $(TEST_BINS)

# ---------------------------------------------------------------- benchmarks
$(BUILD)/bench/%: bench/%.c $(BUILD)/dev/libmm.a
	@mkdir -p $(dir $@)
	$(CC) $(DEV_CFLAGS) -o $@ $< $(BUILD)/dev/libmm.a $(DEV_LIBS)

bench: all $(BENCH_BINS)
	@for b in $(BENCH_BINS); do echo "== $$b"; $$b || exit 1; done

size: release

mutate: all
	@sh tools/mutate/mutate.sh

# ---------------------------------------------------------------- windows
# `make windows`: the same film for Windows from the same sources, cross-
# compiled with mingw-w64 on src/sys/win32/ (plain Win32, no SDL).
#   build/missing-mesh.exe      the release, packed with UPX, size-gated
#   build/missing-mesh-dev.exe  the dev program (stills, timeline; no capture)
# Plain `make` does not build them; `make test` does (the Wine tests).
# 64-bit: measured smaller packed than 32-bit (see docs/ARCHITECTURE.md),
# and Debian's wine64 runs it without an i386 multiarch.
WIN_CC      := x86_64-w64-mingw32-gcc
WIN_BUILD   := $(BUILD)/win
# No _POSIX_C_SOURCE: with it mingw links its own printf (~24 KB); msvcrt's
# is enough. 0x0601: Windows 7 API (SetProcessDPIAware and older). With
# APIENTRY set, glcorearb.h does not pull windows.h (and its macros IN,
# near, ...) into every file; src/sys/win32/ undefines it again.
WIN_STD     := -std=c11 -D__USE_MINGW_ANSI_STDIO=0 -D_WIN32_WINNT=0x0601 -DAPIENTRY=__stdcall
WIN_SRC     := $(filter-out %_test.c src/main/% src/sys/%,$(ALL_SRC)) \
	$(filter-out %_test.c,$(wildcard src/sys/win32/*.c src/sys/loop/*.c src/sys/stdio/*.c))
WIN_DEV_CFLAGS := $(WIN_STD) $(WARN) $(INCLUDE) $(WIN_ARCH) $(STB_CFLAGS) -O2 -DMM_DEV=1 -MMD -MP
# -fdata-sections is left out: mingw would store zeroed statics as file data;
# -ffunction-sections too: the assembler aligns each PE section to 16 bytes,
# which padded every function with nops (1,855 of them), and link-time
# optimisation already drops what nothing calls (UPX's stream -361 bytes).
# The Linux release's optimisation set (REL_OPT) packs the Windows code
# smaller too: 59,904 -> 54,784 bytes with UPX. Its line tables, which strip
# removes, let the size report find each instruction's module here too.
WIN_REL_CFLAGS := $(WIN_STD) $(WARN) $(INCLUDE) $(WIN_ARCH) -Oz -DMM_DEV=0 -MMD -MP \
	-fno-asynchronous-unwind-tables -fno-unwind-tables \
	-fno-stack-protector -fno-ident -fomit-frame-pointer -fmerge-all-constants -fno-math-errno $(REL_OPT)
WIN_LIBS    := -lopengl32 -lgdi32 -lwinmm
WIN_SIZE_LIMIT := $(shell awk '$$1 == "windows" { print $$2 }' $(SIZE_BUDGET))

WIN_DEV_OBJ := $(patsubst %.c,$(WIN_BUILD)/dev/%.o,$(WIN_SRC))
WIN_REL_OBJ := $(patsubst %.c,$(WIN_BUILD)/rel/%.o,$(WIN_SRC))

$(WIN_BUILD)/dev/%.o: %.c Makefile | $(GEN)
	@mkdir -p $(dir $@)
	$(WIN_CC) $(WIN_DEV_CFLAGS) -c -o $@ $<

$(WIN_BUILD)/rel/%.o: %.c Makefile | $(GEN)
	@mkdir -p $(dir $@)
	$(WIN_CC) $(WIN_REL_CFLAGS) -c -o $@ $<

$(BUILD)/missing-mesh-dev.exe: $(WIN_BUILD)/dev/src/main/main_dev.o $(WIN_DEV_OBJ)
	$(WIN_CC) -o $@ $^ $(WIN_LIBS) -lm

# The raw release: a GUI program (no console window), stripped, started at
# win32_entry without mingw's start-up code (src/sys/win32/entry_win32.c).
# The link before strip (.full.exe) is what the size report reads.
WIN_REL_LDFLAGS := -mwindows -nostartfiles -Wl,-e,win32_entry -Wl,--gc-sections \
	-Wl,--disable-reloc-section -Wl,--no-insert-timestamp -Wl,-Map,$(WIN_BUILD)/missing-mesh.map
$(WIN_BUILD)/missing-mesh.raw.exe: $(WIN_BUILD)/rel/src/main/main_release.o $(WIN_REL_OBJ)
	$(WIN_CC) $(WIN_REL_CFLAGS) $(WIN_REL_LDFLAGS) -o $(@:.raw.exe=.full.exe) $^ $(WIN_LIBS) -lm
	x86_64-w64-mingw32-strip -s -o $@ $(@:.raw.exe=.full.exe)

$(BUILD)/missing-mesh.exe: $(WIN_BUILD)/missing-mesh.raw.exe tools/pack/pack_windows.sh tools/pack/size_report_windows.sh \
		tools/pack/size_modules.sh tools/pack/size_report_start.sh $(SIZE_BUDGET)
	sh tools/pack/pack_windows.sh $< $@
	sh tools/pack/size_report_windows.sh $@ $< $(WIN_BUILD)/missing-mesh.full.exe $(WIN_SIZE_LIMIT) \
		$(WIN_REL_OBJ) $(WIN_BUILD)/rel/src/main/main_release.o

windows: $(BUILD)/missing-mesh.exe $(BUILD)/missing-mesh-dev.exe

# The Wine tests (tests/windows_*_test.c) run both.
test: windows

# ---------------------------------------------------------------- playing
play:
	@sh tools/play.sh

clean:
	rm -rf $(BUILD)

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
