/*
** l_linear.c -- act:linearize{...}: the linear model of an actuator at an
** operating point (study/linear.h), as an ehalab.Linear object.
**
** The object holds the eha_linear (it keeps no reference to the actuator:
** the linearisation worked on a copy, and the names it keeps are the
** architectures' static ones).  As for a result, methods and computed fields
** share __index: a method name gives the method, a field name a fresh table.
*/
#include <math.h>
#include <string.h>

#include "core/suggest.h"
#include "lua/l_actuator.h"
#include "lua/lx.h"
#include "study/linear.h"

#define LX_LINEAR "ehalab.Linear"
#define PI 3.14159265358979323846

static eha_linear *check_linear(lua_State *L, int idx)
{
	return luaL_checkudata(L, idx, LX_LINEAR);
}

/* the dimension of an open-loop command (what the drive takes, as act:run's
   mode = "open"), and the nominal size its step is scaled by: the one of the
   state it drives (the speed's 100 rad/s, the PWM voltage's 10 V, 1 % of the
   servopump's displacement; 1 V of a servo valve) */
static const eha_dim *open_dim(const lx_actuator *a, const char **unit, double *scale)
{
	if (a->is_cva) {
		*unit = "a servo valve command, e.g. \"2 V\"";
		*scale = 1.0;
		return &EHA_DIM_VOLTAGE;
	}
	if (a->hyd.pump_ops->variable) {
		*unit = "a servopump displacement, e.g. \"1 cm3/rev\"";
		*scale = 0.01 * a->hyd.plin.displacement;
		return &EHA_DIM_DISPLACEMENT;
	}
	if (a->hyd.motor_ops->input == EHA_MOTOR_VOLTAGE) {
		*unit = "a motor voltage, e.g. \"100 V\"";
		*scale = 10.0;
		return &EHA_DIM_VOLTAGE;
	}
	*unit = "a motor speed, e.g. \"1000 rpm\"";
	*scale = 100.0;
	return &EHA_DIM_FREQ;
}

static const char *const lin_known[] = { "at", "load", "outputs", "friction", "deadband", "mode", "rel_step", NULL };

/*
** act:linearize{ at = "0 mm", load = "0 N", outputs = { "x" }, friction = "sliding" | "operating_point",
**                deadband = "outside" | "operating_point", mode = "position" | "open", rel_step = 1e-6 }
*/
static int act_linearize(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	lx_no_nested_run(L, "act:linearize");
	if (lua_isnoneornil(L, 2)) {
		lua_settop(L, 1);
		lua_newtable(L);
	}
	luaL_checktype(L, 2, LUA_TTABLE);
	lua_settop(L, 2);
	lx_check_keys(L, 2, "linearize", lin_known, 0);
	eha_system *sys = lx_actuator_system(a);
	const eha_cylinder *cyl = &lx_actuator_rod(a)->cyl;
	eha_lin_opts o;
	memset(&o, 0, sizeof o);

	lua_getfield(L, 2, "mode");
	const char *mode = lx_optcstring(L, -1, "position", "linearize: 'mode'");
	if (strcmp(mode, "position") && strcmp(mode, "open"))
		return lx_error(L, "linearize: 'mode' must be \"position\" (closed loop: 'at' is the position command) or "
		                "\"open\" (open loop: 'at' is the drive's own input), got \"%s\"", mode);
	o.open_loop = strcmp(mode, "open") == 0;
	lua_pop(L, 1);

	lua_getfield(L, 2, "friction");
	const char *fr = lx_optcstring(L, -1, "sliding", "linearize: 'friction'");
	if (strcmp(fr, "sliding") == 0)
		o.friction = EHA_LIN_SLIDING;
	else if (strcmp(fr, "operating_point") == 0)
		o.friction = EHA_LIN_AS_IS;
	else
		return lx_error(L, "linearize: 'friction' must be \"sliding\" (a stuck rod or motor shaft taken as sliding: "
		                "the default) or \"operating_point\" (every part in the mode it is in there), got \"%s\"", fr);
	lua_pop(L, 1);

	lua_getfield(L, 2, "deadband");
	const char *db = lx_optcstring(L, -1, "outside", "linearize: 'deadband'");
	if (strcmp(db, "outside") && strcmp(db, "operating_point"))
		return lx_error(L, "linearize: 'deadband' must be \"outside\" (an error within the controller's deadband "
		                "taken outside it: the default) or \"operating_point\" (as it is there: no gain), got \"%s\"", db);
	o.deadband_as_is = strcmp(db, "operating_point") == 0;
	lua_pop(L, 1);

	/* the operating point: closed loop a position within the stroke (default
	   mid-stroke, or 0 when 0 is on the stroke), open loop the drive's input */
	if (o.open_loop) {
		const char *unit;
		const eha_dim *dim = open_dim(a, &unit, &o.command_scale);
		lua_getfield(L, 2, "at");
		if (!lua_isnil(L, -1)) {
			eha_err err;
			if (lx_quantity(L, -1, dim, 0, "linearize: option 'at' (open loop: the drive's input)", &o.command, &err) < 0)
				return lx_error(L, "%s; expected %s", err.msg, unit);
		}
		lua_pop(L, 1);
	} else {
		double mid = cyl->x_min <= 0.0 && cyl->x_max >= 0.0 ? 0.0 : 0.5 * (cyl->x_min + cyl->x_max);
		o.command = lx_opt_field(L, 2, "at", &EHA_DIM_LENGTH, mid, "linearize");
		if (!(o.command >= cyl->x_min && o.command <= cyl->x_max))
			return lx_error(L, "linearize: 'at' = %g mm is outside the stroke [%g, %g] mm", o.command * 1e3,
			                cyl->x_min * 1e3, cyl->x_max * 1e3);
	}
	o.load = lx_opt_field(L, 2, "load", &EHA_DIM_FORCE, 0.0, "linearize");
	if (!isfinite(o.load))
		return lx_error(L, "linearize: 'load' = %g N must be finite", o.load);
	o.rel_step = lx_opt_field(L, 2, "rel_step", &EHA_DIM_NONE, EHA_LIN_STEP, "linearize");
	if (!(o.rel_step >= 1e-9 && o.rel_step <= 1e-3))
		return lx_error(L, "linearize: 'rel_step' = %g is out of range (accepted: 1e-9 .. 1e-3)", o.rel_step);

	/* the outputs: a list of channel names, or one name */
	lua_getfield(L, 2, "outputs");
	if (lua_isstring(L, -1)) {
		o.noutputs = 1;
		o.outputs[0] = lua_tostring(L, -1);
	} else if (lua_istable(L, -1)) {
		int no = (int)luaL_len(L, -1);
		if (no < 1 || no > EHA_LIN_MAX_OUT)
			return lx_error(L, "linearize: 'outputs' must list 1 to %d channel names, got %d", EHA_LIN_MAX_OUT, no);
		for (int k = 0; k < no; k++) {
			lua_rawgeti(L, -1, k + 1);
			if (lua_type(L, -1) != LUA_TSTRING)
				return lx_error(L, "linearize: 'outputs'[%d] must be a channel name, got a %s", k + 1, luaL_typename(L, -1));
			o.outputs[k] = lua_tostring(L, -1);
			lua_pop(L, 1);     /* the string stays alive in the table, which stays on the stack */
		}
		o.noutputs = no;
	} else if (!lua_isnil(L, -1))
		return lx_error(L, "linearize: 'outputs' must be a list of channel names (e.g. { \"x\", \"p_A\" }), got a %s",
		                luaL_typename(L, -1));

	if (a->lua_control && !o.open_loop)
		return lx_error(L, "linearize: a control.lua law is discrete and runs in Lua: it has no linear model "
		                "(linearise with control.p, control.pi or control.pid, or with mode = \"open\")");
	eha_linear *lin = lua_newuserdatauv(L, sizeof *lin, 0);
	eha_err err;
	if (eha_linearize(sys, &o, lin, &err) < 0)
		return lx_raise(L, &err);
	luaL_setmetatable(L, LX_LINEAR);
	return 1;
}

/* ------------------------------------------------------------ the object */

static void push_row(lua_State *L, const double *v, int n)
{
	lua_createtable(L, n, 0);
	for (int i = 0; i < n; i++) {
		lua_pushnumber(L, v[i]);
		lua_rawseti(L, -2, i + 1);
	}
}

static void push_names(lua_State *L, const eha_channel *ch, int n)
{
	lua_createtable(L, n, 0);
	for (int i = 0; i < n; i++) {
		lua_pushstring(L, ch[i].name);
		lua_rawseti(L, -2, i + 1);
	}
}

static const char *const input_names[EHA_LIN_NIN] = { "command", "load" };

static void push_number_or_nil(lua_State *L, double v)
{
	if (isnan(v))
		lua_pushnil(L);
	else
		lua_pushnumber(L, v);
}

static void push_eigen(lua_State *L, const eha_linear *lin)
{
	lua_createtable(L, lin->n, 0);
	for (int k = 0; k < lin->n; k++) {
		const eha_lin_mode *e = &lin->eig[k];
		lua_createtable(L, 0, 10);
		lua_pushnumber(L, e->re);
		lua_setfield(L, -2, "re");
		lua_pushnumber(L, e->im);
		lua_setfield(L, -2, "im");
		lua_pushnumber(L, e->wn);
		lua_setfield(L, -2, "wn");
		lua_pushnumber(L, e->f);
		lua_setfield(L, -2, "f");
		push_number_or_nil(L, e->zeta);
		lua_setfield(L, -2, "zeta");
		push_number_or_nil(L, e->tau);
		lua_setfield(L, -2, "tau");
		lua_pushstring(L, lin->states[e->state].name);
		lua_setfield(L, -2, "state");
		lua_pushstring(L, lin->states[e->participant].name);
		lua_setfield(L, -2, "participant");
		lua_createtable(L, 0, lin->n);
		for (int i = 0; i < lin->n; i++) {
			lua_pushnumber(L, lin->participation[k][i]);
			lua_setfield(L, -2, lin->states[i].name);
		}
		lua_setfield(L, -2, "participation");
		lua_createtable(L, 0, lin->n);       /* |v_i| / nominal_i, 1 at the dominant state */
		for (int i = 0; i < lin->n; i++) {
			lua_pushnumber(L, hypot(lin->vec_re[k][i], lin->vec_im[k][i]) / lin->nominal[i]);
			lua_setfield(L, -2, lin->states[i].name);
		}
		lua_setfield(L, -2, "shape");
		lua_rawseti(L, -2, k + 1);
	}
}

static int l_index(lua_State *L)
{
	eha_linear *lin = check_linear(L, 1);
	const char *key = luaL_checkstring(L, 2);
	/* a method */
	luaL_getmetatable(L, LX_LINEAR);
	lua_getfield(L, -1, "methods");
	lua_getfield(L, -1, key);
	if (!lua_isnil(L, -1))
		return 1;
	lua_pop(L, 3);
	const int n = lin->n, no = lin->no;
	if (strcmp(key, "states") == 0)
		push_names(L, lin->states, n);
	else if (strcmp(key, "outputs") == 0)
		push_names(L, lin->outputs, no);
	else if (strcmp(key, "inputs") == 0) {
		lua_createtable(L, EHA_LIN_NIN, 0);
		for (int u = 0; u < EHA_LIN_NIN; u++) {
			lua_pushstring(L, input_names[u]);
			lua_rawseti(L, -2, u + 1);
		}
	} else if (strcmp(key, "A") == 0 || strcmp(key, "B") == 0 || strcmp(key, "C") == 0 || strcmp(key, "D") == 0) {
		int rows = key[0] == 'A' || key[0] == 'B' ? n : no;
		lua_createtable(L, rows, 0);
		for (int i = 0; i < rows; i++) {
			switch (key[0]) {
			case 'A': push_row(L, lin->A[i], n); break;
			case 'B': push_row(L, lin->B[i], EHA_LIN_NIN); break;
			case 'C': push_row(L, lin->C[i], n); break;
			default: push_row(L, lin->D[i], EHA_LIN_NIN); break;
			}
			lua_rawseti(L, -2, i + 1);
		}
	} else if (strcmp(key, "modes") == 0)
		lua_pushstring(L, lin->modes);
	else if (strcmp(key, "friction") == 0)
		lua_pushstring(L, lin->friction == EHA_LIN_SLIDING ? "sliding" : "operating_point");
	else if (strcmp(key, "deadband") == 0)
		lua_pushstring(L, lin->deadband_as_is ? "operating_point" : "outside");
	else if (strcmp(key, "mode") == 0)
		lua_pushstring(L, lin->open_loop ? "open" : "position");
	else if (strcmp(key, "architecture") == 0)
		lua_pushstring(L, lin->architecture);
	else if (strcmp(key, "at") == 0)
		lua_pushnumber(L, lin->u0[EHA_LIN_COMMAND]);
	else if (strcmp(key, "load") == 0)
		lua_pushnumber(L, lin->u0[EHA_LIN_LOAD]);
	else if (strcmp(key, "operating_point") == 0 || strcmp(key, "steps") == 0 || strcmp(key, "rates") == 0) {
		const double *v = key[0] == 'o' ? lin->y0 : key[0] == 's' ? lin->h : lin->ydot0;
		lua_createtable(L, 0, n);
		for (int i = 0; i < n; i++) {
			lua_pushnumber(L, v[i]);
			lua_setfield(L, -2, lin->states[i].name);
		}
	} else if (strcmp(key, "output_values") == 0) {
		lua_createtable(L, 0, no);
		for (int k = 0; k < no; k++) {
			lua_pushnumber(L, lin->z0[k]);
			lua_setfield(L, -2, lin->outputs[k].name);
		}
	} else if (strcmp(key, "eigen") == 0)
		push_eigen(L, lin);
	else if (strcmp(key, "stats") == 0) {
		lua_createtable(L, 0, 2);
		lua_pushinteger(L, lin->evals);
		lua_setfield(L, -2, "evaluations");
		lua_pushnumber(L, lin->wall_time);
		lua_setfield(L, -2, "wall_time");
	} else {
		static const char *const fields[] = { "states", "inputs", "outputs", "A", "B", "C", "D", "modes", "friction",
		                                      "deadband", "mode", "architecture", "at", "load", "operating_point", "output_values",
		                                      "steps", "rates", "eigen", "stats", "bode", NULL };
		eha_suggest sg;
		eha_suggest_init(&sg, key);
		for (int i = 0; fields[i]; i++)
			eha_suggest_add(&sg, fields[i]);
		const char *best = eha_suggest_best(&sg);
		if (best)
			return lx_error(L, "linear model: no field '%s' (did you mean '%s'?)", key, best);
		return lx_error(L, "linear model: no field '%s' (fields: states, inputs, outputs, A, B, C, D, modes, friction, "
		                "deadband, mode, architecture, at, load, operating_point, output_values, steps, rates, eigen, stats; "
		                "method bode)", key);
	}
	return 1;
}

/* the index of name in the list of n channel names (or input names), -1 if absent; suggest otherwise */
static int pick(lua_State *L, const char *what, const char *name, const char *const *names, int n)
{
	for (int k = 0; k < n; k++)
		if (strcmp(names[k], name) == 0)
			return k;
	eha_suggest sg;
	eha_suggest_init(&sg, name);
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	for (int k = 0; k < n; k++) {
		eha_suggest_add(&sg, names[k]);
		if (k)
			luaL_addstring(&b, ", ");
		luaL_addstring(&b, names[k]);
	}
	luaL_pushresult(&b);
	const char *best = eha_suggest_best(&sg);
	char hint[96] = "";
	if (best)
		snprintf(hint, sizeof hint, " (did you mean '%s'?)", best);
	return lx_error(L, "bode: unknown %s '%s'%s; the linear model has %s", what, name, hint, lua_tostring(L, -1));
}

static const char *const bode_known[] = { "input", "output", NULL };

/*
** lin:bode(frequencies [, { input = "command", output = <the first output> }])
**   -> { frequency = {...}, gain = {...}, gain_db = {...}, phase = {...}, input =, output = }
*/
static int l_bode(lua_State *L)
{
	eha_linear *lin = check_linear(L, 1);
	if (lua_type(L, 2) != LUA_TTABLE)
		return lx_error(L, "bode: expected a list of frequencies (Hz, or strings with units), got a %s",
		                luaL_typename(L, 2));
	int input = EHA_LIN_COMMAND, output = 0;
	if (!lua_isnoneornil(L, 3)) {
		luaL_checktype(L, 3, LUA_TTABLE);
		lx_check_keys(L, 3, "bode", bode_known, 0);
		lua_getfield(L, 3, "input");
		if (!lua_isnil(L, -1))
			input = pick(L, "input", lx_checkcstring(L, -1, "bode: 'input'", NULL), input_names, EHA_LIN_NIN);
		lua_pop(L, 1);
		lua_getfield(L, 3, "output");
		if (!lua_isnil(L, -1)) {
			const char *names[EHA_LIN_MAX_OUT];
			for (int k = 0; k < lin->no; k++)
				names[k] = lin->outputs[k].name;
			output = pick(L, "output", lx_checkcstring(L, -1, "bode: 'output'", NULL), names, lin->no);
		}
		lua_pop(L, 1);
	}
	int nf = (int)luaL_len(L, 2);
	if (nf < 1)
		return lx_error(L, "bode: the frequency list is empty (give at least one frequency > 0 Hz)");
	if (nf > 1000000)
		return lx_error(L, "bode: %d frequencies are too many (at most 1000000)", nf);
	double *buf = lua_newuserdatauv(L, sizeof(double) * 4 * (size_t)nf, 0);
	double *f = buf, *g = buf + nf, *gdb = buf + 2 * nf, *ph = buf + 3 * nf;
	for (int k = 0; k < nf; k++) {
		lua_rawgeti(L, 2, k + 1);
		char what[64];
		snprintf(what, sizeof what, "bode: frequency %d", k + 1);
		eha_err err;
		if (lx_quantity(L, -1, &EHA_DIM_FREQ, 0, what, &f[k], &err) < 0)
			return lx_raise(L, &err);
		/* in Hz: an angular rate (rad/s, rpm) is refused rather than guessed
		   (ehalab.test's Bode bounds do the same) */
		eha_quantity q;
		if (lua_type(L, -1) == LUA_TSTRING && eha_units_parse(lua_tostring(L, -1), &q, NULL) == 0 && q.has_angle)
			return lx_error(L, "bode: frequency %d: give it in Hz (a number or \"10 Hz\"): '%s' is an angular rate "
			                "(%.6g Hz)", k + 1, lua_tostring(L, -1), f[k] / (2.0 * PI));
		lua_pop(L, 1);
		if (!(f[k] > 0.0) || !isfinite(f[k]))
			return lx_error(L, "bode: frequency %d = %g Hz must be > 0 Hz and finite", k + 1, f[k]);
	}
	eha_err err;
	if (eha_linear_bode(lin, input, output, f, nf, g, gdb, ph, &err) < 0)
		return lx_raise(L, &err);
	lua_createtable(L, 0, 6);
	push_row(L, f, nf);
	lua_setfield(L, -2, "frequency");
	push_row(L, g, nf);
	lua_setfield(L, -2, "gain");
	push_row(L, gdb, nf);
	lua_setfield(L, -2, "gain_db");
	push_row(L, ph, nf);
	lua_setfield(L, -2, "phase");
	lua_pushstring(L, input_names[input]);
	lua_setfield(L, -2, "input");
	lua_pushstring(L, lin->outputs[output].name);
	lua_setfield(L, -2, "output");
	return 1;
}

static int l_tostring(lua_State *L)
{
	eha_linear *lin = check_linear(L, 1);
	lua_pushfstring(L, "ehalab.Linear(%s, %d states, %s)", lin->architecture, lin->n,
	                lin->friction == EHA_LIN_SLIDING ? "sliding" : "operating_point");
	return 1;
}

/* the metatable, made at the first linearisation */
static int linearize(lua_State *L)
{
	if (luaL_newmetatable(L, LX_LINEAR)) {
		lua_pushcfunction(L, l_index);
		lua_setfield(L, -2, "__index");
		lua_pushcfunction(L, l_tostring);
		lua_setfield(L, -2, "__tostring");
		lua_pushliteral(L, LX_LINEAR);
		lua_setfield(L, -2, "__metatable");
		lua_createtable(L, 0, 1);
		lua_pushcfunction(L, l_bode);
		lua_setfield(L, -2, "bode");
		lua_setfield(L, -2, "methods");
	}
	lua_pop(L, 1);
	return act_linearize(L);
}

const luaL_Reg lx_linear_methods[] = {
	{ "linearize", linearize },
	{ NULL, NULL }
};
