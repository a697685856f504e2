/*
** l_with.c -- act:with{ ["slot.param"] = value, ... }: a new actuator built
** from a copy of act's specification with some parameters changed.
**
** A path names a component of the actuator and one of its parameters:
** "motor.k_m", "cylinder.friction.coulomb", "cylinder.friction.positive.Fc"
** (a LuGre set; "cylinder.friction.Fc" sets both), or a field of the
** actuator itself ("motor_speed", "port_volume").  Each changed component
** goes through its constructor again, so a value is checked for units,
** finiteness and range with the message a script gets when it writes the
** component, and the actuator is rebuilt by eha.actuator.  The original is
** not touched: the copy is deep.
**
** A parameter the constructor derives from others (cylinder.area_b from
** area, x_min and x_max from stroke, a breakaway force from the Coulomb
** force, ...) follows the change when its value is the one the constructor
** would derive; given explicitly to another value, it stays.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lua/l_actuator.h"
#include "lua/lx.h"

/* the fields of the actuator itself that act:with can change (offsets unused) */
static const eha_param actuator_params[] = {
	{ "motor_speed", &EHA_DIM_FREQ, 0, 0, 0, INFINITY, EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s",
	  "constant motor speed of a vpfs actuator" },
	{ "port_volume", &EHA_DIM_VOLUME, 0, 0, 0, INFINITY, EHA_P_LO_OPEN, "m^3", "volume of each servo valve port (cva)" },
};
static const eha_component_desc actuator_desc = {
	.name = "actuator", .params = actuator_params, .nparams = EHA_NPARAMS(actuator_params)
};

/* ------------------------------------------------------------ suggestions */

/* the one "did you mean" rule (model/param.h), the key given with each candidate */
typedef eha_suggest nearest;
#define NEAREST_INIT { NULL, "", 1 << 20 }

static void near_add(nearest *n, const char *key, const char *cand)
{
	n->key = key;
	eha_suggest_add(n, cand);
}

static const char *near_best(const nearest *n, const char *key)
{
	(void)key;
	return eha_suggest_best(n);
}

static int compare_names(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/*
** The string keys of the table at t whose values are tables (its
** components), sorted and joined, pushed: "check, control, cylinder, ...";
** each is offered to n as a suggestion for key.  Sorted in C: the message
** must not depend on the hash order, nor call the script's `table`.
*/
static const char *component_list(lua_State *L, int t, nearest *n, const char *key)
{
	t = lua_absindex(L, t);
	int count = 0, k = 0;
	lua_pushnil(L);
	while (lua_next(L, t)) {
		count += lua_type(L, -2) == LUA_TSTRING && lua_istable(L, -1);
		lua_pop(L, 1);
	}
	const char **names = lua_newuserdatauv(L, sizeof(char *) * (size_t)(count + 1), 0);
	lua_pushnil(L);
	while (lua_next(L, t)) {
		if (lua_type(L, -2) == LUA_TSTRING && lua_istable(L, -1) && k < count) {
			names[k++] = lua_tostring(L, -2);     /* anchored in the table */
			if (n)
				near_add(n, key, lua_tostring(L, -2));
		}
		lua_pop(L, 1);
	}
	qsort(names, (size_t)k, sizeof *names, compare_names);
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	for (int i = 0; i < k; i++) {
		if (i > 0)
			luaL_addstring(&b, ", ");
		luaL_addstring(&b, names[i]);
	}
	luaL_pushresult(&b);
	lua_remove(L, -2);
	return lua_tostring(L, -1);
}

static void param_names(luaL_Buffer *b, const eha_component_desc *d)
{
	for (int i = 0; d && i < d->nparams; i++) {
		if (luaL_bufflen(b) > 0)
			luaL_addstring(b, ", ");
		luaL_addstring(b, d->params[i].name);
	}
}

/* ------------------------------------------------------------------ paths */

static int name_char(int c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

static void split_path(lua_State *L, const char *path, lx_path *out)
{
	memset(out, 0, sizeof *out);
	out->value = NAN;
	if (strlen(path) >= sizeof out->text)
		luaL_error(L, "'%s' is too long for a parameter path", path);
	snprintf(out->text, sizeof out->text, "%s", path);
	const char *p = path;
	for (;;) {
		size_t len = 0;
		while (name_char((unsigned char)p[len]))
			len++;
		if (len == 0 || len >= sizeof out->part[0] || out->nparts == LX_PATH_DEPTH || (p[len] && p[len] != '.'))
			luaL_error(L, "'%s' is not a parameter path: write \"component.parameter\" (e.g. \"motor.k_m\", "
			           "\"cylinder.friction.coulomb\")", path);
		memcpy(out->part[out->nparts], p, len);
		out->part[out->nparts++][len] = '\0';
		if (p[len] == '\0')
			break;
		p += len + 1;
	}
}

/* the first i names of the path joined by dots into buf */
static const char *prefix(const lx_path *lp, int i, char *buf, size_t n)
{
	buf[0] = '\0';
	for (int k = 0; k < i; k++) {
		size_t len = strlen(buf);
		snprintf(buf + len, n - len, "%s%s", k ? "." : "", lp->part[k]);
	}
	return buf;
}

/* the parameter called name of kind: in part 0 or 1 of its descriptors */
static const eha_param *kind_param(const char *kind, const char *name, const eha_component_desc **desc)
{
	for (int part = 0; part < 2; part++) {
		const eha_component_desc *d = lx_kind_desc(kind, part);
		const eha_param *p = d ? eha_param_find(d, name) : NULL;
		if (p) {
			*desc = d;
			return p;
		}
	}
	return NULL;
}

/* "coulomb, breakaway, viscous" for kind, pushed */
static const char *kind_params_text(lua_State *L, const char *kind)
{
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	param_names(&b, lx_kind_desc(kind, 0));
	param_names(&b, lx_kind_desc(kind, 1));
	luaL_pushresult(&b);
	return lua_tostring(L, -1);
}

static void nearest_param(nearest *n, const char *kind, const char *key)
{
	for (int part = 0; part < 2; part++) {
		const eha_component_desc *d = lx_kind_desc(kind, part);
		for (int i = 0; d && i < d->nparams; i++)
			near_add(n, key, d->params[i].name);
	}
}

/* a field of the actuator itself: motor_speed (fpvs, vpfs, vpvs) or port_volume (cva) */
static void actuator_field(lua_State *L, int spec, lx_path *out)
{
	lua_getfield(L, spec, "architecture");
	int cva = lua_type(L, -1) == LUA_TSTRING && strcmp(lua_tostring(L, -1), "cva") == 0;
	lua_pop(L, 1);
	const char *name = out->part[0], *field = cva ? "port_volume" : "motor_speed";
	if (lua_getfield(L, spec, name) == LUA_TTABLE && lua_getfield(L, -1, "kind") == LUA_TSTRING) {
		const char *k = lua_tostring(L, -1);
		luaL_error(L, "'%s' is a component (%s), not a parameter: write \"%s.<parameter>\" (%s)", name, k, name,
		           kind_params_text(L, k));
	}
	lua_settop(L, spec);
	if (strcmp(name, field) != 0) {
		nearest n = NEAREST_INIT;
		near_add(&n, name, field);
		const char *comps = component_list(L, spec, &n, name);
		const char *best = near_best(&n, name);
		if (best)
			luaL_error(L, "the actuator has no parameter '%s' (did you mean '%s'?); a path is "
			           "\"component.parameter\", components: %s", name, best, comps);
		luaL_error(L, "the actuator has no parameter '%s': a path is \"component.parameter\" (e.g. \"motor.k_m\"), "
		           "components: %s; or the actuator's own '%s'", name, comps, field);
	}
	out->desc = &actuator_desc;
	out->param = eha_param_find(&actuator_desc, field);
	lua_getfield(L, spec, field);
	if (lua_type(L, -1) == LUA_TNUMBER && lua_tonumber(L, -1) > 0.0)
		out->value = lua_tonumber(L, -1);
	lua_pop(L, 1);
}

void lx_resolve_path(lua_State *L, int idx, const char *path, lx_path *out)
{
	int top = lua_gettop(L);
	lx_check_actuator(L, idx);
	split_path(L, path, out);
	lua_getiuservalue(L, idx, 1);
	int spec = lua_gettop(L), t = spec;
	char where[160];
	if (out->nparts == 1) {
		actuator_field(L, spec, out);
		lua_settop(L, top);
		return;
	}
	int in_set = 0;
	for (int i = 0; i < out->nparts - 1; i++) {
		const char *key = out->part[i];
		lua_getfield(L, t, key);
		if (!lua_istable(L, -1)) {
			nearest n = NEAREST_INIT;
			if (i == 0) {
				const char *comps = component_list(L, spec, &n, key);
				const char *best = near_best(&n, key);
				if (best)
					luaL_error(L, "the actuator has no component '%s' (did you mean '%s'? it has: %s)", key, best, comps);
				luaL_error(L, "the actuator has no component '%s' (it has: %s)", key, comps);
			}
			prefix(out, i, where, sizeof where);
			if (lua_type(L, -1) == LUA_TNUMBER || (out->kind[0] && kind_param(out->kind, key, &out->desc)))
				luaL_error(L, "'%s.%s' is a parameter of %s, not a component: write \"%s.%s\"", where, key,
				           out->kind, where, key);
			component_list(L, t, &n, key);
			lua_pop(L, 1);
			if (out->kind[0])
				nearest_param(&n, out->kind, key);
			const char *best = near_best(&n, key);
			if (best)
				luaL_error(L, "%s (%s) has no '%s' (did you mean '%s'?)", where, out->kind, key, best);
			luaL_error(L, "%s (%s) has no '%s' (its parameters: %s)", where, out->kind, key,
			           kind_params_text(L, out->kind));
		}
		t = lua_gettop(L);
		lua_getfield(L, t, "kind");
		if (lua_type(L, -1) == LUA_TSTRING) {
			out->comp = i + 1;
			snprintf(out->kind, sizeof out->kind, "%s", lua_tostring(L, -1));
		} else if (strcmp(out->kind, "friction.lugre") == 0 && out->comp == i && !in_set &&
		           (strcmp(key, "positive") == 0 || strcmp(key, "negative") == 0))
			in_set = 1;
		else {
			prefix(out, i + 1, where, sizeof where);
			luaL_error(L, "'%s' is a table of %s, not a component: act:with changes the parameters of components",
			           where, out->kind[0] ? out->kind : "the actuator");
		}
		lua_pop(L, 1);
	}
	const char *name = out->part[out->nparts - 1];
	prefix(out, out->nparts - 1, where, sizeof where);
	const eha_component_desc *lugre = lx_kind_desc("friction.lugre", 0);
	if (in_set)
		out->desc = lugre;
	out->param = in_set ? eha_param_find(lugre, name) : kind_param(out->kind, name, &out->desc);
	if (out->param && !in_set && strcmp(out->kind, "friction.lugre") == 0)
		out->both_sets = 1;
	if (out->param == NULL) {
		lua_getfield(L, t, name);
		if (lua_istable(L, -1)) {
			lua_getfield(L, -1, "kind");
			if (lua_type(L, -1) == LUA_TSTRING) {
				const char *k = lua_tostring(L, -1);
				luaL_error(L, "'%s.%s' is a component (%s), not a parameter: write \"%s.%s.<parameter>\" (%s)",
				           where, name, k, where, name, kind_params_text(L, k));
			}
			luaL_error(L, "'%s.%s' is a table, not a parameter: act:with changes numeric parameters", where, name);
		}
		nearest n = NEAREST_INIT;
		if (in_set)
			for (int i = 0; i < lugre->nparams; i++)
				near_add(&n, name, lugre->params[i].name);
		else
			nearest_param(&n, out->kind, name);
		const char *best = near_best(&n, name);
		if (best)
			luaL_error(L, "%s (%s) has no parameter '%s' (did you mean '%s'?)", where, out->kind, name, best);
		luaL_error(L, "%s (%s) has no parameter '%s' (known: %s)", where, out->kind, name,
		           kind_params_text(L, out->kind));
	}
	if (out->both_sets) {          /* the value of the positive set stands for both */
		lua_getfield(L, t, "positive");
		t = lua_gettop(L);
	}
	lua_getfield(L, t, name);
	if (lua_type(L, -1) == LUA_TNUMBER)
		out->value = lua_tonumber(L, -1);
	lua_settop(L, top);
}

/* ---------------------------------------------------------------- copying */

/* a deep copy of the table at t (metatables kept, functions and userdata shared) at the top */
static void deep_copy(lua_State *L, int t, int depth)
{
	t = lua_absindex(L, t);
	luaL_checkstack(L, 6, "act:with: the specification is nested too deeply");
	lua_newtable(L);
	lua_pushnil(L);
	while (lua_next(L, t)) {                       /* copy key value */
		if (lua_istable(L, -1) && depth < 16) {
			deep_copy(L, -1, depth + 1);
			lua_replace(L, -2);                   /* copy key value' */
		}
		lua_pushvalue(L, -2);
		lua_insert(L, -2);                        /* copy key key value' */
		lua_rawset(L, -4);
	}
	if (lua_getmetatable(L, t))
		lua_setmetatable(L, -2);
}

/* push the table reached from t by the first n names of the path */
static void walk(lua_State *L, int t, const lx_path *lp, int n)
{
	lua_pushvalue(L, t);
	for (int i = 0; i < n; i++) {
		lua_getfield(L, -1, lp->part[i]);
		lua_remove(L, -2);
	}
}

/* a shallow copy of the table at t, without its metatable, at the top */
static void plain_copy(lua_State *L, int t)
{
	t = lua_absindex(L, t);
	lua_newtable(L);
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pushvalue(L, -2);
		lua_insert(L, -2);
		lua_rawset(L, -4);
	}
}

/* ---------------------------------------------------- derived parameters */

static int same(double a, double b)
{
	return a == b || fabs(a - b) <= 1e-12 * fmax(fabs(a), fabs(b));
}

enum { DERIVE_MAX = 96 };

typedef union derive_buf {
	double d[1024];
	void *p;
} derive_buf;

/*
** The parameters in cand (flags) whose value, with all of them removed
** together, comes back from the component's check: clears the others.
** Returns 1 when the check passed for that set, 0 when it refused it.
*/
static int derive_set(const eha_component_desc *d, const derive_buf *old, derive_buf *tmp, int *cand)
{
	for (;;) {
		int any = 0;
		memcpy(tmp, old, d->size);
		for (int i = 0; i < d->nparams; i++)
			if (cand[i]) {
				*eha_param_ptr(tmp, &d->params[i]) = NAN;
				any = 1;
			}
		if (!any)
			return 1;
		eha_err err;
		if (eha_params_check(d, tmp, &err) < 0)
			return 0;
		int dropped = 0;
		for (int i = 0; i < d->nparams; i++)
			if (cand[i] && !same(*eha_param_ptr(tmp, &d->params[i]), *eha_param_ptr((void *)old, &d->params[i]))) {
				cand[i] = 0;               /* given explicitly: it stays */
				dropped = 1;
			}
		if (!dropped)
			return 1;
	}
}

/*
** Remove from the new component table at dst the parameters the constructor
** derives from others (see the head of the file), judged on the original
** component at orig; the changed names stay.  Parameters without a default
** that are not required are the candidates; the check function of the
** descriptor derives them.  The fluid's viscosity part is left as it is (its
** check needs the viscosity table), and so are LuGre sets (nothing derived).
*/
static void drop_derived(lua_State *L, int orig, int dst, const char *kind, const char *const *changed, int nchanged)
{
	const eha_component_desc *d = lx_kind_desc(kind, 0);
	if (d == NULL || strcmp(kind, "friction.lugre") == 0 || d->nparams > DERIVE_MAX || d->size > sizeof(derive_buf))
		return;
	derive_buf old, tmp;
	int cand[DERIVE_MAX], single[DERIVE_MAX], ncand = 0;
	memset(&old, 0, sizeof old);
	eha_params_defaults(d, &old);
	for (int i = 0; i < d->nparams; i++) {
		const eha_param *p = &d->params[i];
		int derivable = !(p->flags & EHA_P_REQUIRED) && isnan(*eha_param_ptr(&old, p));
		lua_getfield(L, orig, p->name);
		cand[i] = 0;
		if (lua_type(L, -1) == LUA_TNUMBER) {
			*eha_param_ptr(&old, p) = lua_tonumber(L, -1);
			cand[i] = derivable;
		}
		lua_pop(L, 1);
		for (int k = 0; k < nchanged; k++)
			if (strcmp(changed[k], p->name) == 0)
				cand[i] = 0;
		ncand += cand[i];
	}
	if (ncand == 0)
		return;
	int keep[DERIVE_MAX];
	memcpy(keep, cand, sizeof keep);
	if (!derive_set(d, &old, &tmp, cand)) {
		/* the check refused them together (x_min without x_max): one by one */
		for (int i = 0; i < d->nparams; i++) {
			memset(single, 0, sizeof single);
			single[i] = keep[i];
			cand[i] = keep[i] && derive_set(d, &old, &tmp, single) && single[i];
		}
	}
	for (int i = 0; i < d->nparams; i++)
		if (cand[i]) {
			lua_pushnil(L);
			lua_setfield(L, dst, d->params[i].name);
		}
}

/* ------------------------------------------------------------- act:with */

/* the component path of lp as text ("cylinder.friction"), for grouping */
static const char *comp_key(const lx_path *lp, char *buf, size_t n)
{
	return prefix(lp, lp->comp, buf, n);
}

int lx_with_p(lua_State *L)
{
	lx_check_actuator(L, 1);
	if (!lua_istable(L, 2))
		return luaL_error(L, "expected a table of changes { [\"motor.k_m\"] = value, ... }, got a %s",
		                  luaL_typename(L, 2));
	lua_settop(L, 2);
	/* the paths, sorted: the order of the checks (and of their messages) does not depend on hashing */
	int n = 0;
	lua_pushnil(L);
	while (lua_next(L, 2)) {
		size_t len;
		if (lua_type(L, -2) != LUA_TSTRING)
			luaL_error(L, "the keys are parameter paths such as \"motor.k_m\" (got a %s key)", luaL_typename(L, -2));
		const char *key = lua_tolstring(L, -2, &len);      /* a string: lua_next is not disturbed */
		if (strlen(key) != len)
			luaL_error(L, "the path '%s' is followed by a NUL byte (\\0): paths are text without NUL bytes", key);
		n++;
		lua_pop(L, 1);
	}
	const char **names = lua_newuserdatauv(L, sizeof(char *) * (size_t)(n + 1), 0);     /* 3 */
	lx_path *paths = lua_newuserdatauv(L, sizeof(lx_path) * (size_t)(n + 1), 0);       /* 4 */
	int k = 0;
	lua_pushnil(L);
	while (lua_next(L, 2)) {
		names[k++] = lua_tostring(L, -2);      /* anchored in the changes table */
		lua_pop(L, 1);
	}
	qsort(names, (size_t)n, sizeof *names, compare_names);
	for (int i = 0; i < n; i++)
		lx_resolve_path(L, 1, names[i], &paths[i]);

	lua_getiuservalue(L, 1, 1);
	int spec = lua_gettop(L);                  /* 5 */
	deep_copy(L, spec, 0);
	int copy = lua_gettop(L);                  /* 6 */
	for (int i = 0; i < n; i++) {
		const lx_path *lp = &paths[i];
		const char *name = lp->part[lp->nparts - 1];
		walk(L, copy, lp, lp->nparts - 1);
		int t = lua_gettop(L);
		for (int s = 0; s < (lp->both_sets ? 2 : 1); s++) {
			if (lp->both_sets)
				lua_getfield(L, t, s ? "negative" : "positive");
			lua_getfield(L, 2, names[i]);
			lua_setfield(L, lp->both_sets ? -2 : t, name);
			if (lp->both_sets)
				lua_pop(L, 1);
		}
		lua_settop(L, copy);
	}

	/* each changed component through its constructor, the deepest first
	   (cylinder.friction before cylinder: the cylinder takes the friction as it is) */
	for (int depth = LX_PATH_DEPTH; depth >= 1; depth--)
		for (int i = 0; i < n; i++) {
			char key[160], other[160];
			if (paths[i].comp != depth)
				continue;
			comp_key(&paths[i], key, sizeof key);
			int first = 1;
			for (int j = 0; j < i; j++)
				if (paths[j].comp == depth && strcmp(comp_key(&paths[j], other, sizeof other), key) == 0)
					first = 0;
			if (!first)
				continue;
			const char *changed[64];
			int nchanged = 0;
			for (int j = i; j < n && nchanged < 64; j++)
				if (paths[j].comp == depth && strcmp(comp_key(&paths[j], other, sizeof other), key) == 0 &&
				    paths[j].nparts == depth + 1)
					changed[nchanged++] = paths[j].part[depth];
			walk(L, spec, &paths[i], depth);            /* orig */
			walk(L, copy, &paths[i], depth - 1);        /* orig parent */
			int orig = lua_gettop(L) - 1, parent = lua_gettop(L);
			lua_pushcfunction(L, lx_build_component);
			lua_pushstring(L, paths[i].kind);
			lua_getfield(L, parent, paths[i].part[depth - 1]);
			plain_copy(L, -1);
			lua_remove(L, -2);                          /* ... build kind new */
			drop_derived(L, orig, lua_gettop(L), paths[i].kind, changed, nchanged);
			lua_call(L, 2, 1);
			lua_setfield(L, parent, paths[i].part[depth - 1]);
			lua_settop(L, copy);
		}

	/* the builder refuses motor_speed = 0, which marks "none" */
	lua_getfield(L, copy, "motor_speed");
	if (lua_type(L, -1) == LUA_TNUMBER && lua_tonumber(L, -1) == 0.0) {
		lua_pushnil(L);
		lua_setfield(L, copy, "motor_speed");
	}
	lua_pop(L, 1);
	lua_pushcfunction(L, lx_build_actuator);
	lua_pushvalue(L, copy);
	lua_call(L, 1, 1);
	return 1;
}

int lx_actuator_with(lua_State *L)
{
	lx_check_actuator(L, 1);
	if (!lua_istable(L, 2))
		return lx_error(L, "act:with: expected a table of changes, e.g. act:with{ [\"control.kp\"] = 2 } (got a %s)",
		                luaL_typename(L, 2));
	lua_settop(L, 2);
	lua_pushcfunction(L, lx_with_p);
	lua_insert(L, 1);
	int rc = lua_pcall(L, 2, 1, 0);
	if (rc == LUA_OK)
		return 1;
	/* a memory error or a tripped limit goes on as it is */
	if (rc == LUA_ERRMEM || lx_ctx(L)->killed || lua_type(L, -1) != LUA_TSTRING)
		return lua_error(L);
	return lx_error(L, "act:with: %s", lua_tostring(L, -1));
}
