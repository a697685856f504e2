/*
** fuzz_units.c -- the unit parser and formatter.
**
** Properties, for any text:
**  - eha_units_parse returns 0 with a finite value, or -1 with a message
**    (non-empty, within the buffer);
**  - a parsed quantity written back in SI ("%.17g" and eha_dim_format's
**    unit) parses to the same dimension and value (relative 1e-15: the SI
**    expression carries factors of exactly 1);
**  - eha.format, the formatter scripts use, written with 17 digits in the
**    text's own unit, reads back through eha.units.si within 1e-13 relative
**    (plus 1e-9 K for the degC offset), and with its default 4 digits
**    within 5.001e-4 relative: the formatter's stated rounding.
*/
#include <math.h>

#include "fuzz.h"
#include "core/units.h"

static lua_State *LS;   /* one sandboxed state for the eha.format checks */

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc; (void)argv;
	LS = fuzz_state(64, 1L << 40, 0.0, NULL);
	char err[512];
	static const char prog[] =
		"local eha = require 'ehalab'\n"
		"return function(v, unit, digits)\n"
		"  local s = eha.format(v, unit, digits)\n"
		"  return s, eha.units.si(s, unit)\n"
		"end\n";
	if (fuzz_run(LS, prog, sizeof prog - 1, "=fuzz_units", err, sizeof err) != LUA_OK)
		FUZZ_FAIL("setup: %s", err);
	lua_setglobal(LS, "roundtrip");
	return 0;
}

static int near(double a, double b, double rel, double abs_tol)
{
	return fabs(a - b) <= rel * fmax(fabs(a), fabs(b)) + abs_tol;
}

/* eha.format(v, unit, digits) read back; 0 when the check could not run
   (a Lua error), 1 when it ran, with the value read in *back */
static int lua_roundtrip(double v, const char *unit, int digits, double *back, char *shown, size_t n)
{
	lua_getglobal(LS, "roundtrip");
	lua_pushnumber(LS, v);
	lua_pushstring(LS, unit);
	lua_pushinteger(LS, digits);
	char err[1024];
	if (eha_lua_pcall(LS, 3, 2, err, sizeof err) != LUA_OK) {
		snprintf(shown, n, "%s", err);
		return 0;
	}
	snprintf(shown, n, "%s", lua_tostring(LS, -2) ? lua_tostring(LS, -2) : "?");
	*back = lua_tonumber(LS, -1);
	lua_pop(LS, 2);
	return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (size > 4096)
		return 0;
	char *text = fuzz_cstr(data, size);
	eha_quantity q;
	eha_err err;
	memset(&err, 0x55, sizeof err);          /* a message must be written, not left over */
	if (eha_units_parse(text, &q, &err) != 0) {
		size_t len = strnlen(err.msg, sizeof err.msg);
		if (len == 0 || len == sizeof err.msg)
			FUZZ_FAIL("parse failed without a terminated message");
		free(text);
		return 0;
	}
	if (!isfinite(q.value))
		FUZZ_FAIL("'%s' parsed to a non-finite value %g", text, q.value);

	/* SI round trip */
	char unit[128], again[256];
	eha_dim_format(q.dim, unit, sizeof unit);
	if (eha_dim_eq(q.dim, EHA_DIM_NONE))
		snprintf(again, sizeof again, "%.17g", q.value);
	else
		snprintf(again, sizeof again, "%.17g %s", q.value, unit);
	eha_quantity r;
	/* FUZZ_SKIP=units-exp: a base exponent past 99 (W^41 is kg^41 m^82
	   s^-123) is formatted but refused by the parser (known open) */
	int big = abs(q.dim.m) > 99 || abs(q.dim.kg) > 99 || abs(q.dim.s) > 99 || abs(q.dim.A) > 99 || abs(q.dim.K) > 99;
	if (big && fuzz_skip("units-exp")) {
		free(text);
		return 0;
	}
	if (eha_units_parse(again, &r, &err) != 0)
		FUZZ_FAIL("'%s' parsed, but its SI form '%s' does not: %s", text, again, err.msg);
	if (!eha_dim_eq(r.dim, q.dim))
		FUZZ_FAIL("'%s' -> '%s' changed the dimension", text, again);
	if (!near(r.value, q.value, 1e-15, 0.0))
		FUZZ_FAIL("'%s' -> '%s' -> %.17g", text, again, r.value);

	/* the script formatter in the text's own unit: the part after the number */
	char *end;
	(void)strtod(text, &end);
	while (*end == ' ' || *end == '\t')
		end++;
	if (*end != '\0' && !strchr(end, '\n') && !strchr(end, '\r')) {
		double back = 0.0;
		char shown[1024];
		int degc = strstr(end, "degC") || strstr(end, "\xc2\xb0" "C");
		/* FUZZ_SKIP=units-underflow: a unit whose scale underflows ("um^72"
		   is 1e-432 m^72) parses to 0 instead of being refused (known open) */
		char one[4200];
		eha_quantity u;
		snprintf(one, sizeof one, "1 %s", end);
		if (fuzz_skip("units-underflow") && eha_units_parse(one, &u, &err) == 0 && !isnormal(u.value)) {
			free(text);
			return 0;
		}
		int ran = lua_roundtrip(q.value, end, 17, &back, shown, sizeof shown);
		if (getenv("FUZZ_SHOW"))
			fprintf(stderr, "'%s' -> SI '%s'; eha.format 17: '%s' -> %.17g\n", text, again, shown, back);
		if (ran) {
			if (!near(back, q.value, 1e-13, degc ? 1e-9 : 0.0))
				FUZZ_FAIL("'%s': eha.format(%.17g, '%s', 17) = '%s' reads back as %.17g",
				          text, q.value, end, shown, back);
			if (lua_roundtrip(q.value, end, 4, &back, shown, sizeof shown) &&
			    !near(back, q.value, 5.001e-4, degc ? 1e-9 + 5e-4 * 273.15 : 0.0) &&
			    fabs(q.value) > 1e-290)
				FUZZ_FAIL("'%s': eha.format(%.17g, '%s') = '%s' reads back as %.17g",
				          text, q.value, end, shown, back);
		} else if (strlen(end) < 80) {
			/* a unit that parses in a quantity must work as a reference unit */
			FUZZ_FAIL("'%s' parsed, but eha.format/eha.units.si with unit '%s' raised: %s", text, end, shown);
		}
	}
	lua_settop(LS, 0);
	free(text);
	return 0;
}
