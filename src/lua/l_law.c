/*
** l_law.c -- an actuator's control.lua law during a study: the one hook
** the studies (act:bode, act:load_spectrum, ...) set on the prototype when
** its controller calls Lua, and which therefore runs in the calling thread.
*/
#include <math.h>
#include <string.h>

#include "lua/l_actuator.h"

void lx_no_nested_run(lua_State *L, const char *what)
{
	const char *cb = lx_ctx(L)->in_sim_callback;
	if (cb != NULL)
		lx_error(L, "%s called inside a running simulation's %s: a simulation cannot start another one (it "
		         "would replace the outer run's command and law); run it before or after the outer run", what, cb);
}

void lx_law_push(lua_State *L, int act, lx_actuator *a, lx_law *law)
{
	act = lua_absindex(L, act);
	eha_system *sys = lx_actuator_system(a);
	law->L = L;
	law->failed = 0;
	law->error[0] = '\0';
	lua_pushcfunction(L, lx_msghandler);
	law->msgh = lua_gettop(L);
	lua_getiuservalue(L, act, 1);
	lua_getfield(L, -1, "control");
	lua_getfield(L, -1, "law");
	lua_replace(L, -3);
	lua_pop(L, 1);
	law->law = lua_gettop(L);
	law->cls = sys->cls;
	sys->sample_period = 1.0 / lx_actuator_control(a)->sample_rate;
}

/* control.lua: law(t, outputs) -> u (m), as act:run calls it (l_study.c) */
int lx_law_sample(void *user, double t, const double *out, double *u)
{
	lx_law *f = user;
	lua_State *L = f->L;
	eha_lua_ctx *c = lx_ctx(L);
	lua_pushvalue(L, f->law);
	lua_pushnumber(L, t);
	lua_createtable(L, 0, f->cls->noutputs);
	for (int k = 0; k < f->cls->noutputs; k++) {
		lua_pushnumber(L, out[k]);
		lua_setfield(L, -2, f->cls->outputs[k].name);
	}
	const char *outer = c->in_sim_callback;
	c->in_sim_callback = "control.lua law";
	int st = lua_pcall(L, 2, 1, f->msgh);
	c->in_sim_callback = outer;
	if (st != LUA_OK) {
		if (!f->failed)
			snprintf(f->error, sizeof f->error, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "error");
		f->failed = 1;
		lua_pop(L, 1);
		return -1;
	}
	int isnum;
	double v = lua_tonumberx(L, -1, &isnum);
	if (!isnum || !isfinite(v)) {
		if (!f->failed) {
			lua_Debug ar;
			lua_pushvalue(L, f->law);
			lua_getinfo(L, ">S", &ar);
			snprintf(f->error, sizeof f->error, "%s:%d: control.lua law must return a finite number, got %s",
			         ar.short_src, ar.linedefined, isnum ? "a non-finite number" : luaL_typename(L, -1));
		}
		f->failed = 1;
		lua_pop(L, 1);
		return -1;
	}
	lua_pop(L, 1);
	*u = v;
	return 0;
}
