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
	if (eha_units_parse(lx_checkcstring(L, 1, "units.parse", NULL), &q, &err) < 0)
		return lx_error(L, "units.parse: %s", err.msg);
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
	const char *unit = lx_checkcstring(L, 2, "units.si: the reference unit", NULL);
	if ((size_t)snprintf(text, sizeof text, "1 %s", unit) >= sizeof text)
		return lx_error(L, "units.si: reference unit '%.40s...' is too long", unit);
	if (eha_units_parse(text, &ref, &err) < 0)
		return lx_error(L, "units.si: reference unit '%s': %s", unit, err.msg);
	double v;
	/* cycles and radians per second are 2 pi apart with one SI dimension: a
	   text in one asked in the other ("5 Hz" for rad/s, "60 rpm" for Hz)
	   is ambiguous and refused; a text with both ("1 Hz/rev") or neither
	   is converted */
	if (eha_dim_eq(ref.dim, EHA_DIM_FREQ) && lua_type(L, 1) == LUA_TSTRING) {
		eha_quantity q;
		const char *text1 = lua_tostring(L, 1);
		if (eha_units_parse(text1, &q, NULL) == 0 && !q.bare) {
			int ref_angle = ref.has_angle && !ref.has_hz, ref_hz = ref.has_hz && !ref.has_angle;
			int q_angle = q.has_angle && !q.has_hz, q_hz = q.has_hz && !q.has_angle;
			if ((ref_angle && q_hz) || (ref_hz && q_angle))
				return lx_error(L, "units.si: '%s' is %s, '%s' %s: they are 2 pi apart; give the value in the "
				                "reference's kind (%s)", text1, q_hz ? "in cycles per second" : "an angular rate",
				                unit, ref_hz ? "cycles per second" : "an angular rate",
				                ref_hz ? "Hz, 1/s" : "rad/s, rpm");
		}
	}
	if (lx_quantity(L, 1, &ref.dim, 0, "units.si", &v, &err) < 0)
		return lx_raise(L, &err);
	lua_pushnumber(L, v);
	return 1;
}

static int u_to(lua_State *L)
{
	if (lua_type(L, 1) != LUA_TNUMBER)
		return lx_error(L, "units.to: the value must be a number in SI, got a %s", luaL_typename(L, 1));
	double v = lua_tonumber(L, 1);
	eha_quantity ref;
	eha_err err;
	char text[96];
	const char *unit = lx_checkcstring(L, 2, "units.to: the unit", NULL);
	if ((size_t)snprintf(text, sizeof text, "1 %s", unit) >= sizeof text)
		return lx_error(L, "units.to: unit '%.40s...' is too long", unit);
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
