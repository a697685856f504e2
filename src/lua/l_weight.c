/*
** l_weight.c -- core._weight{...}: the weight and envelope estimates of
** design/weight.h on SI numbers.  lua/ehalab/weight.lua reads the design,
** the coefficients (with their units) and the options, calls it and builds
** the estimate's sheet.
**
**   core._weight { area =, rod =, stroke =, valves =, V_g =, P_mot =, n_mot =,
**                  P_dc = (the power electronics, EHA-SM: with electronics = {...}),
**                  A_acc =, V_acc =, V_acc_body = (the accumulator: with accumulator = {...}),
**                  envelope = true | false, h_lim =, l_lim =, piping =,
**                  cylinder = { mass = { k0 =, k1 =, k2 = }, size = { k0 =, ..., k5 = } },
**                  pump = { mass = { k0 =, k1 = }, size = { k0 =, k1 =, lambda = } },
**                  motor = { mass = { k0 =, k1 = }, size = { k0 =, k1 =, ld = { min, max } } },
**                  accumulator = { mass = { k0 =, k1 =, k2 = }, size = { ld = { min, max } } },
**                  electronics = { mass = { k0 =, k1 = }, size = { surface =, thickness =, lb = } } }
**   -> a table of every field of eha_weight, or nil and the reason
**   core._weight_forms: { cylinder = { mass = "m = ...", size = "h_Zyl = ..." }, ... }
**
** An absent number is NaN, which eha_weight_check refuses naming it; the
** Lua layer says first which coefficient is missing.
*/
#include <math.h>
#include <string.h>

#include "design/weight.h"
#include "lua/lx.h"

/* t[k] at index t as a number, NaN when absent (or def) */
static double num_at(lua_State *L, int t, const char *k, double def)
{
	char what[64];
	snprintf(what, sizeof what, "weight: '%s'", k);
	lua_getfield(L, t, k);
	double v = lx_optnum(L, -1, def, what);
	lua_pop(L, 1);
	return v;
}

/* push t[a][b] (a table or nil), leaving it on the stack; returns its index or 0 */
static int sub(lua_State *L, int t, const char *a)
{
	if (t == 0) {
		lua_pushnil(L);
		return 0;
	}
	if (lua_getfield(L, t, a) == LUA_TTABLE)
		return lua_gettop(L);
	return 0;
}

/* the coefficients k0.. of comp.tab into k[n]; NaN where absent; 1 when comp.tab is a table */
static int coefs(lua_State *L, const char *comp, const char *tab, double *k, int n)
{
	static const char *const names[6] = { "k0", "k1", "k2", "k3", "k4", "k5" };
	int top = lua_gettop(L);
	int c = sub(L, 1, comp), t = sub(L, c, tab);
	for (int i = 0; i < n; i++)
		k[i] = t ? num_at(L, t, names[i], NAN) : NAN;
	lua_settop(L, top);
	return t != 0;
}

/* comp.size.name, NaN when absent */
static double size_num(lua_State *L, const char *comp, const char *name)
{
	int top = lua_gettop(L);
	int c = sub(L, 1, comp), t = sub(L, c, "size");
	double v = t ? num_at(L, t, name, NAN) : NAN;
	lua_settop(L, top);
	return v;
}

/* comp.size.ld = { min, max } */
static void ld_pair(lua_State *L, const char *comp, double ld[2])
{
	int top = lua_gettop(L);
	int c = sub(L, 1, comp), t = sub(L, c, "size");
	ld[0] = ld[1] = NAN;
	if (t && lua_getfield(L, t, "ld") == LUA_TTABLE) {
		int r = lua_gettop(L);
		lua_geti(L, r, 1);
		lua_geti(L, r, 2);
		ld[0] = lx_optnum(L, -2, NAN, "weight: size.ld[1]");
		ld[1] = lx_optnum(L, -1, NAN, "weight: size.ld[2]");
	}
	lua_settop(L, top);
}

static int has_table(lua_State *L, const char *k)
{
	int t = lua_getfield(L, 1, k) == LUA_TTABLE;
	lua_pop(L, 1);
	return t;
}

#define SET(name, v) lx_set_number(L, (name), (v))
#define SETS(name, s) (lua_pushstring(L, (s)), lua_setfield(L, -2, (name)))

static int l_weight(lua_State *L)
{
	luaL_checktype(L, 1, LUA_TTABLE);
	lua_settop(L, 1);
	eha_weight_in in;
	memset(&in, 0, sizeof in);
	in.area = num_at(L, 1, "area", NAN);
	in.rod = num_at(L, 1, "rod", 0.0);
	in.stroke = num_at(L, 1, "stroke", NAN);
	in.valves = num_at(L, 1, "valves", NAN);
	in.V_g = num_at(L, 1, "V_g", NAN);
	in.P_mot = num_at(L, 1, "P_mot", NAN);
	in.n_mot = num_at(L, 1, "n_mot", NAN);
	in.electronics = has_table(L, "electronics");
	in.P_dc = num_at(L, 1, "P_dc", NAN);
	in.accumulator = has_table(L, "accumulator");
	in.A_acc = num_at(L, 1, "A_acc", NAN);
	in.V_acc = num_at(L, 1, "V_acc", NAN);
	in.V_acc_body = num_at(L, 1, "V_acc_body", in.V_acc);
	lua_getfield(L, 1, "envelope");
	in.envelope = lua_isnil(L, -1) || lua_toboolean(L, -1);
	lua_pop(L, 1);
	in.h_lim = num_at(L, 1, "h_lim", INFINITY);
	in.l_lim = num_at(L, 1, "l_lim", INFINITY);
	in.piping = num_at(L, 1, "piping", 0.0);
	coefs(L, "cylinder", "mass", in.cyl_m, 3);
	coefs(L, "pump", "mass", in.pump_m, 2);
	coefs(L, "motor", "mass", in.mot_m, 2);
	coefs(L, "accumulator", "mass", in.acc_m, 3);
	coefs(L, "electronics", "mass", in.pe_m, 2);
	coefs(L, "cylinder", "size", in.cyl_s, 6);
	coefs(L, "pump", "size", in.pump_s, 2);
	in.pump_lambda = size_num(L, "pump", "lambda");
	coefs(L, "motor", "size", in.mot_s, 2);
	ld_pair(L, "motor", in.mot_ld);
	ld_pair(L, "accumulator", in.acc_ld);
	in.pe_area = size_num(L, "electronics", "surface");
	in.pe_thickness = size_num(L, "electronics", "thickness");
	in.pe_lb = size_num(L, "electronics", "lb");

	eha_weight o;
	eha_err err;
	if (eha_weight_estimate(&in, &o, &err) < 0) {
		lua_pushnil(L);
		lua_pushstring(L, err.msg);
		return 2;
	}
	lua_createtable(L, 0, 48);
	SET("V_H", o.V_H);
	SET("M_nom", o.M_nom);
	SET("total", o.total);
	lua_createtable(L, 0, EHA_WT_NPARTS);
	for (int i = 0; i < EHA_WT_NPARTS; i++)
		if (o.mass[i] > 0.0)
			SET(eha_wt_part_name((eha_wt_part)i), o.mass[i]);
	lua_setfield(L, -2, "mass");
	if (!in.envelope)
		return 1;
	SET("d_Z", o.d_Z);
	SET("h_zyl", o.h_zyl);
	SET("b_zyl", o.b_zyl);
	SET("l_zyl", o.l_zyl);
	SET("l_P", o.l_P);
	SET("d_P", o.d_P);
	SET("V_mot", o.V_mot);
	SET("ld_mot", o.ld_mot);
	SET("d_mot", o.d_mot);
	SET("l_mot", o.l_mot);
	SETS("bind_mot", eha_wt_rule_name(o.bind_mot));
	if (in.accumulator) {
		SET("ld_acc", o.ld_acc);
		SET("d_acc", o.d_acc);
		SET("l_acc", o.l_acc);
		SETS("bind_acc", eha_wt_rule_name(o.bind_acc));
	}
	if (in.electronics) {
		SET("A_pe", o.A_pe);
		SET("l_pe", o.l_pe);
		SET("b_pe", o.b_pe);
		SET("h_pe", o.h_pe);
	}
	SET("height", o.height);
	SET("length", o.length);
	SET("width", o.width);
	SETS("tallest", eha_wt_part_name(o.tallest));
	SETS("longest", eha_wt_part_name(o.longest));
	lua_pushboolean(L, o.piping_added);
	lua_setfield(L, -2, "piping_added");
	SETS("binding", eha_wt_rule_name(o.binding));
	lua_createtable(L, o.n_viol, 0);
	for (int i = 0; i < o.n_viol; i++) {
		const eha_wt_violation *v = &o.viol[i];
		lua_createtable(L, 0, 5);
		SETS("rule", eha_wt_rule_name(v->rule));
		SETS("part", eha_wt_part_name(v->part));
		SET("value", v->value);
		SET("limit", v->limit);
		SET("excess", v->value - v->limit);
		lua_rawseti(L, -2, i + 1);
	}
	lua_setfield(L, -2, "violations");
	return 1;
}

void lx_open_weight(lua_State *L)
{
	static const luaL_Reg f[] = { { "_weight", l_weight }, { NULL, NULL } };
	luaL_setfuncs(L, f, 0);
	/* the forms, one text each, so that the Lua layer quotes what the C computes */
	lua_createtable(L, 0, EHA_WT_NPARTS);
	for (int i = 0; i < EHA_WT_NPARTS; i++) {
		lua_createtable(L, 0, 2);
		SETS("mass", eha_wt_form((eha_wt_part)i, 0));
		SETS("size", eha_wt_form((eha_wt_part)i, 1));
		lua_setfield(L, -2, eha_wt_part_name((eha_wt_part)i));
	}
	lua_setfield(L, -2, "_weight_forms");
}
