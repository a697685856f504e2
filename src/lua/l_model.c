/*
** l_model.c -- component constructors and the actuator builder.
**
** A component constructor (eha.motor.lag2{...}, eha.cylinder{...}, ...)
** validates its table at once -- so an error points at the line that wrote
** it -- and returns a normalised copy: a table with `kind` and every
** parameter in SI.  eha.actuator{...} reads those tables again into the C
** structs of the architecture.  Parameters are described once, in the model
** layer's eha_param tables; this file only walks them.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lua/l_actuator.h"
#include "lua/lx.h"
#include "model/registry.h"

/*
** Lengths of lists are raw (lua_rawlen): luaL_len honours __len, which may
** answer differently each time -- a map was sized from one answer and copied
** with another (a heap overflow).  Tables with __len or __index are refused
** where they come in (lx_check_plain); the raw length keeps the sizing and
** the copying of what is read consistent in any case.
*/
static lua_Integer rawlen(lua_State *L, int idx)
{
	return lua_istable(L, idx) ? (lua_Integer)lua_rawlen(L, idx) : 0;
}

/* ------------------------------------------------------------------ kinds */

/*
** The kinds come from the registry (model/registry.h): one constructor per
** row, its parameters read through the row's table.  What a Lua table holds
** beyond plain parameters -- nested tables and functions -- is the binding's
** business: those few kinds have a row here, with the fields they take and
** the function that reads them.
*/
typedef struct lx_kind_lua {
	const char *name;                      /* "pump.map" */
	const char *const *extra;              /* fields besides the parameters, read by `nested` */
	/* normalise the nested fields of the table at src into the table at dst */
	void (*nested)(lua_State *L, int src, int dst);
	int params_nested;                     /* the parameters are in the nested sets, not flat (friction.lugre) */
	/* building an actuator: after the parameters of the normalised table at
	   comp are in obj, the arrays of its nested tables into the actuator */
	void (*load)(lua_State *L, int comp, lx_actuator *a, void *obj);
} lx_kind_lua;

static void lugre_nested(lua_State *L, int src, int dst);
static void pump_nested(lua_State *L, int src, int dst);
static void cylinder_nested(lua_State *L, int src, int dst);
static void law_nested(lua_State *L, int src, int dst);
static void fluid_nested(lua_State *L, int src, int dst);
static void induction_nested(lua_State *L, int src, int dst);
static void pump_map_load(lua_State *L, int comp, lx_actuator *a, void *obj);
static void pump_gear_load(lua_State *L, int comp, lx_actuator *a, void *obj);
static void induction_load(lua_State *L, int comp, lx_actuator *a, void *obj);
static void lugre_load(lua_State *L, int comp, lx_actuator *a, void *obj);

static const char *const pump_extra[] = { "kind", "flow_map", "torque_map", "speed_map", NULL };
static const char *const cyl_extra[] = { "kind", "friction", NULL };
static const char *const kind_extra[] = { "kind", NULL };
static const char *const lugre_extra[] = { "kind", "positive", "negative", NULL };
static const char *const law_extra[] = { "kind", "law", NULL };
static const char *const fluid_extra[] = { "kind", "temperature", "viscosity", "kinematic_viscosity", "viscosity_table", NULL };
/* the fluid's own parameters, seen from its viscosity part */
static const char *const visc_extra[] = { "kind", "bulk_modulus", "density", "ambient_pressure", "vapour_pressure",
                                          "gas_release_pressure", "gas_fraction", "viscosity_table", NULL };
static const char *const curve_extra[] = { "kind", "curve", NULL };

static const lx_kind_lua lua_kinds[] = {
	{ "fluid", fluid_extra, fluid_nested, 0, NULL },
	{ "pump.map", pump_extra, pump_nested, 0, pump_map_load },
	{ "pump.gear", kind_extra, NULL, 0, pump_gear_load },
	{ "cylinder", cyl_extra, cylinder_nested, 0, NULL },
	{ "friction.lugre", lugre_extra, lugre_nested, 1, lugre_load },
	{ "control.lua", law_extra, law_nested, 0, NULL },
	{ "motor.induction", curve_extra, induction_nested, 0, induction_load },
};

static const lx_kind_lua plain_kind = { NULL, kind_extra, NULL, 0, NULL };

/* the binding's part of a kind: its row above, or plain parameters */
static const lx_kind_lua *lua_part(const eha_component_desc *k)
{
	for (size_t i = 0; i < sizeof lua_kinds / sizeof lua_kinds[0]; i++)
		if (strcmp(lua_kinds[i].name, k->name) == 0)
			return &lua_kinds[i];
	return &plain_kind;
}

/* a kind of the registry by name (a part such as "fluid.viscosity" is not one), or NULL */
static const eha_component_desc *find_kind(const char *name)
{
	const eha_component_desc *k = eha_kind_find(name);
	return k != NULL && k->family != NULL ? k : NULL;
}

/* a scratch struct big enough for any component (registry.h; test_model checks every kind fits) */
typedef union lx_scratch {
	unsigned char bytes[EHA_KIND_MAX_SIZE];
	double align_d;
	void *align_p;
} lx_scratch;

/* read the table at src as a component of kind k; push its normalised copy */
static void normalise(lua_State *L, int src, const eha_component_desc *k)
{
	const lx_kind_lua *lk = lua_part(k);
	src = lua_absindex(L, src);
	lua_newtable(L);
	int dst = lua_gettop(L);
	if (!lk->params_nested) {
		lx_scratch obj;
		if (k->size > sizeof obj)
			lx_error(L, "%s: internal: the struct (%zu bytes) is larger than EHA_KIND_MAX_SIZE", k->name, k->size);
		memset(&obj, 0, sizeof obj);
		lx_read_params(L, src, k, &obj, lk->extra);
		lx_warn_implausible(L, src, k, &obj);
		for (int i = 0; i < k->nparams; i++) {
			double v = *eha_param_ptr(&obj, &k->params[i]);
			if (isnan(v))
				continue;
			lua_pushnumber(L, v);
			lua_setfield(L, dst, k->params[i].name);
		}
	}
	if (lk->nested)
		lk->nested(L, src, dst);
	lua_pushstring(L, k->name);
	lua_setfield(L, dst, "kind");
	luaL_setmetatable(L, LX_COMPONENT);
}

/* whether the value at idx is a component a constructor made (it carries their metatable) */
static int is_component(lua_State *L, int idx)
{
	if (!lua_istable(L, idx) || !lua_getmetatable(L, idx))
		return 0;
	luaL_getmetatable(L, LX_COMPONENT);
	int same = lua_rawequal(L, -1, -2);
	lua_pop(L, 2);
	return same;
}

/* eha.<family>.<kind>{...}: the closure's upvalue is the kind's record */
static int l_component(lua_State *L)
{
	const eha_component_desc *k = lua_touserdata(L, lua_upvalueindex(1));
	if (!lua_istable(L, 1))
		return lx_error(L, "%s: expected a table of parameters, e.g. eha.%s{ ... }", k->name, k->name);
	if (is_component(L, 1)) {
		lua_getfield(L, 1, "kind");
		if (lua_type(L, -1) == LUA_TSTRING && strcmp(lua_tostring(L, -1), k->name) == 0) {
			lua_pop(L, 1);
			lua_settop(L, 1);        /* already normalised */
			return 1;
		}
		lua_pop(L, 1);
	}
	normalise(L, 1, k);
	return 1;
}

/* the kind's parameter descriptors: part 0 its own, part 1 its second table (the fluid's viscosity); NULL when none */
const eha_component_desc *lx_kind_desc(const char *kind, int part)
{
	const eha_component_desc *k = find_kind(kind);
	if (k == NULL)
		return NULL;
	return part == 0 ? k : part == 1 ? k->more : NULL;
}

/* lua_CFunction: (kind, table) -> the table read as that kind, as its constructor would (act:with) */
int lx_build_component(lua_State *L)
{
	const char *kind = lx_checkcstring(L, 1, "component kind", NULL);
	const eha_component_desc *k = find_kind(kind);
	if (!lua_istable(L, 2))
		return lx_error(L, "%s: expected a table of parameters, got a %s", kind, luaL_typename(L, 2));
	if (k == NULL)
		return lx_error(L, "unknown component kind '%s'", kind);
	normalise(L, 2, k);
	return 1;
}

/* -------------------------------------------------------------- friction */

static void lugre_set(lua_State *L, int src, const char *which, int dst)
{
	eha_lugre_set s;
	char name[64];
	eha_component_desc d = eha_lugre_set_desc;
	snprintf(name, sizeof name, "friction.lugre (%s)", which);
	d.name = name;
	lx_read_params(L, src, &d, &s, kind_extra);
	lx_warn_implausible(L, src, &d, &s);
	lx_push_params(L, &eha_lugre_set_desc, &s);
	lua_setfield(L, dst, which);
}

/* either positive = {...}, negative = {...}, or one flat set for both directions */
static void lugre_nested(lua_State *L, int src, int dst)
{
	lua_getfield(L, src, "positive");
	lua_getfield(L, src, "negative");
	int have_pos = !lua_isnil(L, -2), have_neg = !lua_isnil(L, -1);
	if (have_pos != have_neg)
		lx_error(L, "friction.lugre: give both 'positive' and 'negative' parameter sets, or one flat set");
	if (have_pos) {
		lua_pushnil(L);
		while (lua_next(L, src)) {
			const char *key = lx_tokey(L, -2, "friction.lugre");
			if (key == NULL || (strcmp(key, "positive") && strcmp(key, "negative") && strcmp(key, "kind")))
				lx_error(L, "friction.lugre: with 'positive' and 'negative' sets, put '%s' inside them",
				         key ? key : luaL_typename(L, -2));
			lua_pop(L, 1);
		}
		lugre_set(L, lua_absindex(L, -2), "positive", dst);
		lugre_set(L, lua_absindex(L, -1), "negative", dst);
	} else {
		lugre_set(L, src, "positive", dst);
		lugre_set(L, src, "negative", dst);
	}
	lua_pop(L, 2);
}

static void cylinder_nested(lua_State *L, int src, int dst)
{
	lua_getfield(L, src, "friction");
	if (!lua_isnil(L, -1)) {
		if (!luaL_testudata(L, -1, LX_COMPONENT) && !lua_istable(L, -1))
			lx_error(L, "cylinder: 'friction' must be a friction law, e.g. eha.friction.lugre{...}");
		lua_getfield(L, -1, "kind");
		const char *kind = lua_type(L, -1) == LUA_TSTRING ? lx_checkcstring(L, -1, "cylinder: friction kind", NULL) : NULL;
		if (kind == NULL || (strcmp(kind, "friction.lugre") && strcmp(kind, "friction.coulomb") &&
		                     strcmp(kind, "friction.stribeck")))
			lx_error(L, "cylinder: 'friction' must be made by eha.friction.lugre{...}, .coulomb{...} "
			         "or .stribeck{...} (got %s)", kind ? kind : "a plain table");
		lua_pop(L, 1);
		lua_setfield(L, dst, "friction");
	} else
		lua_pop(L, 1);
}

/* control.lua{ law = function(t, m) ... return u end, sample_rate = ..., <gain> = ... } */
static void law_nested(lua_State *L, int src, int dst)
{
	lua_getfield(L, src, "law");
	if (!lua_isfunction(L, -1))
		lx_error(L, "control.lua: 'law' must be a function(t, m) returning the controller output in m "
		         "(got %s)", luaL_typename(L, -1));
	lua_setfield(L, dst, "law");
}

/*
** A list field of SI numbers (or strings with units of dimension dim) into a
** new Lua array at the top; at least 2 entries.
*/
static int number_list(lua_State *L, int t, const char *field, const eha_dim *dim, const char *where)
{
	lua_getfield(L, t, field);
	if (!lua_istable(L, -1))
		lx_error(L, "%s: '%s' must be a list of numbers", where, field);
	lx_check_plain(L, -1, where);
	int n = (int)rawlen(L, -1);
	if (n < 2)
		lx_error(L, "%s: '%s' needs at least 2 points, got %d", where, field, n);
	lua_createtable(L, n, 0);
	for (int i = 1; i <= n; i++) {
		char what[128];
		double v;
		eha_err err;
		snprintf(what, sizeof what, "%s: %s[%d]", where, field, i);
		lua_rawgeti(L, -2, i);
		if (lx_quantity(L, -1, dim, 0, what, &v, &err) < 0)
			lx_raise(L, &err);
		if (!isfinite(v))
			lx_error(L, "%s is not a finite number", what);
		if (!lx_number_ok(v))
			lx_error(L, "%s = %g is subnormal (below 2.2e-308): no physical value", what, v);
		lua_pop(L, 1);
		lua_pushnumber(L, v);
		lua_rawseti(L, -2, i);
	}
	lua_remove(L, -2);
	return n;
}

/* copy a normalised list field into C doubles (n entries at most); returns the count */
static int copy_list(lua_State *L, int t, const char *field, double *dst, int n)
{
	lua_getfield(L, t, field);
	int len = (int)rawlen(L, -1);
	for (int i = 0; i < len && i < n; i++) {
		lua_rawgeti(L, -1, i + 1);
		dst[i] = lua_tonumber(L, -1);
		lua_pop(L, 1);
	}
	lua_pop(L, 1);
	return len;
}

#define LX_CURVE_MAX 256   /* points of a user curve or viscosity table */

/*
** The oil's viscosity parameters and optional table, read with the
** fluid.viscosity descriptor and checked now, including the temperature
** against the table (so that a temperature outside it is reported at the
** line that set it).  viscosity_table = { temperature = {...}, viscosity = {...} }.
*/
static void fluid_nested(lua_State *L, int src, int dst)
{
	eha_viscosity v;
	double tx[LX_CURVE_MAX], ty[LX_CURVE_MAX];
	eha_err err;
	memset(&v, 0, sizeof v);
	eha_component_desc d = eha_viscosity_desc;
	d.name = "fluid";
	d.check = NULL;                   /* run below, with the table */
	lx_read_params(L, src, &d, &v, visc_extra);
	lx_warn_implausible(L, src, &d, &v);
	if (lua_getfield(L, src, "viscosity_table") != LUA_TNIL) {
		if (!lua_istable(L, -1))
			lx_error(L, "fluid: 'viscosity_table' must be { temperature = {...}, viscosity = {...} }");
		int tab = lua_gettop(L);
		lua_newtable(L);
		int n = number_list(L, tab, "temperature", &EHA_DIM_TEMPERATURE, "fluid: viscosity_table");
		lua_setfield(L, -2, "temperature");
		if (number_list(L, tab, "viscosity", &EHA_DIM_VISCOSITY_DYN, "fluid: viscosity_table") != n)
			lx_error(L, "fluid: viscosity_table: 'temperature' and 'viscosity' must have as many points");
		lua_setfield(L, -2, "viscosity");
		if (n > LX_CURVE_MAX)
			lx_error(L, "fluid: viscosity_table has %d points, at most %d", n, LX_CURVE_MAX);
		copy_list(L, -1, "temperature", tx, n);
		copy_list(L, -1, "viscosity", ty, n);
		v.table = (eha_table1){ n, tx, ty };
		lua_setfield(L, dst, "viscosity_table");
	}
	lua_pop(L, 1);
	if (eha_viscosity_desc.check(&v, &err) < 0 ||
	    eha_viscosity_check_temperature(&v, v.temperature, &err) < 0)
		lx_raise(L, &err);
	lx_push_params(L, &eha_viscosity_desc, &v);
	lua_pushnil(L);
	while (lua_next(L, -2)) {           /* merge into dst */
		lua_pushvalue(L, -2);
		lua_insert(L, -2);
		lua_settable(L, dst);
	}
	lua_pop(L, 1);
}

/* curve = { speed = {n/n_syn ...}, torque = {M/M_k ...} }: checked with the motor's other parameters */
static void induction_nested(lua_State *L, int src, int dst)
{
	if (lua_getfield(L, src, "curve") == LUA_TNIL) {
		lua_pop(L, 1);
		return;
	}
	if (!lua_istable(L, -1))
		lx_error(L, "motor.induction: 'curve' must be { speed = {n/n_syn ...}, torque = {M/M_k ...} }");
	int tab = lua_gettop(L);
	lua_newtable(L);
	int n = number_list(L, tab, "speed", &EHA_DIM_NONE, "motor.induction: curve");
	lua_setfield(L, -2, "speed");
	if (number_list(L, tab, "torque", &EHA_DIM_NONE, "motor.induction: curve") != n)
		lx_error(L, "motor.induction: curve: 'speed' and 'torque' must have as many points");
	lua_setfield(L, -2, "torque");
	if (n > LX_CURVE_MAX)
		lx_error(L, "motor.induction: curve has %d points, at most %d", n, LX_CURVE_MAX);
	double cx[LX_CURVE_MAX], cy[LX_CURVE_MAX];
	copy_list(L, -1, "speed", cx, n);
	copy_list(L, -1, "torque", cy, n);
	eha_motor_induction m;
	eha_err err;
	memset(&m, 0, sizeof m);
	lx_read_params(L, src, &eha_motor_induction_desc, &m, curve_extra);
	m.curve = (eha_table1){ n, cx, cy };
	if (eha_induction_check_curve(&m, &err) < 0)
		lx_raise(L, &err);
	lua_setfield(L, dst, "curve");
	lua_pop(L, 1);
}

/* ------------------------------------------------------------ pump maps */

typedef struct map_axes {
	const char *map, *xname, *yname, *zname;
	const eha_dim *xdim, *ydim, *zdim;
} map_axes;

static const map_axes flow_axes = { "flow_map", "speed", "pressure", "flow", &EHA_DIM_FREQ, &EHA_DIM_PRESSURE, &EHA_DIM_FLOW };
static const map_axes torque_axes = { "torque_map", "speed", "pressure", "torque", &EHA_DIM_FREQ, &EHA_DIM_PRESSURE, &EHA_DIM_TORQUE };
static const map_axes speed_axes = { "speed_map", "flow", "pressure", "speed", &EHA_DIM_FLOW, &EHA_DIM_PRESSURE, &EHA_DIM_FREQ };

/* the scale of plain numbers in the map's units = { axis = "unit" } table, 1 if absent */
static double unit_scale(lua_State *L, int map, const char *axis, const eha_dim *dim, const char *where)
{
	double scale = 1.0;
	lua_getfield(L, map, "units");
	if (lua_istable(L, -1)) {
		lx_check_plain(L, -1, where);
		lua_getfield(L, -1, axis);
		if (lua_type(L, -1) == LUA_TSTRING) {
			char what[128];
			eha_err err;
			snprintf(what, sizeof what, "%s: units.%s", where, axis);
			/* the whole unit, however long (a fixed buffer would cut it silently) */
			lua_pushfstring(L, "1 %s", lx_checkcstring(L, -1, what, NULL));
			if (lx_quantity(L, -1, dim, 0, what, &scale, &err) < 0)
				lx_raise(L, &err);
			lua_pop(L, 1);
		} else if (!lua_isnil(L, -1))
			lx_error(L, "%s: units.%s must be a unit string such as \"rpm\"", where, axis);
		lua_pop(L, 1);
	} else if (!lua_isnil(L, -1))
		lx_error(L, "%s: 'units' must be a table such as { speed = \"rpm\" }", where);
	lua_pop(L, 1);
	return scale;
}

/* one number of a map: plain (times the unit scale) or a string with units */
static double map_number(lua_State *L, int idx, const eha_dim *dim, double scale, const char *what)
{
	double v;
	eha_err err;
	if (lua_type(L, idx) == LUA_TNUMBER)
		v = lua_tonumber(L, idx) * scale;
	else if (lx_quantity(L, idx, dim, 0, what, &v, &err) < 0)
		lx_raise(L, &err);
	if (!isfinite(v))
		lx_error(L, "%s is not a finite number", what);
	if (!lx_number_ok(v))
		lx_error(L, "%s = %g is subnormal (below 2.2e-308): no physical value", what, v);
	return v;
}

/* read an axis list into a new Lua array of SI numbers at the top */
static int map_axis(lua_State *L, int map, const char *where, const char *axis, const eha_dim *dim)
{
	double scale = unit_scale(L, map, axis, dim, where);
	lua_getfield(L, map, axis);
	if (!lua_istable(L, -1))
		lx_error(L, "%s: axis '%s' is missing (a list of breakpoints)", where, axis);
	lx_check_plain(L, -1, where);
	int n = (int)rawlen(L, -1);
	if (n < 2)
		lx_error(L, "%s: axis '%s' needs at least 2 breakpoints, got %d", where, axis, n);
	lua_createtable(L, n, 0);
	double prev = -INFINITY;
	for (int i = 1; i <= n; i++) {
		char what[128];
		snprintf(what, sizeof what, "%s: %s[%d]", where, axis, i);
		lua_rawgeti(L, -2, i);
		double v = map_number(L, -1, dim, scale, what);
		lua_pop(L, 1);
		if (!(v > prev))
			lx_error(L, "%s: axis '%s' must be strictly increasing, but [%d] = %g follows [%d] = %g",
			         where, axis, i, v, i - 1, prev);
		prev = v;
		lua_pushnumber(L, v);
		lua_rawseti(L, -2, i);
	}
	lua_remove(L, -2);
	return n;
}

/* normalise the map in field m->map of src into dst[m->map] = { x=, y=, z= (row-major) } */
static void read_map(lua_State *L, int src, int dst, const map_axes *m, int required)
{
	char where[64];
	snprintf(where, sizeof where, "pump.map: %s", m->map);
	lua_getfield(L, src, m->map);
	if (lua_isnil(L, -1)) {
		if (required)
			lx_error(L, "pump.map: '%s' is required: { %s = {...}, %s = {...}, %s = {{...}, ...} }",
			         m->map, m->xname, m->yname, m->zname);
		lua_pop(L, 1);
		return;
	}
	if (!lua_istable(L, -1))
		lx_error(L, "%s must be a table { %s = {...}, %s = {...}, %s = {{...}, ...} }", where, m->xname, m->yname, m->zname);
	int map = lua_gettop(L);
	lx_check_plain(L, map, where);
	/* a map already normalised (x, y, z in SI, as act:spec() gives it): kept
	   as it is; load_pump checks it with the rest */
	if (lua_getfield(L, map, "x") == LUA_TTABLE && lua_getfield(L, map, "z") == LUA_TTABLE &&
	    lua_getfield(L, map, m->xname) == LUA_TNIL) {
		lua_pop(L, 3);
		lua_setfield(L, dst, m->map);
		return;
	}
	lua_settop(L, map);
	lua_pushnil(L);
	while (lua_next(L, map)) {
		const char *key = lx_tokey(L, -2, where);
		if (key == NULL)
			key = "?";
		if (strcmp(key, m->xname) && strcmp(key, m->yname) && strcmp(key, m->zname) && strcmp(key, "units"))
			lx_error(L, "%s: unknown field '%s' (known: %s, %s, %s, units)", where, key, m->xname, m->yname, m->zname);
		lua_pop(L, 1);
	}
	lua_newtable(L);
	int out = lua_gettop(L);
	int nx = map_axis(L, map, where, m->xname, m->xdim);
	lua_setfield(L, out, "x");
	int ny = map_axis(L, map, where, m->yname, m->ydim);
	lua_setfield(L, out, "y");
	double scale = unit_scale(L, map, m->zname, m->zdim, where);
	lua_getfield(L, map, m->zname);
	if (!lua_istable(L, -1) || (lx_check_plain(L, -1, where), (int)rawlen(L, -1) != nx))
		lx_error(L, "%s: '%s' must be a list of %d rows (one per %s breakpoint)", where, m->zname, nx, m->xname);
	lua_createtable(L, nx * ny, 0);
	for (int i = 1; i <= nx; i++) {
		lua_rawgeti(L, -2, i);
		if (!lua_istable(L, -1) || (lx_check_plain(L, -1, where), (int)rawlen(L, -1) != ny))
			lx_error(L, "%s: %s row %d must have %d values (one per %s breakpoint)", where, m->zname, i, ny, m->yname);
		for (int j = 1; j <= ny; j++) {
			char what[128];
			snprintf(what, sizeof what, "%s: %s[%d][%d]", where, m->zname, i, j);
			lua_rawgeti(L, -1, j);
			double v = map_number(L, -1, m->zdim, scale, what);
			lua_pop(L, 1);
			lua_pushnumber(L, v);
			lua_rawseti(L, -3, (i - 1) * ny + j);
		}
		lua_pop(L, 1);
	}
	lua_setfield(L, out, "z");
	lua_pop(L, 1);                   /* the raw values */
	lua_setfield(L, dst, m->map);
	lua_pop(L, 1);                   /* the raw map */
}

/* doubles needed by the C arrays of a normalised map field (0 if absent) */
static size_t map_size(lua_State *L, int comp, const char *field)
{
	size_t n = 0;
	if (lua_getfield(L, comp, field) == LUA_TTABLE) {
		lua_getfield(L, -1, "x");
		size_t nx = rawlen(L, -1);
		lua_getfield(L, -2, "y");
		size_t ny = rawlen(L, -1);
		lua_pop(L, 2);
		n = nx + ny + nx * ny;
	}
	lua_pop(L, 1);
	return n;
}

/* the numbers of list t[field] into dst, at most max of them (a longer list is the caller's error); their count */
static int copy_array(lua_State *L, int t, const char *field, double *dst, int max)
{
	lua_getfield(L, t, field);
	lua_Integer len = lua_istable(L, -1) ? rawlen(L, -1) : 0;
	if (len > max)
		len = max;
	for (lua_Integer i = 0; i < len; i++) {
		lua_rawgeti(L, -1, i + 1);
		dst[i] = lua_tonumber(L, -1);
		lua_pop(L, 1);
	}
	lua_pop(L, 1);
	return (int)len;
}

/* the length of list t[field], 0 when it is not a list */
static lua_Integer list_len(lua_State *L, int t, const char *field)
{
	lua_getfield(L, t, field);
	lua_Integer n = lua_istable(L, -1) ? rawlen(L, -1) : 0;
	lua_pop(L, 1);
	return n;
}

/*
** The normalised map field into a C table whose arrays live at *arena (room
** for map_size's count).  A map given already normalised (as act:spec()
** returns it) was not checked on the way in: z must hold exactly x by y
** values, else -1 with err -- never more copied than the arena holds.
*/
static int load_map(lua_State *L, int comp, const char *field, eha_table2 *t, double **arena, eha_err *err)
{
	memset(t, 0, sizeof *t);
	if (lua_getfield(L, comp, field) != LUA_TTABLE) {
		lua_pop(L, 1);
		return 0;
	}
	int m = lua_gettop(L);
	lua_Integer nx = list_len(L, m, "x"), ny = list_len(L, m, "y"), nz = list_len(L, m, "z");
	if (nx > 100000 || ny > 100000 || nz != nx * ny) {
		lua_pop(L, 1);
		return eha_err_set(err, "pump.map: %s: z has %lld values; the %lld x %lld breakpoints need %lld (row by row)",
		                   field, (long long)nz, (long long)nx, (long long)ny, (long long)(nx * ny));
	}
	double *p = *arena;
	t->x = p;
	t->nx = copy_array(L, m, "x", p, (int)nx);
	p += t->nx;
	t->y = p;
	t->ny = copy_array(L, m, "y", p, (int)ny);
	p += t->ny;
	t->z = p;
	p += copy_array(L, m, "z", p, (int)(nx * ny));
	*arena = p;
	lua_pop(L, 1);
	return 1;
}

/*
** The pump of a normalised pump.map table into p, its arrays in a new arena
** (returned, caller frees); the speed map is derived when not given.
*/
/* a normalised map field's table and lists without __index/__len (raises: before any allocation) */
static void check_map_plain(lua_State *L, int comp, const char *field)
{
	char where[64];
	snprintf(where, sizeof where, "pump.map: %s", field);
	if (lua_getfield(L, comp, field) == LUA_TTABLE) {
		lx_check_plain(L, -1, where);
		static const char *const lists[] = { "x", "y", "z" };
		for (int i = 0; i < 3; i++) {
			lua_getfield(L, -1, lists[i]);
			lx_check_plain(L, -1, where);
			lua_pop(L, 1);
		}
	}
	lua_pop(L, 1);
}

static double *load_pump(lua_State *L, int comp, eha_pump_map *p, eha_err *err)
{
	lx_read_params(L, comp, &eha_pump_map_desc, p, pump_extra);
	check_map_plain(L, comp, "flow_map");
	check_map_plain(L, comp, "torque_map");
	check_map_plain(L, comp, "speed_map");
	size_t need = map_size(L, comp, "flow_map") + map_size(L, comp, "torque_map") + map_size(L, comp, "speed_map");
	/* room for a derived speed map: rows flow breakpoints by the flow map's pressures */
	need += 2 * (map_size(L, comp, "flow_map") + 8) + 64;
	double *arena = malloc(sizeof(double) * need), *a = arena;
	if (arena == NULL) {
		eha_err_set(err, "pump.map: out of memory for the maps");
		return NULL;
	}
	int have_speed;
	if (load_map(L, comp, "flow_map", &p->flow, &a, err) < 0 || load_map(L, comp, "torque_map", &p->torque, &a, err) < 0 ||
	    (have_speed = load_map(L, comp, "speed_map", &p->speed, &a, err)) < 0 || eha_pump_map_check_tables(p, err) < 0) {
		free(arena);
		return NULL;
	}
	if (!have_speed) {
		int rows = eha_pump_map_speed_rows(p);
		double *q = a, *z = a + rows;
		eha_pump_map_derive_speed(p, q, z);
	}
	return arena;
}

static void pump_nested(lua_State *L, int src, int dst)
{
	read_map(L, src, dst, &flow_axes, 1);
	read_map(L, src, dst, &torque_axes, 1);
	read_map(L, src, dst, &speed_axes, 0);
	/* check the maps now, so that a bad map is reported at the line that wrote it
	   (dst already holds displacement and drain in SI) */
	eha_pump_map p;
	eha_err err;
	double *arena = load_pump(L, dst, &p, &err);
	if (arena == NULL)
		lx_raise(L, &err);
	free(arena);
}

/* ------------------------------------------------------------ actuator */

lx_actuator *lx_check_actuator(lua_State *L, int idx)
{
	lx_actuator *a = luaL_checkudata(L, idx, LX_ACTUATOR);
	/* the arena is freed only by __gc, which scripts cannot reach (the
	   metatable is protected); this keeps a finalised actuator from ever
	   running on freed tables */
	if (a->arena == NULL)
		luaL_error(L, "actuator: this actuator has been finalised and cannot be used");
	return a;
}

static int actuator_gc(lua_State *L)
{
	lx_actuator *a = luaL_checkudata(L, 1, LX_ACTUATOR);
	free(a->arena);
	free(a->extra);
	free(a->parts);
	a->arena = NULL;
	a->extra = a->parts = NULL;
	return 0;
}

static int actuator_tostring(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	lua_pushfstring(L, "ehalab.Actuator(%s, %f mm stroke)", lx_actuator_system(a)->cls->architecture,
	                lx_actuator_rod(a)->cyl.stroke * 1e3);
	return 1;
}

/*
** A slot of an actuator takes a component of one family (any of its kinds)
** or of one kind; a plain table (no constructor) is read as `plain`.
*/
typedef struct slot_spec {
	const char *slot;
	const char *family;    /* any kind of this family ... */
	const char *kind;      /* ... or this kind only (NULL: the family's) */
	int required;
	const char *plain;     /* the kind a plain table is read as, NULL: a constructor is needed */
	const char *also;      /* more of the hint ("or { mass = ..., spring = ... }"), or NULL */
} slot_spec;

static const slot_spec slots[] = {
	{ "fluid", "fluid", "fluid", 0, "fluid", NULL },
	{ "motor", "motor", NULL, 1, NULL, NULL },
	{ "pump", "pump", NULL, 1, NULL, NULL },
	{ "cylinder", "cylinder", "cylinder", 1, "cylinder", NULL },
	{ "load", "load", "load", 1, "load", "or { mass = ..., spring = ... }" },
	{ "relief", "valve", "valve.relief", 0, "valve.relief", NULL },
	{ "check", "valve", "valve.check", 0, "valve.check", NULL },
	{ "shuttle", "valve", "valve.shuttle", 0, "valve.shuttle", NULL },
	{ "reservoir", "reservoir", "reservoir", 0, "reservoir", NULL },   /* or an accumulator: one of the two */
	{ "damper", "damper", "damper", 0, "damper", NULL },
	{ "control", "control", NULL, 1, NULL, NULL },
	{ "accumulator", "accumulator", "accumulator", 0, "accumulator", NULL },
	{ "rig", "rig", "rig", 0, "rig", NULL },
	{ "thermal", "thermal", "thermal.lumped", 0, NULL, NULL },
};

/* the constructors a slot takes, from the registry: "eha.motor.lag2{...}, .dc{...} or .pmsm{...}" */
static const char *slot_hint(const slot_spec *s, char *buf, size_t n)
{
	const eha_component_desc *fits[32];
	int nf = 0;
	for (int i = 0; i < eha_registry_count && nf < 32; i++) {
		const eha_component_desc *k = eha_registry[i];
		if (k->family && strcmp(k->family, s->family) == 0 && (s->kind == NULL || strcmp(k->name, s->kind) == 0))
			fits[nf++] = k;
	}
	size_t used = 0;
	buf[0] = '\0';
	for (int i = 0; i < nf && used < n; i++) {
		const char *name = fits[i]->name, *dot = strchr(name, '.');
		int w = i == 0 ? snprintf(buf + used, n - used, "eha.%s{...}", name)
		              : snprintf(buf + used, n - used, "%s.%s{...}", i == nf - 1 ? " or " : ", ", dot ? dot + 1 : name);
		if (w < 0)
			break;
		used += (size_t)w;
	}
	if (s->also && used < n)
		snprintf(buf + used, n - used, " %s", s->also);
	return buf;
}

/* the component in field s->slot of the spec, normalised into norm[slot]; its kind or NULL */
static const eha_component_desc *spec_component(lua_State *L, int spec, int norm, const slot_spec *s)
{
	char hint[160];
	lua_getfield(L, spec, s->slot);
	/* a line given as false: none on purpose, a direct connection (cva.h) */
	if (strcmp(s->family, "line") == 0 && lua_isboolean(L, -1) && !lua_toboolean(L, -1)) {
		lua_setfield(L, norm, s->slot);      /* kept as false: the spec builds again as it is */
		return NULL;
	}
	if (lua_isnil(L, -1)) {
		if (s->required)
			lx_error(L, "actuator: component '%s' is missing (%s)", s->slot, slot_hint(s, hint, sizeof hint));
		lua_pop(L, 1);
		return NULL;
	}
	if (!lua_istable(L, -1))
		lx_error(L, "actuator: '%s' must be a component (%s), got a %s", s->slot, slot_hint(s, hint, sizeof hint),
		         luaL_typename(L, -1));
	int made = is_component(L, -1);
	if (!made) {
		char what[64];
		snprintf(what, sizeof what, "actuator: '%s'", s->slot);
		lx_check_plain(L, -1, what);
	}
	lua_getfield(L, -1, "kind");
	const char *kind = NULL;
	if (lua_type(L, -1) == LUA_TSTRING)
		kind = lx_checkcstring(L, -1, "actuator: a component's kind", NULL);
	else if (!lua_isnil(L, -1))
		lx_error(L, "actuator: '%s' has kind = a %s; a kind is a name such as \"%s\"", s->slot, luaL_typename(L, -1),
		         s->plain ? s->plain : s->family);
	const eha_component_desc *found = kind ? find_kind(kind) : NULL;
	if (found != NULL && (strcmp(found->family, s->family) != 0 || (s->kind && strcmp(found->name, s->kind) != 0)))
		found = NULL;
	if (kind != NULL && found == NULL)
		lx_error(L, "actuator: '%s' is a %s; it must be %s", s->slot, kind, slot_hint(s, hint, sizeof hint));
	lua_pop(L, 1);
	if (kind == NULL) {
		if (!s->plain)
			lx_error(L, "actuator: '%s' must be made with %s", s->slot, slot_hint(s, hint, sizeof hint));
		found = find_kind(s->plain);
		normalise(L, -1, found);
		lua_remove(L, -2);
	} else if (!made) {
		/* a plain table naming its kind was never checked by the constructor: it is, now
		   (its lists, their lengths, every value), as if written eha.<kind>{...} */
		normalise(L, -1, found);
		lua_remove(L, -2);
	}
	lua_setfield(L, norm, s->slot);
	return found;
}

/* the parameters of norm[slot] into obj, a struct of kind d (zeroed first: kinds of one struct read different subsets) */
static int read_slot(lua_State *L, int norm, const char *slot, const eha_component_desc *d, void *obj)
{
	memset(obj, 0, d->size);
	if (lua_getfield(L, norm, slot) == LUA_TNIL) {
		eha_params_defaults(d, obj);
		lua_pop(L, 1);
		return 0;
	}
	static const char *const any_extra[] = { "kind", "friction", "flow_map", "torque_map", "speed_map", "law", "curve",
	                                         "temperature", "viscosity", "kinematic_viscosity", "viscosity_table", NULL };
	lx_read_params(L, -1, d, obj, any_extra);
	lua_pop(L, 1);
	return 1;
}

static const char *const actuator_fields[] = {
	"architecture", "fluid", "motor", "pump", "cylinder", "load", "relief", "check", "shuttle", "reservoir",
	"damper", "control", "accumulator", "motor_speed", "rig", "thermal", NULL
};

/* refuse a field the architecture does not take, suggesting the nearest */
static void check_actuator_fields(lua_State *L, const char *const *fields)
{
	lx_check_plain(L, 1, "actuator");
	lua_pushnil(L);
	while (lua_next(L, 1)) {
		const char *key = lx_tokey(L, -2, "actuator");
		int known = 0;
		for (const char *const *f = fields; key && *f; f++)
			known |= strcmp(*f, key) == 0;
		if (!known) {
			eha_suggest sg;
			eha_suggest_init(&sg, key);
			for (const char *const *f = fields; *f; f++)
				eha_suggest_add(&sg, *f);
			const char *best = eha_suggest_best(&sg);
			if (best)
				lx_error(L, "actuator: unknown component '%s' (did you mean '%s'?)", key, best);
			luaL_Buffer b;
			luaL_buffinit(L, &b);
			for (const char *const *f = fields; *f; f++) {
				luaL_addstring(&b, f == fields ? "" : ", ");
				luaL_addstring(&b, *f);
			}
			luaL_pushresult(&b);
			lx_error(L, "actuator: unknown component '%s' (known: %s)", key ? key : "(not a name)", lua_tostring(L, -1));
		}
		lua_pop(L, 1);
	}
}

static const char *const architectures[] = { "fpvs", "vpfs", "vpvs", NULL };

/* cylinder.friction, one of the laws (its kind's record), into the rod's law union */
static void read_friction(lua_State *L, int norm, lx_actuator *a, eha_rod *rod)
{
	lua_getfield(L, norm, "cylinder");
	rod->friction_kind = NULL;
	if (lua_getfield(L, -1, "friction") == LUA_TTABLE) {
		int comp = lua_gettop(L);
		void *law = &rod->lugre;         /* the union's address (rod.h) */
		lua_getfield(L, comp, "kind");
		const eha_component_desc *k = lua_type(L, -1) == LUA_TSTRING
		                              ? eha_kind_in_family(lx_checkcstring(L, -1, "cylinder: friction kind", NULL), "friction")
		                              : NULL;
		lua_pop(L, 1);
		rod->friction_kind = k;          /* cylinder_nested refused any other kind */
		if (k != NULL) {
			const lx_kind_lua *lk = lua_part(k);
			if (!lk->params_nested) {
				memset(law, 0, k->size);
				lx_read_params(L, comp, k, law, kind_extra);
			}
			if (lk->load)
				lk->load(L, comp, a, law);
		}
	}
	lua_pop(L, 2);
}

/* the rod: cylinder, friction, load and the optional damper */
static void read_rod(lua_State *L, int norm, lx_actuator *a, eha_rod *rod)
{
	read_slot(L, norm, "cylinder", &eha_cylinder_desc, &rod->cyl);
	read_slot(L, norm, "load", &eha_load_desc, &rod->load);
	rod->has_damper = read_slot(L, norm, "damper", &eha_damper_desc, &rod->damper);
	rod->has_rig = read_slot(L, norm, "rig", &eha_rig_desc, &rod->rig);
	read_friction(L, norm, a, rod);
}

/* the length of list field `list` of norm[slot][field], 0 when absent */
static size_t nested_len(lua_State *L, int norm, const char *slot, const char *field, const char *list)
{
	size_t n = 0;
	int top = lua_gettop(L);
	if (lua_getfield(L, norm, slot) == LUA_TTABLE && lua_getfield(L, -1, field) == LUA_TTABLE) {
		lua_getfield(L, -1, list);
		n = rawlen(L, -1);
	}
	lua_settop(L, top);
	return n;
}

/* the fluid and its viscosity; the viscosity table's arrays in a->extra */
static void read_fluid(lua_State *L, int norm, lx_actuator *a, eha_fluid *f, eha_viscosity *v)
{
	read_slot(L, norm, "fluid", &eha_fluid_desc, f);
	size_t nvt = nested_len(L, norm, "fluid", "viscosity_table", "temperature");
	a->extra = malloc(sizeof(double) * (2 * nvt + 1));
	if (a->extra == NULL)
		lx_error(L, "actuator: out of memory");
	eha_viscosity_init(v);
	int top = lua_gettop(L);
	if (lua_getfield(L, norm, "fluid") == LUA_TTABLE) {
		lx_read_params(L, -1, &eha_viscosity_desc, v, visc_extra);
		if (nvt > 0 && lua_getfield(L, -1, "viscosity_table") == LUA_TTABLE) {
			copy_list(L, -1, "temperature", a->extra, (int)nvt);
			copy_list(L, -1, "viscosity", a->extra + nvt, (int)nvt);
			v->table = (eha_table1){ (int)nvt, a->extra, a->extra + nvt };
		}
	}
	lua_settop(L, top);
}

/* the normalised components of the spec at 1 into a new table at the top; their kinds in kinds_of */
static int normalise_spec(lua_State *L, const slot_spec *sl, size_t n, const char *arch,
                          const eha_component_desc **kinds_of)
{
	lua_newtable(L);
	int norm = lua_gettop(L);
	lua_pushstring(L, arch);
	lua_setfield(L, norm, "architecture");
	for (size_t i = 0; i < n; i++)
		kinds_of[i] = spec_component(L, 1, norm, &sl[i]);
	return norm;
}

/* a new, empty actuator userdata at the top */
static lx_actuator *new_actuator(lua_State *L)
{
	lx_actuator *a = lua_newuserdatauv(L, sizeof *a, 1);
	memset(a, 0, sizeof *a);              /* valid and empty before any resource */
	luaL_setmetatable(L, LX_ACTUATOR);
	return a;
}

/* the component of kind k in norm[slot] into obj, with the arrays its kind keeps in the actuator */
static int read_kind_slot(lua_State *L, int norm, const char *slot, const eha_component_desc *k, lx_actuator *a,
                          void *obj)
{
	int given = read_slot(L, norm, slot, k, obj);
	const lx_kind_lua *lk = lua_part(k);
	if (given && lk->load) {
		lua_getfield(L, norm, slot);
		lk->load(L, lua_gettop(L), a, obj);
		lua_pop(L, 1);
	}
	return given;
}

/* pump.map: the maps into the actuator's arena (the speed map derived when not given) */
static void pump_map_load(lua_State *L, int comp, lx_actuator *a, void *obj)
{
	eha_err err;
	a->arena = load_pump(L, comp, obj, &err);
	if (a->arena == NULL)
		lx_raise(L, &err);
}

/* pump.gear: one density in the circuit, the fluid's (read before the pump) */
static void pump_gear_load(lua_State *L, int comp, lx_actuator *a, void *obj)
{
	((eha_pump_gear *)obj)->density = a->hyd.fluid.density;
}

/* friction.lugre: its two direction sets into the law (its record describes one set) */
static void lugre_load(lua_State *L, int comp, lx_actuator *a, void *obj)
{
	static const char *const sets[2] = { "positive", "negative" };
	eha_lugre *law = obj;
	memset(law, 0, sizeof *law);
	for (int i = 0; i < 2; i++) {
		lua_getfield(L, comp, sets[i]);
		lx_read_params(L, -1, &eha_lugre_set_desc, &law->set[i], kind_extra);
		lua_pop(L, 1);
	}
}

/* motor.induction: a user curve's arrays into the actuator */
static void induction_load(lua_State *L, int comp, lx_actuator *a, void *obj)
{
	eha_motor_induction *m = obj;
	if (lua_getfield(L, comp, "curve") == LUA_TTABLE) {
		lua_getfield(L, -1, "speed");
		int n = (int)rawlen(L, -1);
		lua_pop(L, 1);
		a->parts = malloc(sizeof(double) * (2 * (size_t)n + 1));
		if (a->parts == NULL)
			lx_error(L, "actuator: out of memory");
		copy_list(L, -1, "speed", a->parts, n);
		copy_list(L, -1, "torque", a->parts + n, n);
		m->curve = (eha_table1){ n, a->parts, a->parts + n };
		eha_err err;
		if (eha_induction_check_curve(m, &err) < 0)
			lx_raise(L, &err);
	}
	lua_pop(L, 1);
}

/* the EHA architectures: fpvs, vpfs, vpvs */
static int hydrostatic_actuator(lua_State *L, int ai)
{
	check_actuator_fields(L, actuator_fields);
	const eha_component_desc *kinds_of[sizeof slots / sizeof slots[0]];
	int norm = normalise_spec(L, slots, sizeof slots / sizeof slots[0], architectures[ai], kinds_of);
	const eha_component_desc *ctrl = kinds_of[10];
	/* the circuit's boost source: a pressurised reservoir or a gas-charged accumulator */
	if (kinds_of[8] == NULL && kinds_of[11] == NULL)
		lx_error(L, "actuator: component 'reservoir' is missing (eha.reservoir{...}, or accumulator = eha.accumulator{...} "
		         "as the boost source)");
	if (kinds_of[8] != NULL && kinds_of[11] != NULL)
		lx_error(L, "actuator: give the circuit one boost source, 'reservoir' or 'accumulator', not both");
	double motor_speed = 0.0;
	if (lua_getfield(L, 1, "motor_speed") != LUA_TNIL) {
		eha_err e;
		if (lx_quantity(L, -1, &EHA_DIM_FREQ, 1, "actuator: 'motor_speed'", &motor_speed, &e) < 0)
			lx_raise(L, &e);
		if (!(motor_speed > 0.0 && isfinite(motor_speed)))
			lx_error(L, "actuator: 'motor_speed' = %g rad/s must be > 0", motor_speed);
	}
	lua_pop(L, 1);
	if (motor_speed > 0.0) {            /* only when given: the spec must build again as it is */
		lua_pushnumber(L, motor_speed);
		lua_setfield(L, norm, "motor_speed");
	}

	lx_actuator *a = new_actuator(L);
	eha_hydrostatic *s = &a->hyd;
	eha_err err;
	s->arch = (eha_hyd_arch)ai;
	s->motor_speed = motor_speed;

	read_fluid(L, norm, a, &s->fluid, &s->viscosity);
	s->motor_kind = kinds_of[1];
	read_kind_slot(L, norm, "motor", s->motor_kind, a, &s->lag2);    /* the motor union (hydrostatic.h) */
	read_rod(L, norm, a, &s->rod);
	s->has_relief = read_slot(L, norm, "relief", &eha_relief_desc, &s->relief);
	s->has_check = read_slot(L, norm, "check", &eha_check_desc, &s->check);
	s->has_shuttle = read_slot(L, norm, "shuttle", &eha_shuttle_desc, &s->shuttle);
	read_slot(L, norm, "reservoir", &eha_reservoir_desc, &s->res);
	s->has_accumulator = read_slot(L, norm, "accumulator", &eha_accumulator_desc, &s->acc);
	s->has_thermal = read_slot(L, norm, "thermal", &eha_thermal_lumped_desc, &s->thermal);
	read_slot(L, norm, "control", ctrl, &s->ctrl);
	s->pump_kind = kinds_of[2];
	read_kind_slot(L, norm, "pump", s->pump_kind, a, &s->pmap);      /* the pump union */
	if (a->arena == NULL)
		a->arena = malloc(sizeof(double));   /* no tables; the arena marks the actuator alive */
	if (a->arena == NULL)
		lx_error(L, "actuator: out of memory");

	/* a discrete Lua controller: the study layer calls spec.control.law */
	a->lua_control = strcmp(ctrl->name, "control.lua") == 0;
	if (eha_hydrostatic_init(s, &err) < 0)
		lx_error(L, "actuator: %s", err.msg);
	lua_pushvalue(L, norm);
	lua_setiuservalue(L, -2, 1);
	return 1;
}

/* ------------------------------------------------------------ the CVA */

static const slot_spec cva_slots[] = {
	{ "fluid", "fluid", "fluid", 0, "fluid", NULL },
	{ "supply", "supply", NULL, 1, NULL, NULL },
	{ "pressure_line", "line", "line", 1, "line", "or false (none: the valve on the supply)" },
	{ "return_line", "line", "line", 1, "line", "or false (none: port T to the reservoir)" },
	{ "valve", "servovalve", NULL, 1, NULL, NULL },
	{ "cylinder", "cylinder", "cylinder", 1, "cylinder", NULL },
	{ "load", "load", "load", 1, "load", "or { mass = ..., spring = ... }" },
	{ "reservoir", "reservoir", "reservoir", 1, "reservoir", NULL },
	{ "damper", "damper", "damper", 0, "damper", NULL },
	{ "control", "control", NULL, 0, NULL, NULL },
	{ "rig", "rig", "rig", 0, "rig", NULL },
};

static const char *const cva_fields[] = {
	"architecture", "fluid", "supply", "pressure_line", "return_line", "valve", "cylinder", "load", "reservoir",
	"damper", "control", "port_volume", "rig", NULL
};

/*
** eha.actuator{ architecture = "cva", supply = ..., pressure_line = eha.line{...},
**               return_line = eha.line{...}, valve = eha.servovalve.*{...}, cylinder = ...,
**               load = ..., reservoir = ..., damper = ..., control = ..., fluid = ..., port_volume = ... }
*/
static int cva_actuator(lua_State *L)
{
	check_actuator_fields(L, cva_fields);
	const eha_component_desc *kinds_of[sizeof cva_slots / sizeof cva_slots[0]];
	int norm = normalise_spec(L, cva_slots, sizeof cva_slots / sizeof cva_slots[0], "cva", kinds_of);
	const eha_component_desc *ctrl = kinds_of[9];
	/* each valve port's passage; 1 cm^3 is a drilling of a servo valve manifold */
	double port_volume = lx_opt_field(L, 1, "port_volume", &EHA_DIM_VOLUME, 1e-6, "actuator");
	lua_pushnumber(L, port_volume);
	lua_setfield(L, norm, "port_volume");

	lx_actuator *a = new_actuator(L);
	a->is_cva = 1;
	eha_cva *s = &a->cva;
	eha_err err;
	s->port_volume = port_volume;
	read_fluid(L, norm, a, &s->fluid, &s->viscosity);
	s->supply_kind = kinds_of[1];
	read_kind_slot(L, norm, "supply", s->supply_kind, a, &s->sup_const);     /* the supply union (cva.h) */
	/* a line given as false: a direct connection (cva.h), its struct left empty */
	s->direct_p = kinds_of[2] == NULL;
	s->direct_t = kinds_of[3] == NULL;
	if (!s->direct_p)
		read_slot(L, norm, "pressure_line", &eha_line_desc, &s->pressure_line);
	if (!s->direct_t)
		read_slot(L, norm, "return_line", &eha_line_desc, &s->return_line);
	s->valve_kind = kinds_of[4];
	read_kind_slot(L, norm, "valve", s->valve_kind, a, &s->sv_lin);          /* the valve union */
	read_rod(L, norm, a, &s->rod);
	read_slot(L, norm, "reservoir", &eha_reservoir_desc, &s->res);
	/* no controller: open loop only (Yang ran the CVA's velocity steps open loop) */
	if (ctrl)
		read_slot(L, norm, "control", ctrl, &s->ctrl);
	else {
		eha_params_defaults(&eha_p_desc, &s->ctrl);
		s->ctrl.kp = 0.0;
	}
	a->arena = malloc(sizeof(double));       /* no tables; the arena marks the actuator alive */
	if (a->arena == NULL)
		lx_error(L, "actuator: out of memory");
	a->lua_control = ctrl != NULL && strcmp(ctrl->name, "control.lua") == 0;
	if (eha_cva_init(s, &err) < 0)
		lx_error(L, "actuator: %s", err.msg);
	lua_pushvalue(L, norm);
	lua_setiuservalue(L, -2, 1);
	return 1;
}

/*
** eha.actuator{ architecture = "fpvs" | "vpfs" | "vpvs" | "cva", ... }: the
** components each architecture takes are in `slots` and `cva_slots`.
*/
int lx_build_actuator(lua_State *L)
{
	if (!lua_istable(L, 1))
		return lx_error(L, "actuator: expected a table { architecture = ..., motor = ..., ... }, got a %s",
		                luaL_typename(L, 1));
	lx_check_plain(L, 1, "actuator");
	lua_getfield(L, 1, "architecture");
	if (!lua_isnil(L, -1) && lua_type(L, -1) != LUA_TSTRING)
		lx_error(L, "actuator: 'architecture' must be a name (fpvs, vpfs, vpvs, cva), got a %s", luaL_typename(L, -1));
	const char *arch = lx_optcstring(L, -1, "fpvs", "actuator: 'architecture'");
	int ai = 0;
	while (architectures[ai] && strcmp(architectures[ai], arch) != 0)
		ai++;
	lua_pop(L, 1);
	if (strcmp(arch, "cva") == 0)
		return cva_actuator(L);
	if (!architectures[ai])
		lx_error(L, "actuator: unknown architecture '%s' (known: fpvs, vpfs, vpvs, cva)", arch);
	return hydrostatic_actuator(L, ai);
}

/* act:spec() -> the normalised specification (a copy is not needed: it is read-only by convention) */
static int actuator_spec(lua_State *L)
{
	lx_check_actuator(L, 1);
	lua_getiuservalue(L, 1, 1);
	return 1;
}

static int actuator_index(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	const char *key = lx_tokey(L, 2, "actuator");
	if (key == NULL)
		return lx_error(L, "actuator: fields and methods are named (act.architecture, act:step{...}), not indexed "
		                "by a %s", luaL_typename(L, 2));
	if (strcmp(key, "architecture") == 0) {
		lua_pushstring(L, lx_actuator_system(a)->cls->architecture);
		return 1;
	}
	lua_getmetatable(L, 1);
	lua_getfield(L, -1, "methods");
	lua_getfield(L, -1, key);
	return 1;
}

/* eha.describe(kind) -> list of { name, unit, default, range, doc } for the docs and the workbench */
static int l_describe(lua_State *L)
{
	const char *name = lx_checkcstring(L, 1, "describe: the kind", NULL);
	const eha_component_desc *d = find_kind(name);
	if (d == NULL)
		return lx_error(L, "describe: unknown component kind '%s'", name);
	/* the fluid's table has its viscosity parameters too (one Lua kind, two C structs) */
	const eha_component_desc *parts[2] = { d, d->more };
	lua_newtable(L);
	int row = 0;
	for (int j = 0; j < 2 && parts[j]; j++)
		for (int i = 0; i < parts[j]->nparams; i++) {
			const eha_param *p = &parts[j]->params[i];
			char range[96];
			eha_param_range_text(p, range, sizeof range);
			lua_createtable(L, 0, 6);
			lua_pushstring(L, p->name);
			lua_setfield(L, -2, "name");
			lua_pushstring(L, p->unit);
			lua_setfield(L, -2, "unit");
			if (!(p->flags & (EHA_P_REQUIRED | EHA_P_OPTIONAL))) {
				lua_pushnumber(L, p->def);
				lua_setfield(L, -2, "default");
			}
			lua_pushboolean(L, (p->flags & EHA_P_REQUIRED) != 0);
			lua_setfield(L, -2, "required");
			lua_pushstring(L, range);
			lua_setfield(L, -2, "range");
			lua_pushstring(L, p->doc);
			lua_setfield(L, -2, "doc");
			lua_rawseti(L, -2, ++row);
		}
	return 1;
}

/* eha.kinds() -> list of { name, family, doc }: the registry, in its order */
static int l_kinds(lua_State *L)
{
	lua_newtable(L);
	int row = 0;
	for (int i = 0; i < eha_registry_count; i++) {
		const eha_component_desc *k = eha_registry[i];
		if (k->family == NULL)
			continue;
		lua_createtable(L, 0, 3);
		lua_pushstring(L, k->name);
		lua_setfield(L, -2, "name");
		lua_pushstring(L, k->family);
		lua_setfield(L, -2, "family");
		lua_pushstring(L, k->doc);
		lua_setfield(L, -2, "doc");
		lua_rawseti(L, -2, ++row);
	}
	return 1;
}

static int component_tostring(lua_State *L)
{
	lua_getfield(L, 1, "kind");
	lua_pushfstring(L, "ehalab.Component(%s)", lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "?");
	return 1;
}

/*
** __index of a family table (eha.pump, eha.motor, ...): eha.pump.mapp{...}
** was "attempt to call a nil value (field 'mapp')"; now it names the kind
** and suggests the nearest one.  The upvalue is the family name.
*/
static int family_index(lua_State *L)
{
	const char *family = lua_tostring(L, lua_upvalueindex(1));
	const char *key = lx_tokey(L, 2, family);
	if (key == NULL)
		return 0;
	size_t flen = strlen(family);
	eha_suggest sg;
	eha_suggest_init(&sg, key);
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	for (int i = 0; i < eha_registry_count; i++) {
		const char *name = eha_registry[i]->name;
		if (strncmp(name, family, flen) != 0 || name[flen] != '.')
			continue;
		eha_suggest_add(&sg, name + flen + 1);
		luaL_addstring(&b, luaL_bufflen(&b) ? ", " : "");
		luaL_addstring(&b, name);
	}
	luaL_pushresult(&b);
	const char *best = eha_suggest_best(&sg);
	if (best)
		return lx_error(L, "unknown component kind '%s.%s' (did you mean '%s.%s'? known: %s)",
		                family, key, family, best, lua_tostring(L, -1));
	return lx_error(L, "unknown component kind '%s.%s' (known: %s)", family, key, lua_tostring(L, -1));
}

void lx_open_model(lua_State *L)
{
	/* metatables */
	luaL_newmetatable(L, LX_COMPONENT);
	lua_pushcfunction(L, component_tostring);
	lua_setfield(L, -2, "__tostring");
	lua_pop(L, 1);

	luaL_newmetatable(L, LX_ACTUATOR);
	static const luaL_Reg meta[] = {
		{ "__gc", actuator_gc }, { "__tostring", actuator_tostring }, { "__index", actuator_index }, { NULL, NULL }
	};
	luaL_setfuncs(L, meta, 0);
	/* getmetatable(act) must not hand out __gc: calling it frees the tables
	   the actuator still points at */
	lua_pushliteral(L, LX_ACTUATOR);
	lua_setfield(L, -2, "__metatable");
	lua_newtable(L);
	luaL_setfuncs(L, lx_actuator_study_methods, 0);
	luaL_setfuncs(L, lx_linear_methods, 0);
	luaL_setfuncs(L, lx_freq_methods, 0);
	luaL_setfuncs(L, lx_analytic_methods, 0);
	luaL_setfuncs(L, lx_studies_methods, 0);
	lua_pushcfunction(L, actuator_spec);
	lua_setfield(L, -2, "spec");
	lua_pushcfunction(L, lx_actuator_with);
	lua_setfield(L, -2, "with");
	lua_setfield(L, -2, "methods");
	lua_pop(L, 1);

	/* constructors: core.<family>.<kind> or core.<name> */
	for (int i = 0; i < eha_registry_count; i++) {
		const eha_component_desc *k = eha_registry[i];
		const char *name = k->name, *dot = strchr(name, '.');
		if (k->family == NULL)
			continue;              /* a part of another kind (the fluid's viscosity) */
		if (dot) {
			lua_pushlstring(L, name, (size_t)(dot - name));
			if (lua_getfield(L, -2, lua_tostring(L, -1)) != LUA_TTABLE) {
				lua_pop(L, 1);
				lua_newtable(L);
				lua_pushvalue(L, -1);
				lua_setfield(L, -4, lua_tostring(L, -3));
				/* unknown kinds of the family raise with a suggestion */
				lua_createtable(L, 0, 1);                   /* ... name family meta */
				lua_pushvalue(L, -3);
				lua_pushcclosure(L, family_index, 1);
				lua_setfield(L, -2, "__index");
				lua_setmetatable(L, -2);
			}
			lua_pushlightuserdata(L, (void *)k);
			lua_pushcclosure(L, l_component, 1);
			lua_setfield(L, -2, dot + 1);
			lua_pop(L, 2);
		} else {
			lua_pushlightuserdata(L, (void *)k);
			lua_pushcclosure(L, l_component, 1);
			lua_setfield(L, -2, name);
		}
	}
	lua_pushcfunction(L, lx_build_actuator);
	lua_setfield(L, -2, "actuator");
	lua_pushcfunction(L, l_describe);
	lua_setfield(L, -2, "describe");
	lua_pushcfunction(L, l_kinds);
	lua_setfield(L, -2, "kinds");
}
