/*
** fuzz.h -- what the libFuzzer harnesses of tests/fuzz/ share.  Each
** harness defines LLVMFuzzerTestOneInput (and may define
** LLVMFuzzerInitialize); `make fuzz` links it with clang's libFuzzer and
** ASan/UBSan, `make check` with tests/fuzz/driver.c, which replays the kept
** corpus (tests/fuzz/corpus/<harness>/) once with the normal compiler.
**
** A finding is an abort(): the message says which property broke, and
** libFuzzer (or the driver) names the input that broke it.
*/
#ifndef EHA_FUZZ_H
#define EHA_FUZZ_H

#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "lua/sandbox.h"

/* the source tree's folders (the Makefile passes absolute paths) */
#ifndef FUZZ_LUADIR
#define FUZZ_LUADIR "lua"
/*
** FUZZ_SKIP=name,name... turns off the checks of known-open defects, so that a
** long run explores past them instead of stopping at the first input that
** shows one (make fuzz FUZZ_SKIP=...); make check runs every check.
*/
static inline int fuzz_skip(const char *name)
{
	const char *s = getenv("FUZZ_SKIP");
	size_t n = strlen(name);
	while (s && *s) {
		if (strncmp(s, name, n) == 0 && (s[n] == ',' || s[n] == '\0'))
			return 1;
		s = strchr(s, ',');
		if (s)
			s++;
	}
	return 0;
}

/* the input as bytes to draw from; 0 once it is used up */
typedef struct fuzz_rd {
	const uint8_t *p;
	size_t n;
} fuzz_rd;

static inline unsigned fuzz_u8(fuzz_rd *r)
{
	if (r->n == 0)
		return 0;
	r->n--;
	return *r->p++;
}

/* a number worth trying: mostly small values of a few magnitudes, also raw
   bit patterns, NaN, infinities, subnormals and the extremes */
static inline double fuzz_num(fuzz_rd *r)
{
	unsigned t = fuzz_u8(r);
	switch (t % 10) {
	case 0: case 1: case 2: case 3: case 4: {
		static const double mag[8] = { 1e-6, 1e-3, 0.1, 1, 10, 1e3, 1e6, 1e7 };
		return (double)(int8_t)fuzz_u8(r) * mag[(t / 10) % 8];
	}
	case 5: {
		uint64_t b = 0;
		for (int i = 0; i < 8; i++)
			b = b << 8 | fuzz_u8(r);
		double d;
		memcpy(&d, &b, sizeof d);
		return d;
	}
	case 6: return (double)NAN;
	case 7: return t & 16 ? -(double)INFINITY : (double)INFINITY;
	case 8: return t & 16 ? 5e-324 : -1e-310;
	default: return t & 16 ? 1.7976931348623157e308 : -1.7976931348623157e308;
	}
}

#endif
#ifndef FUZZ_TESTLUA
#define FUZZ_TESTLUA "tests/lua"
/*
** FUZZ_SKIP=name,name... turns off the checks of known-open defects, so that a
** long run explores past them instead of stopping at the first input that
** shows one (make fuzz FUZZ_SKIP=...); make check runs every check.
*/
static inline int fuzz_skip(const char *name)
{
	const char *s = getenv("FUZZ_SKIP");
	size_t n = strlen(name);
	while (s && *s) {
		if (strncmp(s, name, n) == 0 && (s[n] == ',' || s[n] == '\0'))
			return 1;
		s = strchr(s, ',');
		if (s)
			s++;
	}
	return 0;
}

/* the input as bytes to draw from; 0 once it is used up */
typedef struct fuzz_rd {
	const uint8_t *p;
	size_t n;
} fuzz_rd;

static inline unsigned fuzz_u8(fuzz_rd *r)
{
	if (r->n == 0)
		return 0;
	r->n--;
	return *r->p++;
}

/* a number worth trying: mostly small values of a few magnitudes, also raw
   bit patterns, NaN, infinities, subnormals and the extremes */
static inline double fuzz_num(fuzz_rd *r)
{
	unsigned t = fuzz_u8(r);
	switch (t % 10) {
	case 0: case 1: case 2: case 3: case 4: {
		static const double mag[8] = { 1e-6, 1e-3, 0.1, 1, 10, 1e3, 1e6, 1e7 };
		return (double)(int8_t)fuzz_u8(r) * mag[(t / 10) % 8];
	}
	case 5: {
		uint64_t b = 0;
		for (int i = 0; i < 8; i++)
			b = b << 8 | fuzz_u8(r);
		double d;
		memcpy(&d, &b, sizeof d);
		return d;
	}
	case 6: return (double)NAN;
	case 7: return t & 16 ? -(double)INFINITY : (double)INFINITY;
	case 8: return t & 16 ? 5e-324 : -1e-310;
	default: return t & 16 ? 1.7976931348623157e308 : -1.7976931348623157e308;
	}
}

#endif

#define FUZZ_FAIL(...) do { \
	fprintf(stderr, "fuzz finding (%s:%d): ", __FILE__, __LINE__); \
	fprintf(stderr, __VA_ARGS__); \
	fputc('\n', stderr); \
	abort(); \
} while (0)

/* the input as a NUL-terminated string (a NUL inside cuts it; callers that
   care pass the length); caller frees */
static inline char *fuzz_cstr(const uint8_t *data, size_t size)
{
	char *s = malloc(size + 1);
	if (s == NULL)
		abort();
	memcpy(s, data, size);
	s[size] = '\0';
	return s;
}

static volatile sig_atomic_t fuzz_abort_flag;
static long fuzz_steps, fuzz_step_limit;

/* a small instruction budget on top of the sandbox's own limits: an input
   that loops is cut short, deterministically (not by wall time) */
static void fuzz_hook(lua_State *L, lua_Debug *ar)
{
	(void)ar;
	if (++fuzz_steps > fuzz_step_limit)
		lx_kill(L, "instruction limit exceeded");
}

/*
** A sandboxed state as `ehalab run` makes it (ehalab's Lua library from the
** source tree, no --trust), with a memory budget of mem_mb MiB, a time limit
** of time_limit s (0: none) and at most steps x 1000 instructions; require
** finds the fixtures of tests/lua (act.lua).  tap: test mode.
*/
static inline lua_State *fuzz_state(int mem_mb, long steps, double time_limit, eha_tap *tap)
{
	static eha_lua_opts o;
	char err[512];
	memset(&o, 0, sizeof o);
	o.time_limit = time_limit;
	o.memory_limit = (size_t)mem_mb << 20;
	o.out_dir = "/nonexistent-fuzz-out";
	o.plot_dump = 1;
	o.lib_dir = FUZZ_LUADIR;
	o.script_dir = FUZZ_TESTLUA;
	o.tap = tap;
	lua_State *L = eha_lua_new(&o, &fuzz_abort_flag, err, sizeof err);
	if (L == NULL)
		FUZZ_FAIL("cannot create a Lua state: %s", err);
	fuzz_steps = 0;
	fuzz_step_limit = steps;
	lua_sethook(L, fuzz_hook, LUA_MASKCOUNT, 1000);
	return L;
}

/* run chunk (text, named name) in L; the result of the protected call.  A Lua
   error is fine -- it is what hostile input should get; a crash is not. */
static inline int fuzz_run(lua_State *L, const char *chunk, size_t len, const char *name, char *err, size_t errn)
{
	int st = luaL_loadbufferx(L, chunk, len, name, "t");
	if (st != LUA_OK) {
		snprintf(err, errn, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "?");
		lua_pop(L, 1);
		return st;
	}
	return eha_lua_pcall(L, 0, 1, err, errn);
}

/*
** FUZZ_SKIP=name,name... turns off the checks of known-open defects, so that a
** long run explores past them instead of stopping at the first input that
** shows one (make fuzz FUZZ_SKIP=...); make check runs every check.
*/
static inline int fuzz_skip(const char *name)
{
	const char *s = getenv("FUZZ_SKIP");
	size_t n = strlen(name);
	while (s && *s) {
		if (strncmp(s, name, n) == 0 && (s[n] == ',' || s[n] == '\0'))
			return 1;
		s = strchr(s, ',');
		if (s)
			s++;
	}
	return 0;
}

/* the input as bytes to draw from; 0 once it is used up */
typedef struct fuzz_rd {
	const uint8_t *p;
	size_t n;
} fuzz_rd;

static inline unsigned fuzz_u8(fuzz_rd *r)
{
	if (r->n == 0)
		return 0;
	r->n--;
	return *r->p++;
}

/* a number worth trying: mostly small values of a few magnitudes, also raw
   bit patterns, NaN, infinities, subnormals and the extremes */
static inline double fuzz_num(fuzz_rd *r)
{
	unsigned t = fuzz_u8(r);
	switch (t % 10) {
	case 0: case 1: case 2: case 3: case 4: {
		static const double mag[8] = { 1e-6, 1e-3, 0.1, 1, 10, 1e3, 1e6, 1e7 };
		return (double)(int8_t)fuzz_u8(r) * mag[(t / 10) % 8];
	}
	case 5: {
		uint64_t b = 0;
		for (int i = 0; i < 8; i++)
			b = b << 8 | fuzz_u8(r);
		double d;
		memcpy(&d, &b, sizeof d);
		return d;
	}
	case 6: return (double)NAN;
	case 7: return t & 16 ? -(double)INFINITY : (double)INFINITY;
	case 8: return t & 16 ? 5e-324 : -1e-310;
	default: return t & 16 ? 1.7976931348623157e308 : -1.7976931348623157e308;
	}
}

#endif
