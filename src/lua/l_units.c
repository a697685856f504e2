/*
** l_units.c -- eha.units: the units parser for scripts.
**   eha.units.parse("28 MPa")          -> 28e6, "Pa"
**   eha.units.si("28 MPa", "pressure") -> 28e6 (raises on a wrong dimension)
**   eha.units.to(28e6, "MPa")          -> 28   (SI value expressed in a unit)
*/
#include <string.h>

#include "lua/lx.h"

static int u_parse(lua_State *L)
{
	eha_quantity q;
	eha_err err;
	if (eha_units_parse(luaL_checkstring(L, 1), &q, &err) < 0)
		return lx_raise(L, &err);
	char d[48];
	eha_dim_format(q.dim, d, sizeof d);
	lua_pushnumber(L, q.value);
	lua_pushstring(L, d);
	return 2;
}

/* the SI value of a text in the dimension of a reference unit ("Pa", "m^3/s") */
static int u_si(lua_State *L)
{
	eha_quantity ref;
	eha_err err;
	char text[96];
	const char *unit = luaL_checkstring(L, 2);
	snprintf(text, sizeof text, "1 %s", unit);
	if (eha_units_parse(text, &ref, &err) < 0)
		return lx_error(L, "units.si: reference unit '%s': %s", unit, err.msg);
	double v;
	if (lx_quantity(L, 1, &ref.dim, 0, "units.si", &v, &err) < 0)
		return lx_raise(L, &err);
	lua_pushnumber(L, v);
	return 1;
}

static int u_to(lua_State *L)
{
	double v = luaL_checknumber(L, 1);
	eha_quantity ref;
	eha_err err;
	char text[96];
	const char *unit = luaL_checkstring(L, 2);
	snprintf(text, sizeof text, "1 %s", unit);
	if (eha_units_parse(text, &ref, &err) < 0)
		return lx_error(L, "units.to: '%s': %s", unit, err.msg);
	if (strstr(unit, "degC") || strstr(unit, "\xc2\xb0" "C"))
		lua_pushnumber(L, v - 273.15);
	else
		lua_pushnumber(L, v / ref.value);
	return 1;
}

void lx_open_units(lua_State *L)
{
	static const luaL_Reg f[] = { { "parse", u_parse }, { "si", u_si }, { "to", u_to }, { NULL, NULL } };
	luaL_newlib(L, f);
	lua_setfield(L, -2, "units");
}
