/*
** lx.c -- helpers shared by the binding files (see lx.h).
*/
#include "lua/lx.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "plot/outfile.h"

/*
** Level 1 of luaL_where is the Lua function that called the running C
** function, i.e. the script line (level 2 would be that line's caller, and
** nothing at all for the main chunk).  The text is formatted by vsnprintf:
** lua_pushvfstring knows no %g and would raise "invalid option" instead.
*/
int lx_error(lua_State *L, const char *fmt, ...)
{
	char msg[2048];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	luaL_where(L, 1);
	lua_pushstring(L, msg);
	lua_concat(L, 2);
	return lua_error(L);
}

int lx_raise(lua_State *L, const eha_err *err)
{
	return lx_error(L, "%s", err->msg);
}

int lx_quantity(lua_State *L, int idx, const eha_dim *dim, int angular, const char *what, double *out, eha_err *err)
{
	int t = lua_type(L, idx);
	if (t == LUA_TNUMBER) {
		*out = lua_tonumber(L, idx);
		if (fpclassify(*out) == FP_SUBNORMAL)
			return eha_err_set(err, "%s = %g is subnormal (below 2.2e-308): no physical value", what, *out);
		return 0;
	}
	if (t != LUA_TSTRING) {
		char u[48];
		eha_dim_format(*dim, u, sizeof u);
		return eha_err_set(err, "%s: expected a number in %s or a string with units, got a %s",
		                   what, u, lua_typename(L, t));
	}
	size_t len;
	const char *text = lua_tolstring(L, idx, &len);
	if (strlen(text) != len)
		return eha_err_set(err, "%s: '%s' is followed by a NUL byte (\\0) and %zu more bytes: a value is text "
		                   "without NUL bytes", what, text, len - strlen(text) - 1);
	eha_err e;
	if (eha_units_convert(text, *dim, out, &e) < 0)
		return eha_err_set(err, "%s: %s", what, e.msg);
	eha_quantity q;
	if (eha_units_parse(text, &q, NULL) < 0)
		return 0;
	if (q.bare)                   /* a bare number is SI, as a Lua number is */
		return 0;
	if (angular && q.has_hz)
		return eha_err_set(err, "%s: '%s' is a frequency in cycles per second; give an angular rate "
		                   "(rad/s or rpm): %s = %.6g rad/s", what, text, text, q.value * 2.0 * 3.14159265358979323846);
	/* rad is 1 in SI, so "9.94 cm3" parses as a displacement per radian:
	   2 pi times too large if the engineer meant per revolution */
	if (dim == &EHA_DIM_DISPLACEMENT && !q.has_angle)   /* not volumes: same dimension */
		return eha_err_set(err, "%s: '%s' gives no angle; a displacement is per revolution or per radian "
		                   "(e.g. '%s/rev')", what, text, text);
	return 0;
}

/* see lx.h */
int lx_quantity_any(lua_State *L, int idx, const char *what, double *v, eha_dim *dim)
{
	if (lua_type(L, idx) == LUA_TNUMBER) {
		*v = lua_tonumber(L, idx);
		if (!isfinite(*v))
			lx_error(L, "%s = %g is not a finite number", what, *v);
		if (!lx_number_ok(*v))
			lx_error(L, "%s = %g is subnormal (below 2.2e-308): no physical value", what, *v);
		return 0;
	}
	if (lua_type(L, idx) != LUA_TSTRING)
		lx_error(L, "%s: expected a number or a string with units, got a %s", what, luaL_typename(L, idx));
	eha_quantity q;
	eha_err err;
	const char *text = lx_checkcstring(L, idx, what, NULL);
	if (eha_units_parse(text, &q, &err) < 0)
		lx_error(L, "%s: %s", what, err.msg);
	if (!isfinite(q.value))      /* eha_units_parse refuses subnormal values itself */
		lx_error(L, "%s = '%s' is not a finite number", what, text);
	*v = q.value;
	*dim = q.dim;
	return 1;
}

void lx_set_number(lua_State *L, const char *k, double v)
{
	lua_pushnumber(L, v);
	lua_setfield(L, -2, k);
}

double lx_opt_field(lua_State *L, int t, const char *field, const eha_dim *dim, double def, const char *what)
{
	double v = def;
	eha_err err;
	char name[128];
	lua_getfield(L, t, field);
	if (!lua_isnil(L, -1)) {
		snprintf(name, sizeof name, "%s: option '%s'", what, field);
		if (lx_quantity(L, -1, dim, 0, name, &v, &err) < 0)
			lx_raise(L, &err);
		if (!isfinite(v))
			lx_error(L, "%s: option '%s' must be a finite number", what, field);
		if (!lx_number_ok(v))
			lx_error(L, "%s: option '%s' = %g is subnormal (below 2.2e-308): no physical value", what, field, v);
	}
	lua_pop(L, 1);
	return v;
}

/* the value at idx as the messages quote it: numbers with all their digits */
static const char *quote_value(lua_State *L, int idx, char *buf, size_t n)
{
	if (lua_isinteger(L, idx))
		snprintf(buf, n, "%lld", (long long)lua_tointeger(L, idx));
	else if (lua_type(L, idx) == LUA_TNUMBER)
		snprintf(buf, n, "%.17g", lua_tonumber(L, idx));
	else if (lua_type(L, idx) == LUA_TSTRING)
		snprintf(buf, n, "'%.60s'", lua_tostring(L, idx));
	else
		snprintf(buf, n, "a %s", luaL_typename(L, idx));
	return buf;
}

/* the value at idx as an integer: an integer, or a float with an integral value
   (2^10, 1e3) that a lua_Integer holds; strings are not (a count has no unit) */
static int to_integer(lua_State *L, int idx, lua_Integer *out)
{
	if (lua_isinteger(L, idx)) {
		*out = lua_tointeger(L, idx);
		return 1;
	}
	if (lua_type(L, idx) != LUA_TNUMBER)
		return 0;
	double d = lua_tonumber(L, idx);
	if (!(d == floor(d) && d >= -9223372036854775808.0 && d < 9223372036854775808.0))
		return 0;                    /* a fraction, or beyond the integers (2^63, inf, nan) */
	*out = (lua_Integer)d;
	return 1;
}

int lx_opt_count(lua_State *L, int t, const char *field, int def, int lo, int hi, const char *what, const char *unit)
{
	lua_getfield(L, t, field);
	int v = def;
	if (!lua_isnil(L, -1)) {
		char val[96];
		lua_Integer i;
		if (!to_integer(L, -1, &i) || i < lo || i > hi)
			lx_error(L, "%s: '%s' = %s must be a whole number%s%s, %d .. %d", what, field, quote_value(L, -1, val, sizeof val),
			         unit ? " of " : "", unit ? unit : "", lo, hi);
		v = (int)i;
	}
	lua_pop(L, 1);
	return v;
}

int lx_number_ok(double v)
{
	return isfinite(v) && fpclassify(v) != FP_SUBNORMAL;
}

/* the message for a string value that holds a NUL: what C would have read, and what it would have lost */
static int nul_error(lua_State *L, const char *what, const char *s, size_t len)
{
	size_t at = strlen(s);
	return lx_error(L, "%s: the text '%.80s' is followed by a NUL byte (\\0) at byte %zu and %zu more bytes; "
	                "C would read only the part before it: give text without NUL bytes", what, s, at + 1, len - at - 1);
}

const char *lx_checkcstring(lua_State *L, int idx, const char *what, size_t *len)
{
	size_t n;
	int t = lua_type(L, idx);
	if (t != LUA_TSTRING && t != LUA_TNUMBER)
		lx_error(L, "%s: expected a string, got a %s", what, luaL_typename(L, idx));
	const char *s = lua_tolstring(L, idx, &n);
	if (strlen(s) != n)
		nul_error(L, what, s, n);
	if (len)
		*len = n;
	return s;
}

const char *lx_optcstring(lua_State *L, int idx, const char *def, const char *what)
{
	if (lua_isnoneornil(L, idx))
		return def;
	return lx_checkcstring(L, idx, what, NULL);
}

const char *lx_tokey(lua_State *L, int idx, const char *what)
{
	size_t n;
	if (lua_type(L, idx) != LUA_TSTRING)
		return NULL;                 /* lua_tolstring would convert a number key and confuse lua_next */
	const char *s = lua_tolstring(L, idx, &n);
	if (strlen(s) != n)
		lx_error(L, "%s: the key '%.80s' is followed by a NUL byte (\\0) and %zu more bytes: names are text "
		         "without NUL bytes", what, s, n - strlen(s) - 1);
	return s;
}

lua_Integer lx_checkint(lua_State *L, int idx, lua_Integer lo, lua_Integer hi, const char *what)
{
	char v[96];
	lua_Integer i = 0;
	/* no (int) casts of a lua_Number: 2^32 + 640 became 640 */
	if (!to_integer(L, idx, &i))
		lx_error(L, "%s = %s must be a whole number (%lld .. %lld)", what, quote_value(L, idx, v, sizeof v),
		         (long long)lo, (long long)hi);
	if (i < lo || i > hi)
		lx_error(L, "%s = %s is out of range (accepted: %lld .. %lld)", what, quote_value(L, idx, v, sizeof v),
		         (long long)lo, (long long)hi);
	return i;
}

lua_Integer lx_optint(lua_State *L, int idx, lua_Integer def, lua_Integer lo, lua_Integer hi, const char *what)
{
	return lua_isnoneornil(L, idx) ? def : lx_checkint(L, idx, lo, hi, what);
}

double lx_optnum(lua_State *L, int idx, double def, const char *what)
{
	char v[96];
	if (lua_isnoneornil(L, idx))
		return def;
	if (lua_type(L, idx) != LUA_TNUMBER)
		lx_error(L, "%s = %s must be a plain number (a factor, without units)", what, quote_value(L, idx, v, sizeof v));
	double d = lua_tonumber(L, idx);
	if (!lx_number_ok(d))
		lx_error(L, "%s = %g must be a finite number", what, d);
	return d;
}

void lx_check_plain(lua_State *L, int idx, const char *what)
{
	if (!lua_istable(L, idx) || !lua_getmetatable(L, idx))
		return;
	static const char *const events[] = { "__index", "__len", "__pairs", NULL };
	for (const char *const *e = events; *e; e++) {
		int has = lua_getfield(L, -1, *e) != LUA_TNIL;
		lua_pop(L, 1);
		if (has) {
			lua_pop(L, 1);
			lx_error(L, "%s: the table has a metatable with %s; options are read from the table itself "
			         "(a key supplied through %s would escape the check of unknown names): pass a plain table",
			         what, *e, *e);
		}
	}
	lua_pop(L, 1);
}

/* lx.h: once per state and message, the registry keeps the messages given */
void lx_warn_implausible(lua_State *L, int src, const eha_component_desc *desc, const void *obj)
{
	src = lua_absindex(L, src);
	for (int i = 0; i < desc->nparams; i++) {
		const eha_param *p = &desc->params[i];
		char msg[512];
		if (!eha_param_implausible(desc, p, *eha_param_ptr((void *)obj, p), msg, sizeof msg))
			continue;
		int given = lua_getfield(L, src, p->name) != LUA_TNIL;   /* a plain table: check_plain passed */
		lua_pop(L, 1);
		if (!given)
			continue;
		if (lua_getfield(L, LUA_REGISTRYINDEX, "ehalab.warned") != LUA_TTABLE) {
			lua_pop(L, 1);
			lua_newtable(L);
			lua_pushvalue(L, -1);
			lua_setfield(L, LUA_REGISTRYINDEX, "ehalab.warned");
		}
		int seen = lua_getfield(L, -1, msg) != LUA_TNIL;
		lua_pop(L, 1);
		if (!seen) {
			lua_pushboolean(L, 1);
			lua_setfield(L, -2, msg);
		}
		lua_pop(L, 1);
		if (seen)
			continue;
		luaL_where(L, 1);
		lua_pushfstring(L, "warning: %s", msg);
		lua_concat(L, 2);
		eha_lua_ctx *c = lx_ctx(L);
		if (c && c->opts.print_fn)
			c->opts.print_fn(c->opts.ui_user, lua_tostring(L, -1));
		else
			fprintf(stderr, "ehalab: %s\n", lua_tostring(L, -1));
		lua_pop(L, 1);
	}
}

/* nearest of the descriptor's names and the extra names */
static const char *suggest(const eha_component_desc *d, const char *const *extra, const char *name)
{
	eha_suggest s;
	eha_suggest_init(&s, name);
	for (int i = 0; i < d->nparams; i++)
		eha_suggest_add(&s, d->params[i].name);
	for (const char *const *x = extra; x && *x; x++)
		eha_suggest_add(&s, *x);
	const char *best = eha_suggest_best(&s);
	if (best == NULL)
		return NULL;
	/* the candidate's own string, not the struct's copy */
	const eha_param *p = eha_param_find(d, best);
	if (p)
		return p->name;
	for (const char *const *x = extra; x && *x; x++)
		if (strcmp(*x, best) == 0)
			return *x;
	return NULL;
}

static int is_extra(const char *const *extra, const char *name)
{
	for (const char *const *x = extra; x && *x; x++)
		if (strcmp(*x, name) == 0)
			return 1;
	return 0;
}

static void list_names(luaL_Buffer *b, const eha_component_desc *d, const char *const *extra)
{
	for (int i = 0; i < d->nparams; i++) {
		if (i)
			luaL_addstring(b, ", ");
		luaL_addstring(b, d->params[i].name);
	}
	for (const char *const *x = extra; x && *x; x++) {
		luaL_addstring(b, ", ");
		luaL_addstring(b, *x);
	}
}

void lx_read_params(lua_State *L, int idx, const eha_component_desc *desc, void *obj, const char *const *extra)
{
	eha_err err;
	idx = lua_absindex(L, idx);
	if (!lua_istable(L, idx))
		lx_error(L, "%s: expected a table of parameters, got a %s", desc->name, luaL_typename(L, idx));
	lx_check_plain(L, idx, desc->name);
	eha_params_defaults(desc, obj);
	lua_pushnil(L);
	while (lua_next(L, idx)) {                   /* key value */
		const char *name = lx_tokey(L, -2, desc->name);
		if (name == NULL)
			lx_error(L, "%s: parameters are named (name = value); found a %s key",
			         desc->name, luaL_typename(L, -2));
		const eha_param *p = eha_param_find(desc, name);
		if (p != NULL) {
			char what[128];
			snprintf(what, sizeof what, "%s: parameter '%s'", desc->name, name);
			/* a switch (a dimensionless 0 .. 1 with a default of 0 or 1:
			   control's anti_windup, motor.pmsm's voltage_limit) takes
			   false and true as 0 and 1 */
			if (lua_isboolean(L, -1) && p->dim == &EHA_DIM_NONE && p->lo == 0.0 && p->hi == 1.0 &&
			    !(p->flags & (EHA_P_LO_OPEN | EHA_P_HI_OPEN | EHA_P_REQUIRED | EHA_P_OPTIONAL)) &&
			    (p->def == 0.0 || p->def == 1.0))
				*eha_param_ptr(obj, p) = lua_toboolean(L, -1) ? 1.0 : 0.0;
			else if (lx_quantity(L, -1, p->dim, (p->flags & EHA_P_ANGULAR) != 0, what, eha_param_ptr(obj, p), &err) < 0)
				lx_raise(L, &err);
			/* NaN marks an absent parameter in the struct: a NaN given here
			   (0/0) would read as "required" or silently as "not given" */
			if (isnan(*eha_param_ptr(obj, p)) && eha_param_check_value(desc, p, NAN, &err) < 0)
				lx_raise(L, &err);
		} else if (!is_extra(extra, name)) {
			const char *s = suggest(desc, extra, name);
			if (s)
				lx_error(L, "%s: unknown parameter '%s' (did you mean '%s'?)", desc->name, name, s);
			luaL_Buffer b;
			luaL_buffinit(L, &b);
			list_names(&b, desc, extra);
			luaL_pushresult(&b);
			lx_error(L, "%s: unknown parameter '%s' (known: %s)", desc->name, name, lua_tostring(L, -1));
		}
		lua_pop(L, 1);
	}
	if (eha_params_check(desc, obj, &err) < 0)
		lx_raise(L, &err);
}

void lx_push_params(lua_State *L, const eha_component_desc *desc, const void *obj)
{
	lua_createtable(L, 0, desc->nparams);
	for (int i = 0; i < desc->nparams; i++) {
		double v = *eha_param_ptr((void *)obj, &desc->params[i]);
		if (isnan(v))
			continue;
		lua_pushnumber(L, v);
		lua_setfield(L, -2, desc->params[i].name);
	}
}

int lx_leaves_folder(const char *p)
{
	if (p[0] == '/')
		return 1;
	for (const char *s = p; *s; ) {
		const char *e = strchr(s, '/');
		size_t n = e ? (size_t)(e - s) : strlen(s);
		if (n == 2 && s[0] == '.' && s[1] == '.')
			return 1;
		if (!e)
			break;
		s = e + 1;
	}
	return 0;
}

/*
** Every output path a script names comes here.  The length is Lua's, so an
** embedded NUL ("ok.txt\0/../x") is seen and refused instead of cutting the
** name; control characters are refused too (a newline in a file name forges
** lines of every listing that prints it).  Sandboxed, the path must stay
** below --out lexically, and the output folder is opened once and made the
** confinement root of plot/outfile.c: the file is then created by walking
** from that descriptor without following links, so a link already under
** --out (or swapped in meanwhile) cannot send it elsewhere.  --trust lifts
** both: the path is used as given and its folders are made by name.
*/
const char *lx_output_path(lua_State *L, const char *path, size_t len, char *buf, size_t n)
{
	eha_lua_ctx *c = lx_ctx(L);
	eha_err err;
	char shown[300];
	const char *out = c->opts.out_dir ? c->opts.out_dir : ".";
	if (path == NULL || len == 0)
		lx_error(L, "output path is empty");
	eha_outfile_show(path, len, shown, sizeof shown);
	const char *nul = memchr(path, '\0', len);
	if (nul != NULL)
		lx_error(L, "output path '%s' contains a NUL byte (at byte %d): a file name cannot hold one, "
		         "and the name would be cut there", shown, (int)(nul - path) + 1);
	for (size_t i = 0; i < len; i++)
		if ((unsigned char)path[i] < 0x20 || path[i] == 0x7f)
			lx_error(L, "output path '%s' contains a control character (0x%02x at byte %d): newlines, "
			         "tabs and other control characters are not allowed in file names", shown,
			         (unsigned char)path[i], (int)i + 1);
	if (!c->opts.trust && lx_leaves_folder(path))
		lx_error(L, "output path '%s' leaves the output folder: sandboxed scripts write only below "
		         "--out DIR (use a relative path, or run with --trust)", shown);
	if (path[0] == '/') {
		if ((size_t)snprintf(buf, n, "%s", path) >= n)
			lx_error(L, "output path '%.200s...' is too long", shown);
	} else if ((size_t)snprintf(buf, n, "%s/%s", out, path) >= n) {
		lx_error(L, "output path '%.200s...' is too long", shown);
	}
	if (!c->opts.trust) {
		/* the folders below --out are made by the walk in eha_outfile_open */
		if (eha_mkdir_p(out, &err) < 0 || eha_outfile_confine(out, &err) < 0)
			lx_raise(L, &err);
		return buf;
	}
	/* trusted: create the folders it needs, by name */
	char dir[4096];
	snprintf(dir, sizeof dir, "%s", buf);
	char *slash = strrchr(dir, '/');
	if (slash != NULL && slash != dir) {
		*slash = '\0';
		if (eha_mkdir_p(dir, &err) < 0)
			lx_raise(L, &err);
	}
	return buf;
}

/*
** Refuse unknown keys of the table at t, suggesting the nearest; integer
** keys 1..npos are the positional fields.
*/
void lx_check_keys(lua_State *L, int t, const char *what, const char *const *known, int npos)
{
	t = lua_absindex(L, t);
	lx_check_plain(L, t, what);
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		if (lua_type(L, -1) == LUA_TNUMBER && lua_isinteger(L, -1) && lua_tointeger(L, -1) >= 1 &&
		    lua_tointeger(L, -1) <= npos)
			continue;
		const char *key = lx_tokey(L, -1, what);
		int found = 0;
		eha_suggest sg;
		eha_suggest_init(&sg, key);
		for (const char *const *k = known; key && *k; k++) {
			found |= strcmp(*k, key) == 0;
			eha_suggest_add(&sg, *k);
		}
		if (found)
			continue;
		const char *best = eha_suggest_best(&sg);
		luaL_Buffer b;
		luaL_buffinit(L, &b);
		for (const char *const *k = known; *k; k++) {
			luaL_addstring(&b, k == known ? "" : ", ");
			luaL_addstring(&b, *k);
		}
		luaL_pushresult(&b);
		if (best)
			lx_error(L, "%s: unknown option '%s' (did you mean '%s'?)", what, key, best);
		if (key)
			lx_error(L, "%s: unknown option '%s' (known: %s)", what, key, lua_tostring(L, -1));
		lx_error(L, "%s: unknown option %s (known: %s)", what, luaL_tolstring(L, -2, NULL), lua_tostring(L, -2));
	}
}
