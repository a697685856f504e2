/*
** fuzz_spec.c -- the Lua actuator spec reader.  The input is the body of a
** Lua table constructor, run in a fresh sandboxed state (64 MiB, 2 s, at
** most 2 million instructions; `eha` and the fixture builder `act` in
** scope) as
**     local spec = { <input> }
**     local a = eha.actuator(spec)
** then rebuilt from a:spec() and stepped for 2 ms.  Whatever the input, the
** reader must answer with a Lua error or an actuator: a crash, a sanitizer
** report, a hang past the limits or a leak is a finding.  The seeds are the
** specifications of every architecture the examples build.
*/
#include "fuzz.h"

static const char head[] =
	"local eha = require 'ehalab'\n"
	"local act = require 'act'\n"
	"local spec = {\n";
static const char tail[] =
	"\n}\n"
	"local a = eha.actuator(spec)\n"
	"local b = eha.actuator(a:spec())\n"
	"b:step { to = '1 mm', duration = '2 ms' }\n"
	"return tostring(b)\n";

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (size > 16384)
		return 0;
	size_t n = sizeof head - 1 + size + sizeof tail - 1;
	char *chunk = malloc(n);
	if (chunk == NULL)
		abort();
	memcpy(chunk, head, sizeof head - 1);
	memcpy(chunk + sizeof head - 1, data, size);
	memcpy(chunk + sizeof head - 1 + size, tail, sizeof tail - 1);
	lua_State *L = fuzz_state(64, 2000, 2.0, NULL);
	char err[4096];
	err[0] = '\0';
	int st = fuzz_run(L, chunk, n, "=spec", err, sizeof err);
	if (getenv("FUZZ_SHOW"))
		fprintf(stderr, "%s\n-> %s\n", st == LUA_OK ? "built" : "error", st == LUA_OK ? lua_tostring(L, -1) : err);
	/* an error message must be text, inside the buffer */
	if (st != LUA_OK && strnlen(err, sizeof err) == sizeof err)
		FUZZ_FAIL("unterminated error message");
	eha_lua_close(L);
	free(chunk);
	return 0;
}
