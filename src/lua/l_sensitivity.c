/*
** l_sensitivity.c -- eha.sensitivity{...}: Yang's sample-based sensitivity
** index of a script's outputs to a few parameters (the numerics are
** src/study/sensitivity.c, which states the definition).
**
**   eha.sensitivity { parameters = { ["cylinder.leakage"] = { lo, hi }, ... },
**                     samples = n, evaluate = function(values, condition) ... end,
**                     conditions = { c1, c2, ... } }
**
** One parameter at a time goes through n equidistant samples of its range,
** the others stay at the middle of theirs (Yang: "the remaining parameters
** were fixed and set as the average value of their value range");
** evaluate gets a new table { [path] = value in SI } for each point and the
** condition, and returns { [output] = number }.  The parameter names are
** only keys: evaluate decides what they mean (usually act:with(values)).
** evaluate is called directly, so its errors reach the script as they are;
** everything collected lives in userdata on the stack.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lua/lx.h"
#include "study/sensitivity.h"

typedef struct sens_param {
	const char *name;            /* a key of the parameters table, kept alive by it */
	double lo, hi;
} sens_param;

static int compare_params(const void *a, const void *b)
{
	return strcmp(((const sens_param *)a)->name, ((const sens_param *)b)->name);
}

static int compare_names(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* the parameters table at t into a sorted userdata array, left on the stack; returns it */
static sens_param *read_parameters(lua_State *L, int t, int *np)
{
	int n = 0;
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		if (lx_tokey(L, -1, "sensitivity: parameters") == NULL)   /* refuses a NUL in a path */
			lx_error(L, "sensitivity: parameters: keys must be parameter paths such as \"cylinder.leakage\", "
			         "got a %s key", luaL_typename(L, -1));
		n++;
	}
	if (n == 0)
		lx_error(L, "sensitivity: 'parameters' is empty: give at least one "
		         "[\"component.parameter\"] = { lo, hi }");
	sens_param *p = lua_newuserdatauv(L, sizeof(sens_param) * (size_t)n, 0);
	int k = 0;
	lua_pushnil(L);
	while (lua_next(L, t)) {
		sens_param *q = &p[k++];
		q->name = lua_tostring(L, -2);
		char what[192];
		snprintf(what, sizeof what, "sensitivity: parameter '%s'", q->name);
		if (!lua_istable(L, -1))
			lx_error(L, "%s: the range must be a table { lo, hi }, got a %s", what, luaL_typename(L, -1));
		int r = lua_gettop(L);
		int nkeys = 0;
		lua_pushnil(L);
		while (lua_next(L, r)) {
			lua_pop(L, 1);
			nkeys++;
		}
		if (nkeys != 2 || lua_rawgeti(L, r, 1) == LUA_TNIL || lua_rawgeti(L, r, 2) == LUA_TNIL)
			lx_error(L, "%s: the range must be { lo, hi }: two values and nothing else", what);
		lua_settop(L, r);
		eha_dim d0 = { 0 }, d1 = { 0 };
		char w0[224], w1[224];
		snprintf(w0, sizeof w0, "%s: lo", what);
		snprintf(w1, sizeof w1, "%s: hi", what);
		lua_rawgeti(L, r, 1);
		int u0 = lx_quantity_any(L, -1, w0, &q->lo, &d0);
		lua_rawgeti(L, r, 2);
		int u1 = lx_quantity_any(L, -1, w1, &q->hi, &d1);
		if (u0 && u1 && memcmp(&d0, &d1, sizeof d0) != 0)
			lx_error(L, "%s: lo '%s' and hi '%s' have different dimensions", what, lua_tostring(L, -2),
			         lua_tostring(L, -1));
		if (!(q->lo < q->hi))
			lx_error(L, "%s: lo = %g must be < hi = %g (SI)", what, q->lo, q->hi);
		lua_settop(L, r - 1);
	}
	qsort(p, (size_t)n, sizeof *p, compare_params);
	*np = n;
	return p;
}

/* the conditions list at c: its length; refuses anything but a non-empty sequence 1..n */
static int read_conditions(lua_State *L, int c)
{
	if (!lua_istable(L, c))
		lx_error(L, "sensitivity: 'conditions' must be a list { c1, c2, ... }, got a %s", luaL_typename(L, c));
	int n = (int)luaL_len(L, c);
	lua_pushnil(L);
	while (lua_next(L, c)) {
		lua_pop(L, 1);
		if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > n) {
			const char *key = lua_type(L, -1) == LUA_TSTRING || lua_type(L, -1) == LUA_TNUMBER
			                  ? luaL_tolstring(L, -1, NULL) : luaL_typename(L, -1);
			lx_error(L, "sensitivity: 'conditions' must be a list { c1, c2, ... } (keys 1..%d): it has the key '%s'",
			         n, key);
		}
	}
	if (n < 1)
		lx_error(L, "sensitivity: 'conditions' is empty: give a list { c1, c2, ... } or leave it out");
	return n;
}

static const char *const opts_known[] = { "parameters", "samples", "evaluate", "conditions", "workers", NULL };

/*
** With workers: the study's points go to eha.sweep (l_sweep.c) first, a
** list design over their numbers, each evaluated in a worker process; the
** study then reads their outputs in its own order instead of calling
** evaluate, so that the indices are the same bit for bit.  The sweep's
** evaluate is this closure: upvalue 1 the user's evaluate, 2 the points
** (k -> { values, condition }), 3 whether there are conditions.
*/
static int point_evaluate(lua_State *L)
{
	lua_getfield(L, 1, "point");
	lua_Integer k = lua_tointeger(L, -1);
	lua_pushvalue(L, lua_upvalueindex(1));
	lua_rawgeti(L, lua_upvalueindex(2), k);
	int pt = lua_gettop(L);
	lua_rawgeti(L, pt, 1);
	int nargs = 1;
	if (lua_toboolean(L, lua_upvalueindex(3))) {
		lua_rawgeti(L, pt, 2);
		nargs = 2;
	}
	lua_remove(L, pt);
	lua_call(L, nargs, 1);
	return 1;
}

/* the sweep of the points at idx (k -> { values, condition }) on workers; its runs table pushed */
static void sweep_points(lua_State *L, int points, int evaluate, int has_cond, lua_Integer workers)
{
	points = lua_absindex(L, points);
	lua_Integer np = luaL_len(L, points);
	lua_getfield(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
	lua_getfield(L, -1, "ehalab.core");
	lua_getfield(L, -1, "sweep");
	lua_replace(L, -3);
	lua_pop(L, 1);                                 /* core.sweep */
	lua_createtable(L, 0, 5);
	lua_createtable(L, 1, 0);
	lua_createtable(L, 0, 2);
	lua_pushliteral(L, "point");
	lua_setfield(L, -2, "name");
	lua_createtable(L, (int)np, 0);
	for (lua_Integer k = 1; k <= np; k++) {
		lua_pushinteger(L, k);
		lua_rawseti(L, -2, k);
	}
	lua_setfield(L, -2, "values");
	lua_rawseti(L, -2, 1);
	lua_setfield(L, -2, "parameters");
	lua_pushliteral(L, "list");
	lua_setfield(L, -2, "design");
	lua_pushinteger(L, workers);
	lua_setfield(L, -2, "workers");
	lua_pushboolean(L, 0);
	lua_setfield(L, -2, "progress");
	lua_pushvalue(L, evaluate);
	lua_pushvalue(L, points);
	lua_pushboolean(L, has_cond);
	lua_pushcclosure(L, point_evaluate, 3);
	lua_setfield(L, -2, "evaluate");
	lua_call(L, 1, 1);
	lua_getfield(L, -1, "runs");
	lua_remove(L, -2);
}

static int l_sensitivity(lua_State *L)
{
	if (!lua_istable(L, 1))
		return lx_error(L, "sensitivity: expected a table { parameters = ..., evaluate = ... }, got a %s",
		                luaL_typename(L, 1));
	lua_settop(L, 1);
	lx_check_keys(L, 1, "sensitivity", opts_known, 0);

	if (lua_getfield(L, 1, "parameters") != LUA_TTABLE)          /* 2 */
		return lx_error(L, "sensitivity: 'parameters' is required: a table such as "
		                "{ [\"cylinder.leakage\"] = { lo, hi }, ... }, got a %s", luaL_typename(L, 2));
	int np;
	sens_param *par = read_parameters(L, 2, &np);                 /* 3 */

	int n = 5;
	if (lua_getfield(L, 1, "samples") != LUA_TNIL) {              /* 4 */
		if (!lua_isinteger(L, 4)) {
			if (lua_type(L, 4) == LUA_TNUMBER)
				return lx_error(L, "sensitivity: samples = %g must be a whole number >= 2", lua_tonumber(L, 4));
			return lx_error(L, "sensitivity: samples must be a whole number >= 2, got a %s", luaL_typename(L, 4));
		}
		lua_Integer v = lua_tointeger(L, 4);
		if (v < 2 || v > 100000)
			return lx_error(L, "sensitivity: samples = %lld must be >= 2 (and at most 100000)", (long long)v);
		n = (int)v;
	}
	if (lua_getfield(L, 1, "evaluate") != LUA_TFUNCTION)          /* 5 */
		return lx_error(L, "sensitivity: 'evaluate' must be a function(values, condition) returning "
		                "{ output = number, ... }, got a %s", luaL_typename(L, 5));
	int m = 1, has_cond = 0;
	if (lua_getfield(L, 1, "conditions") != LUA_TNIL) {           /* 6 */
		m = read_conditions(L, 6);
		has_cond = 1;
	}
	lua_Integer workers = 1;
	if (lua_getfield(L, 1, "workers") != LUA_TNIL) {
		if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 0 || lua_tointeger(L, -1) > 1024)
			return lx_error(L, "sensitivity: workers = %s must be a whole number, 0 (one per core) .. 1024",
			                luaL_tolstring(L, -1, NULL));
		workers = lua_tointeger(L, -1);
	}
	lua_pop(L, 1);
	/* with workers, every point evaluated first on them: runs[k] at 7 */
	if (workers != 1) {
		lua_createtable(L, m * np * n, 0);
		int pts = lua_gettop(L), count = 0;
		for (int c = 0; c < m; c++)
			for (int i = 0; i < np; i++)
				for (int k = 0; k < n; k++) {
					lua_createtable(L, 2, 0);
					lua_createtable(L, 0, np);
					double xk = eha_sens_value(par[i].lo, par[i].hi, k, n);
					for (int j = 0; j < np; j++) {
						lua_pushnumber(L, j == i ? xk : 0.5 * (par[j].lo + par[j].hi));
						lua_setfield(L, -2, par[j].name);
					}
					lua_rawseti(L, -2, 1);
					if (has_cond) {
						lua_rawgeti(L, 6, c + 1);
						lua_rawseti(L, -2, 2);
					}
					lua_rawseti(L, pts, ++count);
				}
		sweep_points(L, pts, 5, has_cond, workers);
		lua_remove(L, pts);
	} else
		lua_pushnil(L);                                           /* 7 */
	const int swept = workers != 1;
	int point = 0;

	/* the outputs: names (sorted) from the first evaluation, kept in a table at 8 */
	lua_newtable(L);                                              /* 8: names, 1..nout */
	lua_pushnil(L);                                               /* 9: y, once the outputs are known */
	int nout = 0;
	double *y = NULL;                                             /* [c][i][o][k] */
	for (int c = 0; c < m; c++) {
		for (int i = 0; i < np; i++) {
			for (int k = 0; k < n; k++) {
				double xk = eha_sens_value(par[i].lo, par[i].hi, k, n);
				point++;
				if (swept) {
					/* the worker's answer: its outputs, or what evaluate raised there */
					lua_rawgeti(L, 7, point);
					if (lua_getfield(L, -1, "error") != LUA_TNIL)
						return lua_error(L);
					lua_pop(L, 1);
					lua_getfield(L, -1, "outputs");
					lua_remove(L, -2);
				} else {
					lua_pushvalue(L, 5);
					lua_createtable(L, 0, np);
					for (int j = 0; j < np; j++) {
						lua_pushnumber(L, j == i ? xk : 0.5 * (par[j].lo + par[j].hi));
						lua_setfield(L, -2, par[j].name);
					}
					int nargs = 1;
					if (has_cond) {
						lua_rawgeti(L, 6, c + 1);
						nargs = 2;
					}
					lua_call(L, nargs, 1);
				}
				int r = lua_gettop(L);
				char at[320];
				if (has_cond)
					snprintf(at, sizeof at, "%s = %g (sample %d of %d), condition %d", par[i].name, xk, k + 1, n, c + 1);
				else
					snprintf(at, sizeof at, "%s = %g (sample %d of %d)", par[i].name, xk, k + 1, n);
				if (!lua_istable(L, r))
					return lx_error(L, "sensitivity: evaluate must return a table { output = number, ... }, got a %s at %s",
					                luaL_typename(L, r), at);
				int count = 0;
				lua_pushnil(L);
				while (lua_next(L, r)) {
					lua_pop(L, 1);
					if (lua_type(L, -1) != LUA_TSTRING)
						return lx_error(L, "sensitivity: evaluate returned a %s key at %s: outputs are named, "
						                "{ settling_time = ..., ... }", luaL_typename(L, -1), at);
					count++;
				}
				if (y == NULL) {                   /* the first point fixes the outputs */
					if (count == 0)
						return lx_error(L, "sensitivity: evaluate returned no outputs at %s", at);
					const char **names = lua_newuserdatauv(L, sizeof(char *) * (size_t)count, 0);
					int q = 0;
					lua_pushnil(L);
					while (lua_next(L, r)) {
						lua_pop(L, 1);
						names[q++] = lua_tostring(L, -1);
					}
					qsort(names, (size_t)count, sizeof *names, compare_names);
					for (q = 0; q < count; q++) {
						lua_pushstring(L, names[q]);
						lua_rawseti(L, 8, q + 1);
					}
					lua_pop(L, 1);
					nout = count;
					y = lua_newuserdatauv(L, sizeof(double) * (size_t)m * (size_t)np * (size_t)nout * (size_t)n, 0);
					lua_replace(L, 9);
				}
				for (int o = 0; o < nout; o++) {
					lua_rawgeti(L, 8, o + 1);
					const char *name = lua_tostring(L, -1);
					int t = lua_rawget(L, r);
					if (t == LUA_TNIL)
						return lx_error(L, "sensitivity: evaluate returned no output '%s' at %s "
						                "(the first point returned it)", name, at);
					int isnum;
					double v = lua_tonumberx(L, -1, &isnum);
					if (!isnum || lua_type(L, -1) != LUA_TNUMBER)
						return lx_error(L, "sensitivity: output '%s' is a %s, not a number, at %s", name,
						                luaL_typename(L, -1), at);
					if (!isfinite(v))
						return lx_error(L, "sensitivity: output '%s' = %g is not a finite number at %s", name, v, at);
					y[(((size_t)c * (size_t)np + (size_t)i) * (size_t)nout + (size_t)o) * (size_t)n + (size_t)k] = v;
					lua_pop(L, 1);
				}
				if (count != nout) {
					lua_pushnil(L);
					while (lua_next(L, r)) {
						lua_pop(L, 1);
						int known = 0;
						for (int o = 0; o < nout && !known; o++) {
							lua_rawgeti(L, 8, o + 1);
							known = lua_rawequal(L, -1, -2);
							lua_pop(L, 1);
						}
						if (!known)
							return lx_error(L, "sensitivity: evaluate returned a new output '%s' at %s "
							                "(the first point did not)", lua_tostring(L, -1), at);
					}
				}
				lua_settop(L, 9);
			}
		}
	}

	/* the indices */
	double *s = lua_newuserdatauv(L, sizeof(double) * (size_t)m, 0);   /* 10 */
	lua_createtable(L, 0, nout);                                        /* 11: the result */
	for (int o = 0; o < nout; o++) {
		lua_rawgeti(L, 8, o + 1);
		const char *oname = lua_tostring(L, -1);
		lua_createtable(L, 0, np);
		for (int i = 0; i < np; i++) {
			for (int c = 0; c < m; c++) {
				eha_err err;
				const double *yy = &y[(((size_t)c * (size_t)np + (size_t)i) * (size_t)nout + (size_t)o) * (size_t)n];
				if (eha_sens_index(yy, n, &s[c], &err) < 0) {
					if (has_cond)
						return lx_error(L, "sensitivity: output '%s', parameter '%s', condition %d: %s", oname,
						                par[i].name, c + 1, err.msg + strlen("sensitivity: "));
					return lx_error(L, "sensitivity: output '%s', parameter '%s': %s", oname, par[i].name,
					                err.msg + strlen("sensitivity: "));
				}
			}
			double mean, std;
			eha_sens_stats(s, m, &mean, &std);
			lua_createtable(L, 0, 3);
			lua_pushnumber(L, mean);
			lua_setfield(L, -2, "mean");
			lua_pushnumber(L, std);
			lua_setfield(L, -2, "std");
			lua_createtable(L, m, 0);
			for (int c = 0; c < m; c++) {
				lua_pushnumber(L, s[c]);
				lua_rawseti(L, -2, c + 1);
			}
			lua_setfield(L, -2, "per_condition");
			lua_setfield(L, -2, par[i].name);
		}
		lua_setfield(L, 11, oname);
		lua_pop(L, 1);
	}
	return 1;
}

void lx_open_sensitivity(lua_State *L)
{
	lua_pushcfunction(L, l_sensitivity);
	lua_setfield(L, -2, "sensitivity");
}
