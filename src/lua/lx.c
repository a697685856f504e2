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
		return 0;
	}
	if (t != LUA_TSTRING) {
		char u[48];
		eha_dim_format(*dim, u, sizeof u);
		return eha_err_set(err, "%s: expected a number in %s or a string with units, got a %s",
		                   what, u, lua_typename(L, t));
	}
	const char *text = lua_tostring(L, idx);
	eha_err e;
	if (eha_units_convert(text, *dim, out, &e) < 0)
		return eha_err_set(err, "%s: %s", what, e.msg);
	eha_quantity q;
	if (eha_units_parse(text, &q, NULL) < 0)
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
		return 0;
	}
	if (lua_type(L, idx) != LUA_TSTRING)
		lx_error(L, "%s: expected a number or a string with units, got a %s", what, luaL_typename(L, idx));
	eha_quantity q;
	eha_err err;
	if (eha_units_parse(lua_tostring(L, idx), &q, &err) < 0)
		lx_error(L, "%s: %s", what, err.msg);
	if (!isfinite(q.value))
		lx_error(L, "%s = '%s' is not a finite number", what, lua_tostring(L, idx));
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
	}
	lua_pop(L, 1);
	return v;
}

int lx_opt_count(lua_State *L, int t, const char *field, int def, int lo, int hi, const char *what, const char *unit)
{
	lua_getfield(L, t, field);
	int v = def;
	if (!lua_isnil(L, -1)) {
		int isint;
		lua_Integer i = lua_tointegerx(L, -1, &isint);
		if (!isint || i < lo || i > hi)
			lx_error(L, "%s: '%s' = %s must be a whole number%s%s, %d .. %d", what, field, luaL_tolstring(L, -1, NULL),
			         unit ? " of " : "", unit ? unit : "", lo, hi);
		v = (int)i;
	}
	lua_pop(L, 1);
	return v;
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
	eha_params_defaults(desc, obj);
	lua_pushnil(L);
	while (lua_next(L, idx)) {                   /* key value */
		if (lua_type(L, -2) != LUA_TSTRING)
			lx_error(L, "%s: parameters are named (name = value); found a %s key",
			         desc->name, luaL_typename(L, -2));
		const char *name = lua_tostring(L, -2);
		const eha_param *p = eha_param_find(desc, name);
		if (p != NULL) {
			char what[128];
			snprintf(what, sizeof what, "%s: parameter '%s'", desc->name, name);
			if (lx_quantity(L, -1, p->dim, (p->flags & EHA_P_ANGULAR) != 0, what, eha_param_ptr(obj, p), &err) < 0)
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

const char *lx_output_path(lua_State *L, const char *path, char *buf, size_t n)
{
	eha_lua_ctx *c = lx_ctx(L);
	eha_err err;
	if (path == NULL || !path[0])
		lx_error(L, "output path is empty");
	if (!c->opts.trust && lx_leaves_folder(path))
		lx_error(L, "output path '%s' leaves the output folder: sandboxed scripts write only below "
		         "--out DIR (use a relative path, or run with --trust)", path);
	if (path[0] == '/')
		snprintf(buf, n, "%s", path);
	else if ((size_t)snprintf(buf, n, "%s/%s", c->opts.out_dir ? c->opts.out_dir : ".", path) >= n)
		lx_error(L, "output path '%s' is too long", path);
	/* create the folders it needs */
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
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		if (lua_type(L, -1) == LUA_TNUMBER && lua_isinteger(L, -1) && lua_tointeger(L, -1) >= 1 &&
		    lua_tointeger(L, -1) <= npos)
			continue;
		const char *key = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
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
