/*
** l_core.c -- luaopen_ehalab_core: the C module behind `require "ehalab"`.
** Each area registers its own part; lua/ehalab/init.lua re-exports them
** next to the pure-Lua helpers.
*/
#include "lua/lx.h"

int luaopen_ehalab_core(lua_State *L)
{
	lua_newtable(L);
	lx_open_units(L);
	lx_open_model(L);
	lx_open_result(L);
	lx_open_signal(L);
	lx_open_test(L);
	lx_open_output(L);
	lx_open_input(L);
	lx_open_fit(L);
	lx_open_sensitivity(L);
	lx_open_design(L);
	lx_open_weight(L);
	lx_open_thermal(L);
	lx_open_sweep(L);
	lua_pushstring(L, EHALAB_VERSION);
	lua_setfield(L, -2, "version");
	lua_pushboolean(L, lx_ctx(L)->opts.trust);
	lua_setfield(L, -2, "trusted");
	return 1;
}
