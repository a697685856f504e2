/*
** l_analytic.c -- act:hydraulic_model(): Yang 2024's hydraulic natural
** frequency, damping and velocity gain of the actuator's power element
** (study/analytic.h).
*/
#include "lua/l_actuator.h"
#include "study/analytic.h"

/* act:hydraulic_model() -> { formula, omega_h, f_h, zeta_h, velocity_gain, velocity_gain_unit, area, mass,
                              volume, beta, leakage, kq, kc, kv, displacement } */
static int act_hydraulic_model(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	eha_hydraulic_model m;
	eha_err err;
	if (eha_hydraulic_model_of(lx_actuator_system(a), &m, &err) < 0)
		return lx_error(L, "hydraulic_model: %s", err.msg);
	lua_createtable(L, 0, 16);
	lua_pushstring(L, m.formula);
	lua_setfield(L, -2, "formula");
	lx_set_number(L, "omega_h", m.omega_h);
	lx_set_number(L, "f_h", m.f_h);
	lx_set_number(L, "zeta_h", m.zeta_h);
	lx_set_number(L, "velocity_gain", m.velocity_gain);
	lua_pushstring(L, m.velocity_gain_unit);
	lua_setfield(L, -2, "velocity_gain_unit");
	lx_set_number(L, "area", m.area);
	lx_set_number(L, "mass", m.mass);
	lx_set_number(L, "volume", m.volume);
	lx_set_number(L, "beta", m.beta);
	lx_set_number(L, "leakage", m.leakage);
	lx_set_number(L, "kq", m.kq);
	lx_set_number(L, "kc", m.kc);
	lx_set_number(L, "kv", m.kv);
	lx_set_number(L, "displacement", m.displacement);
	return 1;
}

const luaL_Reg lx_analytic_methods[] = {
	{ "hydraulic_model", act_hydraulic_model },
	{ NULL, NULL }
};
