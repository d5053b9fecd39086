# rt - build, run and test (GNU make).
#
#   make                   build the examples and the test programs (all)
#   make examples          build and run the examples; images go to build/examples/
#   make check             the quick tests: only a C compiler and libm, gcc and asan (see below)
#   make test              build and run the tests in every configuration, then summarise
#   make validate          render every scene in POV-Ray and in rt, compare, report and gate:
#                          build/validate/report.html (VALIDATE_ARGS="--size 640x480 ...")
#   make validate-small    the same at 160x120 with one timed run (part of make test)
#   make validate-samples  POV-Ray's own sample scenes (povray-examples) in both renderers:
#                          build/samples/report.html (SAMPLES_ARGS="--shard 1/4 ...")
#   make install           install rt.h, rt_image.h, rt_obj.h and rt.pc (PREFIX=/usr/local, DESTDIR)
#   make clean             remove build/
#   make V=1 ...           show the commands
#
# Targets that need POV-Ray, libpng, OpenEXR, FreeType, libjpeg, giflib, clang or pkg-config check for them first
# (the deps step, tests/deps.sh); as root the missing packages are installed with apt-get.

PREFIX     ?= /usr/local
INCLUDEDIR ?= $(PREFIX)/include
PCDIR      ?= $(PREFIX)/lib/pkgconfig
# the version is rt.h's (RT_VERSION_MAJOR, _MINOR, _PATCH)
VERSION    := $(shell awk '/^\#define RT_VERSION_(MAJOR|MINOR|PATCH) / { v = v s $$3; s = "." } END { print v }' rt.h)

GCC   ?= gcc
CLANG ?= clang
GXX   ?= g++
BUILD := build

MAKEFLAGS += --no-builtin-rules --no-print-directory
.SUFFIXES:
.DELETE_ON_ERROR:

ifeq ($(V),1)
Q :=
else
Q := @
endif

# Image I/O (examples/rt_image.h): libpng and OpenEXR's C API. Expanded when a recipe runs,
# that is after the deps step. Their include directories are passed as system directories
# (-isystem), so -pedantic -Werror judges our code, not OpenEXR's C headers (which use
# anonymous unions, not C99).
IMG_CFLAGS = $(strip $(patsubst -I%,-isystem %,$(shell pkg-config --cflags OpenEXR libpng 2>/dev/null)))
EXR_LIBS   = $(or $(filter -L% -lOpenEXRCore%,$(shell pkg-config --libs OpenEXR 2>/dev/null)),-lOpenEXRCore-3_1)
IMG_LIBS   = $(strip -lm $(shell pkg-config --libs libpng 2>/dev/null) $(EXR_LIBS) $(FT_LIBS) $(JPEG_LIBS) $(GIF_LIBS))
# FreeType reads the fonts of the scene reader's text (validate/pov/prism.c); it goes wherever
# the image libraries go, as every program and test that links the reader links those too.
FT_CFLAGS  = $(patsubst -I%,-isystem %,$(shell pkg-config --cflags freetype2 2>/dev/null))
FT_LIBS    = $(or $(shell pkg-config --libs freetype2 2>/dev/null),-lfreetype)
IMG_CFLAGS += $(FT_CFLAGS)
# libjpeg reads the reader's JPEG image_map and height_field files (validate/pov/image.c); it
# goes with FreeType, wherever the reader is linked.
JPEG_CFLAGS = $(patsubst -I%,-isystem %,$(shell pkg-config --cflags libjpeg 2>/dev/null))
JPEG_LIBS   = $(or $(shell pkg-config --libs libjpeg 2>/dev/null),-ljpeg)
IMG_CFLAGS += $(JPEG_CFLAGS)
# giflib reads GIF and POT files (validate/pov/image.c); it has no pkg-config file. It goes
# with libjpeg.
GIF_LIBS    = -lgif
WARN      := -Wall -Wextra -pedantic -Werror

HEADERS := rt.h $(wildcard examples/*.h)

# ---- examples: examples/X.c -> build/examples/X, run as build/examples/X build/examples
EXAMPLES   := $(patsubst examples/%.c,%,$(wildcard examples/*.c))
EX_BINS    := $(EXAMPLES:%=$(BUILD)/examples/%)
EX_RUNS    := $(EXAMPLES:%=run-%)
EX_CFLAGS   = -std=c99 $(WARN) -O2 -fopenmp -I. -Iexamples $(IMG_CFLAGS)

# ---- tests: tests/test_X.c -> build/tests/<config>/X, in every configuration
TESTS   := $(patsubst tests/test_%.c,%,$(wildcard tests/test_*.c))
# the scene reader (validate/pov), linked into build/rt, test_pov, test_aa and the fuzz target
POV_SRC := $(wildcard validate/pov/*.c)
# Each implementation is compiled once per configuration, into <dir>/<config>/impl/: rt.h's and
# the companion headers' (tests/impl/X.c -> X.o), the reader's and the metrics' (validate/pov/X.c
# -> validate/pov/X.o, validate/compare/metrics.o). A test links the objects named in
# T_OBJ_<test>, rt.o alone where it is not named. tests/povray.h needs the metrics; test_pov has
# rt.h's implementation itself (it reads struct rt_scene).
T_IMPL    := $(patsubst tests/impl/%.c,%,$(wildcard tests/impl/*.c))
T_POV_OBJ := $(POV_SRC:.c=)
T_SRC_OBJ := $(T_POV_OBJ) validate/compare/metrics
T_POVRAY  := rt rt_image validate/compare/metrics
T_OBJ_aa         := rt rt_image $(T_POV_OBJ)
T_OBJ_csg        := rt rt_shapes rt_csg
T_OBJ_image      := rt rt_image
T_OBJ_lights     := $(T_POVRAY)
T_OBJ_metrics    :=
T_OBJ_obj        := rt_obj
T_OBJ_pattern    := $(T_POVRAY)
T_OBJ_pov        := $(filter-out rt,$(T_POVRAY)) $(T_POV_OBJ)
T_OBJ_pov_shapes := $(T_POVRAY)
T_OBJ_pov_mapping := $(T_POVRAY)
T_OBJ_pov_curved := $(T_POVRAY)
T_OBJ_pov_functions := $(T_POVRAY)
T_OBJ_pov_features := $(T_POVRAY)
T_OBJ_povray     := $(T_POVRAY)
T_OBJ_rt_cli     := $(T_POVRAY)
T_OBJ_shapes     := $(T_POVRAY) rt_shapes
T_OBJ_pov_sky    := $(T_POVRAY)
T_OBJ_pov_image  := $(T_POVRAY)
T_OBJ_pov_density := $(T_POVRAY)
T_OBJ_pov_jpeg := $(T_POVRAY)
T_OBJ_pov_object_pattern := $(T_POVRAY)
T_OBJ_pov_gif := $(T_POVRAY)
T_OBJ_pov_camera := $(T_POVRAY)
T_OBJ_pov_normals := $(T_POVRAY)
T_OBJ_pov_spline := $(T_POVRAY)
T_OBJ_pov_textures := $(T_POVRAY)
T_OBJ_pov_caustics := $(T_POVRAY)
T_OBJ_pov_meshtex := $(T_POVRAY)
T_OBJ_poly       := rt rt_shapes
T_OBJ_blob       := rt rt_shapes
T_OBJ_curved     := rt rt_shapes
T_OBJ_prism      := rt rt_shapes
T_OBJ_pov_outline := $(T_POVRAY)
T_OBJ_pov_revolved := $(T_POVRAY)
T_OBJ_pov_fractal := $(T_POVRAY)
T_OBJ_pov_differs := $(T_POVRAY)
T_OBJ_pov_components := $(T_POVRAY)
T_OBJ_revolved   := rt rt_shapes
t_obj = $(if $(filter undefined,$(origin T_OBJ_$(1))),rt,$(T_OBJ_$(1)))
# gcc-avx2 and gcc-nosimd test the BVH's two other code paths: the 8-wide AVX box test (where
# this machine has AVX2) and the portable C without any SIMD (RT_NO_SIMD)
CONFIGS := gcc gcc-float clang g++ asan $(if $(shell grep -qw avx2 /proc/cpuinfo 2>/dev/null && echo y),gcc-avx2) gcc-nosimd
T_INC    = -I. -Iexamples -Itests $(IMG_CFLAGS)
cc_gcc        = $(GCC)
cflags_gcc    = -std=c99 $(WARN) -O2
cc_gcc-float     = $(GCC)
cflags_gcc-float = -std=c99 $(WARN) -O2 -DRT_FLOAT
cc_clang      = $(CLANG)
cflags_clang  = -std=c99 $(WARN) -O2
cc_g++        = $(GXX)
cflags_g++    = -x c++ -Wall -Wextra -Werror -O2
cc_asan       = $(GCC)
# -g1 (line tables only): the sanitizers' reports keep their file:line, and rt.h compiles in
# two thirds of -g's time; the code is the same
cflags_asan   = -std=c99 $(WARN) -fsanitize=address,undefined -fno-sanitize-recover=all -g1 -O1
# the sanitizers look at every code path the tests take, not at how many rays take it: the
# sanitized runs take the quick sizes of make check (a tenth of the random rays and points)
env_asan      = RT_TEST_QUICK=1
# the builds that vary only how rt.h is compiled (as C++, its SIMD paths) take them too: the
# full sizes run in gcc, gcc-float and clang
env_g++       = RT_TEST_QUICK=1
env_gcc-avx2  = RT_TEST_QUICK=1
env_gcc-nosimd = RT_TEST_QUICK=1
cc_gcc-avx2      = $(GCC)
cflags_gcc-avx2  = -std=c99 $(WARN) -O2 -mavx2 -mfma
cc_gcc-nosimd    = $(GCC)
cflags_gcc-nosimd = -std=c99 $(WARN) -O2 -DRT_NO_SIMD

# The tests of build/rt (its command line and its images against POV-Ray's: those that use
# tests/rt_run.h's COMPARE_HERE) test one program, the same whatever they were compiled with:
# they are built and run in the gcc configuration only, the others in every configuration.
CLI_TESTS := $(patsubst tests/test_%.c,%,$(shell grep -l -E 'COMPARE_HERE|pov_compare_begin' tests/test_*.c))
# The configurations that vary rt.h and its companion headers alone (C++, the SIMD paths) do
# not run the tests that link the scene reader, a C99 program whose code has no SIMD paths:
# the reader is compiled and tested in gcc, gcc-float, clang and asan.
CORE_CONFIGS  := g++ gcc-avx2 gcc-nosimd
READER_TESTS  := $(sort $(foreach t,$(TESTS),$(if $(filter validate/pov/%,$(call t_obj,$(t))),$(t))) \
                   $(filter-out $(CLI_TESTS),$(patsubst tests/test_%.c,%,$(shell grep -l '^\#include "validate/pov/' tests/test_*.c))))
tests_of   = $(if $(filter gcc,$(1)),$(TESTS),$(filter-out $(CLI_TESTS) $(if $(filter $(CORE_CONFIGS),$(1)),$(READER_TESTS)),$(TESTS)))
T_BINS    := $(foreach c,$(CONFIGS),$(addprefix $(BUILD)/tests/$(c)/,$(call tests_of,$(c))))
T_RESULTS := $(T_BINS:=.rc)
CO_RESULT := $(BUILD)/compile_out/rc
CO_CASES  := $(shell sh tests/compile_out.sh --list)
CO_CASE_RESULTS := $(CO_CASES:%=$(BUILD)/compile_out/%.rc)
# the metrics' reference test and the validation run at small size (see "validation" below)
VAL_RESULTS := $(BUILD)/metrics_ref/rc $(BUILD)/validate-small/rc $(BUILD)/harness_test/rc
# and the sample scenes that render today, with the sample runner's own test
VAL_RESULTS += $(BUILD)/samples-small/rc $(BUILD)/samples_test/rc
# and the numerical-stability suite at small size (see "numerical stability" below)
VAL_RESULTS += $(BUILD)/stability-quick/rc
# and make install with its pkg-config file
VAL_RESULTS += $(BUILD)/install_test/rc

.PHONY: all examples check test test-results install clean deps $(EX_RUNS) validate validate-small validate-deps validate-samples

# make -j clean all: clean first, then build
ifneq ($(filter clean,$(MAKECMDGOALS)),)
.NOTPARALLEL:
endif

all: $(EX_BINS) $(T_BINS)

examples: $(EX_RUNS)

$(EX_BINS): $(BUILD)/examples/%: examples/%.c $(HEADERS) | deps
	@mkdir -p $(@D)
	@echo "  CC      $@"
	$(Q)$(CC) $(EX_CFLAGS) $< -o $@ $(IMG_LIBS)

# Each example's output is collected and printed at once, so that make -j keeps it whole.
$(EX_RUNS): run-%: $(BUILD)/examples/%
	@out=$$(./$< $(BUILD)/examples 2>&1); rc=$$?; \
	[ -z "$$out" ] || out=$$(printf '\n%s' "$$out" | sed 's/^./          &/'); \
	[ $$rc -eq 0 ] || out="$$out$$(printf '\n  FAILED  %s (exit status %s)' $* $$rc)"; \
	printf '  RUN     %s -> %s/%s\n' $* $(BUILD)/examples "$$out"; exit $$rc

# CONFIG_RULES,config,dir,tests,include flags,libraries,order-only prerequisites
# What a program or an object includes comes from the compiler (X.d beside X: -MMD), so that
# editing a reader source rebuilds its object, relinks, and recompiles only the tests that
# include it; without its X.d, X is rebuilt. -x none ends g++'s -x c++ before the objects.
define CONFIG_RULES
$(T_IMPL:%=$(2)/$(1)/impl/%.o): $(2)/$(1)/impl/%.o: tests/impl/%.c $(2)/$(1)/impl/%.o.d | $(6)
	@mkdir -p $$(@D)
	@echo "  CC      $$@"
	$$(Q)$$(cc_$(1)) $$(cflags_$(1)) $(4) -MMD -MP -MF $$@.d -c $$< -o $$@

$(T_SRC_OBJ:%=$(2)/$(1)/impl/%.o): $(2)/$(1)/impl/%.o: %.c $(2)/$(1)/impl/%.o.d | $(6)
	@mkdir -p $$(@D)
	@echo "  CC      $$@"
	$$(Q)$$(cc_$(1)) $$(cflags_$(1)) $(4) -MMD -MP -MF $$@.d -c $$< -o $$@

$(foreach t,$(3),$(2)/$(1)/$(t): $(patsubst %,$(2)/$(1)/impl/%.o,$(call t_obj,$(t)))
)
$(3:%=$(2)/$(1)/%): $(2)/$(1)/%: tests/test_%.c $(2)/$(1)/%.d | $(6)
	@mkdir -p $$(@D)
	@echo "  CC      $$@"
	$$(Q)$$(cc_$(1)) $$(cflags_$(1)) $(4) -MMD -MP -MF $$@.d -MT $$@ $$< -x none $$(filter %.o,$$^) -o $$@ $(5)

$(2)/$(1)/%.d: ;
-include $(wildcard $(2)/$(1)/*.d $(2)/$(1)/impl/*.d $(2)/$(1)/impl/validate/*/*.d)

# A run records its output in X.log and its exit status in X.rc; the summary judges them.
# Each run has its own TMPDIR, so that runs in parallel share no scratch files.
$(3:%=$(2)/$(1)/%.rc): %.rc: %
	@rm -rf $$*.tmp && mkdir -p $$*.tmp; \
	TMPDIR=$$(CURDIR)/$$*.tmp RT_POVRAY_CACHE=$$(CURDIR)/$(BUILD)/povray-cache $(env_$(1)) ./$$* > $$*.log 2>&1; echo $$$$? > $$@; \
	rc=$$$$(cat $$@); line=$$$$(grep -E ': [0-9]+ checks, [0-9]+ failed' $$*.log | tail -n 1); \
	if [ "$$$$rc" = 0 ]; then echo "  PASS    $(1)/$$(notdir $$*)  $$$${line#*: }"; \
	else echo "  FAIL    $(1)/$$(notdir $$*)  $$$${line:+$$$${line#*: }, }exit status $$$$rc, see $$*.log"; fi
endef
$(foreach c,$(CONFIGS),$(eval $(call CONFIG_RULES,$(c),$(BUILD)/tests,$(TESTS),$$(T_INC),$$(IMG_LIBS),deps)))

# ---- make check: the tests that need nothing but a C compiler and libm, in the gcc and asan
# configurations, without the deps step (no pkg-config, POV-Ray or clang). The others include
# rt_image.h (libpng, OpenEXR) or povray.h (POV-Ray), which is how they are told apart.
CHECK_CONFIGS := gcc asan
CHECK_TESTS   := $(patsubst tests/test_%.c,%,$(shell grep -L -E '^\#include "(rt_image|povray)\.h"' tests/test_*.c))
CHECK_RESULTS := $(foreach c,$(CHECK_CONFIGS),$(CHECK_TESTS:%=$(BUILD)/check/$(c)/%.rc))
$(foreach c,$(CHECK_CONFIGS),$(eval $(call CONFIG_RULES,$(c),$(BUILD)/check,$(CHECK_TESTS),-I. -Iexamples -Itests,-lm,)))

# in parallel on every core unless make was given -j
CHECK_JOBS = $(if $(filter -j% --jobserver%,$(MAKEFLAGS)),,-j$(shell nproc 2>/dev/null || echo 2))

check:
	@rm -f $(CHECK_RESULTS)
	@RT_TEST_QUICK=1 $(MAKE) -k $(CHECK_JOBS) $(CHECK_RESULTS) || true
	@sh tests/summary.sh --name "make check" $(BUILD)/check "$(CHECK_CONFIGS)" "$(CHECK_TESTS)"

# The compile-out test's cases (tests/compile_out.sh --list) are separate jobs, each with its
# log and exit status; the test's rc is 0 where all of them are, its log theirs in order.
$(CO_CASES:%=$(BUILD)/compile_out/%.rc): $(BUILD)/compile_out/%.rc: tests/compile_out.sh $(HEADERS) $(wildcard examples/*.c) | deps
	@mkdir -p $(@D)
	@EX_CC='$(CC)' EX_CFLAGS='$(EX_CFLAGS)' EX_LIBS='$(IMG_LIBS)' OUT=$(@D) \
	  sh tests/compile_out.sh --case '$*' > $(@D)/$*.log 2>&1; echo $$? > $@

$(CO_RESULT): $(CO_CASE_RESULTS)
	@cat $(CO_CASES:%=$(@D)/%.log) > $(@D)/log; cat $(@D)/log; \
	for r in $^; do [ "$$(cat $$r)" = 0 ] || { echo 1 > $@; exit 0; }; done; echo 0 > $@

# The long single jobs first (the venv's download, the validation runs, the compile-out
# test), the many short test runs last: under make -j they fill the cores to the end
# instead of one long job running alone after them.
test-results: $(VAL_RESULTS) $(CO_RESULT) $(T_RESULTS)

# Builds and runs everything even when something fails (make -k), then judges the results:
# a test that did not build, exited nonzero or reported a failed check is a failure.
# One job more than the cores: a job that waits (the venv's download, a test that sleeps
# until it kills build/rt) leaves no core idle.
TEST_JOBS = $(if $(filter -j% --jobserver%,$(MAKEFLAGS)),,-j$$(($(shell nproc 2>/dev/null || echo 2) + 1)))

# Two stages: first the tools that the long jobs need, so that those jobs start at once in
# the second (make starts a target whose prerequisites are still being built only after it
# has gone through all the others, which would leave validate-small for the end), with the
# compile-out and stability runs beside the venv's download. Neither stage checks the
# packages again (DEPS_CHECKED): test's prerequisites did.
TEST_TOOLS  = $(BUILD)/metrics_ref/python $(VAL_TOOLS) $(CO_CASE_RESULTS) $(BUILD)/stability-quick/rc

test: deps validate-deps
	@rm -f $(T_RESULTS) $(CO_RESULT) $(CO_CASE_RESULTS) $(VAL_RESULTS)
	@$(MAKE) -k $(TEST_JOBS) DEPS_CHECKED=1 $(TEST_TOOLS) || true
	@$(MAKE) -k $(TEST_JOBS) DEPS_CHECKED=1 test-results || true
	@sh tests/summary.sh --compile-out $(CO_RESULT) --only-gcc "$(CLI_TESTS)" --skip "$(CORE_CONFIGS)" "$(READER_TESTS)" \
	  $(BUILD)/tests "$(CONFIGS)" "$(TESTS)" \
	  $(VAL_RESULTS)

# ---- validation against POV-Ray: validate/harness/harness.py renders every scene (scenes/*.pov) in
# POV-Ray and in build/rt, compares them with build/imgcmp and applies the gates of
# validate/harness/thresholds.toml. tests/metrics_ref.py checks imgcmp against NVIDIA's FLIP and
# scikit-image, which it takes from $(PYTHON) or installs into $(BUILD)/venv.
PYTHON        ?= python3
VALIDATE_ARGS ?=
VAL_CFLAGS     = -std=c99 $(WARN) -O2 -I. -Iexamples $(IMG_CFLAGS)
VAL_TOOLS     := $(BUILD)/rt $(BUILD)/imgcmp $(BUILD)/validate/gen_scene
REF_PKGS      := flip-evaluator scikit-image numpy

all: $(BUILD)/imgcmp $(BUILD)/validate/gen_scene

$(BUILD)/imgcmp: validate/compare/imgcmp.c validate/compare/metrics.c validate/compare/metrics.h $(HEADERS) | deps
	@mkdir -p $(@D)
	@echo "  CC      $@"
	$(Q)$(CC) $(VAL_CFLAGS) validate/compare/imgcmp.c validate/compare/metrics.c -o $@ $(IMG_LIBS)

$(BUILD)/validate/gen_scene: validate/harness/gen_scene.c examples/rt_obj.h
	@mkdir -p $(@D)
	@echo "  CC      $@"
	$(Q)$(CC) -std=c99 $(WARN) -O2 $< -o $@ -lm

validate: validate-deps $(VAL_TOOLS)
	$(Q)CC='$(CC)' $(PYTHON) validate/harness/harness.py $(VALIDATE_ARGS)

validate-small: validate-deps $(VAL_TOOLS)
	$(Q)CC='$(CC)' $(PYTHON) validate/harness/harness.py --small --out $(BUILD)/validate-small $(VALIDATE_ARGS)

# For make test, as for the unit tests: the output in log, the exit status in rc.
$(BUILD)/validate-small/rc: validate-deps $(VAL_TOOLS)
	@mkdir -p $(@D)
	@CC='$(CC)' $(PYTHON) validate/harness/harness.py --small --out $(@D) > $(@D)/log 2>&1; echo $$? > $@; \
	if [ "$$(cat $@)" = 0 ]; then echo "  PASS    validate-small  $$(tail -n 1 $(@D)/log)"; \
	else echo "  FAIL    validate-small, see $(@D)/log:"; grep '^FAIL' $(@D)/log | head -n 20 | sed 's/^/          /'; fi

# POV-Ray's sample scenes: validate/harness/samples.py gives each one outcome (matches, differs,
# rejected, beyond Whitted, POV-Ray failed, rt failed; see its header). make test runs the ones
# that render today at 80x60, each of which must match (shapes, CSG, patterns, normals, text,
# fog, sky, cameras, area lights, the language), and tests/samples_test.py.
SAMPLES_ARGS  ?=
comma         := ,
SAMPLES_SMALL := interior/atten1 interior/fog_f interior/skysph1 incdemo/woods/teak incdemo/chars \
                 textures/pigments/crack1 textures/patterns/granite textures/normals/slopemap camera/spherical \
                 language/arrays/array1 language/macros/macro3 portfolio/allobjects objects/quartic/teardrop \
                 objects/csg/cliptst2 objects/blob objects/isosurfaces objects/lathe1a \
                 objects/prism3a objects/superel1 lights/arealit1

validate-samples: validate-deps $(BUILD)/rt $(BUILD)/imgcmp
	$(Q)$(PYTHON) validate/harness/samples.py $(SAMPLES_ARGS)

$(BUILD)/samples-small/rc: validate-deps $(BUILD)/rt $(BUILD)/imgcmp
	@mkdir -p $(@D)
	@$(PYTHON) validate/harness/samples.py --only $(subst $(eval) ,$(comma),$(strip $(SAMPLES_SMALL))) --size 80x60 --speed-size off --no-ladder \
	  --expect-match --out $(@D) \
	  > $(@D)/log 2>&1; echo $$? > $@; \
	if [ "$$(cat $@)" = 0 ]; then echo "  PASS    samples-small  $$(tail -n 1 $(@D)/log)"; \
	else echo "  FAIL    samples-small, see $(@D)/log:"; grep '^FAIL' $(@D)/log | head -n 20 | sed 's/^/          /'; fi

$(BUILD)/samples_test/rc: tests/samples_test.py validate/harness/samples.py validate/harness/harness.py \
    $(BUILD)/rt $(BUILD)/imgcmp | validate-deps
	@mkdir -p $(@D)
	@$(PYTHON) tests/samples_test.py > $(@D)/log 2>&1; echo $$? > $@; line=$$(tail -n 1 $(@D)/log); \
	if [ "$$(cat $@)" = 0 ]; then echo "  PASS    samples_test  $${line#*: }"; \
	else echo "  FAIL    samples_test  $${line#*: }, see $(@D)/log"; fi

# The interpreter with the reference packages: $(PYTHON) if it has them, else a venv.
$(BUILD)/metrics_ref/python: | validate-deps
	@mkdir -p $(@D)
	@if $(PYTHON) -c 'import flip_evaluator, skimage, numpy' 2>/dev/null; then command -v $(PYTHON) > $@; \
	else echo "  VENV    $(BUILD)/venv: pip install $(REF_PKGS)"; \
	  { $(PYTHON) -m venv $(BUILD)/venv && $(BUILD)/venv/bin/pip install $(REF_PKGS); } > $(@D)/venv.log 2>&1 \
	    || { tail -n 20 $(@D)/venv.log; echo "metrics_ref: could not install $(REF_PKGS), see $(@D)/venv.log"; exit 1; }; \
	  echo $(CURDIR)/$(BUILD)/venv/bin/python > $@; fi

$(BUILD)/metrics_ref/rc: tests/metrics_ref.py $(BUILD)/imgcmp $(BUILD)/metrics_ref/python
	@"$$(cat $(@D)/python)" tests/metrics_ref.py $(BUILD)/imgcmp --render scenes/whitted.pov \
	  --render scenes/finish_gallery.pov > $(@D)/log 2>&1; echo $$? > $@; \
	line=$$(tail -n 1 $(@D)/log); \
	if [ "$$(cat $@)" = 0 ]; then echo "  PASS    metrics_ref  $${line#*: }"; \
	else echo "  FAIL    metrics_ref  $${line#*: }, see $(@D)/log"; fi

$(BUILD)/harness_test/rc: tests/harness_test.py validate/harness/harness.py validate/harness/thresholds.toml | validate-deps
	@mkdir -p $(@D)
	@$(PYTHON) tests/harness_test.py > $(@D)/log 2>&1; echo $$? > $@; line=$$(tail -n 1 $(@D)/log); \
	if [ "$$(cat $@)" = 0 ]; then echo "  PASS    harness_test  $${line#*: }"; \
	else echo "  FAIL    harness_test  $${line#*: }, see $(@D)/log"; fi

# POV-Ray, Chromium (the report's screenshot test) and Python 3.11 (tomllib), with the
# reference packages or the means to put them into a venv
ifeq ($(DEPS_CHECKED),)
validate-deps: deps
	@PYTHON='$(PYTHON)' sh tests/deps.sh validate-deps $(BUILD)/validate-deps.log povray povray-examples chromium python3.11 python3-venv
else
validate-deps: ;
endif

# ---- dependencies
ifeq ($(DEPS_CHECKED),)
deps:
	@CLANG='$(CLANG)' GXX='$(GXX)' sh tests/deps.sh deps $(BUILD)/deps.log povray libpng openexr freetype libjpeg giflib clang g++
else
deps: ;
endif

# ---- install: headers and a pkg-config file. rt.h needs only -lm; rt_image.h needs libpng
# and OpenEXR, named by their pkg-config modules rather than by this machine's paths. They
# are Requires, not Requires.private: rt_image.h's implementation is compiled into the
# program that includes it, so its libraries are that program's own link dependencies.
install:
	@echo "  INSTALL $(DESTDIR)$(INCLUDEDIR)/rt.h rt_image.h rt_obj.h rt_shapes.h rt_csg.h"
	$(Q)install -d "$(DESTDIR)$(INCLUDEDIR)" "$(DESTDIR)$(PCDIR)"
	$(Q)install -m 644 rt.h examples/rt_image.h examples/rt_obj.h examples/rt_shapes.h examples/rt_csg.h "$(DESTDIR)$(INCLUDEDIR)/"
	@echo "  INSTALL $(DESTDIR)$(PCDIR)/rt.pc"
	$(Q)printf '%s\n' 'prefix=$(PREFIX)' 'includedir=$(patsubst $(PREFIX)/%,$${prefix}/%,$(INCLUDEDIR))' '' 'Name: rt' \
	  'Description: minimal C99 single-header Whitted ray tracer (rt.h), its image I/O (rt_image.h) and OBJ reader (rt_obj.h)' \
	  'Version: $(VERSION)' 'Requires: libpng OpenEXR' 'Cflags: -I$${includedir}' 'Libs: -lm' > "$(DESTDIR)$(PCDIR)/rt.pc"

# The installed files and rt.pc, used to build a program: see tests/install_test.sh. Its make
# is named through a variable, so that make -n test does not run it.
INSTALL_MAKE := $(MAKE)
$(BUILD)/install_test/rc: tests/install_test.sh Makefile rt.h examples/rt_image.h examples/rt_obj.h | deps
	@mkdir -p $(@D)
	@MAKE='$(INSTALL_MAKE)' CC='$(CC)' sh tests/install_test.sh $(CURDIR)/$(@D) > $(@D)/log 2>&1; echo $$? > $@; \
	if [ "$$(cat $@)" = 0 ]; then echo "  PASS    install_test  $$(tail -n 1 $(@D)/log)"; \
	else echo "  FAIL    install_test, see $(@D)/log"; fi

clean:
	@echo "  CLEAN   $(BUILD)"
	$(Q)rm -rf $(BUILD)

# ---- build/rt: POV-Ray's command line for rt (validate/cli), which reads scenes with
# validate/pov. It is linked from objects so that make -j compiles them in parallel. The
# reader's are the gcc test configuration's where $(CC) is that configuration's compiler: the
# flags are the same but for -Ivalidate, which only validate/cli needs, and -Itests (the
# reader includes its own headers by relative paths).
RT_CLI_SRC    := validate/cli/main.c $(POV_SRC) validate/cli/raytree.c
RT_CLI_CFLAGS  = -std=c99 $(WARN) -O2 -pthread -I. -Iexamples -Ivalidate $(IMG_CFLAGS)
RT_SAME_CC    := $(shell [ "$$($(CC) -v 2>&1 | grep ' version ')" = "$$($(GCC) -v 2>&1 | grep ' version ')" ] && echo y)
RT_POV_DIR    := $(if $(RT_SAME_CC),$(BUILD)/tests/gcc/impl,$(BUILD)/cli)
RT_CLI_OBJ    := $(BUILD)/cli/validate/cli/main.o $(BUILD)/cli/validate/cli/raytree.o $(T_POV_OBJ:%=$(RT_POV_DIR)/%.o)

all: $(BUILD)/rt

$(filter $(BUILD)/cli/%,$(RT_CLI_OBJ)): $(BUILD)/cli/%.o: %.c $(BUILD)/cli/%.o.d | deps
	@mkdir -p $(@D)
	@echo "  CC      $@"
	$(Q)$(CC) $(RT_CLI_CFLAGS) -MMD -MP -MF $@.d -c $< -o $@

$(BUILD)/cli/%.d: ;
-include $(wildcard $(BUILD)/cli/validate/*/*.d)

$(BUILD)/rt: $(RT_CLI_OBJ)
	@mkdir -p $(@D)
	@echo "  LD      $@"
	$(Q)$(CC) -pthread $^ -o $@ $(IMG_LIBS)

# the test runs that run build/rt (through tests/rt_run.h or RT_BIN) wait for it, and run again
# when it changes
RT_CLI_TESTS := $(patsubst tests/test_%.c,%,$(shell grep -l -E '"rt_run\.h"|RT_BIN' tests/test_*.c))
$(foreach c,$(CONFIGS),$(RT_CLI_TESTS:%=$(BUILD)/tests/$(c)/%.rc)): $(BUILD)/rt

# ---- fuzzing the scene reader with clang's libFuzzer: make fuzz [FUZZ_SECONDS=1800]
# New inputs go to build/fuzz/corpus; crashes to build/fuzz/work (crash-*).
FUZZ_SECONDS ?= 600

$(BUILD)/fuzz/fuzz_pov: tests/fuzz/fuzz_pov.c $(POV_SRC) $(wildcard validate/pov/*.h) $(HEADERS) | deps
	@mkdir -p $(@D)
	@echo "  CC      $@"
	$(Q)$(CLANG) -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I. $(IMG_CFLAGS) $< $(POV_SRC) -o $@ -lm $(shell pkg-config --libs libpng 2>/dev/null) $(FT_LIBS) $(JPEG_LIBS) $(GIF_LIBS)

fuzz: $(BUILD)/fuzz/fuzz_pov
	@mkdir -p $(BUILD)/fuzz/corpus $(BUILD)/fuzz/work
	@cp tests/fuzz/corpus/* $(BUILD)/fuzz/corpus/
	cd $(BUILD)/fuzz/work && ../fuzz_pov -dict=$(CURDIR)/tests/fuzz/pov.dict -max_total_time=$(FUZZ_SECONDS) \
	  -timeout=10 -rss_limit_mb=2048 -max_len=8192 ../corpus

.PHONY: fuzz

# ---- benchmarks: make bench [BENCH_ARGS='--quick'] (timings are never part of make test)
# tests/bench/bench.c traces the same rays with rt (double and float, each with BENCH_SIMD,
# with the compiler's defaults and with the portable C) and with Embree 3 (libembree-dev), and
# renders scenes/*.pov with build/rt and POV-Ray. The report goes to stdout, the figures to
# build/bench/results.json.
BENCH_SIMD   ?= -mavx2 -mfma
BENCH_ARGS   ?=
BENCH_CFLAGS  = -std=c99 $(WARN) -O2 -fopenmp -I. -Itests/bench
BENCH_DEPS   := rt.h tests/bench/bench.h tests/bench/bench_rt.c
BENCH_OBJS   := $(addprefix $(BUILD)/bench/,rt_double.o rt_float.o rt_double_sse2.o rt_float_sse2.o \
                rt_double_portable.o rt_float_portable.o bench.o)
# bench_rt.c once per configuration, with its flags: BENCH_SIMD (the AVX box test), none (on
# x86-64 the SSE2 one), RT_NO_SIMD (the portable C)
bench_rt_double           = $(BENCH_SIMD)
bench_rt_float            = -DRT_FLOAT $(BENCH_SIMD)
bench_rt_double_sse2      =
bench_rt_float_sse2       = -DRT_FLOAT
bench_rt_double_portable  = -DRT_NO_SIMD
bench_rt_float_portable   = -DRT_FLOAT -DRT_NO_SIMD

$(BUILD)/bench/rt_%.o: $(BENCH_DEPS) | deps
	@mkdir -p $(@D)
	@echo "  CC      $@"
	$(Q)$(CC) $(BENCH_CFLAGS) $(bench_rt_$*) -DBENCH_RT_SYM=bench_rt_$* -DBENCH_RT_NAME='"rt-$(subst _,-,$*)"' \
	  -c tests/bench/bench_rt.c -o $@

$(BUILD)/bench/bench.o: tests/bench/bench.c validate/harness/gen_scene.c examples/rt_obj.h $(BENCH_DEPS) | deps
	@if [ ! -f /usr/include/embree3/rtcore.h ]; then echo "bench: needs Embree 3: apt-get install -y libembree-dev"; exit 1; fi
	@mkdir -p $(@D)
	@echo "  CC      $@"
	$(Q)$(CC) $(BENCH_CFLAGS) -c $< -o $@

$(BUILD)/bench/bench: $(BENCH_OBJS)
	@echo "  LD      $@"
	$(Q)$(CC) -fopenmp $^ -o $@ -lembree3 -lm

bench: $(BUILD)/bench/bench $(BUILD)/rt
	$(Q)$(BUILD)/bench/bench --out $(BUILD)/bench/results.json $(BENCH_ARGS)

# where build/rt's time goes, scene by scene (perf; one thread, +A0.3): make bench-profile
# [PROFILE_SIZE=640x480]. build/bench/rt-prof is build/rt with frame pointers for perf's call graph.
PROFILE_SIZE ?= 320x240
$(BUILD)/bench/rt-prof: $(RT_CLI_SRC) $(wildcard validate/pov/*.h) validate/cli/raytree.h $(HEADERS) | deps
	@mkdir -p $(@D)
	@echo "  CC      $@"
	$(Q)$(CC) -std=c99 $(WARN) -O2 -g -fno-omit-frame-pointer -pthread -I. -Iexamples -Ivalidate $(IMG_CFLAGS) \
	  $(RT_CLI_SRC) -o $@ $(IMG_LIBS)

bench-profile: $(BUILD)/bench/rt-prof $(BUILD)/bench/bench
	$(Q)$(BUILD)/bench/bench --scenes-only $(BUILD)/bench/scenes
	$(Q)sh tests/bench/profile.sh $(BUILD)/bench/rt-prof $(BUILD)/bench/scenes $(PROFILE_SIZE)

# POV-Ray's sample scenes that rt matches (tests/bench/samples.txt, or BENCH_SAMPLES=a/b,c/d),
# each rendered by both at a size where POV-Ray traces for about a second, one at a time: the
# ratios of their trace times (validate/harness/samples.py's speed pass), to build/bench/samples
BENCH_SAMPLES ?= $(shell paste -sd, tests/bench/samples.txt)
bench-samples: $(BUILD)/rt $(BUILD)/imgcmp
	$(Q)python3 validate/harness/samples.py --only '$(BENCH_SAMPLES)' --no-ladder --no-screenshot --jobs 1 \
	  --out $(BUILD)/bench/samples

.PHONY: bench bench-profile bench-samples

# ---- numerical stability: tests/stability, 36 stiff and extreme cases (A1-J4, see stab.c).
# make stability: every case at full size, in double and float, with POV-Ray, and again in
# five more builds (-O0, -march=native, FMA contraction, clang, sanitizers) that must agree;
# one table on stdout and in $(BUILD)/stability/table.txt (a few minutes to a quarter hour).
# make test runs the same cases small (--quick: canonical builds, no POV-Ray).
STAB_SRC := $(wildcard tests/stability/*)

stability: deps
	$(Q)GCC='$(GCC)' CLANG='$(CLANG)' sh tests/stability/run.sh $(BUILD)/stability

$(BUILD)/stability-quick/rc: $(STAB_SRC) $(HEADERS) | deps
	@mkdir -p $(@D)
	@GCC='$(GCC)' CLANG='$(CLANG)' sh tests/stability/run.sh --quick $(@D) > $(@D)/log 2>&1; echo $$? > $@; \
	line="$$(tail -n 1 $(@D)/log)"; \
	if [ "$$(cat $@)" = 0 ]; then echo "  PASS    stability-quick  $$line"; \
	else echo "  FAIL    stability-quick  $$line, see $(@D)/table.txt"; fi

.PHONY: stability
