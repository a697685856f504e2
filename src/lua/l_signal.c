/*
** l_signal.c -- eha.signal.*: commands and load profiles as values.
**
** A signal constructor checks its fields and returns a normalised table:
** kind, times in s, values in SI, and the dimension of the values as text
** ("m", "N", or "" when only plain numbers were given).  lx_to_signal()
** turns such a table, or a plain number (a constant), into the core's
** eha_signal when a run needs it, checking the dimension there.
*/
#include <math.h>
#include <string.h>

#include "core/signal.h"
#include "lua/l_signal.h"
#include "lua/lx.h"

#define LX_SIGNAL "ehalab.Signal"

typedef struct sig_field {
	const char *name;
	int is_time;        /* 1: a time (s), 0: a value of the signal's dimension, 2: frequency (Hz), 3: phase (rad) */
	int required;
} sig_field;

typedef struct sig_kind {
	const char *name;
	eha_signal_kind kind;
	const sig_field *fields;
} sig_kind;

static const sig_field step_f[] = { { "at", 1, 0 }, { "from", 0, 0 }, { "to", 0, 1 }, { NULL, 0, 0 } };
static const sig_field ramp_f[] = { { "at", 1, 0 }, { "until", 1, 1 }, { "from", 0, 0 }, { "to", 0, 1 }, { NULL, 0, 0 } };
static const sig_field sine_f[] = { { "at", 1, 0 }, { "amplitude", 0, 1 }, { "frequency", 2, 1 }, { "offset", 0, 0 },
                                    { "phase", 3, 0 }, { NULL, 0, 0 } };
static const sig_field chirp_f[] = { { "at", 1, 0 }, { "until", 1, 1 }, { "amplitude", 0, 1 }, { "from_frequency", 2, 1 },
                                     { "to_frequency", 2, 1 }, { "offset", 0, 0 }, { NULL, 0, 0 } };
static const sig_field const_f[] = { { "value", 0, 1 }, { NULL, 0, 0 } };
static const sig_field pwl_f[] = { { "t", 1, 1 }, { "y", 0, 1 }, { NULL, 0, 0 } };

static const sig_kind sig_kinds[] = {
	{ "step", EHA_SIG_STEP, step_f }, { "ramp", EHA_SIG_RAMP, ramp_f }, { "sine", EHA_SIG_SINE, sine_f },
	{ "chirp", EHA_SIG_CHIRP, chirp_f }, { "constant", EHA_SIG_CONST, const_f }, { "pwl", EHA_SIG_PWL, pwl_f },
};

/* parse one value of any dimension; remember the dimension (all values must agree) */
static double sig_value(lua_State *L, int idx, const char *what, char *dimtext, size_t dn)
{
	if (lua_type(L, idx) == LUA_TNUMBER) {
		double v = lua_tonumber(L, idx);
		if (!isfinite(v))
			lx_error(L, "%s must be a finite number", what);
		return v;
	}
	if (lua_type(L, idx) != LUA_TSTRING)
		lx_error(L, "%s: expected a number or a string with units, got a %s", what, luaL_typename(L, idx));
	eha_quantity q;
	eha_err err;
	if (eha_units_parse(lx_checkcstring(L, idx, what, NULL), &q, &err) < 0)
		lx_error(L, "%s: %s", what, err.msg);
	char d[48];
	eha_dim_format(q.dim, d, sizeof d);
	if (dimtext[0] && strcmp(dimtext, d) != 0)
		lx_error(L, "%s: '%s' is in %s, but the other values of this signal are in %s", what, lua_tostring(L, idx), d, dimtext);
	snprintf(dimtext, dn, "%s", d);
	return q.value;
}

static double sig_time(lua_State *L, int idx, const char *what, const eha_dim *dim)
{
	double v;
	eha_err err;
	if (lx_quantity(L, idx, dim, 0, what, &v, &err) < 0)
		lx_raise(L, &err);
	if (!isfinite(v))
		lx_error(L, "%s must be a finite number", what);
	return v;
}

static int l_signal(lua_State *L)
{
	const sig_kind *k = lua_touserdata(L, lua_upvalueindex(1));
	char what[96], dimtext[48] = "";
	if (!lua_istable(L, 1))
		return lx_error(L, "signal.%s: expected a table of fields, e.g. eha.signal.%s{ ... }, got a %s", k->name,
		                k->name, luaL_typename(L, 1));
	snprintf(what, sizeof what, "signal.%s", k->name);
	lx_check_plain(L, 1, what);
	lua_pushnil(L);
	while (lua_next(L, 1)) {
		const char *key = lx_tokey(L, -2, what);
		if (key == NULL)
			key = "?";
		int known = 0;
		for (const sig_field *f = k->fields; f->name; f++)
			known |= strcmp(f->name, key) == 0;
		if (!known) {
			luaL_Buffer b;
			luaL_buffinit(L, &b);
			for (const sig_field *f = k->fields; f->name; f++) {
				luaL_addstring(&b, f == k->fields ? "" : ", ");
				luaL_addstring(&b, f->name);
			}
			luaL_pushresult(&b);
			lx_error(L, "signal.%s: unknown field '%s' (known: %s)", k->name, key, lua_tostring(L, -1));
		}
		lua_pop(L, 1);
	}
	lua_newtable(L);
	int out = lua_gettop(L);
	for (const sig_field *f = k->fields; f->name; f++) {
		snprintf(what, sizeof what, "signal.%s: field '%s'", k->name, f->name);
		lua_getfield(L, 1, f->name);
		if (lua_isnil(L, -1)) {
			if (f->required)
				lx_error(L, "signal.%s: field '%s' is required", k->name, f->name);
			lua_pop(L, 1);
			continue;
		}
		if (k->kind == EHA_SIG_PWL) {
			if (!lua_istable(L, -1))
				lx_error(L, "%s must be a list", what);
			int n = (int)luaL_len(L, -1);
			lua_createtable(L, n, 0);
			for (int i = 1; i <= n; i++) {
				char w2[128];
				snprintf(w2, sizeof w2, "%s[%d]", what, i);
				lua_rawgeti(L, -2, i);
				double v = f->is_time ? sig_time(L, -1, w2, &EHA_DIM_TIME) : sig_value(L, -1, w2, dimtext, sizeof dimtext);
				lua_pop(L, 1);
				lua_pushnumber(L, v);
				lua_rawseti(L, -2, i);
			}
		} else {
			double v;
			if (f->is_time == 1)
				v = sig_time(L, -1, what, &EHA_DIM_TIME);
			else if (f->is_time == 2) {
				/* cycles per second: Hz as written, an angular rate (rad/s,
				   rpm) divided by 2 pi */
				v = sig_time(L, -1, what, &EHA_DIM_FREQ);
				eha_quantity q;
				if (lua_type(L, -1) == LUA_TSTRING && eha_units_parse(lua_tostring(L, -1), &q, NULL) == 0 && q.has_angle)
					v /= 2.0 * 3.14159265358979323846;
			}
			else if (f->is_time == 3)
				v = sig_time(L, -1, what, &EHA_DIM_NONE);
			else
				v = sig_value(L, -1, what, dimtext, sizeof dimtext);
			lua_pushnumber(L, v);
		}
		lua_setfield(L, out, f->name);
		lua_pop(L, 1);
	}
	lua_pushstring(L, k->name);
	lua_setfield(L, out, "kind");
	lua_pushstring(L, dimtext);
	lua_setfield(L, out, "unit");
	/* check it once here, so a bad signal is reported where it was written */
	eha_signal s;
	double buf[2 * LX_SIGNAL_MAXPWL];
	lx_to_signal(L, out, NULL, "signal", &s, buf, LX_SIGNAL_MAXPWL);
	luaL_setmetatable(L, LX_SIGNAL);
	return 1;
}

static double field_or(lua_State *L, int t, const char *name, double def)
{
	lua_getfield(L, t, name);
	double v = lua_isnil(L, -1) ? def : lua_tonumber(L, -1);
	lua_pop(L, 1);
	return v;
}

int lx_to_signal(lua_State *L, int idx, const eha_dim *dim, const char *what, eha_signal *s, double *buf, int maxpts)
{
	eha_err err;
	memset(s, 0, sizeof *s);
	idx = lua_absindex(L, idx);
	if (lua_type(L, idx) == LUA_TNUMBER || lua_type(L, idx) == LUA_TSTRING) {
		s->kind = EHA_SIG_CONST;
		if (dim == NULL)
			s->y0 = lua_tonumber(L, idx);
		else if (lx_quantity(L, idx, dim, 0, what, &s->y0, &err) < 0)
			lx_raise(L, &err);
		return eha_signal_check(s, &err) < 0 ? lx_raise(L, &err) : 0;
	}
	if (!lua_istable(L, idx))
		return lx_error(L, "%s: expected a signal (eha.signal.step{...}, ...) or a number", what);
	lua_getfield(L, idx, "kind");
	const char *kind = lua_type(L, -1) == LUA_TSTRING ? lx_checkcstring(L, -1, what, NULL) : NULL;
	const sig_kind *k = NULL;
	for (size_t i = 0; kind && i < sizeof sig_kinds / sizeof sig_kinds[0]; i++)
		if (strcmp(sig_kinds[i].name, kind) == 0)
			k = &sig_kinds[i];
	lua_pop(L, 1);
	if (k == NULL)
		return lx_error(L, "%s: expected a signal made by eha.signal.step{...}, ramp, sine, chirp, constant or pwl", what);
	if (dim != NULL) {
		char want[48];
		eha_dim_format(*dim, want, sizeof want);
		lua_getfield(L, idx, "unit");
		const char *have = lua_tostring(L, -1);
		if (have && have[0] && strcmp(have, want) != 0)
			lx_error(L, "%s: the signal's values are in %s, expected %s", what, have, want);
		lua_pop(L, 1);
	}
	s->kind = k->kind;
	s->t0 = field_or(L, idx, "at", 0.0);
	switch (k->kind) {
	case EHA_SIG_STEP:
		s->y0 = field_or(L, idx, "from", 0.0);
		s->y1 = field_or(L, idx, "to", 0.0);
		break;
	case EHA_SIG_RAMP:
		s->t1 = field_or(L, idx, "until", 0.0);
		s->y0 = field_or(L, idx, "from", 0.0);
		s->y1 = field_or(L, idx, "to", 0.0);
		break;
	case EHA_SIG_SINE:
		s->amplitude = field_or(L, idx, "amplitude", 0.0);
		s->freq = field_or(L, idx, "frequency", 0.0);
		s->offset = field_or(L, idx, "offset", 0.0);
		s->phase = field_or(L, idx, "phase", 0.0);
		break;
	case EHA_SIG_CHIRP:
		s->t1 = field_or(L, idx, "until", 0.0);
		s->amplitude = field_or(L, idx, "amplitude", 0.0);
		s->freq = field_or(L, idx, "from_frequency", 0.0);
		s->freq1 = field_or(L, idx, "to_frequency", 0.0);
		s->offset = field_or(L, idx, "offset", 0.0);
		break;
	case EHA_SIG_CONST:
		s->y0 = field_or(L, idx, "value", 0.0);
		break;
	case EHA_SIG_PWL: {
		lua_getfield(L, idx, "t");
		lua_getfield(L, idx, "y");
		int n = (int)luaL_len(L, -2);
		if ((int)luaL_len(L, -1) != n)
			lx_error(L, "%s: pwl 't' and 'y' must have the same length (%d and %d)", what, n, (int)luaL_len(L, -1));
		if (n > maxpts)
			lx_error(L, "%s: pwl has %d points, at most %d are accepted", what, n, maxpts);
		for (int i = 0; i < n; i++) {
			lua_rawgeti(L, -2, i + 1);
			buf[i] = lua_tonumber(L, -1);
			lua_rawgeti(L, -2, i + 1);
			buf[maxpts + i] = lua_tonumber(L, -1);
			lua_pop(L, 2);
		}
		lua_pop(L, 2);
		s->n = n;
		s->pt = buf;
		s->py = buf + maxpts;
		break;
	}
	}
	if (eha_signal_check(s, &err) < 0)
		lx_error(L, "%s: %s", what, err.msg);
	return 0;
}

void lx_open_signal(lua_State *L)
{
	luaL_newmetatable(L, LX_SIGNAL);
	lua_pop(L, 1);
	lua_newtable(L);
	for (size_t i = 0; i < sizeof sig_kinds / sizeof sig_kinds[0]; i++) {
		lua_pushlightuserdata(L, (void *)&sig_kinds[i]);
		lua_pushcclosure(L, l_signal, 1);
		lua_setfield(L, -2, sig_kinds[i].name);
	}
	lua_setfield(L, -2, "signal");
}
