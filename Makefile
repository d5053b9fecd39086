# rt - build, run and test (GNU make).
#
#   make                   build the examples and the test programs (all)
#   make examples          build and run the examples; images go to build/examples/
#   make test              build and run the tests in every configuration, then summarise
#   make install           install rt.h, rt_image.h and rt.pc (PREFIX=/usr/local, DESTDIR)
#   make clean             remove build/
#   make V=1 ...           show the commands
#
# Targets that need POV-Ray, libpng, OpenEXR, clang or pkg-config check for them first
# (the deps step); as root the missing packages are installed with apt-get.

PREFIX     ?= /usr/local
INCLUDEDIR ?= $(PREFIX)/include
PCDIR      ?= $(PREFIX)/lib/pkgconfig
VERSION    := 0.1.0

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
IMG_LIBS   = $(strip -lm $(shell pkg-config --libs libpng 2>/dev/null) $(EXR_LIBS))
WARN      := -Wall -Wextra -pedantic -Werror

HEADERS := rt.h $(wildcard examples/*.h)

# ---- examples: examples/X.c -> build/examples/X, run as build/examples/X build/examples
EXAMPLES   := $(patsubst examples/%.c,%,$(wildcard examples/*.c))
EX_BINS    := $(EXAMPLES:%=$(BUILD)/examples/%)
EX_RUNS    := $(EXAMPLES:%=run-%)
EX_CFLAGS   = -std=c99 $(WARN) -O2 -fopenmp -I. -Iexamples $(IMG_CFLAGS)

# ---- tests: tests/test_X.c -> build/tests/<config>/X, in every configuration
TESTS   := $(patsubst tests/test_%.c,%,$(wildcard tests/test_*.c))
T_HEADERS := $(HEADERS) $(wildcard tests/*.h validate/*.h validate/*.c)
CONFIGS := gcc gcc-float clang g++ asan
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
cflags_asan   = -std=c99 $(WARN) -fsanitize=address,undefined -fno-sanitize-recover=all -g -O1

T_BINS    := $(foreach c,$(CONFIGS),$(TESTS:%=$(BUILD)/tests/$(c)/%))
T_RESULTS := $(T_BINS:=.rc)
CO_RESULT := $(BUILD)/compile_out/rc

.PHONY: all examples test test-results install clean deps $(EX_RUNS)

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

define CONFIG_RULES
$(TESTS:%=$(BUILD)/tests/$(1)/%): $(BUILD)/tests/$(1)/%: tests/test_%.c $(T_HEADERS) | deps
	@mkdir -p $$(@D)
	@echo "  CC      $$@"
	$$(Q)$$(cc_$(1)) $$(cflags_$(1)) $$(T_INC) $$< -o $$@ $$(IMG_LIBS)

# A run records its output in X.log and its exit status in X.rc; the summary judges them.
# Each run has its own TMPDIR, so that runs in parallel share no scratch files.
$(TESTS:%=$(BUILD)/tests/$(1)/%.rc): %.rc: %
	@rm -rf $$*.tmp && mkdir -p $$*.tmp; \
	TMPDIR=$$(CURDIR)/$$*.tmp ./$$* > $$*.log 2>&1; echo $$$$? > $$@; \
	rc=$$$$(cat $$@); line=$$$$(grep -E ': [0-9]+ checks, [0-9]+ failed' $$*.log | tail -n 1); \
	if [ "$$$$rc" = 0 ]; then echo "  PASS    $(1)/$$(notdir $$*)  $$$${line#*: }"; \
	else echo "  FAIL    $(1)/$$(notdir $$*)  $$$${line:+$$$${line#*: }, }exit status $$$$rc, see $$*.log"; fi
endef
$(foreach c,$(CONFIGS),$(eval $(call CONFIG_RULES,$(c))))

$(CO_RESULT): tests/compile_out.sh $(HEADERS) $(wildcard examples/*.c) | deps
	@mkdir -p $(@D)
	@EX_CC='$(CC)' EX_CFLAGS='$(EX_CFLAGS)' EX_LIBS='$(IMG_LIBS)' OUT=$(@D) \
	  sh tests/compile_out.sh > $(@D)/log 2>&1; echo $$? > $@; cat $(@D)/log

test-results: $(T_RESULTS) $(CO_RESULT)

# Builds and runs everything even when something fails (make -k), then judges the results:
# a test that did not build, exited nonzero or reported a failed check is a failure.
test: deps
	@rm -f $(T_RESULTS) $(CO_RESULT)
	@$(MAKE) -k test-results || true
	@fail=0; failed=; total_t=0; total_c=0; total_f=0; \
	echo; echo "  config      tests  failed   checks   passed   failed"; \
	for c in $(CONFIGS); do \
	  n=0; bad=0; checks=0; cfail=0; \
	  for t in $(TESTS); do \
	    n=$$((n + 1)); r=$(BUILD)/tests/$$c/$$t; \
	    rc=$$(cat $$r.rc 2>/dev/null || echo none); \
	    set -- $$(sed -n 's/.*: \([0-9][0-9]*\) checks, \([0-9][0-9]*\) failed.*/\1 \2/p' $$r.log 2>/dev/null | tail -n 1); \
	    if [ $$# -eq 2 ]; then checks=$$((checks + $$1)); cfail=$$((cfail + $$2)); fi; \
	    if [ "$$rc" != 0 ] || [ $$# -ne 2 ] || [ "$$2" != 0 ]; then bad=$$((bad + 1)); \
	      if [ "$$rc" = none ]; then why="did not build"; \
	      elif [ $$# -ne 2 ]; then why="exit status $$rc, no summary line"; \
	      else why="exit status $$rc, $$2 of $$1 checks failed"; fi; \
	      failed="$$failed\n    $$c/$$t: $$why"; fi; \
	  done; \
	  printf '  %-10s %6d %7d %8d %8d %8d\n' $$c $$n $$bad $$checks $$((checks - cfail)) $$cfail; \
	  total_t=$$((total_t + n)); total_c=$$((total_c + checks)); total_f=$$((total_f + cfail)); \
	  [ $$bad -eq 0 ] || fail=1; \
	done; \
	co=$$(cat $(CO_RESULT) 2>/dev/null || echo none); \
	if [ "$$co" = 0 ]; then echo "  compile-out test: passed"; \
	else echo "  compile-out test: FAILED (see $(BUILD)/compile_out/log)"; fail=1; fi; \
	if [ $$total_t -eq 0 ]; then echo "  no tests found (tests/test_*.c)"; fail=1; fi; \
	if [ -n "$$failed" ]; then printf "  failed:$$failed\n"; fi; \
	if [ $$fail -ne 0 ]; then \
	  echo "make test: FAILED ($$total_t test runs in $(words $(CONFIGS)) configurations, $$total_c checks, $$total_f failed)"; exit 1; fi; \
	echo "make test: passed ($$total_t test runs in $(words $(CONFIGS)) configurations, $$total_c checks, all passed)"

# ---- dependencies
DEPS_PKGS := povray libpng-dev libopenexr-dev clang pkg-config g++

deps:
	@check() { missing=; \
	  command -v povray >/dev/null 2>&1 || missing="$$missing povray"; \
	  if command -v pkg-config >/dev/null 2>&1; then \
	    pkg-config --exists libpng || missing="$$missing libpng-dev"; \
	    pkg-config --exists OpenEXR || missing="$$missing libopenexr-dev"; \
	  else missing="$$missing pkg-config libpng-dev libopenexr-dev"; fi; \
	  command -v $(CLANG) >/dev/null 2>&1 || missing="$$missing clang"; \
	  command -v $(GXX) >/dev/null 2>&1 || missing="$$missing g++"; \
	  [ -z "$$missing" ]; }; \
	check && exit 0; \
	if [ "$$(id -u)" != 0 ]; then \
	  echo "deps: missing:$$missing"; \
	  echo "deps: to install them, run as root:  apt-get install -y $(DEPS_PKGS)"; exit 1; fi; \
	echo "  DEPS    missing:$$missing; apt-get install -y $(DEPS_PKGS)"; \
	mkdir -p $(BUILD); export DEBIAN_FRONTEND=noninteractive; \
	{ apt-get install -y $(DEPS_PKGS) || { apt-get update && apt-get install -y $(DEPS_PKGS); }; } \
	  > $(BUILD)/deps.log 2>&1 || { tail -n 20 $(BUILD)/deps.log; echo "deps: apt-get failed, see $(BUILD)/deps.log"; exit 1; }; \
	check || { echo "deps: still missing after apt-get:$$missing"; exit 1; }

# ---- install: headers and a pkg-config file (rt.h needs -lm; rt_image.h libpng and OpenEXR)
install:
	@echo "  INSTALL $(DESTDIR)$(INCLUDEDIR)/rt.h rt_image.h"
	$(Q)install -d "$(DESTDIR)$(INCLUDEDIR)" "$(DESTDIR)$(PCDIR)"
	$(Q)install -m 644 rt.h examples/rt_image.h "$(DESTDIR)$(INCLUDEDIR)/"
	@echo "  INSTALL $(DESTDIR)$(PCDIR)/rt.pc"
	$(Q)printf '%s\n' 'prefix=$(PREFIX)' 'includedir=$(patsubst $(PREFIX)/%,$${prefix}/%,$(INCLUDEDIR))' '' 'Name: rt' \
	  'Description: minimal C99 single-header Whitted ray tracer (rt.h) and its image I/O (rt_image.h)' \
	  'Version: $(VERSION)' 'Cflags: -I$${includedir} $(IMG_CFLAGS)' 'Libs: $(IMG_LIBS)' > "$(DESTDIR)$(PCDIR)/rt.pc"

clean:
	@echo "  CLEAN   $(BUILD)"
	$(Q)rm -rf $(BUILD)
