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

/* ------------------------------------------------------------------ kinds */

typedef struct lx_kind lx_kind;
struct lx_kind {
	const char *name;                      /* "motor.lag2" */
	const eha_component_desc *desc;
	const char *const *extra;              /* nested fields handled by `nested` */
	/* normalise the nested fields of the table at src into the table at dst */
	void (*nested)(lua_State *L, int src, int dst);
};

static void lugre_nested(lua_State *L, int src, int dst);
static void pump_nested(lua_State *L, int src, int dst);
static void cylinder_nested(lua_State *L, int src, int dst);

static const char *const pump_extra[] = { "kind", "flow_map", "torque_map", "speed_map", NULL };
static const char *const cyl_extra[] = { "kind", "friction", NULL };
static const char *const kind_extra[] = { "kind", NULL };
static const char *const lugre_extra[] = { "kind", "positive", "negative", NULL };

static const lx_kind kinds[] = {
	{ "fluid", &eha_fluid_desc, kind_extra, NULL },
	{ "motor.lag2", &eha_motor_lag2_desc, kind_extra, NULL },
	{ "pump.map", &eha_pump_map_desc, pump_extra, pump_nested },
	{ "cylinder", &eha_cylinder_desc, cyl_extra, cylinder_nested },
	{ "friction.lugre", NULL, lugre_extra, lugre_nested },
	{ "load", &eha_load_desc, kind_extra, NULL },
	{ "valve.relief", &eha_relief_desc, kind_extra, NULL },
	{ "valve.check", &eha_check_desc, kind_extra, NULL },
	{ "reservoir", &eha_reservoir_desc, kind_extra, NULL },
	{ "control.pi", &eha_pi_desc, kind_extra, NULL },
};

static const lx_kind *find_kind(const char *name)
{
	for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
		if (strcmp(kinds[i].name, name) == 0)
			return &kinds[i];
	return NULL;
}

/* a scratch struct big enough for any component */
typedef union lx_scratch {
	eha_fluid fluid;
	eha_motor_lag2 motor;
	eha_pump_map pump;
	eha_cylinder cyl;
	eha_lugre_set lugre;
	eha_load load;
	eha_relief relief;
	eha_check check;
	eha_reservoir res;
	eha_pi pi;
} lx_scratch;

/* read the table at src as a component of kind k; push its normalised copy */
static void normalise(lua_State *L, int src, const lx_kind *k)
{
	src = lua_absindex(L, src);
	lua_newtable(L);
	int dst = lua_gettop(L);
	if (k->desc != NULL) {
		lx_scratch obj;
		lx_read_params(L, src, k->desc, &obj, k->extra);
		for (int i = 0; i < k->desc->nparams; i++) {
			double v = *eha_param_ptr(&obj, &k->desc->params[i]);
			if (isnan(v))
				continue;
			lua_pushnumber(L, v);
			lua_setfield(L, dst, k->desc->params[i].name);
		}
	}
	if (k->nested)
		k->nested(L, src, dst);
	lua_pushstring(L, k->name);
	lua_setfield(L, dst, "kind");
	luaL_setmetatable(L, LX_COMPONENT);
}

/* eha.<family>.<kind>{...}: the closure's upvalue is the kind */
static int l_component(lua_State *L)
{
	const lx_kind *k = lua_touserdata(L, lua_upvalueindex(1));
	if (!lua_istable(L, 1))
		return lx_error(L, "%s: expected a table of parameters, e.g. eha.%s{ ... }", k->name, k->name);
	if (lua_getmetatable(L, 1)) {
		lua_pop(L, 1);
		lua_getfield(L, 1, "kind");
		if (lua_isstring(L, -1) && strcmp(lua_tostring(L, -1), k->name) == 0) {
			lua_pop(L, 1);
			lua_settop(L, 1);        /* already normalised */
			return 1;
		}
		lua_pop(L, 1);
	}
	normalise(L, 1, k);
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
			if (lua_type(L, -2) != LUA_TSTRING ||
			    (strcmp(lua_tostring(L, -2), "positive") && strcmp(lua_tostring(L, -2), "negative") &&
			     strcmp(lua_tostring(L, -2), "kind")))
				lx_error(L, "friction.lugre: with 'positive' and 'negative' sets, put '%s' inside them",
				         lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?");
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
		const char *kind = lua_tostring(L, -1);
		if (kind == NULL || strcmp(kind, "friction.lugre") != 0)
			lx_error(L, "cylinder: 'friction' must be made by eha.friction.lugre{...} (got %s)",
			         kind ? kind : "a plain table");
		lua_pop(L, 1);
		lua_setfield(L, dst, "friction");
	} else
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
		lua_getfield(L, -1, axis);
		if (lua_isstring(L, -1)) {
			char text[96], what[128];
			eha_err err;
			snprintf(text, sizeof text, "1 %s", lua_tostring(L, -1));
			snprintf(what, sizeof what, "%s: units.%s", where, axis);
			lua_pushstring(L, text);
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
	return v;
}

/* read an axis list into a new Lua array of SI numbers at the top */
static int map_axis(lua_State *L, int map, const char *where, const char *axis, const eha_dim *dim)
{
	double scale = unit_scale(L, map, axis, dim, where);
	lua_getfield(L, map, axis);
	if (!lua_istable(L, -1))
		lx_error(L, "%s: axis '%s' is missing (a list of breakpoints)", where, axis);
	int n = (int)luaL_len(L, -1);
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
	lua_pushnil(L);
	while (lua_next(L, map)) {
		const char *key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : "?";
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
	if (!lua_istable(L, -1) || (int)luaL_len(L, -1) != nx)
		lx_error(L, "%s: '%s' must be a list of %d rows (one per %s breakpoint)", where, m->zname, nx, m->xname);
	lua_createtable(L, nx * ny, 0);
	for (int i = 1; i <= nx; i++) {
		lua_rawgeti(L, -2, i);
		if (!lua_istable(L, -1) || (int)luaL_len(L, -1) != ny)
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
		size_t nx = luaL_len(L, -1);
		lua_getfield(L, -2, "y");
		size_t ny = luaL_len(L, -1);
		lua_pop(L, 2);
		n = nx + ny + nx * ny;
	}
	lua_pop(L, 1);
	return n;
}

static double *copy_array(lua_State *L, int t, const char *field, double *dst, int *n)
{
	lua_getfield(L, t, field);
	int len = (int)luaL_len(L, -1);
	for (int i = 0; i < len; i++) {
		lua_rawgeti(L, -1, i + 1);
		dst[i] = lua_tonumber(L, -1);
		lua_pop(L, 1);
	}
	lua_pop(L, 1);
	if (n)
		*n = len;
	return dst + len;
}

/* the normalised map field into a C table whose arrays live at *arena */
static int load_map(lua_State *L, int comp, const char *field, eha_table2 *t, double **arena)
{
	if (lua_getfield(L, comp, field) != LUA_TTABLE) {
		lua_pop(L, 1);
		memset(t, 0, sizeof *t);
		return 0;
	}
	int m = lua_gettop(L);
	double *p = *arena;
	t->x = p;
	p = copy_array(L, m, "x", p, &t->nx);
	t->y = p;
	p = copy_array(L, m, "y", p, &t->ny);
	t->z = p;
	p = copy_array(L, m, "z", p, NULL);
	*arena = p;
	lua_pop(L, 1);
	return 1;
}

/*
** The pump of a normalised pump.map table into p, its arrays in a new arena
** (returned, caller frees); the speed map is derived when not given.
*/
static double *load_pump(lua_State *L, int comp, eha_pump_map *p, eha_err *err)
{
	lx_read_params(L, comp, &eha_pump_map_desc, p, pump_extra);
	size_t need = map_size(L, comp, "flow_map") + map_size(L, comp, "torque_map") + map_size(L, comp, "speed_map");
	/* room for a derived speed map: rows flow breakpoints by the flow map's pressures */
	need += 2 * (map_size(L, comp, "flow_map") + 8) + 64;
	double *arena = malloc(sizeof(double) * need), *a = arena;
	if (arena == NULL) {
		eha_err_set(err, "pump.map: out of memory for the maps");
		return NULL;
	}
	load_map(L, comp, "flow_map", &p->flow, &a);
	load_map(L, comp, "torque_map", &p->torque, &a);
	int have_speed = load_map(L, comp, "speed_map", &p->speed, &a);
	if (eha_pump_map_check_tables(p, err) < 0) {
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
	a->arena = NULL;
	return 0;
}

static int actuator_tostring(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	lua_pushfstring(L, "ehalab.Actuator(%s, %f mm stroke)", a->fpvs.base.cls->architecture, a->fpvs.cyl.stroke * 1e3);
	return 1;
}

/* the component in field `slot` of the spec, as kind `kind_name` (plain tables allowed when single-kind) */
static void spec_component(lua_State *L, int spec, int norm, const char *slot, const char *kind_name,
                           const char *hint, int required)
{
	lua_getfield(L, spec, slot);
	if (lua_isnil(L, -1)) {
		if (required)
			lx_error(L, "actuator: component '%s' is missing (%s)", slot, hint);
		lua_pop(L, 1);
		return;
	}
	if (!lua_istable(L, -1))
		lx_error(L, "actuator: '%s' must be a component (%s), got a %s", slot, hint, luaL_typename(L, -1));
	lua_getfield(L, -1, "kind");
	const char *kind = lua_tostring(L, -1);
	if (kind != NULL && strcmp(kind, kind_name) != 0)
		lx_error(L, "actuator: '%s' is a %s; this architecture needs %s", slot, kind, hint);
	lua_pop(L, 1);
	if (kind == NULL) {
		const lx_kind *k = find_kind(kind_name);
		if (k->nested == pump_nested || strchr(kind_name, '.') != NULL) {
			/* kinds with a family name must come from their constructor */
			if (strncmp(kind_name, "valve.", 6) != 0)
				lx_error(L, "actuator: '%s' must be made with %s", slot, hint);
		}
		normalise(L, -1, k);
		lua_remove(L, -2);
	}
	lua_setfield(L, norm, slot);
}

static void read_slot(lua_State *L, int norm, const char *slot, const eha_component_desc *d, void *obj, int *present)
{
	if (lua_getfield(L, norm, slot) == LUA_TNIL) {
		if (present)
			*present = 0;
		else
			eha_params_defaults(d, obj);
		lua_pop(L, 1);
		return;
	}
	static const char *const any_extra[] = { "kind", "friction", "flow_map", "torque_map", "speed_map", NULL };
	lx_read_params(L, -1, d, obj, any_extra);
	if (present)
		*present = 1;
	lua_pop(L, 1);
}

static const char *const actuator_fields[] = {
	"architecture", "fluid", "motor", "pump", "cylinder", "load", "relief", "check", "reservoir", "control", NULL
};

/*
** eha.actuator{ architecture = "fpvs", motor = ..., pump = ..., cylinder = ...,
**               load = {...}, relief = ..., check = ..., reservoir = ..., control = ..., fluid = ... }
*/
static int l_actuator(lua_State *L)
{
	luaL_checktype(L, 1, LUA_TTABLE);
	lua_pushnil(L);
	while (lua_next(L, 1)) {
		const char *key = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : NULL;
		int known = 0;
		for (const char *const *f = actuator_fields; key && *f; f++)
			known |= strcmp(*f, key) == 0;
		if (!known) {
			const char *best = NULL;
			int bestd = 1 << 20;
			for (const char *const *f = actuator_fields; key && *f; f++) {
				int k = eha_edit_distance(key, *f);
				if (k < bestd) { bestd = k; best = *f; }
			}
			if (key && bestd <= 3)
				lx_error(L, "actuator: unknown component '%s' (did you mean '%s'?)", key, best);
			lx_error(L, "actuator: unknown component '%s' (known: architecture, fluid, motor, pump, cylinder, "
			         "load, relief, check, reservoir, control)", key ? key : "(not a name)");
		}
		lua_pop(L, 1);
	}
	lua_getfield(L, 1, "architecture");
	const char *arch = luaL_optstring(L, -1, "fpvs");
	if (strcmp(arch, "fpvs") != 0)
		lx_error(L, "actuator: unknown architecture '%s' (known: fpvs)", arch);
	lua_pop(L, 1);

	/* normalise every component into a spec table kept with the actuator */
	lua_newtable(L);
	int norm = lua_gettop(L);
	lua_pushstring(L, "fpvs");
	lua_setfield(L, norm, "architecture");
	spec_component(L, 1, norm, "fluid", "fluid", "eha.fluid{...}", 0);
	spec_component(L, 1, norm, "motor", "motor.lag2", "eha.motor.lag2{...}", 1);
	spec_component(L, 1, norm, "pump", "pump.map", "eha.pump.map{...}", 1);
	spec_component(L, 1, norm, "cylinder", "cylinder", "eha.cylinder{...}", 1);
	spec_component(L, 1, norm, "load", "load", "eha.load{...} or { mass = ..., spring = ... }", 1);
	spec_component(L, 1, norm, "relief", "valve.relief", "eha.valve.relief{...}", 0);
	spec_component(L, 1, norm, "check", "valve.check", "eha.valve.check{...}", 0);
	spec_component(L, 1, norm, "reservoir", "reservoir", "eha.reservoir{...}", 1);
	spec_component(L, 1, norm, "control", "control.pi", "eha.control.pi{...}", 1);

	lx_actuator *a = lua_newuserdatauv(L, sizeof *a, 1);
	memset(a, 0, sizeof *a);              /* valid and empty before any resource */
	luaL_setmetatable(L, LX_ACTUATOR);
	eha_fpvs *s = &a->fpvs;
	s->base.cls = &eha_fpvs_class;
	eha_err err;

	read_slot(L, norm, "fluid", &eha_fluid_desc, &s->fluid, NULL);
	read_slot(L, norm, "motor", &eha_motor_lag2_desc, &s->motor, NULL);
	read_slot(L, norm, "cylinder", &eha_cylinder_desc, &s->cyl, NULL);
	read_slot(L, norm, "load", &eha_load_desc, &s->load, NULL);
	read_slot(L, norm, "relief", &eha_relief_desc, &s->relief, &s->has_relief);
	read_slot(L, norm, "check", &eha_check_desc, &s->check, &s->has_check);
	read_slot(L, norm, "reservoir", &eha_reservoir_desc, &s->res, NULL);
	read_slot(L, norm, "control", &eha_pi_desc, &s->ctrl, NULL);

	/* friction: cylinder.friction.{positive,negative} */
	lua_getfield(L, norm, "cylinder");
	if (lua_getfield(L, -1, "friction") == LUA_TTABLE) {
		static const char *const sets[2] = { "positive", "negative" };
		for (int i = 0; i < 2; i++) {
			lua_getfield(L, -1, sets[i]);
			lx_read_params(L, -1, &eha_lugre_set_desc, &s->fric.set[i], kind_extra);
			lua_pop(L, 1);
		}
		s->has_friction = 1;
	}
	lua_pop(L, 2);

	lua_getfield(L, norm, "pump");
	a->arena = load_pump(L, lua_gettop(L), &s->pump, &err);
	if (a->arena == NULL)
		lx_raise(L, &err);
	lua_pop(L, 1);

	lua_pushvalue(L, norm);
	lua_setiuservalue(L, -2, 1);
	return 1;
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
	const char *key = luaL_checkstring(L, 2);
	if (strcmp(key, "architecture") == 0) {
		lua_pushstring(L, a->fpvs.base.cls->architecture);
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
	const char *name = luaL_checkstring(L, 1);
	const lx_kind *k = find_kind(name);
	const eha_component_desc *d = k ? k->desc : NULL;
	if (k && strcmp(name, "friction.lugre") == 0)
		d = &eha_lugre_set_desc;
	if (d == NULL)
		return luaL_argerror(L, 1, lua_pushfstring(L, "unknown component kind '%s'", name));
	lua_createtable(L, d->nparams, 0);
	for (int i = 0; i < d->nparams; i++) {
		const eha_param *p = &d->params[i];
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
		lua_rawseti(L, -2, i + 1);
	}
	return 1;
}

static int component_tostring(lua_State *L)
{
	lua_getfield(L, 1, "kind");
	lua_pushfstring(L, "ehalab.Component(%s)", luaL_optstring(L, -1, "?"));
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
	if (lua_type(L, 2) != LUA_TSTRING)
		return 0;
	const char *key = lua_tostring(L, 2);
	size_t flen = strlen(family);
	const char *best = NULL;
	int bestd = 1 << 20;
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
		const char *name = kinds[i].name;
		if (strncmp(name, family, flen) != 0 || name[flen] != '.')
			continue;
		int d = eha_edit_distance(key, name + flen + 1);
		if (d < bestd) { bestd = d; best = name; }
		luaL_addstring(&b, luaL_bufflen(&b) ? ", " : "");
		luaL_addstring(&b, name);
	}
	luaL_pushresult(&b);
	int len = (int)strlen(key);
	if (best && bestd <= (len < 6 ? 2 : len / 3 + 1))
		return lx_error(L, "unknown component kind '%s.%s' (did you mean '%s'? known: %s)",
		                family, key, best, lua_tostring(L, -1));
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
	lua_pushcfunction(L, actuator_spec);
	lua_setfield(L, -2, "spec");
	lua_setfield(L, -2, "methods");
	lua_pop(L, 1);

	/* constructors: core.<family>.<kind> or core.<name> */
	for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
		const char *name = kinds[i].name, *dot = strchr(name, '.');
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
			lua_pushlightuserdata(L, (void *)&kinds[i]);
			lua_pushcclosure(L, l_component, 1);
			lua_setfield(L, -2, dot + 1);
			lua_pop(L, 2);
		} else {
			lua_pushlightuserdata(L, (void *)&kinds[i]);
			lua_pushcclosure(L, l_component, 1);
			lua_setfield(L, -2, name);
		}
	}
	lua_pushcfunction(L, l_actuator);
	lua_setfield(L, -2, "actuator");
	lua_pushcfunction(L, l_describe);
	lua_setfield(L, -2, "describe");
}
