/*
** l_thermal.c -- core._thermal{...}: the thermal rating of design/thermal.h
** (Frischemeier 3.3, eqs 5-7) on SI numbers.  lua/ehalab/thermal.lua reads
** the duty cycles and the data with their units, calls it and builds the
** sheet.
**
**   core._thermal { points = { { dE =, time = }, ... }, alpha_acc =, kappa =, c_f =, mass =,
**                   theta_env =, theta_fluid =, t_op =, alpha_eha =, area_eha = }
**   -> a table of every field of eha_thermal (worst and reach_point 1-based,
**      t_reach = math.huge for never) with points = { { power =, t_reach = }, ... },
**      or nil and the reason
** t_op, alpha_eha and area_eha may be nil (NAN: not given).
*/
#include <math.h>
#include <stddef.h>

#include "design/thermal.h"
#include "lua/lx.h"

static double num(lua_State *L, int t, const char *k, double def)
{
	char what[64];
	snprintf(what, sizeof what, "thermal: '%s'", k);
	lua_getfield(L, t, k);
	double v = lx_optnum(L, -1, def, what);
	lua_pop(L, 1);
	return v;
}

#define SET(name, v) (lua_pushnumber(L, (v)), lua_setfield(L, -2, (name)))
#define SETB(name, v) (lua_pushboolean(L, (v)), lua_setfield(L, -2, (name)))

static int l_thermal(lua_State *L)
{
	luaL_checktype(L, 1, LUA_TTABLE);
	lua_settop(L, 1);
	if (lua_getfield(L, 1, "points") != LUA_TTABLE)
		return lx_error(L, "thermal: core._thermal needs points = { { dE =, time = }, ... }");
	lua_Integer n = luaL_len(L, 2);
	if (n > 100000)
		return lx_error(L, "thermal: %lld duty points: at most 100000", (long long)n);
	/* the points in a userdata (index 3), so that a Lua error while reading them frees them */
	eha_thermal_point *p = lua_newuserdatauv(L, sizeof *p * (size_t)(n > 0 ? n : 1), 0);
	eha_thermal_pt_out *po = lua_newuserdatauv(L, sizeof *po * (size_t)(n > 0 ? n : 1), 0);
	for (lua_Integer i = 1; i <= n; i++) {
		if (lua_geti(L, 2, i) != LUA_TTABLE)
			return lx_error(L, "thermal: point %lld must be a table { dE =, time = }", (long long)i);
		int t = lua_gettop(L);
		p[i - 1] = (eha_thermal_point){ num(L, t, "dE", NAN), num(L, t, "time", NAN) };
		lua_pop(L, 1);
	}
	eha_thermal_in in = { .points = p, .n = (int)n, .alpha_acc = num(L, 1, "alpha_acc", NAN),
	                      .kappa = num(L, 1, "kappa", NAN), .c_f = num(L, 1, "c_f", NAN),
	                      .mass = num(L, 1, "mass", NAN), .theta_env = num(L, 1, "theta_env", NAN),
	                      .theta_fluid = num(L, 1, "theta_fluid", NAN), .t_op = num(L, 1, "t_op", NAN),
	                      .alpha_eha = num(L, 1, "alpha_eha", NAN), .area_eha = num(L, 1, "area_eha", NAN) };
	eha_thermal o;
	eha_err err;
	if (eha_thermal_rate(&in, &o, po, &err) < 0) {
		lua_pushnil(L);
		lua_pushstring(L, err.msg);
		return 2;
	}
	lua_createtable(L, 0, 24);
	SET("worst", o.worst + 1);
	SET("dE_max", o.dE_max);
	SET("dtheta", o.dtheta);
	SET("t_op", o.t_op);
	SET("heat_capacity", o.heat_capacity);
	SET("bracket", o.bracket);
	SETB("self_sufficient", o.self_sufficient);
	SET("area_acc", o.area_acc);
	SET("alphaA_req", o.alphaA_req);
	SETB("has_design", o.has_design);
	if (o.has_design) {
		SET("alphaA", o.alphaA);
		SET("E_cap", o.E_cap);
		SET("theta_end", o.theta_end);
		SET("t_spread", o.t_spread);
		SET("t_reach", o.t_reach);        /* math.huge: never */
		if (o.reach_point >= 0)
			SET("reach_point", o.reach_point + 1);
		SET("p_carry", o.p_carry);
	}
	lua_createtable(L, (int)n, 0);
	for (lua_Integer i = 1; i <= n; i++) {
		lua_createtable(L, 0, 2);
		SET("power", po[i - 1].power);
		if (o.has_design)
			SET("t_reach", po[i - 1].t_reach);
		lua_seti(L, -2, i);
	}
	lua_setfield(L, -2, "points");
	return 1;
}

void lx_open_thermal(lua_State *L)
{
	static const luaL_Reg f[] = { { "_thermal", l_thermal }, { NULL, NULL } };
	luaL_setfuncs(L, f, 0);
}
