/*
** l_fit.c -- eha.fit{...}: calibrate parameters of an actuator against
** measured values and time series (the driver is src/study/fit.c).
**
** Every candidate is a new actuator, act:with{ [path] = value, ... }, handed
** to the script's evaluate function; its table of outputs gives the
** residuals.  evaluate runs from inside NLopt, so it is called through
** lua_pcall (eval_p) and its errors come back as codes: a failed candidate
** is recorded and penalised, a tripped limit or an interrupt stops the fit,
** and the error is raised only once the driver has returned (STYLE.md,
** "Do this" 5).  Everything the driver reads lives in userdata on the
** stack, so nothing leaks when an error is raised.
*/
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lua/l_actuator.h"
#include "lua/l_result.h"
#include "lua/lx.h"
#include "study/fit.h"

#define FIT_NAME 64

typedef struct fit_param {
	lx_path path;
	double lower, upper, start;
	int log_scale;              /* scale = "log": the fit works on ln(x/lower)/ln(upper/lower) */
} fit_param;

typedef struct fit_target {
	char name[FIT_NAME];
	char channel[FIT_NAME];      /* series: the result channel */
	int series;
	double value;                /* a single value: the target, SI */
	double scale;                /* the tolerance, or the target's size when only a weight is given */
	double weight;
	int has_tol;
	int n;                       /* series: samples */
	const double *t, *y;         /* ... in a userdata kept on the stack */
	int offset, count;           /* its residuals */
} fit_target;

enum { ABORT_NONE, ABORT_ERROR, ABORT_INTERRUPT, ABORT_DEADLINE };

typedef struct fit_ctx {
	lua_State *L;
	int act, evaluate, failures;   /* stack slots */
	int np, nt, m;
	fit_param *par;
	fit_target *tg;
	/* the evaluation under way (eval_p) */
	const double *x;
	double *r;
	/* a failure to record (record_p) */
	eha_fit_stage fail_stage;
	const char *fail_msg;
	int nfail;
	int abort;                     /* why the callback stopped the fit */
	char abort_msg[EHA_ERR_MSG];
} fit_ctx;

/* raise a formatted message without a location: the caller adds its own */
static int raw_error(lua_State *L, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int raw_error(lua_State *L, const char *fmt, ...)
{
	char msg[1024];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	lua_pushstring(L, msg);
	return lua_error(L);
}

/* ---------------------------------------------------------------- options */

/* the dimension's name for messages: "a pressure (Pa)" */
static void dim_text(eha_dim d, char *buf, size_t n)
{
	char u[48];
	eha_dim_format(d, u, sizeof u);
	const char *name = eha_dim_name(d);
	if (name)
		snprintf(buf, n, "a %s (%s)", name, u);
	else
		snprintf(buf, n, "in %s", u);
}

/* ------------------------------------------------------------- parameters */

typedef struct resolve_args {
	const char *path;
	lx_path *out;
} resolve_args;

static int resolve_p(lua_State *L)
{
	resolve_args *a = lua_touserdata(L, 2);
	lx_resolve_path(L, 1, a->path, a->out);
	return 0;
}

/* "2 V/m", "0.5" (no unit when dimensionless) */
static const char *with_unit(char *buf, size_t n, double v, const char *unit)
{
	snprintf(buf, n, "%g%s%s", v, unit[0] ? " " : "", unit);
	return buf;
}

/* one bound or start of a parameter, in its dimension, within its accepted range */
static double param_value(lua_State *L, int idx, const fit_param *p, const char *field)
{
	char what[192];
	double v;
	eha_err err;
	snprintf(what, sizeof what, "fit: parameter '%s': %s", p->path.text, field);
	if (lx_quantity(L, idx, p->path.param->dim, (p->path.param->flags & EHA_P_ANGULAR) != 0, what, &v, &err) < 0)
		lx_raise(L, &err);
	if (!isfinite(v))
		lx_error(L, "%s = %g is not a finite number", what, v);
	if (eha_param_check_value(p->path.desc, p->path.param, v, &err) < 0)
		lx_error(L, "%s is outside what the parameter accepts: %s", what, err.msg);
	return v;
}

static const char *const param_known[] = { "path", "lower", "upper", "start", "scale", NULL };

/* the scale of the parameter entry at e: 0 linear (the default), 1 log */
static int param_scale(lua_State *L, int e, const char *path)
{
	int is_log = 0;
	if (lua_getfield(L, e, "scale") != LUA_TNIL) {
		const char *name = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
		if (name && strcmp(name, "log") == 0)
			is_log = 1;
		else if (name == NULL)
			lx_error(L, "fit: parameter '%s': scale must be \"linear\" or \"log\", got a %s", path,
			         luaL_typename(L, -1));
		else if (strcmp(name, "linear") != 0)
			lx_error(L, "fit: parameter '%s': unknown scale '%s' (known: linear, log)", path, name);
	}
	lua_pop(L, 1);
	return is_log;
}

static void read_parameters(lua_State *L, int opts, fit_ctx *c)
{
	if (lua_getfield(L, opts, "parameters") != LUA_TTABLE)
		lx_error(L, "fit: 'parameters' is required: a list such as "
		         "{ { \"control.kp\", lower = 0.5, upper = 2 }, ... }");
	int list = lua_gettop(L);
	int n = (int)luaL_len(L, list);
	if (n < 1)
		lx_error(L, "fit: 'parameters' is empty: give at least one { \"component.parameter\", lower = ..., upper = ... }");
	c->np = n;
	c->par = lua_newuserdatauv(L, sizeof(fit_param) * (size_t)n, 0);
	lua_replace(L, list);                      /* the userdata keeps the slot */
	lua_getfield(L, opts, "parameters");
	list = lua_gettop(L);
	for (int i = 0; i < n; i++) {
		fit_param *p = &c->par[i];
		char what[64];
		snprintf(what, sizeof what, "fit: parameters[%d]", i + 1);
		if (lua_rawgeti(L, list, i + 1) != LUA_TTABLE)
			lx_error(L, "%s must be a table { \"component.parameter\", lower = ..., upper = ... }, got a %s",
			         what, luaL_typename(L, -1));
		int e = lua_gettop(L);
		lx_check_keys(L, e, what, param_known, 1);
		if (lua_rawgeti(L, e, 1) == LUA_TNIL) {
			lua_pop(L, 1);
			lua_getfield(L, e, "path");
		}
		if (lua_type(L, -1) != LUA_TSTRING)
			lx_error(L, "%s needs the parameter's path first, e.g. { \"motor.k_m\", lower = ..., upper = ... }", what);
		const char *path = lx_checkcstring(L, -1, what, NULL);   /* a NUL would cut the path */
		resolve_args ra = { path, &p->path };
		lua_pushcfunction(L, resolve_p);
		lua_pushvalue(L, c->act);
		lua_pushlightuserdata(L, &ra);
		if (lua_pcall(L, 2, 0, 0) != LUA_OK)
			lx_error(L, "fit: parameter '%s': %s", path, lua_tostring(L, -1));
		for (int k = 0; k < i; k++)
			if (strcmp(c->par[k].path.text, p->path.text) == 0)
				lx_error(L, "fit: parameter '%s' is given twice", path);
		const char *unit = p->path.param->unit;
		if (lua_getfield(L, e, "lower") == LUA_TNIL || lua_getfield(L, e, "upper") == LUA_TNIL)
			lx_error(L, "fit: parameter '%s' needs both bounds: lower = ..., upper = ... (in %s or with units)", path,
			         unit[0] ? unit : "SI");
		p->lower = param_value(L, -2, p, "lower");
		p->upper = param_value(L, -1, p, "upper");
		lua_pop(L, 2);
		char a[64], b[64];
		if (!(p->lower < p->upper))
			lx_error(L, "fit: parameter '%s': lower = %s must be < upper = %s", path,
			         with_unit(a, sizeof a, p->lower, unit), with_unit(b, sizeof b, p->upper, unit));
		p->log_scale = param_scale(L, e, path);
		if (p->log_scale && !(p->lower > 0.0))
			lx_error(L, "fit: parameter '%s': scale = \"log\" needs lower > 0 (got %s)", path,
			         with_unit(a, sizeof a, p->lower, unit));
		if (lua_getfield(L, e, "start") != LUA_TNIL) {
			p->start = param_value(L, -1, p, "start");
			if (!(p->start >= p->lower && p->start <= p->upper))
				lx_error(L, "fit: parameter '%s': start = %s is outside [lower, upper] = [%g, %s]", path,
				         with_unit(a, sizeof a, p->start, unit), p->lower, with_unit(b, sizeof b, p->upper, unit));
		} else if (isnan(p->path.value))                 /* not set in the actuator: the middle (u = 0.5) */
			p->start = p->log_scale ? fmin(fmax(sqrt(p->lower) * sqrt(p->upper), p->lower), p->upper)
			                  : 0.5 * (p->lower + p->upper);
		else
			p->start = fmin(fmax(p->path.value, p->lower), p->upper);
		lua_settop(L, list);
	}
	lua_pop(L, 1);
}

/* --------------------------------------------------------------- targets */

static const char *const target_known[] = { "name", "value", "tolerance", "weight", "series", "channel", "columns", NULL };

/* the channel names of cls, "t, x, v, ..." pushed; the nearest to name in best */
static const char *channel_names(lua_State *L, const eha_system_class *cls, const char *name, char *best, size_t bn)
{
	luaL_Buffer b;
	char buf[64];
	int nch = eha_result_channels(cls);
	eha_suggest sg;
	eha_suggest_init(&sg, name);
	luaL_buffinit(L, &b);
	for (int k = 0; k < nch; k++) {
		eha_result_channel(cls, k, buf, sizeof buf, NULL);
		eha_suggest_add(&sg, buf);
		if (k < 1 + cls->noutputs) {             /* the power channels are many: only the outputs are listed */
			luaL_addstring(&b, k ? ", " : "");
			luaL_addstring(&b, buf);
		}
	}
	luaL_addstring(&b, ", P_<term>, E_<term>");
	luaL_pushresult(&b);
	const char *near = eha_suggest_best(&sg);
	snprintf(best, bn, "%s", near ? near : "");
	return lua_tostring(L, -1);
}

/* the list field key of the data table at d into a new userdata of n doubles; returns them */
static double *series_column(lua_State *L, int d, const char *key, const char *what, const char *origin, int *n)
{
	if (lua_getfield(L, d, key) != LUA_TTABLE) {
		luaL_Buffer b;
		luaL_buffinit(L, &b);
		lua_pushnil(L);
		while (lua_next(L, d)) {
			lua_pop(L, 1);
			if (lua_type(L, -1) == LUA_TSTRING) {
				luaL_addstring(&b, luaL_bufflen(&b) ? ", " : "");
				lua_pushvalue(L, -1);
				luaL_addvalue(&b);
			}
		}
		luaL_pushresult(&b);
		lx_error(L, "%s: %s has no column '%s' (it has: %s)", what, origin, key, lua_tostring(L, -1));
	}
	int len = (int)luaL_len(L, -1);
	if (*n >= 0 && len != *n)
		lx_error(L, "%s: the columns of %s have different lengths (%d and %d)", what, origin, *n, len);
	if (len < 1)
		lx_error(L, "%s: column '%s' of %s is empty", what, key, origin);
	double *v = lua_newuserdatauv(L, sizeof(double) * (size_t)len, 0);
	for (int k = 0; k < len; k++) {
		lua_rawgeti(L, -2, k + 1);
		int isnum;
		v[k] = lua_tonumberx(L, -1, &isnum);
		if (!isnum || !isfinite(v[k]))
			lx_error(L, "%s: %s[%d] of %s is %s, not a finite number", what, key, k + 1, origin,
			         isnum ? "not finite" : luaL_typename(L, -1));
		lua_pop(L, 1);
	}
	lua_remove(L, -2);
	*n = len;
	return v;
}

/* the series of the target entry at e: t and y into userdata appended to the keep table */
static void read_series(lua_State *L, int e, int keep, fit_target *tg, const char *what)
{
	char origin[160];
	int top = lua_gettop(L);
	lua_getfield(L, e, "series");
	if (lua_type(L, -1) == LUA_TSTRING) {
		const char *file = lua_tostring(L, -1);
		snprintf(origin, sizeof origin, "'%s'", file);
		lx_push_csv(L, file, what);
	} else if (lua_istable(L, -1)) {
		snprintf(origin, sizeof origin, "the series");
		lua_pushvalue(L, -1);
	} else
		lx_error(L, "%s: 'series' must be a table { t = {...}, y = {...} } or a CSV file name, got a %s", what,
		         luaL_typename(L, -1));
	int d = lua_gettop(L);
	const char *tkey = "t", *ykey = NULL;
	if (lua_getfield(L, e, "columns") != LUA_TNIL) {
		if (!lua_istable(L, -1) || luaL_len(L, -1) != 2 || lua_rawgeti(L, -1, 1) != LUA_TSTRING ||
		    lua_rawgeti(L, -2, 2) != LUA_TSTRING)
			lx_error(L, "%s: 'columns' must name the time and the value column, e.g. { \"t\", \"x\" }", what);
		tkey = lua_tostring(L, -2);
		ykey = lua_tostring(L, -1);
	} else {
		lua_getfield(L, d, "y");
		ykey = lua_isnil(L, -1) ? tg->channel : "y";
	}
	int n = -1;
	double *t = series_column(L, d, tkey, what, origin, &n);
	lua_rawseti(L, keep, (lua_Integer)luaL_len(L, keep) + 1);
	double *y = series_column(L, d, ykey, what, origin, &n);
	lua_rawseti(L, keep, (lua_Integer)luaL_len(L, keep) + 1);
	for (int k = 1; k < n; k++)
		if (!(t[k] > t[k - 1]))
			lx_error(L, "%s: the times of %s must increase: %s[%d] = %g follows %s[%d] = %g", what, origin, tkey, k + 1,
			         t[k], tkey, k, t[k - 1]);
	if (t[0] < 0.0)
		lx_error(L, "%s: %s starts at %s = %g s, before the run starts (0 s)", what, origin, tkey, t[0]);
	tg->t = t;
	tg->y = y;
	tg->n = n;
	lua_settop(L, top);
}

static void read_targets(lua_State *L, int opts, int keep, fit_ctx *c, const eha_system_class *cls)
{
	if (lua_getfield(L, opts, "targets") != LUA_TTABLE)
		lx_error(L, "fit: 'targets' is required: a list such as { { \"rise_time\", 0.15, tolerance = 0.005 }, ... }");
	int list = lua_gettop(L), n = (int)luaL_len(L, list);
	if (n < 1)
		lx_error(L, "fit: 'targets' is empty");
	c->nt = n;
	c->tg = lua_newuserdatauv(L, sizeof(fit_target) * (size_t)n, 0);
	memset(c->tg, 0, sizeof(fit_target) * (size_t)n);
	lua_rawseti(L, keep, (lua_Integer)luaL_len(L, keep) + 1);
	c->m = 0;
	for (int i = 0; i < n; i++) {
		fit_target *tg = &c->tg[i];
		char what[FIT_NAME + 32];
		snprintf(what, sizeof what, "fit: targets[%d]", i + 1);
		if (lua_rawgeti(L, list, i + 1) != LUA_TTABLE)
			lx_error(L, "%s must be a table { \"name\", value, tolerance = ... }, got a %s", what, luaL_typename(L, -1));
		int e = lua_gettop(L);
		lx_check_keys(L, e, what, target_known, 2);
		if (lua_rawgeti(L, e, 1) == LUA_TNIL) {
			lua_pop(L, 1);
			lua_getfield(L, e, "name");
		}
		if (lua_type(L, -1) != LUA_TSTRING || lua_rawlen(L, -1) == 0 || lua_rawlen(L, -1) >= FIT_NAME)
			lx_error(L, "%s needs a name first (the key of evaluate's table), e.g. { \"rise_time\", 0.15, tolerance = 0.005 }",
			         what);
		snprintf(tg->name, sizeof tg->name, "%s", lua_tostring(L, -1));
		for (int k = 0; k < i; k++)
			if (strcmp(c->tg[k].name, tg->name) == 0)
				lx_error(L, "fit: target '%s' is given twice", tg->name);
		snprintf(what, sizeof what, "fit: target '%s'", tg->name);
		lua_settop(L, e);

		eha_dim vdim = EHA_DIM_NONE, tdim = EHA_DIM_NONE;
		int vunits = 0, tunits = 0;
		tg->series = lua_getfield(L, e, "series") != LUA_TNIL;
		lua_pop(L, 1);
		if (lua_rawgeti(L, e, 2) == LUA_TNIL) {
			lua_pop(L, 1);
			lua_getfield(L, e, "value");
		}
		int has_value = !lua_isnil(L, -1);
		char vwhat[FIT_NAME + 48];
		snprintf(vwhat, sizeof vwhat, "%s: value", what);
		if (tg->series) {
			if (has_value)
				lx_error(L, "%s: a series target has no single value (give 'series' or a value, not both)", what);
			lua_getfield(L, e, "channel");
			if (!lua_isnil(L, -1) && lua_type(L, -1) != LUA_TSTRING)
				lx_error(L, "%s: 'channel' must be the name of a result channel, e.g. \"x\"", what);
			snprintf(tg->channel, sizeof tg->channel, "%s", lua_isnil(L, -1) ? tg->name : lua_tostring(L, -1));
			lua_pop(L, 1);
			if (eha_result_find(cls, tg->channel) < 0) {
				char best[64];
				const char *names = channel_names(L, cls, tg->channel, best, sizeof best);
				if (best[0])
					lx_error(L, "%s: the actuator's results have no channel '%s' (did you mean '%s'?)", what,
					         tg->channel, best);
				lx_error(L, "%s: the actuator's results have no channel '%s' (channels: %s)", what, tg->channel, names);
			}
			read_series(L, e, keep, tg, what);
		} else {
			if (!has_value)
				lx_error(L, "%s needs its value second, e.g. { \"%s\", 0.15, tolerance = 0.005 }, or a 'series'",
				         what, tg->name);
			vunits = lx_quantity_any(L, -1, vwhat, &tg->value, &vdim);
			if (lua_getfield(L, e, "channel") != LUA_TNIL || lua_getfield(L, e, "columns") != LUA_TNIL)
				lx_error(L, "%s: 'channel' and 'columns' belong to a series target", what);
		}
		lua_settop(L, e);

		if (lua_getfield(L, e, "tolerance") != LUA_TNIL) {
			snprintf(vwhat, sizeof vwhat, "%s: tolerance", what);
			tunits = lx_quantity_any(L, -1, vwhat, &tg->scale, &tdim);
			if (!(tg->scale > 0.0))
				lx_error(L, "%s = %g must be > 0 (the absolute error that counts as one)", vwhat, tg->scale);
			tg->has_tol = 1;
			char a[96], b[96];
			if (vunits && tunits && !eha_dim_eq(vdim, tdim)) {
				dim_text(tdim, a, sizeof a);
				dim_text(vdim, b, sizeof b);
				lx_error(L, "%s is %s, the value is %s", vwhat, a, b);
			}
			if (tg->series && tunits) {
				const char *unit = NULL;
				char buf[64], text[80];
				eha_quantity q;
				eha_result_channel(cls, eha_result_find(cls, tg->channel), buf, sizeof buf, &unit);
				snprintf(text, sizeof text, "1 %s", unit ? unit : "");
				if (eha_units_parse(text, &q, NULL) == 0 && !eha_dim_eq(q.dim, tdim)) {
					dim_text(tdim, a, sizeof a);
					lx_error(L, "%s is %s; channel '%s' is in %s", vwhat, a, tg->channel, unit);
				}
			}
		}
		lua_pop(L, 1);
		tg->weight = 1.0;
		if (lua_getfield(L, e, "weight") != LUA_TNIL) {
			int isnum;
			tg->weight = lua_tonumberx(L, -1, &isnum);
			if (!isnum || !(tg->weight > 0.0) || !isfinite(tg->weight))
				lx_error(L, "%s: weight must be a finite number > 0", what);
		} else if (!tg->has_tol)
			lx_error(L, "%s needs a tolerance (the absolute error that counts as one, in the units of %s) "
			         "or a weight", what, tg->series ? "the channel" : "its value");
		lua_pop(L, 1);
		if (!tg->has_tol) {
			/* only a weight: the error relative to the target's size */
			double size = 0.0;
			if (tg->series) {
				for (int k = 0; k < tg->n; k++)
					size += tg->y[k] * tg->y[k];
				size = sqrt(size / tg->n);
			} else
				size = fabs(tg->value);
			tg->scale = size > 0.0 ? size : 1.0;
		}
		tg->offset = c->m;
		tg->count = tg->series ? tg->n : 1;
		c->m += tg->count;
		lua_settop(L, list);
	}
	lua_pop(L, 1);
}

/* ------------------------------------------------------------ evaluation */

static int compare_names(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* the string keys of the table at t, sorted (in C: no call into the script's `table`) and joined, pushed */
static const char *key_list(lua_State *L, int t)
{
	t = lua_absindex(L, t);
	int count = 0, k = 0;
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		count += lua_type(L, -1) == LUA_TSTRING;
	}
	const char **names = lua_newuserdatauv(L, sizeof(char *) * (size_t)(count + 1), 0);
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		if (lua_type(L, -1) == LUA_TSTRING && k < count)
			names[k++] = lua_tostring(L, -1);     /* anchored in the table */
	}
	qsort(names, (size_t)k, sizeof *names, compare_names);
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	for (int i = 0; i < k; i++) {
		luaL_addstring(&b, i > 0 ? ", " : "");
		luaL_addstring(&b, names[i]);
	}
	if (k == 0)
		luaL_addstring(&b, "nothing");
	luaL_pushresult(&b);
	lua_remove(L, -2);
	return lua_tostring(L, -1);
}

/* push the changes table { [path] = x } for the parameters x */
static void push_changes(lua_State *L, const fit_ctx *c, const double *x)
{
	lua_createtable(L, 0, c->np);
	for (int j = 0; j < c->np; j++) {
		lua_pushnumber(L, x[j]);
		lua_setfield(L, -2, c->par[j].path.text);
	}
}

/* the residuals of series target tg from the run result res */
static void series_residuals(lua_State *L, const fit_target *tg, const lx_result *res, double *r)
{
	const eha_result *run = &res->r;
	int ch = eha_result_find(run->cls, tg->channel);
	if (ch < 0)
		raw_error(L, "target '%s': the result has no channel '%s'", tg->name, tg->channel);
	if (run->n < 1)
		raw_error(L, "target '%s': the run has no samples", tg->name);
	const double *t = eha_result_series(run, 0), *y = eha_result_series(run, ch);
	double t_end = t[run->n - 1], w = sqrt(tg->weight / tg->n);
	int k = 0;
	for (int i = 0; i < tg->n; i++) {
		double tq = tg->t[i], v;
		if (tq < t[0] - 1e-12 * fabs(t_end) || tq > t_end + 1e-9 * fabs(t_end))
			raw_error(L, "target '%s': the series has t = %g s, outside the run (%g to %g s)", tg->name, tq, t[0], t_end);
		while (k < run->n - 2 && t[k + 1] < tq)
			k++;
		if (run->n == 1)
			v = y[0];
		else {
			double f = (tq - t[k]) / (t[k + 1] - t[k]);
			v = y[k] + fmin(fmax(f, 0.0), 1.0) * (y[k + 1] - y[k]);
		}
		if (!isfinite(v))
			raw_error(L, "target '%s': channel '%s' is not finite at t = %g s", tg->name, tg->channel, tq);
		r[i] = w * (v - tg->y[i]) / tg->scale;
	}
}

/* protected (ctx, act, evaluate): one candidate through act:with and evaluate, its residuals into c->r */
static int eval_p(lua_State *L)
{
	fit_ctx *c = lua_touserdata(L, 1);
	lua_pushcfunction(L, lx_with_p);
	lua_pushvalue(L, 2);
	push_changes(L, c, c->x);
	if (lua_pcall(L, 2, 1, 0) != LUA_OK) {
		if (lx_ctx(L)->killed || lua_type(L, -1) != LUA_TSTRING)
			return lua_error(L);
		return raw_error(L, "the actuator cannot be built with these values: %s", lua_tostring(L, -1));
	}
	int cand = lua_gettop(L);
	lua_pushvalue(L, 3);
	lua_pushvalue(L, cand);
	lua_call(L, 1, 2);                      /* its errors go up with their own location */
	int out = lua_gettop(L) - 1;
	if (!lua_istable(L, out)) {
		if (lua_isnil(L, out) && lua_type(L, out + 1) == LUA_TSTRING)
			return raw_error(L, "evaluate returned nil, \"%s\"", lua_tostring(L, out + 1));
		return raw_error(L, "evaluate must return a table of values by target name, got a %s", luaL_typename(L, out));
	}
	for (int i = 0; i < c->nt; i++) {
		const fit_target *tg = &c->tg[i];
		int type = lua_getfield(L, out, tg->name);
		if (type == LUA_TNIL)
			return raw_error(L, "evaluate returned no '%s' for the target of that name (it returned: %s)", tg->name,
			                 key_list(L, out));
		if (tg->series) {
			const lx_result *res = luaL_testudata(L, -1, LX_RESULT);
			if (res == NULL)
				return raw_error(L, "target '%s' is a series: evaluate must return a run result for it "
				                 "(from act:step or act:run), got a %s", tg->name, luaL_typename(L, -1));
			series_residuals(L, tg, res, c->r + tg->offset);
		} else {
			if (type != LUA_TNUMBER)
				return raw_error(L, "evaluate returned a %s for '%s', expected a number (SI)", luaL_typename(L, -1),
				                 tg->name);
			double v = lua_tonumber(L, -1);
			if (!isfinite(v))
				return raw_error(L, "evaluate returned a non-finite value for '%s' (%g)", tg->name, v);
			c->r[tg->offset] = sqrt(tg->weight) * (v - tg->value) / tg->scale;
		}
		lua_pop(L, 1);
	}
	return 0;
}

static int fit_residual(void *user, eha_fit_stage stage, const double *x, double *r, char *msg, size_t msgn)
{
	fit_ctx *c = user;
	lua_State *L = c->L;
	eha_lua_ctx *lc = lx_ctx(L);
	if (!lc->killed && lx_should_stop(lc)) {
		c->abort = lc->abort_flag && *lc->abort_flag ? ABORT_INTERRUPT : ABORT_DEADLINE;
		snprintf(msg, msgn, "stopped");
		return EHA_FIT_ABORT;
	}
	int top = lua_gettop(L);
	c->x = x;
	c->r = r;
	/* the slots c->act, c->evaluate are l_fit's: this runs in its frame (from NLopt) */
	lua_pushcfunction(L, eval_p);
	lua_pushlightuserdata(L, c);
	lua_pushvalue(L, c->act);
	lua_pushvalue(L, c->evaluate);
	int rc = lua_pcall(L, 3, 0, 0);
	if (rc == LUA_OK) {
		lua_settop(L, top);
		return EHA_FIT_OK;
	}
	snprintf(msg, msgn, "%s", lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "(error object is not a string)");
	lua_settop(L, top);
	if (rc == LUA_ERRMEM || lc->killed) {
		/* a limit tripped inside evaluate: the script must stop with that message */
		c->abort = ABORT_ERROR;
		snprintf(c->abort_msg, sizeof c->abort_msg, "%s", msg);
		return EHA_FIT_ABORT;
	}
	if (lx_should_stop(lc)) {
		c->abort = lc->abort_flag && *lc->abort_flag ? ABORT_INTERRUPT : ABORT_DEADLINE;
		return EHA_FIT_ABORT;
	}
	return EHA_FIT_POINT_FAILED;
}

static const char *stage_name(eha_fit_stage s)
{
	switch (s) {
	case EHA_FIT_EVAL_START: return "start";
	case EHA_FIT_EVAL_SEARCH: return "search";
	case EHA_FIT_EVAL_FINAL: return "final";
	default: return "jacobian";
	}
}

/* protected (ctx, failures): append { values = {...}, message = ..., stage = ... } to the failures */
static int record_p(lua_State *L)
{
	fit_ctx *c = lua_touserdata(L, 1);
	lua_createtable(L, 0, 3);
	push_changes(L, c, c->x);
	lua_setfield(L, -2, "values");
	lua_pushstring(L, c->fail_msg);
	lua_setfield(L, -2, "message");
	lua_pushstring(L, stage_name(c->fail_stage));
	lua_setfield(L, -2, "stage");
	lua_rawseti(L, 2, ++c->nfail);
	return 0;
}

static void fit_failed(void *user, eha_fit_stage stage, const double *x, const char *msg)
{
	fit_ctx *c = user;
	if (stage == EHA_FIT_EVAL_START)
		return;                            /* raised by eha.fit instead */
	lua_State *L = c->L;
	int top = lua_gettop(L);
	c->x = x;
	c->fail_msg = msg;
	c->fail_stage = stage;
	lua_pushcfunction(L, record_p);
	lua_pushlightuserdata(L, c);
	lua_pushvalue(L, c->failures);
	lua_pcall(L, 2, 0, 0);                 /* out of memory: the failure goes unrecorded */
	lua_settop(L, top);
}

/* "control.kp = 1.5, pump.gap = 1.2e-05 m" */
static void values_text(const fit_ctx *c, const double *x, char *buf, size_t n)
{
	buf[0] = '\0';
	for (int j = 0; j < c->np; j++) {
		size_t len = strlen(buf);
		const char *unit = c->par[j].path.param->unit;
		snprintf(buf + len, n - len, "%s%s = %g%s%s", j ? ", " : "", c->par[j].path.text, x[j], unit[0] ? " " : "", unit);
	}
}

/* ---------------------------------------------------------------- eha.fit */

static const char *const fit_known[] = { "actuator", "parameters", "evaluate", "targets", "method", "max_evaluations",
                                         "xtol", "ftol", NULL };

static void read_opts(lua_State *L, int t, eha_fit_opts *o)
{
	eha_fit_defaults(o);
	if (lua_getfield(L, t, "method") != LUA_TNIL) {
		const char *m = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
		int k = eha_fit_method_find(m);
		if (k < 0) {
			eha_suggest sg;
			eha_suggest_init(&sg, m);
			for (int i = 0; i < 3; i++)
				eha_suggest_add(&sg, eha_fit_method_name((eha_fit_method)i));
			const char *best = eha_suggest_best(&sg);
			if (best)
				lx_error(L, "fit: unknown method '%s' (did you mean '%s'? known: bobyqa, neldermead, cobyla)", m, best);
			lx_error(L, "fit: unknown method '%s' (known: bobyqa, neldermead, cobyla)", m ? m : luaL_typename(L, -1));
		}
		o->method = (eha_fit_method)k;
	}
	lua_pop(L, 1);
	if (lua_getfield(L, t, "max_evaluations") != LUA_TNIL) {
		int isnum;
		lua_Number v = lua_tonumberx(L, -1, &isnum);
		if (!isnum || !(v >= 1.0 && v <= 1e9) || v != floor(v))
			lx_error(L, "fit: 'max_evaluations' must be a whole number >= 1, got %s", luaL_tolstring(L, -1, NULL));
		o->max_evaluations = (int)v;
	}
	lua_pop(L, 1);
	static const char *const tols[2] = { "xtol", "ftol" };
	for (int i = 0; i < 2; i++) {
		if (lua_getfield(L, t, tols[i]) != LUA_TNIL) {
			int isnum;
			lua_Number v = lua_tonumberx(L, -1, &isnum);
			if (!isnum || !(v >= 0.0 && v < 1.0))
				lx_error(L, "fit: '%s' must be a number in [0, 1) (0: off), got %s", tols[i], luaL_tolstring(L, -1, NULL));
			*(i ? &o->ftol : &o->xtol) = v;
		}
		lua_pop(L, 1);
	}
}


/* the result table of a finished fit at the top */
static void push_result(lua_State *L, fit_ctx *c, const eha_fit_opts *o, const eha_fit_result *res)
{
	lua_createtable(L, 0, 20);
	int f = lua_gettop(L);
	/* the fitted actuator */
	lua_pushcfunction(L, lx_with_p);
	lua_pushvalue(L, c->act);
	push_changes(L, c, res->x);
	if (lua_pcall(L, 2, 1, 0) != LUA_OK)
		lx_error(L, "fit: the fitted actuator cannot be built: %s", lua_tostring(L, -1));
	lua_setfield(L, f, "actuator");

	lua_createtable(L, 0, c->np);             /* values */
	lua_createtable(L, 0, c->np);             /* start */
	lua_createtable(L, 0, c->np);             /* sensitivity */
	lua_createtable(L, c->np, 0);             /* parameters */
	for (int j = 0; j < c->np; j++) {
		const fit_param *p = &c->par[j];
		lua_pushnumber(L, res->x[j]);
		lua_setfield(L, -5, p->path.text);
		lua_pushnumber(L, p->start);
		lua_setfield(L, -4, p->path.text);
		const char *scale = p->log_scale ? "log" : "linear";
		lua_createtable(L, 0, 5);
		lua_pushstring(L, scale);
		lua_setfield(L, -2, "scale");
		lx_set_number(L, "column_norm", res->column_norm[j]);
		lx_set_number(L, "sigma", res->sigma[j]);
		lx_set_number(L, "sigma_fraction", res->sigma_fraction[j]);
		lua_pushboolean(L, res->determined[j]);
		lua_setfield(L, -2, "determined");
		lua_setfield(L, -3, p->path.text);
		lua_createtable(L, 0, 7);
		lua_pushstring(L, p->path.text);
		lua_setfield(L, -2, "path");
		lua_pushstring(L, scale);
		lua_setfield(L, -2, "scale");
		lua_pushstring(L, p->path.param->unit);
		lua_setfield(L, -2, "unit");
		lx_set_number(L, "lower", p->lower);
		lx_set_number(L, "upper", p->upper);
		lx_set_number(L, "start", p->start);
		lx_set_number(L, "value", res->x[j]);
		lua_rawseti(L, -2, j + 1);
	}
	lua_setfield(L, f, "parameters");
	lua_setfield(L, f, "sensitivity");
	lua_setfield(L, f, "start");
	lua_setfield(L, f, "values");

	lua_createtable(L, c->nt, 0);             /* residuals */
	for (int i = 0; i < c->nt; i++) {
		const fit_target *tg = &c->tg[i];
		double ss = 0.0;
		for (int k = 0; k < tg->count; k++)
			ss += res->residuals[tg->offset + k] * res->residuals[tg->offset + k];
		lua_createtable(L, 0, 6);
		lua_pushstring(L, tg->name);
		lua_setfield(L, -2, "name");
		if (tg->series) {
			double e = sqrt(ss / tg->weight);   /* RMS of the normalised errors */
			lx_set_number(L, "residual", e * tg->scale);
			lx_set_number(L, "normalised", e);
			lua_pushinteger(L, tg->n);
			lua_setfield(L, -2, "points");
			lua_pushstring(L, tg->channel);
			lua_setfield(L, -2, "channel");
		} else {
			double e = res->residuals[tg->offset] / sqrt(tg->weight);
			lx_set_number(L, "target", tg->value);
			lx_set_number(L, "value", tg->value + e * tg->scale);
			lx_set_number(L, "residual", e * tg->scale);
			lx_set_number(L, "normalised", e);
		}
		lx_set_number(L, "cost", ss);
		lua_rawseti(L, -2, i + 1);
	}
	lua_setfield(L, f, "residuals");
	lx_set_number(L, "cost", res->cost);
	lx_set_number(L, "cost_start", res->cost_start);
	lua_pushinteger(L, res->improvements);
	lua_setfield(L, f, "iterations");
	lua_pushinteger(L, res->evaluations);
	lua_setfield(L, f, "evaluations");
	lua_pushinteger(L, res->jacobian_evaluations);
	lua_setfield(L, f, "jacobian_evaluations");
	lua_pushvalue(L, c->failures);
	lua_setfield(L, f, "failures");
	lua_pushstring(L, res->status_name);
	lua_setfield(L, f, "status");
	lua_pushstring(L, eha_fit_method_name(o->method));
	lua_setfield(L, f, "method");
	lx_set_number(L, "condition", res->condition);
	luaL_setmetatable(L, LX_FIT);
}

/*
** eha.fit{ actuator = act, parameters = {...}, evaluate = function(a) ... end,
**          targets = {...}, method = "bobyqa", max_evaluations = 200, xtol = 1e-4, ftol = 0 }
*/
static int l_fit(lua_State *L)
{
	if (!lua_istable(L, 1))
		return lx_error(L, "fit: expected a table { actuator = ..., parameters = {...}, evaluate = function(a) ... end, "
		                "targets = {...} }");
	lua_settop(L, 1);
	lx_check_keys(L, 1, "fit", fit_known, 0);
	fit_ctx c;
	memset(&c, 0, sizeof c);
	c.L = L;
	lua_getfield(L, 1, "actuator");
	if (!luaL_testudata(L, -1, LX_ACTUATOR))
		return lx_error(L, "fit: 'actuator' must be an actuator (made by eha.actuator{...}), got a %s",
		                luaL_typename(L, -1));
	lx_actuator *a = lx_check_actuator(L, -1);
	c.act = lua_gettop(L);                                   /* 2 */
	lua_getfield(L, 1, "evaluate");
	if (!lua_isfunction(L, -1))
		return lx_error(L, "fit: 'evaluate' must be a function(actuator) returning a table of values by target "
		                "name, got a %s", luaL_typename(L, -1));
	c.evaluate = lua_gettop(L);                              /* 3 */
	lua_newtable(L);
	c.failures = lua_gettop(L);                              /* 4 */
	lua_newtable(L);
	int keep = lua_gettop(L);                                /* 5: userdata the driver reads */
	eha_fit_opts o;
	read_opts(L, 1, &o);
	read_parameters(L, 1, &c);                               /* 6: the parameters' userdata */
	read_targets(L, 1, keep, &c, lx_actuator_system(a)->cls);
	size_t size = eha_fit_result_size(c.np, c.m);
	if (size == 0)
		return lx_error(L, "fit: %d parameters and %d residuals are too many", c.np, c.m);
	void *block = lua_newuserdatauv(L, size, 0);
	lua_rawseti(L, keep, (lua_Integer)luaL_len(L, keep) + 1);

	double *bounds = lua_newuserdatauv(L, sizeof(double) * 3 * (size_t)c.np, 0);
	lua_rawseti(L, keep, (lua_Integer)luaL_len(L, keep) + 1);
	int *logs = lua_newuserdatauv(L, sizeof(int) * (size_t)c.np, 0);
	lua_rawseti(L, keep, (lua_Integer)luaL_len(L, keep) + 1);
	for (int j = 0; j < c.np; j++) {
		bounds[j] = c.par[j].lower;
		bounds[c.np + j] = c.par[j].upper;
		bounds[2 * c.np + j] = c.par[j].start;
		logs[j] = c.par[j].log_scale;
	}
	eha_fit_problem p = { c.np, c.m, bounds, bounds + c.np, bounds + 2 * c.np, fit_residual, &c, fit_failed, logs };
	eha_fit_result res;
	eha_err err;
	eha_fit_result_init(&res, c.np, c.m, block);
	luaL_checkstack(L, 32, "fit: no room on the Lua stack");
	/* no Lua error can be raised from here until eha_fit returns: the callbacks are protected */
	int rc = eha_fit(&p, &o, &res, &err);
	eha_lua_ctx *lc = lx_ctx(L);
	if (rc < 0) {
		if (c.abort == ABORT_ERROR) {
			lua_pushstring(L, c.abort_msg);
			return lua_error(L);
		}
		if (c.abort == ABORT_INTERRUPT || (lc->abort_flag && *lc->abort_flag))
			return lx_error(L, "script stopped: interrupted during eha.fit after %d evaluations", res.evaluations);
		if (c.abort == ABORT_DEADLINE) {
			lx_kill(L, "time limit exceeded");
			return lx_error(L, "script stopped: time limit of %g s exceeded (--time-limit) during eha.fit after %d "
			                "evaluations", lc->opts.time_limit, res.evaluations);
		}
		if (res.start_failed) {
			char vals[512];
			values_text(&c, p.start, vals, sizeof vals);
			return lx_error(L, "fit: the start point (%s) failed: %s", vals, err.msg);
		}
		return lx_error(L, "%s", err.msg);
	}
	push_result(L, &c, &o, &res);
	return 1;
}

/* --------------------------------------------------------------- f:report */

/* a number for the report: 6 significant digits, "inf", "n/a" */
static void cell_number(char *buf, size_t n, double v)
{
	if (isnan(v))
		snprintf(buf, n, "n/a");
	else if (isinf(v))
		snprintf(buf, n, "%sinf", v < 0 ? "-" : "");
	else
		snprintf(buf, n, "%.6g", v);
}

/*
** The rows (a Lua array of arrays of strings at rows) as aligned text,
** pushed: the first column left-aligned, the others right-aligned, a rule
** under the header -- the layout of eha.text_table.  Each line is made in C
** and added whole, so the buffer's box stays at the top between its calls.
*/
static void push_table(lua_State *L, int rows)
{
	enum { MAXC = 12, LINE = 2048 };
	size_t w[MAXC] = { 0 };
	int nr = (int)luaL_len(L, rows), nc = 0;
	for (int i = 1; i <= nr; i++) {
		lua_rawgeti(L, rows, i);
		int n = (int)luaL_len(L, -1);
		n = n > MAXC ? MAXC : n;
		nc = n > nc ? n : nc;
		for (int k = 1; k <= n; k++) {
			lua_rawgeti(L, -1, k);
			size_t len = lua_rawlen(L, -1);
			w[k - 1] = len > w[k - 1] ? len : w[k - 1];
			lua_pop(L, 1);
		}
		lua_pop(L, 1);
	}
	luaL_Buffer b;
	char line[LINE];
	luaL_buffinit(L, &b);
	for (int i = 1; i <= nr; i++) {
		size_t pos = 0;
		lua_rawgeti(L, rows, i);
		int n = (int)luaL_len(L, -1);
		for (int k = 1; k <= n && k <= MAXC; k++) {
			lua_rawgeti(L, -1, k);
			size_t len = lua_rawlen(L, -1), pad = w[k - 1] - len;
			const char *cell = lua_tostring(L, -1);
			if (pos + w[k - 1] + 3 < LINE) {
				if (k > 1) {
					memset(line + pos, ' ', 2 + pad);
					pos += 2 + pad;
				}
				memcpy(line + pos, cell, len);
				pos += len;
				if (k == 1 && n > 1) {
					memset(line + pos, ' ', pad);
					pos += pad;
				}
			}
			lua_pop(L, 1);
		}
		lua_pop(L, 1);
		line[pos++] = '\n';
		line[pos] = '\0';
		luaL_addstring(&b, line);
		if (i == 1) {
			pos = 0;
			for (int k = 0; k < nc && pos + w[k] + 3 < LINE; k++) {
				if (k) {
					memcpy(line + pos, "  ", 2);
					pos += 2;
				}
				memset(line + pos, '-', w[k]);
				pos += w[k];
			}
			line[pos++] = '\n';
			line[pos] = '\0';
			luaL_addstring(&b, line);
		}
	}
	luaL_pushresult(&b);
}

/* push the row of strings { ... } (NULL-terminated) onto the rows table at rows */
static void add_row(lua_State *L, int rows, const char *const *cells)
{
	lua_newtable(L);
	for (int k = 0; cells[k]; k++) {
		lua_pushstring(L, cells[k]);
		lua_rawseti(L, -2, k + 1);
	}
	lua_rawseti(L, rows, (lua_Integer)luaL_len(L, rows) + 1);
}

static double field_number(lua_State *L, int t, const char *k)
{
	lua_getfield(L, t, k);
	double v = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : NAN;
	lua_pop(L, 1);
	return v;
}

static void field_string(lua_State *L, int t, const char *k, char *buf, size_t n, const char *def)
{
	lua_getfield(L, t, k);
	snprintf(buf, n, "%s", lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : def);
	lua_pop(L, 1);
}

/* f:report() -> the fit as text: the run, the parameters with their uncertainty, the targets */
static int fit_report(lua_State *L)
{
	luaL_checktype(L, 1, LUA_TTABLE);
	lua_settop(L, 1);
	char method[32], status[48], c0[32], c1[32];
	field_string(L, 1, "method", method, sizeof method, "?");
	field_string(L, 1, "status", status, sizeof status, "?");
	int nfail = lua_getfield(L, 1, "failures") == LUA_TTABLE ? (int)luaL_len(L, -1) : 0;
	lua_pop(L, 1);
	cell_number(c0, sizeof c0, field_number(L, 1, "cost_start"));
	cell_number(c1, sizeof c1, field_number(L, 1, "cost"));
	char head[512];
	snprintf(head, sizeof head, "eha.fit: %s, %s; %d evaluations (+%d for the sensitivity), %d improvements, %d failed\n"
	         "cost %s at the start, %s fitted\n\n", method, status, (int)field_number(L, 1, "evaluations"),
	         (int)field_number(L, 1, "jacobian_evaluations"), (int)field_number(L, 1, "iterations"), nfail, c0, c1);
	lua_pushstring(L, head);                                     /* 2 */

	lua_newtable(L);
	int rows = lua_gettop(L);                                    /* 3 */
	static const char *const phead[] = { "parameter", "unit", "start", "fitted", "lower", "upper", "scale", "sigma",
	                                     "sensitivity", "verdict", NULL };
	add_row(L, rows, phead);
	lua_getfield(L, 1, "parameters");
	lua_getfield(L, 1, "sensitivity");
	int params = rows + 1, sens = rows + 2;
	for (int j = 1; lua_istable(L, params) && lua_rawgeti(L, params, j) == LUA_TTABLE; j++) {
		int p = lua_gettop(L);
		char v[6][32], path[128], unit[32], scale[16];
		field_string(L, p, "path", path, sizeof path, "?");
		field_string(L, p, "unit", unit, sizeof unit, "");
		field_string(L, p, "scale", scale, sizeof scale, "linear");
		cell_number(v[0], 32, field_number(L, p, "start"));
		cell_number(v[1], 32, field_number(L, p, "value"));
		cell_number(v[2], 32, field_number(L, p, "lower"));
		cell_number(v[3], 32, field_number(L, p, "upper"));
		snprintf(v[4], 32, "n/a");
		snprintf(v[5], 32, "n/a");
		const char *verdict = "n/a";
		if (lua_istable(L, sens) && lua_getfield(L, sens, path) == LUA_TTABLE) {
			double norm = field_number(L, -1, "column_norm");
			cell_number(v[4], 32, field_number(L, -1, "sigma"));
			cell_number(v[5], 32, norm);
			lua_getfield(L, -1, "determined");
			if (!isnan(norm))
				verdict = lua_toboolean(L, -1) ? "determined" : "poorly determined";
		}
		const char *cells[] = { path, unit[0] ? unit : "-", v[0], v[1], v[2], v[3], scale, v[4], v[5], verdict, NULL };
		add_row(L, rows, cells);
		lua_settop(L, sens);
	}
	lua_settop(L, rows);
	push_table(L, rows);
	lua_remove(L, rows);                                         /* head params */
	lua_pushliteral(L, "\n");

	lua_newtable(L);
	rows = lua_gettop(L);
	static const char *const thead[] = { "target", "target value", "fitted value", "residual", "normalised", NULL };
	add_row(L, rows, thead);
	lua_getfield(L, 1, "residuals");
	int resid = rows + 1;
	for (int i = 1; lua_istable(L, resid) && lua_rawgeti(L, resid, i) == LUA_TTABLE; i++) {
		int t = lua_gettop(L);
		char v[4][48], name[96], r[32];
		field_string(L, t, "name", name, sizeof name, "?");
		if (lua_getfield(L, t, "points") == LUA_TNUMBER) {
			snprintf(v[0], 48, "series, %d points", (int)lua_tointeger(L, -1));
			snprintf(v[1], 48, "-");
			cell_number(r, sizeof r, field_number(L, t, "residual"));
			snprintf(v[2], 48, "RMS %s", r);
		} else {
			cell_number(v[0], 48, field_number(L, t, "target"));
			cell_number(v[1], 48, field_number(L, t, "value"));
			cell_number(v[2], 48, field_number(L, t, "residual"));
		}
		cell_number(v[3], 48, field_number(L, t, "normalised"));
		const char *cells[] = { name, v[0], v[1], v[2], v[3], NULL };
		add_row(L, rows, cells);
		lua_settop(L, resid);
	}
	lua_settop(L, rows);
	push_table(L, rows);
	lua_remove(L, rows);
	lua_concat(L, lua_gettop(L) - 1);
	return 1;
}

static int fit_tostring(lua_State *L)
{
	char c0[32], c1[32];
	cell_number(c0, sizeof c0, field_number(L, 1, "cost_start"));
	cell_number(c1, sizeof c1, field_number(L, 1, "cost"));
	lua_pushfstring(L, "ehalab.Fit(cost %s -> %s)", c0, c1);
	return 1;
}

void lx_open_fit(lua_State *L)
{
	luaL_newmetatable(L, LX_FIT);
	lua_newtable(L);
	lua_pushcfunction(L, fit_report);
	lua_setfield(L, -2, "report");
	lua_setfield(L, -2, "__index");
	lua_pushcfunction(L, fit_tostring);
	lua_setfield(L, -2, "__tostring");
	lua_pop(L, 1);
	lua_pushcfunction(L, l_fit);
	lua_setfield(L, -2, "fit");
}
