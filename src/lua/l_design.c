/*
** l_design.c -- core._rate{...}: the stationary rating of design/rating.h
** on SI numbers.  lua/ehalab/design.lua reads the requirements with their
** units, calls it and builds the design sheet and the actuator.
**
**   core._rate { kind = "sm" | "sp", F0 =, F1 =, v1 =, F2 =, v2 =, p_max =, k_by =,
**                K_Lin =, K_Lp =, eta_hm =,
**                sp: n_syn =, s_k =, S_AC =, margin =
**                sm: n_max =, op1_share =, S_DC =, u_bus =, emf_share =,
**                    cont = { x = {...}, y = {...} }, peak = { ... } }
**   -> a table of every field of eha_rating, or nil and the reason
*/
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "design/rating.h"
#include "lua/lx.h"

static double num(lua_State *L, const char *k, double def)
{
	char what[64];
	snprintf(what, sizeof what, "design: '%s'", k);
	lua_getfield(L, 1, k);
	double v = lx_optnum(L, -1, def, what);
	lua_pop(L, 1);
	return v;
}

/* t[k] = { x = {...}, y = {...} } into c, the arrays in a userdata left on the stack */
static void curve(lua_State *L, const char *k, eha_table1 *c)
{
	memset(c, 0, sizeof *c);
	if (lua_getfield(L, 1, k) != LUA_TTABLE) {
		lua_pop(L, 1);
		return;
	}
	int t = lua_gettop(L);
	lua_getfield(L, t, "x");
	lua_getfield(L, t, "y");
	if (!lua_istable(L, -2) || !lua_istable(L, -1))
		lx_error(L, "design: the %s curve must be { x = {n/n_max ...}, y = {M ...} }", k);
	lua_Integer n = luaL_len(L, -2);
	if (n != luaL_len(L, -1) || n < 2 || n > 1000)
		lx_error(L, "design: the %s curve needs as many speeds as torques, 2 .. 1000", k);
	double *a = lua_newuserdatauv(L, sizeof(double) * 2 * (size_t)n, 0);
	for (lua_Integer i = 1; i <= n; i++) {
		lua_geti(L, t + 1, i);
		lua_geti(L, t + 2, i);
		char wx[64], wy[64];
		snprintf(wx, sizeof wx, "design: the %s curve's x[%lld]", k, (long long)i);
		snprintf(wy, sizeof wy, "design: the %s curve's y[%lld]", k, (long long)i);
		a[i - 1] = lx_optnum(L, -2, NAN, wx);
		a[n + i - 1] = lx_optnum(L, -1, NAN, wy);
		lua_pop(L, 2);
	}
	*c = (eha_table1){ (int)n, a, a + n };
	lua_replace(L, t);      /* the userdata keeps the arrays alive */
	lua_pop(L, 2);
}

/* t[k] = { x = {...}, y = {...}, z = {...} } (z row by row, z[i*ny + j] at x[i], y[j]) into m, the arrays kept on the stack */
static void map2(lua_State *L, const char *k, eha_table2 *m)
{
	memset(m, 0, sizeof *m);
	if (lua_getfield(L, 1, k) != LUA_TTABLE) {
		lua_pop(L, 1);
		return;
	}
	int t = lua_gettop(L);
	lua_getfield(L, t, "x");
	lua_getfield(L, t, "y");
	lua_getfield(L, t, "z");
	for (int i = 1; i <= 3; i++)
		if (!lua_istable(L, t + i))
			lx_error(L, "design: the %s map must be { x = {...}, y = {...}, z = {...} }, its %s is a %s", k,
			         i == 1 ? "x" : i == 2 ? "y" : "z", luaL_typename(L, t + i));
	lua_Integer nx = luaL_len(L, t + 1), ny = luaL_len(L, t + 2), nz = luaL_len(L, t + 3);
	if (nx < 2 || ny < 2 || nx > 1000 || ny > 1000 || nz != nx * ny)
		lx_error(L, "design: the %s map needs 2 .. 1000 speeds and pressures and one value for each pair (%lld x %lld "
		         "= %lld, got %lld)", k, (long long)nx, (long long)ny, (long long)(nx * ny), (long long)nz);
	double *a = lua_newuserdatauv(L, sizeof(double) * (size_t)(nx + ny + nz), 0);
	for (lua_Integer i = 1; i <= nx; i++, lua_pop(L, 1)) {
		char w[64];
		snprintf(w, sizeof w, "design: the %s map's x[%lld]", k, (long long)i);
		lua_geti(L, t + 1, i);
		a[i - 1] = lx_optnum(L, -1, NAN, w);
	}
	for (lua_Integer i = 1; i <= ny; i++, lua_pop(L, 1)) {
		char w[64];
		snprintf(w, sizeof w, "design: the %s map's y[%lld]", k, (long long)i);
		lua_geti(L, t + 2, i);
		a[nx + i - 1] = lx_optnum(L, -1, NAN, w);
	}
	for (lua_Integer i = 1; i <= nz; i++, lua_pop(L, 1)) {
		char w[64];
		snprintf(w, sizeof w, "design: the %s map's z[%lld]", k, (long long)i);
		lua_geti(L, t + 3, i);
		a[nx + ny + i - 1] = lx_optnum(L, -1, NAN, w);
	}
	*m = (eha_table2){ (int)nx, (int)ny, a, a + nx, a + nx + ny };
	lua_replace(L, t);      /* the userdata keeps the arrays alive */
	lua_pop(L, 3);
}

#define SET(name, v) (lua_pushnumber(L, (v)), lua_setfield(L, -2, (name)))

static int l_rate(lua_State *L)
{
	luaL_checktype(L, 1, LUA_TTABLE);
	lua_settop(L, 1);
	lua_getfield(L, 1, "kind");
	const char *kind = lx_checkcstring(L, -1, "design: 'kind'", NULL);
	int sp = strcmp(kind, "sp") == 0;
	lua_pop(L, 1);
	eha_rating_req r = { .F0 = num(L, "F0", NAN), .F1 = num(L, "F1", NAN), .v1 = num(L, "v1", NAN),
	                     .F2 = num(L, "F2", NAN), .v2 = num(L, "v2", NAN), .p_max = num(L, "p_max", NAN),
	                     .k_by = num(L, "k_by", 0.0) };
	eha_rating_pump p = { .K_Lin = num(L, "K_Lin", 0.0), .K_Lp = num(L, "K_Lp", 0.0), .eta_hm = num(L, "eta_hm", 1.0) };
	map2(L, "vol_map", &p.vol_map);
	map2(L, "hm_map", &p.hm_map);
	eha_rating o;
	eha_err err;
	int rc;
	if (sp) {
		eha_rating_sp m = { .n_syn = num(L, "n_syn", NAN), .s_k = num(L, "s_k", NAN), .S_AC = num(L, "S_AC", 1.0),
		                    .margin = num(L, "margin", 1.0) };
		rc = eha_rate_sp(&r, &p, &m, &o, &err);
	} else {
		eha_rating_sm m = { .n_max = num(L, "n_max", NAN), .op1_share = num(L, "op1_share", 0.9),
		                    .S_DC = num(L, "S_DC", 1.0), .u_bus = num(L, "u_bus", 0.0),
		                    .emf_share = num(L, "emf_share", 0.85) };
		curve(L, "cont", &m.cont);
		curve(L, "peak", &m.peak);
		rc = eha_rate_sm(&r, &p, &m, &o, &err);
	}
	if (rc < 0) {
		lua_pushnil(L);
		lua_pushstring(L, err.msg);
		return 2;
	}
	lua_createtable(L, 0, 40);
	SET("F1", o.F1);
	SET("F2", o.F2);
	SET("pL0", o.pL0);
	SET("pL1", o.pL1);
	SET("pL2", o.pL2);
	SET("area", o.area);
	SET("q_max", o.q_max);
	SET("D", o.D);
	SET("D1", o.D1);
	SET("D2", o.D2);
	SET("sizing_point", o.sizing_point);
	SET("n0", o.n0);
	SET("n1", o.n1);
	SET("n2", o.n2);
	SET("eta_vol1", o.eta_vol1);
	SET("eta_vol2", o.eta_vol2);
	SET("M0", o.M0);
	SET("M1", o.M1);
	SET("M2", o.M2);
	SET("P1", o.P1);
	SET("P2", o.P2);
	SET("map_iterations", o.map_iterations);
	if (sp) {
		SET("s_90", o.s_90);
		SET("n_90", o.n_90);
		SET("M_k", o.M_k);
		SET("M_k1", o.M_k1);
		SET("M_k2", o.M_k2);
		SET("iterations", o.iterations);
		SET("residual", o.residual);
		SET("eps2", o.eps2);
	} else {
		SET("op1_share", o.op1_share);
		SET("evaluations", o.iterations);
		SET("M_cont", o.M_cont);
		SET("M_peak", o.M_peak);
		SET("P_cont", o.P_cont);
		if (o.K_M > 0.0) {
			SET("K_M", o.K_M);
			SET("I0", o.I0);
			SET("I1", o.I1);
			SET("I2", o.I2);
		}
	}
	return 1;
}

/* core._kloss(s, s_k) -> M/M_k; core._kloss_slip(m, s_k) -> s */
static int l_kloss(lua_State *L)
{
	lua_pushnumber(L, eha_kloss(luaL_checknumber(L, 1), luaL_checknumber(L, 2)));
	return 1;
}

static int l_kloss_slip(lua_State *L)
{
	lua_pushnumber(L, eha_kloss_slip(luaL_checknumber(L, 1), luaL_checknumber(L, 2)));
	return 1;
}

void lx_open_design(lua_State *L)
{
	static const luaL_Reg f[] = { { "_rate", l_rate }, { "_kloss", l_kloss }, { "_kloss_slip", l_kloss_slip },
	                              { NULL, NULL } };
	luaL_setfuncs(L, f, 0);
}
