# parasol — build, demo, test. Out-of-tree objects in build/.
#   make            build build/parasol (and the static library the tests link)
#   make demo       install missing Debian packages (as root), build, run the study's airbag
#   make test       build and run the whole suite (tests/run_tests.sh)
#   make smpi       build build-smpi/parasol for SimGrid's smpirun (docs/EXPERIMENTS.md §SMPI)
#   knobs: DEBUG=1 (-O0), ASAN=1 (address+undefined sanitizers), PEDANTIC=1 (-Werror)
CC      ?= mpicc
ifeq ($(CC),cc)
CC      := mpicc
endif
BUILD   ?= build
# OpenMP: threads in the normal build; in the SMPI build only the simd pragmas (one thread
# per simulated rank: the ranks are contexts of one process, which libgomp's thread teams
# would not survive), the omp_* calls from libgomp
OMPFLAG := -fopenmp
HYPRE_INC ?= /usr/include/hypre
# -O3: GCC's loop and SLP vectorizers; no FP reassociation or contraction on x86-64, so the
# results are the same bits as -O2's (the airbag's history compared with cmp) and the
# membrane kernels 1.38x faster (M3D4 2903 -> 2106 ns per element pass, parasol calibrate)
CFLAGS  ?= -O3 -g
HYPRE_LIB := -lHYPRE
NOT_SRC := src/amg_none.c
# SMPI=1 (make smpi): smpicc, no hypre (src/amg_none.c: asking for AMG is an error), the
# timing module on the simulated clock (-DPARASOL_SMPI)
ifeq ($(SMPI),1)
CC      := smpicc
BUILD   := build-smpi
OMPFLAG := -fopenmp-simd
HYPRE_LIB :=
LDLIBS  += -lgomp
NOT_SRC := src/amg.c
CFLAGS  += -DPARASOL_SMPI
endif
CFLAGS  += -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra $(OMPFLAG) -MMD -MP -Isrc -Ikernels -Ibalance -I$(HYPRE_INC)
LDLIBS  += -lmetis -lhwloc $(HYPRE_LIB) -lz -lm
LDFLAGS += $(OMPFLAG)
ifeq ($(DEBUG),1)
CFLAGS  += -O0
endif
ifeq ($(ASAN),1)
CFLAGS  += -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
LDFLAGS += -fsanitize=address,undefined -fno-sanitize-recover=undefined
BUILD   := build-asan
endif
ifeq ($(PEDANTIC),1)
CFLAGS  += -Werror
endif

# The commit this build is from, for `parasol --version` and the timing JSON: git describe
# of this checkout (not of a repository that happens to hold an unpacked tarball), else
# "unknown". build/commit.txt changes only when the commit does, so that main.o and timing.o
# are rebuilt then and only then.
COMMIT := $(shell [ "$$(git -C '$(CURDIR)' rev-parse --show-toplevel 2>/dev/null)" = '$(CURDIR)' ] && \
            git -C '$(CURDIR)' describe --always --dirty 2>/dev/null || echo unknown)
BUILD_CFLAGS := $(CFLAGS)
VERSION_FLAGS := -DPARASOL_COMMIT='"$(COMMIT)"'
$(BUILD)/src/main.o: VERSION_FLAGS += -DPARASOL_CC='"$(CC)"' -DPARASOL_CFLAGS='"$(subst ',,$(subst ",,$(BUILD_CFLAGS)))"'
$(BUILD)/src/main.o $(BUILD)/src/timing.o: $(BUILD)/commit.txt
$(BUILD)/src/main.o $(BUILD)/src/timing.o: CFLAGS += $(VERSION_FLAGS)
$(BUILD)/commit.txt: FORCE
	@mkdir -p $(dir $@)
	@[ "$$(cat $@ 2>/dev/null)" = '$(COMMIT) $(BUILD_CFLAGS)' ] || printf '%s\n' '$(COMMIT) $(BUILD_CFLAGS)' > $@
FORCE:
commit-id:
	@echo '$(COMMIT)'

LIB_SRC  := $(filter-out src/main.c $(NOT_SRC),$(wildcard src/*.c)) $(wildcard src/scenes/*.c) \
            $(wildcard kernels/*.c) $(wildcard balance/*.c)
LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/%.o)
TEST_SRC := $(wildcard tests/t*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(BUILD)/tests/%)
# every experiments/*/*.c is a benchmark program, but the SMPI preload library (make smpi)
BENCH_SRC := $(filter-out experiments/speedup/burstclock.c,$(wildcard experiments/*/*.c))
BENCH_BIN := $(patsubst experiments/%.c,$(BUILD)/experiments/%,$(BENCH_SRC))
LIB      := $(BUILD)/libparasol.a
PARASOL  := $(BUILD)/parasol

.PHONY: all demo test test-bins experiments fuzz clean deps smpi FORCE commit-id
all: $(PARASOL) $(TEST_BIN) $(BENCH_BIN)

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $< -o $@

$(LIB): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(PARASOL): $(BUILD)/src/main.o $(LIB)
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(BUILD)/tests/%: tests/%.c $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -o $@ $< $(LIB) $(LDFLAGS) $(LDLIBS)

# -Itests: a bench may share the suite's helpers ("lib/amg_util.h", as the tests include them)
$(BUILD)/experiments/%: experiments/%.c $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests -o $@ $< $(LIB) $(LDFLAGS) $(LDLIBS)

# parasol for SimGrid SMPI (libsimgrid-dev): run it with smpirun (experiments/speedup/smpi.sh)
smpi:
	$(MAKE) SMPI=1 build-smpi/parasol build-smpi/burstclock.so

# the preload that times SimGrid's compute bursts on the wall clock (experiments/speedup/burstclock.c)
build-smpi/burstclock.so: experiments/speedup/burstclock.c
	@mkdir -p $(@D)
	gcc -O2 -Wall -Wextra -shared -fPIC -o $@ $< -ldl

# Install what a fresh Debian 12 machine lacks (only as root; otherwise just say what is missing).
deps:
	@sh tools/install-deps.sh

demo: deps
	$(MAKE) $(PARASOL)
	sh tools/demo.sh $(PARASOL)

# ASan: leak checking off (Open MPI's unloaded components leak at exit; see .ci/run)
test: deps
	$(MAKE) all
	@if command -v smpicc >/dev/null 2>&1; then $(MAKE) smpi; else echo "no smpicc (libsimgrid-dev): t445 will be skipped"; fi
	$(if $(filter 1,$(ASAN)),ASAN_OPTIONS=detect_leaks=0) BUILD=$(BUILD) sh tests/run_tests.sh

# every study in turn; fails at the end, naming the studies that failed
experiments: all
	@failed=; for d in experiments/*/; do [ -x $$d/run.sh ] || continue; echo "== $$d"; \
	  $$d/run.sh || failed="$$failed $$d"; done; \
	[ -z "$$failed" ] || { echo "experiments failed:$$failed" >&2; exit 1; }

# libFuzzer + ASan/UBSan on the deck reader (clang); FUZZ_SECONDS=1800 for the 30-minute run
fuzz:
	sh tools/fuzz.sh

clean:
	rm -rf build build-asan build-smpi

# the tests' and benches' too: editing a test header rebuilds the tests that include it
-include $(LIB_OBJ:.o=.d) $(BUILD)/src/main.d $(TEST_BIN:=.d) $(BENCH_BIN:=.d)
