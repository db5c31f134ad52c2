# mcwarp: `make test` and `make report` bootstrap everything they need (.venv, the
# pip packages of requirements.txt, the compiled extension); no manual step.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
BUILD  := build

# Pinned floating-point behaviour, the same as python/mcwarp/_build.py: no -ffast-math,
# no FMA contraction (results do not depend on the compiler's fusing choices); no errno
# and no trapping-math, which change no value but let the kernels vectorise.
CFLAGS_FP := -O3 -ffp-contract=off -fno-math-errno -fno-trapping-math
# Every C file and header must pass these; -Wdouble-promotion keeps doubles out of
# the float32 instances.
CWARN := -std=c99 -Wall -Wextra -Wpedantic -Wdouble-promotion -Werror

# The modules a C build compiles (`make lib MODULES="disk cosine"`); headers are
# header-only and need no module at all.
ALL_MODULES := $(filter-out registry,$(basename $(notdir $(wildcard csrc/*.c))))
MODULES ?= $(ALL_MODULES)
HEADERS := $(wildcard csrc/mcwarp/*.h csrc/mcwarp/impl/*.h csrc/mcwarp/impl/*.inl)
SOURCES := $(ALL_MODULES:%=csrc/%.c) csrc/registry.c
upper = $(shell echo $(1) | tr a-z A-Z)
# C tests of the modules that are not registry warps (tests/c/test_<name>.c).
NONWARP_TESTS := tabulated mis estimator multijitter vmath pointsets erfc fuzz_regress
SELECT := -DMCW_SELECT_MODULES $(foreach m,$(sort $(MODULES)),-DMCW_HAVE_$(call upper,$(m))=1)

.PHONY: render figures all test test-c test-headers test-select test-py report bench bench-driver bench-peers docs chi2-summary accuracy lib clean \
	vecreport vecreport-vmath bench-vmath

all: $(VENV)/.built

$(VENV)/.deps: requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q -r requirements.txt
	touch $@

$(VENV)/.built: $(VENV)/.deps $(HEADERS) $(SOURCES) python/mcwarp/_build.py setup.py pyproject.toml
	$(PY) -m pip install -q --no-build-isolation --no-deps -e .
	touch $@

# The C tests, then pytest: one after the other (with `make -j2 test` each is parallel
# inside).  pytest runs on PYTEST_JOBS processes (pytest-xdist; default: one per core,
# PYTEST_JOBS=0 for a single process); --dist loadfile keeps each test file in one process,
# so the files that run `make` into a shared build directory (test_modules, test_render)
# never race.  Every test seeds itself, so results do not depend on the distribution.
PYTEST_JOBS ?= auto
# plain `make test` compiles and runs the C tests on every core too (unless -j was given)
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
test:
	@$(MAKE) --no-print-directory $(if $(filter -j%,$(MAKEFLAGS)),,-j$(JOBS)) test-c
	@$(MAKE) --no-print-directory test-py

test-py: $(VENV)/.built
	$(PY) -m pytest -q -n $(PYTEST_JOBS) --dist loadfile --durations=15 tests

# Each C test program is a target of its own (test-c-run-<name>), so that `make -j2 test-c`
# runs two at a time; each one's output goes to build/log/<name>.log and is printed whole
# when it ends, and a failing program fails the target.  MCWARP_TEST_QUICK=1 in the
# environment is the reduced mode of the large sweeps (tests/c/check.h).
TEST_C_RUNS := $(addprefix test-c-run-,core threads edges $(NONWARP_TESTS))
.PHONY: $(TEST_C_RUNS)
test-c: test-headers test-select $(TEST_C_RUNS)
$(TEST_C_RUNS): test-c-run-%: $(BUILD)/test_%
	@mkdir -p $(BUILD)/log; ./$(BUILD)/test_$* >$(BUILD)/log/$*.log 2>&1; rc=$$?; \
	  cat $(BUILD)/log/$*.log; test $$rc = 0 || { echo "FAILED: test_$* (exit $$rc)"; exit 1; }

# Every module compiled once (all modules, no selection) and shared by the C tests.
ALL_OBJ := $(SOURCES:csrc/%.c=$(BUILD)/all/%.o)
$(BUILD)/all/%.o: csrc/%.c $(HEADERS)
	@mkdir -p $(BUILD)/all
	$(CC) $(CWARN) $(CFLAGS_FP) -Icsrc -c $< -o $@
$(BUILD)/all/libmcwarp.a: $(ALL_OBJ)
	@rm -f $@
	ar rcs $@ $(ALL_OBJ)

$(BUILD)/test_core: tests/c/test_core.c tests/c/check.h $(BUILD)/all/libmcwarp.a $(HEADERS)
	$(CC) $(CWARN) $(CFLAGS_FP) -Icsrc tests/c/test_core.c $(BUILD)/all/libmcwarp.a -lm -o $@

# Concurrent batch calls (pthreads) == a serial run, bit for bit (tests/c/test_threads.c);
# the edge semantics of the C API (tests/c/test_edges.c, docs/robustness.md).
$(BUILD)/test_threads: tests/c/test_threads.c tests/c/check.h $(BUILD)/all/libmcwarp.a $(HEADERS)
	$(CC) $(CWARN) $(CFLAGS_FP) -pthread -Icsrc tests/c/test_threads.c $(BUILD)/all/libmcwarp.a -lm -o $@
$(BUILD)/test_edges: tests/c/test_edges.c tests/c/check.h $(BUILD)/all/libmcwarp.a $(HEADERS)
	$(CC) $(CWARN) $(CFLAGS_FP) -Icsrc tests/c/test_edges.c $(BUILD)/all/libmcwarp.a -lm -o $@

# The C tests of NONWARP_TESTS, one program each.
$(NONWARP_TESTS:%=$(BUILD)/test_%): $(BUILD)/test_%: tests/c/test_%.c tests/c/check.h $(BUILD)/all/libmcwarp.a $(HEADERS)
	$(CC) $(CWARN) $(CFLAGS_FP) -Icsrc $< $(filter %.o,$^) $(BUILD)/all/libmcwarp.a -lm -o $@

# test_vmath also links the vmath loops built at -O2, for its bit-identity check across builds.
$(BUILD)/test_vmath: $(BUILD)/vmath_loop_O2.o
$(BUILD)/vmath_loop_O2.o: tests/c/vmath_loop.c $(HEADERS)
	@mkdir -p $(BUILD)
	$(CC) $(CWARN) $(subst -O3,-O2,$(CFLAGS_FP)) -DVL_PREFIX=vlo2_ -Icsrc -c $< -o $@

# The vmath functions (impl/vmath.inl) must not stop vectorisation: every loop marked
# VMATH-LOOP in tests/c/vmath_loop.c (default ISA, -mavx2, -mavx512f) and in
# tests/c/test_vmath.c (loops with target attributes) must be reported vectorised.
VMATH_VEC := tests/c/vmath_loop.c: tests/c/vmath_loop.c:-mavx2 tests/c/vmath_loop.c:-mavx512f tests/c/test_vmath.c:
vecreport-vmath:
	@fail=0; for fi in $(VMATH_VEC); do f=$${fi%%:*}; isa=$${fi#*:}; \
	  rep=$$($(CC) $(CWARN) $(CFLAGS_FP) $$isa -Icsrc -c $$f -o /dev/null -fopt-info-vec-optimized 2>&1); \
	  lines=$$(grep -n '/\* VMATH-LOOP \*/' $$f | cut -d: -f1); \
	  for l in $$lines; do echo "$$rep" | grep -q "^$$f:$$l:.*loop vectorized" || \
	    { echo "NOT VECTORISED: $$f:$$l $$isa"; fail=1; }; done; \
	  echo "vecreport-vmath: $$f $${isa:-(default ISA)}: $$(echo $$lines | wc -w) loops checked"; \
	done; exit $$fail

# Microbenchmark of the vmath functions against libm, ns/value at each ISA (not a test).
bench-vmath:
	@mkdir -p $(BUILD)
	@for isa in "" -mavx2 -mavx512f; do \
	  $(CC) $(CWARN) $(CFLAGS_FP) $$isa -DVMATH_BENCH -Icsrc tests/c/vmath_loop.c -lm -o $(BUILD)/bench_vmath && \
	  ./$(BUILD)/bench_vmath || exit 1; done

# Each public header compiles alone, in a translation unit of its own.
test-headers:
	@for h in csrc/mcwarp/*.h; do \
	  printf '#include "mcwarp/%s"\n' $$(basename $$h) | \
	    $(CC) $(CWARN) -Icsrc -x c -fsyntax-only - || { echo "header $$h does not compile alone"; exit 1; }; \
	done; echo "headers: every public header compiles alone"

# A build of selected modules contains those and nothing else.
test-select:
	@$(MAKE) --no-print-directory lib MODULES=cosine BUILD=$(BUILD)/select >/dev/null
	@$(CC) $(CWARN) -Icsrc tests/c/test_select.c $(BUILD)/select/libmcwarp.a -lm -o $(BUILD)/select/test_select
	./$(BUILD)/select/test_select cosine
	@$(MAKE) --no-print-directory lib MODULES=cosine PRECISIONS=f32 BUILD=$(BUILD)/select32 >/dev/null
	@nm -g --defined-only $(BUILD)/select32/libmcwarp.a | grep -q ' T mcw_square_to_cosine_hemisphere_f32_n$$' && \
	  ! nm -g --defined-only $(BUILD)/select32/libmcwarp.a | grep '_f64\(_n\)\?$$' && \
	  echo "select: PRECISIONS=f32 has the f32 kernels and no f64 symbol: ok"

# ---- `make lib MODULES="cosine cone" PRECISIONS=f32` and `make amalgamate` ------------
# The static library of the selected modules (all by default) and precisions (f32 f64 by
# default; one of them compiles with MCW_NO_F64 / MCW_NO_F32).  No compiled module needs
# another's object (every one needs only registry.o), so MODULES is exactly what is built;
# header dependencies (cone.h includes frame.h, ...) are inline and need nothing linked.
# The configuration is kept in two files, rewritten only when they change: $(BUILD)/obj/config
# (compiler, flags, precisions: every object depends on it) and $(BUILD)/obj/modules (the
# sorted list: registry.o, the only object that reads MCW_HAVE_*, depends on it).  Changing
# MODULES compiles the new modules and registry.c; changing PRECISIONS or CC everything;
# repeating a build, or the same list in another order, nothing.
ALL_PRECISIONS := f32 f64
PRECISIONS ?= $(ALL_PRECISIONS)
LIB_MODULES := $(sort $(MODULES))
LIB_PRECISIONS := $(sort $(PRECISIONS))
ifneq ($(filter-out $(ALL_MODULES),$(LIB_MODULES)),)
$(error unknown module(s) in MODULES: $(filter-out $(ALL_MODULES),$(LIB_MODULES)); valid names: $(ALL_MODULES))
endif
ifeq ($(LIB_MODULES),)
$(error MODULES is empty; valid names: $(ALL_MODULES))
endif
ifneq ($(filter-out $(ALL_PRECISIONS),$(LIB_PRECISIONS)),)
$(error unknown precision(s) in PRECISIONS: $(filter-out $(ALL_PRECISIONS),$(LIB_PRECISIONS)); valid: $(ALL_PRECISIONS))
endif
ifeq ($(LIB_PRECISIONS),)
$(error PRECISIONS is empty; valid: $(ALL_PRECISIONS))
endif
LIB_PREC_FLAGS := $(foreach p,$(filter-out $(LIB_PRECISIONS),$(ALL_PRECISIONS)),-DMCW_NO_$(call upper,$(p)))
LIB_CFLAGS := $(CWARN) $(CFLAGS_FP) $(LIB_PREC_FLAGS)
LIB_OBJ := $(LIB_MODULES:%=$(BUILD)/obj/%.o) $(BUILD)/obj/registry.o

.PHONY: FORCE amalgamate module-sizes
$(BUILD)/obj/config: FORCE
	@mkdir -p $(@D)
	@echo '$(CC) $(LIB_CFLAGS)' | cmp -s - $@ || echo '$(CC) $(LIB_CFLAGS)' > $@
$(BUILD)/obj/modules: FORCE
	@mkdir -p $(@D)
	@echo '$(LIB_MODULES)' | cmp -s - $@ || echo '$(LIB_MODULES)' > $@
$(BUILD)/obj/%.o: csrc/%.c $(HEADERS) $(BUILD)/obj/config
	$(CC) $(LIB_CFLAGS) -Icsrc -c $< -o $@
$(BUILD)/obj/registry.o: csrc/registry.c $(HEADERS) $(BUILD)/obj/config $(BUILD)/obj/modules
	$(CC) $(LIB_CFLAGS) $(SELECT) -Icsrc -c $< -o $@

lib: $(BUILD)/libmcwarp.a
$(BUILD)/libmcwarp.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $(LIB_OBJ)
	@echo "libmcwarp.a: $(LIB_MODULES) ($(LIB_PRECISIONS))"

# One stb-style header of the selected modules (python/mcwarp/_amalgamate.py, system python):
# `#define MCWARP_IMPLEMENTATION` before including it in one file compiles their kernels.
AMALGAMATE_OUT ?= $(if $(OUT),$(OUT),$(BUILD)/amalgamate/mcwarp.h)
amalgamate:
	$(PYTHON) python/mcwarp/_amalgamate.py --out $(AMALGAMATE_OUT) $(LIB_MODULES)

# The object size of every module (README's table): python/mcwarp/_amalgamate.py --sizes.
module-sizes:
	$(PYTHON) python/mcwarp/_amalgamate.py --sizes --cc "$(CC)"

report: $(VENV)/.built
	$(PY) -m mcwarp.report

clean:
	rm -rf $(BUILD) python/mcwarp/_mcwarp*.so python/mcwarp/_mcwarp.c *.egg-info python/*.egg-info

# ---- `make bench` (python -m mcwarp.bench; BENCH_ARGS="--full", "--only disk" ...) ------
# The C driver (bench/): the library compiled with the pinned flags, and the scalar loops
# of bench/loops.c compiled three ways: as a renderer would (-O2; -O3 -march=native; both
# GNU C, without -fno-math-errno) and with the project's flags.
BENCH := $(BUILD)/bench
BENCH_ISA := $(if $(shell grep -rl mcw_isa_set csrc/mcwarp 2>/dev/null),-DMCWB_HAVE_ISA=1)
BENCH_WARN := -Wall -Wextra -Wpedantic -Wdouble-promotion -Werror
BENCH_LOOP_FLAGS_o2 := -std=gnu99 -O2
BENCH_LOOP_FLAGS_native := -std=gnu99 -O3 -march=native
BENCH_LOOP_FLAGS_proj := -std=c99 $(CFLAGS_FP)
# Not linked: -fno-inline keeps every call visible, so python -m mcwarp.bench can read from
# its call graph which loops reach a transcendental function (libm's or mcwarp's own).
BENCH_LOOP_FLAGS_probe := -std=gnu99 -O1 -fno-inline -ffunction-sections
BENCH_OBJS := $(SOURCES:csrc/%.c=$(BENCH)/obj/%.o) $(BENCH)/bench.o \
              $(BENCH)/loops_o2.o $(BENCH)/loops_native.o $(BENCH)/loops_proj.o
BENCH_ARGS ?=

$(BENCH)/obj/%.o: csrc/%.c $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CWARN) $(CFLAGS_FP) -fPIC -Icsrc -c $< -o $@
$(BENCH)/loops_%.o: bench/loops.c bench/loops_prec.h bench/naive.h bench/params.h $(HEADERS)
	@mkdir -p $(@D)
	$(CC) $(BENCH_WARN) $(BENCH_LOOP_FLAGS_$*) -fPIC -DMCWB_TAG=$* -Icsrc -c $< -o $@
$(BENCH)/bench.o: bench/bench.c bench/params.h $(HEADERS)
	@mkdir -p $(@D)
	$(CC) -std=c99 $(BENCH_WARN) $(CFLAGS_FP) $(BENCH_ISA) -fPIC -Icsrc -c $< -o $@
$(BENCH)/libmcwbench.so: $(BENCH_OBJS)
	$(CC) -shared $(BENCH_OBJS) -lm -lpthread -o $@
$(BENCH)/mcwbench: bench/main.c $(BENCH_OBJS)
	$(CC) -std=c99 $(BENCH_WARN) -O2 bench/main.c $(BENCH_OBJS) -lm -lpthread -o $@

bench-driver: $(BENCH)/libmcwbench.so $(BENCH)/mcwbench $(BENCH)/loops_probe.o

bench: $(VENV)/.built bench-driver
	$(PY) -m mcwarp.bench $(BENCH_ARGS)

# Mitsuba 3's mitsuba.warp (LLVM, one thread) beside mcwarp: bench/peers.sh makes .venv-peers
# (requirements-peers.txt; libllvm19 by apt-get when root), writes bench/peers.json and the
# docs are regenerated with its column.  Skipped with a message where it cannot be installed.
bench-peers: $(VENV)/.built bench-driver
	bash bench/peers.sh $(PEERS_ARGS)
	$(PY) -m mcwarp.bench --docs-only

docs: $(VENV)/.built
	$(PY) -m mcwarp._docs README.md

chi2-summary: $(VENV)/.built
	$(PY) tests/chi2_summary.py

# The compiler's vectorisation report of every batch kernel at every instruction-set
# level (docs/vectorisation.md); fails when a kernel listed as vectorised stops being so.
vecreport:
	$(PYTHON) python/mcwarp/_vecreport.py

accuracy: $(VENV)/.built
	$(PY) -m mcwarp.accuracy

# ---- `make render`, `make figures`: the example renderer (examples/render.c) -----------
# Its module list is written once, on the `MODULES:` line of examples/render.c.  It is
# compiled against a staged include directory holding the headers of exactly those
# modules (plus common.h, status.h, registry.h, pcg32.h and the private impl/ bodies), so
# including any other module's header fails to compile; it links nothing of mcwarp (it
# uses the header-only scalar forms).  `make render RENDER_ARGS="--strategy brdf"`.
RENDER_MODULES := $(shell sed -n 's/^ \* MODULES://p' examples/render.c)
RENDER_INC := $(BUILD)/render/include
RENDER_BIN := $(BUILD)/render/render
RENDER_ARGS ?=
$(RENDER_BIN): examples/render.c $(HEADERS)
	@rm -rf $(RENDER_INC) && mkdir -p $(RENDER_INC)/mcwarp
	cp -r csrc/mcwarp/impl csrc/mcwarp/common.h csrc/mcwarp/status.h csrc/mcwarp/registry.h csrc/mcwarp/pcg32.h \
	  $(RENDER_MODULES:%=csrc/mcwarp/%.h) $(RENDER_INC)/mcwarp/
	$(CC) $(CWARN) $(CFLAGS_FP) -pthread -I$(RENDER_INC) examples/render.c -lm -o $@

render: $(RENDER_BIN)
	./$(RENDER_BIN) --png $(BUILD)/render.png --pfm $(BUILD)/render.pfm $(RENDER_ARGS)
	@echo "render: wrote $(BUILD)/render.png and $(BUILD)/render.pfm (modules:$(RENDER_MODULES))"

# The lecture's comparisons at equal spp and at equal time, RMSE against a cached
# high-sample reference: docs/images/*.png and docs/images/figures.md (python3, stdlib only).
figures: $(RENDER_BIN)
	$(PYTHON) examples/figures.py --renderer $(RENDER_BIN) --cache $(BUILD)/render --out docs/images

# ---- `make install PREFIX=... [DESTDIR=...]` / `make uninstall` --------------------------
# Installs the headers (include/mcwarp/, impl/ too), the static library and a versioned
# shared library of the selected MODULES (libmcwarp.so -> .so.MAJOR -> .so.MAJOR.MINOR.PATCH,
# soname libmcwarp.so.MAJOR), lib/pkgconfig/mcwarp.pc and a CMake package
# (lib/cmake/mcwarp: find_package(mcwarp CONFIG) gives mcwarp::mcwarp and mcwarp::headers).
# The version is read from csrc/mcwarp/common.h (MCW_VERSION_*), its one source.
PREFIX ?= /usr/local
DESTDIR ?=
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
mcw_version_part = $(shell sed -n 's/^\#define MCW_VERSION_$(1) \([0-9][0-9]*\)$$/\1/p' csrc/mcwarp/common.h)
VERSION_MAJOR := $(call mcw_version_part,MAJOR)
VERSION_MINOR := $(call mcw_version_part,MINOR)
VERSION_PATCH := $(call mcw_version_part,PATCH)
VERSION := $(VERSION_MAJOR).$(VERSION_MINOR).$(VERSION_PATCH)
SONAME := libmcwarp.so.$(VERSION_MAJOR)
SHLIB := $(BUILD)/shared/libmcwarp.so.$(VERSION)
PUBLIC_HEADERS := $(wildcard csrc/mcwarp/*.h)
IMPL_HEADERS := $(wildcard csrc/mcwarp/impl/*.h csrc/mcwarp/impl/*.inl)
INSTALLED := $(PUBLIC_HEADERS:csrc/%=$(INCLUDEDIR)/%) $(IMPL_HEADERS:csrc/%=$(INCLUDEDIR)/%) \
	$(LIBDIR)/libmcwarp.a $(LIBDIR)/libmcwarp.so.$(VERSION) $(LIBDIR)/$(SONAME) $(LIBDIR)/libmcwarp.so \
	$(LIBDIR)/pkgconfig/mcwarp.pc $(LIBDIR)/cmake/mcwarp/mcwarpConfig.cmake \
	$(LIBDIR)/cmake/mcwarp/mcwarpConfigVersion.cmake
# Substitutes the @...@ fields of the templates in csrc/pkgconfig and csrc/cmake.
CONFIGURE = sed -e 's|@VERSION@|$(VERSION)|g' -e 's|@VERSION_MAJOR@|$(VERSION_MAJOR)|g' \
	-e 's|@VERSION_MINOR@|$(VERSION_MINOR)|g' -e 's|@VERSION_PATCH@|$(VERSION_PATCH)|g' \
	-e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(LIBDIR)|g' -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|g' \
	-e 's|@SONAME@|$(SONAME)|g' -e 's|@MODULES@|$(strip $(MODULES))|g'

.PHONY: shared install uninstall test-install
# The shared library's position-independent objects: the same flags, module list and
# configuration files as the static library's (the `make lib` section above).
SHOBJ := $(LIB_MODULES:%=$(BUILD)/shared/obj/%.o) $(BUILD)/shared/obj/registry.o
$(BUILD)/shared/obj/%.o: csrc/%.c $(HEADERS) $(BUILD)/obj/config
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -fPIC -Icsrc -c $< -o $@
$(BUILD)/shared/obj/registry.o: csrc/registry.c $(HEADERS) $(BUILD)/obj/config $(BUILD)/obj/modules
	@mkdir -p $(@D)
	$(CC) $(LIB_CFLAGS) -fPIC $(SELECT) -Icsrc -c $< -o $@

shared: $(SHLIB)
$(SHLIB): $(SHOBJ)
	$(CC) -shared -Wl,-soname,$(SONAME) $(SHOBJ) -lm -o $@

install: $(BUILD)/libmcwarp.a $(SHLIB)
	install -d $(DESTDIR)$(INCLUDEDIR)/mcwarp/impl $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(LIBDIR)/cmake/mcwarp
	install -m 644 $(PUBLIC_HEADERS) $(DESTDIR)$(INCLUDEDIR)/mcwarp/
	install -m 644 $(IMPL_HEADERS) $(DESTDIR)$(INCLUDEDIR)/mcwarp/impl/
	install -m 644 $(BUILD)/libmcwarp.a $(DESTDIR)$(LIBDIR)/libmcwarp.a
	install -m 755 $(SHLIB) $(DESTDIR)$(LIBDIR)/libmcwarp.so.$(VERSION)
	ln -sf libmcwarp.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libmcwarp.so
	$(CONFIGURE) csrc/pkgconfig/mcwarp.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/mcwarp.pc
	$(CONFIGURE) csrc/cmake/mcwarpConfig.cmake.in > $(DESTDIR)$(LIBDIR)/cmake/mcwarp/mcwarpConfig.cmake
	$(CONFIGURE) csrc/cmake/mcwarpConfigVersion.cmake.in > $(DESTDIR)$(LIBDIR)/cmake/mcwarp/mcwarpConfigVersion.cmake

# Removes exactly the files install writes, then mcwarp's own directories if empty.
uninstall:
	rm -f $(addprefix $(DESTDIR),$(INSTALLED))
	-rmdir $(DESTDIR)$(INCLUDEDIR)/mcwarp/impl $(DESTDIR)$(INCLUDEDIR)/mcwarp $(DESTDIR)$(LIBDIR)/cmake/mcwarp 2>/dev/null

# Installs into a temporary prefix and builds a program against it by pkg-config, by CMake
# and by -I csrc, as C99, C11, C++11 and C++17 (tests/test_install.py).
test-install: $(VENV)/.built
	$(PY) -m pytest -q tests/test_install.py

# ---- `make sanitize`, `make valgrind` (docs/robustness.md, "Sanitizers and valgrind") ----
# sanitize: every C test program of test-c, compiled (GCC, the compiler of the normal builds
# and of the Python extension) with AddressSanitizer + UndefinedBehaviorSanitizer, float
# division by zero and float-to-int overflow included, every finding fatal, into
# $(SAN_BUILD); run at each ISA level the CPU has (the programs that compare every level
# themselves once), in the reduced mode of the large sweeps (MCWARP_TEST_QUICK=1).  Then
# the Python extension linked against the same instrumented objects, in a package tree of
# its own ($(SAN_BUILD)/py: symlinks to python/mcwarp plus that extension; .venv's is not
# touched), and SAN_PYTESTS run on it with the compiler's libasan preloaded (the
# interpreter is not instrumented; its own allocations are not leak-checked).
# -O1: the checks are the same at any level (UBSan instruments the source operations,
# before if-conversion and vectorisation) and the build is ~30 % cheaper than at -O3.
SAN_BUILD := $(BUILD)/asan
# every finding fatal (SAN_RECOVER=-fsanitize-recover=all to see them all in one run)
SAN_RECOVER ?= -fno-sanitize-recover=all
SAN_FLAGS := -fsanitize=address,undefined -fsanitize=float-divide-by-zero,float-cast-overflow \
	$(SAN_RECOVER) -fno-omit-frame-pointer -g
SAN_CFLAGS := -O1 -ffp-contract=off -fno-math-errno -fno-trapping-math -fPIC $(SAN_FLAGS)
C_TESTS := core $(NONWARP_TESTS) threads edges
# The C tests that run every ISA level themselves (mcw_isa_set or target attributes), and
# those run once at the CPU's level (threads: it switches levels itself; edges: statuses
# and memory, the same code at every level).
C_TESTS_ALL_LEVELS := vmath erfc pointsets
C_TESTS_ONCE := threads edges
SAN_PYTESTS ?= tests/test_registry.py tests/test_api.py tests/test_signatures.py tests/test_pylayer.py
SAN_ENV := MCWARP_TEST_QUICK=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1
# $(call RUN_LOGGED,title,command): runs command into $(SAN_BUILD)/run.log, prints the title
# and the log's last line, or the whole log and fails.
RUN_LOGGED = mkdir -p $(SAN_BUILD); echo "$(1)"; $(2) >$(SAN_BUILD)/run.log 2>&1 || \
	{ cat $(SAN_BUILD)/run.log; echo "FAILED: $(1)"; exit 1; }; tail -1 $(SAN_BUILD)/run.log
ISA_LEVELS = $$($(PY) -c 'from mcwarp.isa import isa_levels; print(*isa_levels())')
.PHONY: sanitize sanitize-build sanitize-c sanitize-py valgrind

sanitize: sanitize-c sanitize-py

# The instrumented objects and programs; a change of compiler or flags rebuilds them all.
sanitize-build:
	@mkdir -p $(SAN_BUILD) && echo '$(CC) $(SAN_CFLAGS)' | cmp -s - $(SAN_BUILD)/flags || \
	  { rm -rf $(SAN_BUILD) && mkdir -p $(SAN_BUILD) && echo '$(CC) $(SAN_CFLAGS)' > $(SAN_BUILD)/flags; }
	@$(MAKE) --no-print-directory BUILD=$(SAN_BUILD) CFLAGS_FP="$(SAN_CFLAGS)" \
	  $(C_TESTS:%=$(SAN_BUILD)/test_%) $(SAN_BUILD)/all/libmcwarp.a

sanitize-c: $(VENV)/.built sanitize-build
	@$(MAKE) --no-print-directory lib MODULES=cosine BUILD=$(SAN_BUILD)/select CFLAGS_FP="$(SAN_CFLAGS)" >/dev/null
	$(CC) $(CWARN) $(SAN_CFLAGS) -Icsrc tests/c/test_select.c $(SAN_BUILD)/select/libmcwarp.a -lm -o $(SAN_BUILD)/test_select
	@$(call RUN_LOGGED,sanitize: test_select cosine,$(SAN_ENV) ./$(SAN_BUILD)/test_select cosine)
	@for isa in $(ISA_LEVELS); do for t in $(filter-out $(C_TESTS_ALL_LEVELS) $(C_TESTS_ONCE),$(C_TESTS)); do \
	  $(call RUN_LOGGED,sanitize: test_$$t MCWARP_ISA=$$isa,$(SAN_ENV) MCWARP_ISA=$$isa ./$(SAN_BUILD)/test_$$t); done; done
	@for t in $(C_TESTS_ALL_LEVELS) $(C_TESTS_ONCE); do \
	  $(call RUN_LOGGED,sanitize: test_$$t (once),$(SAN_ENV) ./$(SAN_BUILD)/test_$$t); done

SAN_PY := $(SAN_BUILD)/py
SAN_LIBASAN = $$($(CC) -print-file-name=libasan.so)
sanitize-py: $(VENV)/.built sanitize-build
	@rm -rf $(SAN_PY) && mkdir -p $(SAN_PY)/mcwarp
	@for f in python/mcwarp/*; do case $$f in *_mcwarp*) ;; *) ln -s $(CURDIR)/$$f $(SAN_PY)/mcwarp/;; esac; done
	MCWARP_SANITIZE="$(SAN_FLAGS)" MCWARP_OBJECTS=$(CURDIR)/$(SAN_BUILD)/all/libmcwarp.a \
	  $(PY) python/mcwarp/_build.py $(SAN_PY) >$(SAN_BUILD)/py-build.log 2>&1 || { cat $(SAN_BUILD)/py-build.log; exit 1; }
	LD_PRELOAD=$(SAN_LIBASAN) ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  PYTHONPATH=$(CURDIR)/$(SAN_PY) $(PY) -c 'import mcwarp._mcwarp as m; assert "asan" in m.__file__, m.__file__'
	LD_PRELOAD=$(SAN_LIBASAN) ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  PYTHONPATH=$(CURDIR)/$(SAN_PY) $(PY) -m pytest -q -s -p no:cacheprovider $(SAN_PYTESTS)

# valgrind: the test-c programs themselves (the project's -O3 flags, no extra build) under
# memcheck, every error fatal, in the reduced mode; valgrind's CPU hides AVX-512, so the
# dispatch picks a lower level there (test_core prints the level that ran).
VALGRIND := valgrind -q --error-exitcode=1 --errors-for-leak-kinds=definite --leak-check=full
# One target per run, so that `make -j2 valgrind` runs two at a time (each program is
# single-threaded; each run has its own log in build/valgrind/, printed when it fails).
VALGRIND_RUNS := $(C_TESTS:%=valgrind-%) valgrind-core-portable
.PHONY: valgrind $(VALGRIND_RUNS)
valgrind: $(VALGRIND_RUNS)
valgrind-core-portable: $(BUILD)/test_core
	@mkdir -p $(BUILD)/valgrind; log=$(BUILD)/valgrind/core-portable.log; \
	  MCWARP_ISA=portable $(VALGRIND) ./$(BUILD)/test_core >$$log 2>&1 || \
	  { cat $$log; echo "FAILED: valgrind: test_core MCWARP_ISA=portable"; exit 1; }; \
	  echo "valgrind: test_core MCWARP_ISA=portable: `tail -1 $$log`"
$(C_TESTS:%=valgrind-%): valgrind-%: $(BUILD)/test_%
	@mkdir -p $(BUILD)/valgrind; log=$(BUILD)/valgrind/$*.log; \
	  MCWARP_TEST_QUICK=1 MCWARP_TEST_SKIP_HUGE=1 $(VALGRIND) ./$(BUILD)/test_$* >$$log 2>&1 || \
	  { cat $$log; echo "FAILED: valgrind: test_$*"; exit 1; }; \
	  echo "valgrind: test_$*: `tail -1 $$log`"

# ---- `make fuzz` (FUZZ_SECONDS=60 per harness) and `make fuzz-ci` ---------------------
# libFuzzer harnesses of tests/fuzz/ (Clang): the library compiled with the pinned flags plus
# coverage, AddressSanitizer and UndefinedBehaviorSanitizer (float-cast-overflow included,
# every report fatal), each harness run for FUZZ_SECONDS from its checked-in corpus
# tests/fuzz/corpus/<harness>/ (read-only: new inputs go to $(FUZZ_BUILD)/new/<harness>).
# `make fuzz-merge` folds what a run found into the corpus, minimised (-merge=1, keeping one
# input per new coverage edge: without hit counters the corpus stays a few thousand tiny files).
# See docs/robustness.md, "Fuzzing".
FUZZ_CC ?= clang
FUZZ_HARNESSES := $(basename $(notdir $(wildcard tests/fuzz/fuzz_*.c)))
FUZZ_SECONDS ?= 60
# how long each harness runs in `make fuzz`: FUZZ_SECONDS of new mutations (or any
# libFuzzer limit, e.g. FUZZ_LIMIT=-runs=0: every input of the corpus once)
FUZZ_LIMIT ?= -max_total_time=$(FUZZ_SECONDS)
FUZZ_ARGS ?=
FUZZ_BUILD := $(BUILD)/fuzz
FUZZ_SAN := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
FUZZ_CFLAGS := $(CWARN) $(CFLAGS_FP) -g $(FUZZ_SAN)
FUZZ_OBJ := $(SOURCES:csrc/%.c=$(FUZZ_BUILD)/obj/%.o)
.PHONY: fuzz fuzz-ci fuzz-build fuzz-merge
$(FUZZ_BUILD)/obj/%.o: csrc/%.c $(HEADERS)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link -Icsrc -c $< -o $@
$(FUZZ_BUILD)/libmcwarp.a: $(FUZZ_OBJ)
	@rm -f $@
	ar rcs $@ $(FUZZ_OBJ)
$(FUZZ_BUILD)/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/*.h $(FUZZ_BUILD)/libmcwarp.a $(HEADERS)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer -Icsrc $< $(FUZZ_BUILD)/libmcwarp.a -lm -o $@
fuzz-build: $(FUZZ_HARNESSES:%=$(FUZZ_BUILD)/%)
fuzz: fuzz-build
	@for h in $(FUZZ_HARNESSES); do \
	  mkdir -p $(FUZZ_BUILD)/new/$$h tests/fuzz/corpus/$$h; \
	  echo "fuzz: $$h ($(FUZZ_LIMIT))"; \
	  ./$(FUZZ_BUILD)/$$h $(FUZZ_LIMIT) -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_BUILD)/ $(FUZZ_ARGS) \
	    $(FUZZ_BUILD)/new/$$h tests/fuzz/corpus/$$h > $(FUZZ_BUILD)/$$h.log 2>&1; rc=$$?; \
	  grep -E 'INITED|DONE|stat::(number_of_executed_units|average_exec_per_sec|new_units_added)' \
	    $(FUZZ_BUILD)/$$h.log; \
	  test $$rc = 0 || { tail -40 $(FUZZ_BUILD)/$$h.log; \
	    echo "fuzz: $$h FAILED (log: $(FUZZ_BUILD)/$$h.log; reproducer: $(FUZZ_BUILD)/crash-*)"; exit 1; }; \
	done
# make fuzz-ci (.ci/run): per harness, the checked-in corpus replayed (each input once) at
# each ISA level of the batch kernels (MCWARP_ISA; a level this CPU lacks falls back to the
# best one it has, a repeat), then FUZZ_CI_RUNS executions (the corpus's included) of
# mutations from it with a fixed seed into an empty directory, at the CPU's level: bounded
# by a count, not a time, so the pass is the same on every run of a given build (about
# 30 s in all here); any violation fails it (reproducer in build/fuzz/).
FUZZ_CI_RUNS ?= 100000
fuzz-ci: fuzz-build
	@for h in $(FUZZ_HARNESSES); do \
	  log=$(FUZZ_BUILD)/$$h-ci.log; rm -rf $(FUZZ_BUILD)/ci/$$h && mkdir -p $(FUZZ_BUILD)/ci/$$h; : >$$log; \
	  for isa in portable avx2 avx512; do MCWARP_ISA=$$isa ./$(FUZZ_BUILD)/$$h -runs=0 \
	    -artifact_prefix=$(FUZZ_BUILD)/ tests/fuzz/corpus/$$h >>$$log 2>&1 || \
	    { tail -40 $$log; echo "fuzz-ci: $$h FAILED at MCWARP_ISA=$$isa (log: $$log)"; exit 1; }; done; \
	  ./$(FUZZ_BUILD)/$$h -seed=1 -runs=$(FUZZ_CI_RUNS) -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD)/ \
	    $(FUZZ_BUILD)/ci/$$h tests/fuzz/corpus/$$h >>$$log 2>&1 || \
	    { tail -40 $$log; echo "fuzz-ci: $$h FAILED (log: $$log; reproducer: $(FUZZ_BUILD)/crash-*)"; exit 1; }; \
	  echo "fuzz-ci: $$h: `ls tests/fuzz/corpus/$$h | wc -l` corpus inputs replayed at 3 levels, then" \
	    "`sed -n 's/^stat::number_of_executed_units: *//p' $$log | tail -1` executions from seed 1: clean"; \
	done
fuzz-merge: fuzz-build
	@for h in $(FUZZ_HARNESSES); do \
	  mkdir -p $(FUZZ_BUILD)/merged/$$h && rm -f $(FUZZ_BUILD)/merged/$$h/*; \
	  ./$(FUZZ_BUILD)/$$h -merge=1 -use_counters=0 -use_cmp=0 $(FUZZ_BUILD)/merged/$$h tests/fuzz/corpus/$$h \
	    $(FUZZ_BUILD)/new/$$h 2>&1 | tail -1; \
	  rm -rf tests/fuzz/corpus/$$h && cp -r $(FUZZ_BUILD)/merged/$$h tests/fuzz/corpus/$$h; \
	done; du -sh tests/fuzz/corpus
