# cmsim - command-line vehicle test-run simulator
# Targets: all test test-slurm sanitize clang fuzz bench run install clean
# Everything builds out of tree into $(B) (build/ by default); binaries go to bin/.

CC      ?= cc
PREFIX  ?= /usr/local
B       ?= build
BIN     ?= bin
VERSION := 0.1.0

WARN    := -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
           -Wconversion -Wwrite-strings -Wformat=2
# -O3: the step loop's small fixed-size loops unrolled and vectorized (-11 % instructions per
# step, bit-identical results: ISO C mode keeps -ffp-contract=off); -fno-math-errno: sqrt
# inline without the errno path (math errno is never read here)
OPT     ?= -O3 -g -fno-math-errno
# link-time optimization (GCC): the hooks between the families (vehicle -> road, tires, K&C,
# powertrain) inlined across files, -4 % instructions per step, bit-identical results;
# fat objects so that libcmsim.a also links without it. The clang and sanitizer builds
# leave it out (LTO= ).
LTO     ?= -flto=auto -ffat-lto-objects
# -mavx2 for all code (beyond the AVX2 clones of the hot loops) was measured in session 5:
# 3 % fewer instructions per step and bit-identical, but 5-15 % SLOWER in wall time on this
# machine (docs/PERFORMANCE.md), so the default stays the x86-64 baseline. ARCH adds
# target options for an experiment (make clean first).
ARCH    ?=
CPPFLAGS += -Icore -Iparser -D_DEFAULT_SOURCE -DCMSIM_VERSION='"$(VERSION)"' \
            -DCMSIM_DATADIR='"$(CURDIR)/data"' -D_POSIX_C_SOURCE=200809L
CFLAGS  ?=
CFLAGS  += -std=c11 $(WARN) $(OPT) $(ARCH) $(LTO)
LDFLAGS += $(LTO)
LDLIBS  += -lz -lm

PARSER_SRC := $(wildcard parser/*.c)
CORE_SRC   := $(wildcard core/*.c core/*/*.c)
LIB_SRC    := $(PARSER_SRC) $(CORE_SRC)
LIB_OBJ    := $(LIB_SRC:%.c=$(B)/%.o)
TEST_SRC   := $(wildcard tests/test_*.c) $(wildcard tests/lib_*.c) tests/runner.c
TEST_OBJ   := $(TEST_SRC:%.c=$(B)/%.o)
CLI_TOOLS  := cmsim

.PHONY: all test unit sanitize clang fuzz bench run install clean
all: $(BIN)/cmsim $(BIN)/tireutil $(BIN)/obstutil

$(B)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -MMD -MP -c $< -o $@

$(B)/libcmsim.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BIN)/cmsim: $(B)/cli/cmsim.o $(B)/cli/cli_ifile.o $(B)/cli/cli_run.o $(B)/cli/cli_util.o \
              $(B)/cli/cli_diff.o $(B)/cli/cli_sweep.o $(B)/cli/cli_kc.o $(B)/cli/cli_plot.o \
              $(B)/cli/svg.o $(B)/libcmsim.a
	@mkdir -p $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) $^ $(LDLIBS) -o $@

$(BIN)/tireutil: $(B)/cli/tireutil.o $(B)/libcmsim.a
	@mkdir -p $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) $^ $(LDLIBS) -o $@

$(BIN)/obstutil: $(B)/cli/obstutil.o $(B)/libcmsim.a
	@mkdir -p $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) $^ $(LDLIBS) -o $@

# the suite list: one X(name) per tests/test_*.c (no hand-kept table to forget)
$(B)/tests/suites.h: $(wildcard tests/test_*.c) tests/gen_suites.sh
	@mkdir -p $(dir $@)
	@sh tests/gen_suites.sh $(wildcard tests/test_*.c) > $@.tmp && mv $@.tmp $@

$(B)/tests/runner.o: tests/runner.c $(B)/tests/suites.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -I$(B)/tests $(CFLAGS) -MMD -MP -c $< -o $@

$(B)/tests/runner: $(TEST_OBJ) $(B)/libcmsim.a
	$(CC) $(CFLAGS) $(LDFLAGS) $^ $(LDLIBS) -o $@

# unit tests, CLI tests, bad-input fixtures; one combined "N passed, N failed" line last
test: $(BIN)/cmsim $(BIN)/tireutil $(BIN)/obstutil $(B)/tests/runner
	@sh tests/run.sh $(B)/tests/runner $(BIN)/cmsim

# golden results: every data/TestRun against tests/golden/ (also part of "make test");
# golden-update rewrites the references (commit them with the reason for the change)
.PHONY: golden golden-update
golden: $(BIN)/cmsim
	@CMSIM=$(BIN)/cmsim sh tests/cli/test_golden.sh

golden-update: $(BIN)/cmsim
	@GOLDEN_UPDATE=1 CMSIM=$(BIN)/cmsim sh tests/cli/test_golden.sh

# a 20-run sweep through a single-node Slurm started on this machine (not part of make test:
# needs root; installs Debian's slurm-wlm and munge if missing)
.PHONY: test-slurm
test-slurm: $(BIN)/cmsim
	@CMSIM=$(BIN)/cmsim sh tests/slurm/test_slurm.sh

# the same tests under ASan+UBSan, in a separate build tree
sanitize:
	$(MAKE) --no-print-directory B=build-san BIN=build-san/bin LTO= ARCH= \
	  OPT='-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all' \
	  LDFLAGS='-fsanitize=address,undefined' test

# zero-warning build with clang (the default build uses $(CC), normally gcc), tests included
clang:
	$(MAKE) --no-print-directory CC=clang LTO= B=build-clang BIN=build-clang/bin all build-clang/tests/runner

# libFuzzer on the infofile reader; FUZZ_SECONDS bounds the run (not part of CI)
FUZZ_SECONDS ?= 60
FUZZ_MAXLEN ?= 8192
fuzz:
	@mkdir -p build-fuzz tests/fuzz/corpus
	clang $(CPPFLAGS) -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	  tests/fuzz/fuzz_infofile.c $(PARSER_SRC) $(CORE_SRC) $(LDLIBS) -o build-fuzz/fuzz_infofile
	sh tests/fuzz/seed.sh tests/fuzz/corpus
	build-fuzz/fuzz_infofile -max_total_time=$(FUZZ_SECONDS) -max_len=$(FUZZ_MAXLEN) \
	  -dict=tests/fuzz/infofile.dict tests/fuzz/corpus

bench: $(BIN)/cmsim $(B)/bench/bench
	@$(B)/bench/bench
	@for r in DemoRun DM_DLC DM_HydESPBrake DemoTrailerLC; do sh bench/callgrind.sh $(BIN)/cmsim $$r || exit 1; done

$(B)/bench/bench: $(B)/bench/bench.o $(B)/bench/bench_models.o $(B)/libcmsim.a
	$(CC) $(CFLAGS) $(LDFLAGS) $^ $(LDLIBS) -o $@

# the built-in demo: check it, then run it (results in build/run/)
run: $(BIN)/cmsim
	$(BIN)/cmsim check -p . DemoRun
	$(BIN)/cmsim run -p . -o $(B)/run -f erg -f csv DemoRun

# the library and the headers of the Appendix B interface (Obstacles.h, infoc.h and what they
# include): user code as in B.2.14 builds with -I$(PREFIX)/include -L$(PREFIX)/lib -lcmsim -lm -lz
INSTALL_HDR := parser/read_traffic.h parser/infoc.h parser/infofile.h parser/diag.h
install: $(BIN)/cmsim $(BIN)/tireutil $(BIN)/obstutil $(B)/libcmsim.a
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1 \
	  $(DESTDIR)$(PREFIX)/share/man/man5 $(DESTDIR)$(PREFIX)/share/cmsim
	install -m 755 $(BIN)/cmsim $(DESTDIR)$(PREFIX)/bin/
	install -m 755 $(BIN)/tireutil $(DESTDIR)$(PREFIX)/bin/
	install -m 755 $(BIN)/obstutil $(DESTDIR)$(PREFIX)/bin/
	install -m 644 man/*.1 $(DESTDIR)$(PREFIX)/share/man/man1/
	install -m 644 man/*.5 $(DESTDIR)$(PREFIX)/share/man/man5/
	cp -R data $(DESTDIR)$(PREFIX)/share/cmsim/
	install -d $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include/cmsim/road \
	  $(DESTDIR)$(PREFIX)/include/cmsim/traffic
	install -m 644 $(B)/libcmsim.a $(DESTDIR)$(PREFIX)/lib/
	install -m 644 $(INSTALL_HDR) $(DESTDIR)$(PREFIX)/include/cmsim/
	install -m 644 core/road/road.h core/road/obstacle.h $(DESTDIR)$(PREFIX)/include/cmsim/road/
	install -m 644 core/traffic/obstacles.h $(DESTDIR)$(PREFIX)/include/cmsim/traffic/
	install -m 644 include/Obstacles.h include/infoc.h $(DESTDIR)$(PREFIX)/include/

# a make variable as the build sees it (tests/cli/test_b214.sh: LDFLAGS of make sanitize)
print-%:
	@echo '$($*)'

clean:
	rm -rf build build-san build-clang build-fuzz bin

-include $(shell find $(B) -name '*.d' 2>/dev/null)
