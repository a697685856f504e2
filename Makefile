# ehalab -- terminal workbench for electro-hydrostatic actuators.
# make            build build/ehalab
# make demo       install missing Debian packages, build, run the default study
# make check      install missing Debian packages, build, run every test (TAP via prove)
# make bench      benchmark figures (never fails on speed)
# make calibrate  fit the Yang 2024 models to condition (a) again (examples/yang2024_calibrated.lua)
# make install    PREFIX=/usr/local DESTDIR=
# make check SAN=1  build with AddressSanitizer + UndefinedBehaviorSanitizer
# make fuzz       libFuzzer harnesses (clang), FUZZ_TIME s each, kept corpus in tests/fuzz/corpus/
# make valgrind   the C tests and a sample of scripts under valgrind's memcheck

PREFIX    ?= /usr/local
BINDIR    ?= $(PREFIX)/bin
DATADIR   ?= $(PREFIX)/share/ehalab
MANPREFIX ?= $(PREFIX)/share/man
DESTDIR   ?=

CC         ?= cc
PKG_CONFIG ?= pkg-config
VERSION    := 0.1.0

# Recursive (=) so that pkg-config runs after scripts/deps installed what is missing.
LUA_CFLAGS     = $(shell $(PKG_CONFIG) --cflags lua5.4 2>/dev/null || echo -I/usr/include/lua5.4)
LUA_LIBS       = $(shell $(PKG_CONFIG) --libs lua5.4 2>/dev/null || echo -llua5.4)
CURSES_CFLAGS  = $(shell $(PKG_CONFIG) --cflags ncursesw 2>/dev/null)
CURSES_LIBS    = $(shell $(PKG_CONFIG) --libs ncursesw 2>/dev/null || echo -lncursesw)
# eha.write_json, eha.json_encode: jansson (libjansson-dev)
JSON_CFLAGS   ?= $(shell $(PKG_CONFIG) --cflags jansson 2>/dev/null)
JSON_LIBS     ?= $(shell $(PKG_CONFIG) --libs jansson 2>/dev/null || echo -ljansson)
# SUNDIALS 6.4 ships no pkg-config file.
SUNDIALS_LIBS ?= -lsundials_cvode -lsundials_nvecserial
# eha.fit: NLopt's derivative-free minimisers; LAPACKE's dgesvd for the identifiability
NLOPT_LIBS ?= -lnlopt
LAPACKE_LIBS ?= -llapacke

WARN    = -Wall -Wextra -Wshadow -Wno-unused-parameter
ifeq ($(CI),true)
WARN   += -Werror
endif
ifdef WERROR
WARN   += -Werror
endif
OPT    ?= -O2 -g
ifeq ($(SAN),1)
OPT     = -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
BUILD  ?= build-san
endif
BUILD  ?= build

# POSIX 2008 and glibc's default extensions (realpath, ...), which ncursesw's
# flags brought to every file when they were used for all
CPPFLAGS += -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -DEHALAB_VERSION='"$(VERSION)"' \
            -DEHALAB_LUADIR='"$(DATADIR)/lua"' -Isrc
CFLAGS   += -std=c11 -pthread $(WARN) $(OPT)
ALL_CFLAGS = $(CPPFLAGS) $(CFLAGS) $(LUA_CFLAGS) $(JSON_CFLAGS) $(UNIT_CFLAGS)
# the curses headers' flags only where curses is used: the workbench
$(BUILD)/obj/src/tui/%.o: UNIT_CFLAGS = $(CURSES_CFLAGS)
# ncursesw is linked even before the workbench uses it (no --as-needed drop),
# so a machine that cannot build the screens fails at the first build
LDLIBS_ALL = $(LUA_LIBS) -Wl,--no-as-needed $(CURSES_LIBS) -Wl,--as-needed $(SUNDIALS_LIBS) $(NLOPT_LIBS) $(LAPACKE_LIBS) $(JSON_LIBS) -lm

LIB_SRC  := $(sort $(wildcard src/core/*.c src/model/*.c src/system/*.c src/study/*.c src/design/*.c \
                               src/plot/*.c src/lua/*.c src/tui/*.c))
LIB_OBJ  := $(LIB_SRC:%.c=$(BUILD)/obj/%.o)
TEST_SRC := $(sort $(wildcard tests/c/test_*.c))
TEST_BIN := $(TEST_SRC:tests/c/%.c=$(BUILD)/tests/%)
# the fuzz harnesses (tests/fuzz/fuzz_*.c): make check replays their corpora
# with tests/fuzz/driver.c as main and the normal compiler; make fuzz links
# them with clang's libFuzzer
FUZZ_SRC := $(sort $(wildcard tests/fuzz/fuzz_*.c))
FUZZ_REPLAY := $(FUZZ_SRC:tests/fuzz/%.c=$(BUILD)/fuzz/replay_%)
FUZZ_DEFS = -DFUZZ_LUADIR='"$(abspath lua)"' -DFUZZ_TESTLUA='"$(abspath tests/lua)"' -Itests/fuzz
FUZZ_TIME ?= 60

.PHONY: all demo check check-only bench calibrate install uninstall clean deps tests fuzz valgrind

all: $(BUILD)/ehalab

deps:
	@scripts/deps

# -MMD -MP: each object lists the headers it includes (BUILD/obj/.../*.d),
# so touching one header rebuilds only what includes it
$(BUILD)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -MMD -MP -c $< -o $@

-include $(LIB_OBJ:.o=.d) $(BUILD)/obj/src/main.d $(TEST_BIN:=.d) $(FUZZ_REPLAY:=.d)

$(BUILD)/libehalab.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/ehalab: $(BUILD)/obj/src/main.o $(BUILD)/libehalab.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS_ALL)

$(BUILD)/tests/%: tests/c/%.c $(BUILD)/libehalab.a
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -MMD -MP -o $@ $< $(BUILD)/libehalab.a $(LDLIBS_ALL)

$(BUILD)/fuzz/replay_%: tests/fuzz/%.c tests/fuzz/driver.c $(BUILD)/libehalab.a
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(FUZZ_DEFS) -MMD -MP -o $@ $< tests/fuzz/driver.c $(BUILD)/libehalab.a $(LDLIBS_ALL)

tests: $(BUILD)/ehalab $(TEST_BIN) $(FUZZ_REPLAY)

# The two set-up commands of the README: each installs what is missing first.
demo: deps
	@$(MAKE) --no-print-directory all
	@scripts/demo $(BUILD)/ehalab

check: deps
	@$(MAKE) --no-print-directory check-only

check-only: tests
	EHALAB=$(abspath $(BUILD)/ehalab) EHALAB_BUILD=$(abspath $(BUILD)) \
	  prove --exec '' $(TEST_BIN) tests/*.t

# libFuzzer: the library again with clang's coverage and ASan/UBSan in
# BUILD-fuzz, each harness run FUZZ_TIME s on its kept corpus (new inputs
# that add coverage are merged into tests/fuzz/corpus/HARNESS/); findings
# land in BUILD-fuzz/findings/ (scripts/fuzz prints runs and findings)
fuzz:
	@scripts/deps fuzz
	@$(MAKE) -s --no-print-directory BUILD=$(BUILD)-fuzz CC=clang SAN= WERROR= \
	  OPT='-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined' \
	  $(FUZZ_SRC:tests/fuzz/%.c=$(BUILD)-fuzz/libfuzzer/%)
	@scripts/fuzz $(BUILD)-fuzz $(FUZZ_TIME) $(FUZZ_SRC:tests/fuzz/%.c=%)

# a harness linked with libFuzzer (only in the clang build of make fuzz)
$(BUILD)/libfuzzer/%: tests/fuzz/%.c $(BUILD)/libehalab.a
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(FUZZ_DEFS) -fsanitize=fuzzer -o $@ $< $(BUILD)/libehalab.a $(LDLIBS_ALL)

# memcheck over the C tests and a sample of short script runs; zero errors
# (scripts/valgrind prints the summary)
valgrind:
	@scripts/deps valgrind
	@$(MAKE) --no-print-directory tests
	@scripts/valgrind $(BUILD)

# fit the Yang 2024 models to the released condition (a) again and write the
# set the examples load (examples/yang2024_calibrated.lua; about 3 minutes)
calibrate: deps
	@$(MAKE) --no-print-directory all
	$(BUILD)/ehalab run examples/yang2024_calibration.lua fit --out examples

bench: deps
	@$(MAKE) --no-print-directory all
	@scripts/bench $(BUILD)

install: $(BUILD)/ehalab
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(DATADIR)/lua/ehalab $(DESTDIR)$(DATADIR)/examples \
	           $(DESTDIR)$(DATADIR)/doc $(DESTDIR)$(MANPREFIX)/man1 $(DESTDIR)$(MANPREFIX)/man7
	install -m 755 $(BUILD)/ehalab $(DESTDIR)$(BINDIR)/ehalab
	install -m 644 lua/ehalab/*.lua $(DESTDIR)$(DATADIR)/lua/ehalab/
	install -m 644 examples/*.lua $(DESTDIR)$(DATADIR)/examples/
	install -m 644 doc/papers.md $(DESTDIR)$(DATADIR)/doc/papers.md
	install -m 644 man/ehalab.1 $(DESTDIR)$(MANPREFIX)/man1/ehalab.1
	install -m 644 man/ehalab-lua.7 $(DESTDIR)$(MANPREFIX)/man7/ehalab-lua.7

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/ehalab $(DESTDIR)$(MANPREFIX)/man1/ehalab.1 \
	      $(DESTDIR)$(MANPREFIX)/man7/ehalab-lua.7
	rm -rf $(DESTDIR)$(DATADIR)

clean:
	rm -rf $(BUILD) $(BUILD)-fuzz out
