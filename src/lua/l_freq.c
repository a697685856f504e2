/*
** l_freq.c -- act:bode{...}: the frequency response of the nonlinear
** actuator by sine dwell (study/freq.h).
**
** The frequencies run in parallel, each on a copy of the actuator made in
** sample storage this binding allocates as userdata (so that the memory
** budget sees it): an lx_actuator is a plain struct whose class and layout
** live inside it, so a copy is rebound by its architecture's init; its
** pump maps, viscosity tables and curves point at the arrays of the
** original, which are read only and stay alive on the stack during the
** call.  An actuator whose controller is a Lua law (control.lua) calls Lua
** during the run and there is one lua_State: its frequencies run one after
** the other on the original, in this thread (the result says workers = 1).
*/
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "study/freq.h"
#include "lua/l_actuator.h"
#include "lua/l_copy.h"
#include "lua/lx.h"

#define PI 3.14159265358979323846

static const char *const bode_known[] = {
	"frequencies", "amplitude", "around", "load", "kind", "settle", "settle_time", "settle_tol", "settle_max",
	"measure", "measure_time",
	"workers", "rtol", "dt", "max_step", NULL
};
static const char *const range_known[] = { "from", "to", "n", NULL };

/* a frequency in Hz: a number (Hz), or a string in Hz or as an angular rate (rad/s, rpm) */
static double read_hz(lua_State *L, int idx, const char *what)
{
	if (lua_type(L, idx) == LUA_TNUMBER)
		return lua_tonumber(L, idx);
	if (lua_type(L, idx) != LUA_TSTRING)
		lx_error(L, "bode: %s: expected a frequency in Hz (a number or a string such as \"2 Hz\"), got a %s", what,
		         luaL_typename(L, idx));
	char w[96];
	snprintf(w, sizeof w, "bode: %s", what);
	const char *text = lx_checkcstring(L, idx, w, NULL);
	eha_quantity q;
	eha_err err;
	if (eha_units_parse(text, &q, &err) < 0)
		lx_error(L, "bode: %s: %s", what, err.msg);
	if (!eha_dim_eq(q.dim, EHA_DIM_FREQ))
		lx_error(L, "bode: %s: '%s' is not a frequency (give Hz, e.g. \"2 Hz\", or rad/s)", what, text);
	if (q.has_angle)                     /* rad/s, rpm: the SI value is rad/s */
		return q.value / (2.0 * PI);
	if (!q.has_hz)
		lx_error(L, "bode: %s: '%s' is ambiguous: give Hz (\"2 Hz\") or an angular rate (\"12.6 rad/s\")", what, text);
	return q.value;
}

/*
** The frequency list at field 'frequencies' of the options at t: an array,
** or { from = ..., to = ..., n = ... } log spaced.  Returns the count; the
** values go in a userdata left on the stack.
*/
static int read_frequencies(lua_State *L, int t, double **out)
{
	lua_getfield(L, t, "frequencies");
	int ft = lua_gettop(L);
	if (lua_isnil(L, ft))
		lx_error(L, "bode: 'frequencies' is required: a list in Hz such as { 0.5, 1, \"2 Hz\" }, or "
		         "{ from = \"0.1 Hz\", to = \"30 Hz\", n = 25 } (log spaced)");
	if (!lua_istable(L, ft))
		lx_error(L, "bode: 'frequencies' must be a list of frequencies or { from = ..., to = ..., n = ... }, got a %s",
		         luaL_typename(L, ft));
	lua_getfield(L, ft, "from");
	int ranged = !lua_isnil(L, -1);
	lua_pop(L, 1);
	lua_getfield(L, ft, "to");
	ranged = ranged || !lua_isnil(L, -1);
	lua_pop(L, 1);
	int n;
	double *f;
	if (ranged) {
		lx_check_keys(L, ft, "bode: frequencies", range_known, 0);
		lua_getfield(L, ft, "from");
		lua_getfield(L, ft, "to");
		if (lua_isnil(L, -2) || lua_isnil(L, -1))
			lx_error(L, "bode: 'frequencies' needs both 'from' and 'to' (and 'n', default 25)");
		double fa = read_hz(L, -2, "frequencies.from"), fb = read_hz(L, -1, "frequencies.to");
		lua_pop(L, 2);
		lua_getfield(L, ft, "n");
		lua_Integer ni = 25;
		if (!lua_isnil(L, -1))
			ni = lx_checkint(L, -1, 2, EHA_FREQ_MAX, "bode: frequencies.n");
		lua_pop(L, 1);
		if (ni < 2 || ni > EHA_FREQ_MAX)
			lx_error(L, "bode: frequencies.n = %lld is out of range (accepted: 2 .. %d)", (long long)ni, EHA_FREQ_MAX);
		if (!(fa > 0.0) || !isfinite(fa) || !(fb > fa) || !isfinite(fb))
			lx_error(L, "bode: frequencies from %g Hz to %g Hz: need 0 < from < to, finite", fa, fb);
		n = (int)ni;
		f = lua_newuserdatauv(L, sizeof(double) * (size_t)n, 0);
		for (int i = 0; i < n; i++)
			f[i] = fa * pow(fb / fa, (double)i / (double)(n - 1));
		f[n - 1] = fb;
	} else {
		lua_Integer len = luaL_len(L, ft);
		if (len < 1)
			lx_error(L, "bode: the frequency list is empty (give at least one frequency > 0 Hz)");
		if (len > EHA_FREQ_MAX)
			lx_error(L, "bode: %lld frequencies are too many (at most %d)", (long long)len, EHA_FREQ_MAX);
		lx_check_keys(L, ft, "bode: frequencies", range_known, (int)len);
		n = (int)len;
		f = lua_newuserdatauv(L, sizeof(double) * (size_t)n, 0);
		for (int i = 0; i < n; i++) {
			char what[48];
			snprintf(what, sizeof what, "frequency %d", i + 1);
			lua_geti(L, ft, i + 1);
			f[i] = read_hz(L, -1, what);
			lua_pop(L, 1);
			if (!(f[i] > 0.0) || !isfinite(f[i]))
				lx_error(L, "bode: frequency %d = %g Hz must be > 0 Hz and finite", i + 1, f[i]);
			if (i > 0 && !(f[i] > f[i - 1]))
				lx_error(L, "bode: the frequencies must increase: frequency %d = %g Hz follows %g Hz", i + 1, f[i],
				         f[i - 1]);
		}
	}
	lua_remove(L, ft);                   /* the userdata stays */
	*out = f;
	return n;
}

/* the stall force A_A dp_max a "%" of a force amplitude refers to; 0 when there is none */
static double stall_force(const lx_actuator *a, const char **what)
{
	if (a->is_cva) {
		*what = "the stall force A_A p_supply (the nominal supply pressure)";
		return a->cva.rod.cyl.area * a->cva.p_nominal;
	}
	*what = "the stall force A_A p_open (the relief valves' opening pressure)";
	return a->hyd.has_relief ? a->hyd.rod.cyl.area * a->hyd.relief.p_open : 0.0;
}

/* the amplitude: SI (m or N), or a string with units; "%" of the stroke / of the stall force */
static double read_amplitude(lua_State *L, int t, const lx_actuator *a, eha_freq_kind kind)
{
	const eha_cylinder *cyl = &(a->is_cva ? &a->cva.rod : &a->hyd.rod)->cyl;
	const char *ex = kind == EHA_FREQ_STIFFNESS ? "a force such as \"2 kN\" or \"5 %\" of the stall force"
	                                            : "\"2 %\" of the stroke or a length such as \"0.5 mm\"";
	lua_getfield(L, t, "amplitude");
	if (lua_isnil(L, -1))
		lx_error(L, "bode: 'amplitude' is required (the sine's amplitude: %s)", ex);
	double v = NAN;
	if (lua_type(L, -1) == LUA_TSTRING && strchr(lua_tostring(L, -1), '%')) {
		eha_quantity q;
		eha_err err;
		if (eha_units_parse(lua_tostring(L, -1), &q, &err) < 0 || !eha_dim_eq(q.dim, EHA_DIM_NONE))
			lx_error(L, "bode: 'amplitude' = '%s': a percentage is written \"2 %%\"", lua_tostring(L, -1));
		if (kind == EHA_FREQ_STIFFNESS) {
			const char *what;
			double fs = stall_force(a, &what);
			if (!(fs > 0.0))
				lx_error(L, "bode: 'amplitude' = '%s': a percentage of a force needs %s, and this actuator has no "
				         "relief valves; give the force (\"2 kN\")", lua_tostring(L, -1), what);
			v = q.value * fs;
		} else
			v = q.value * cyl->stroke;
	} else {
		eha_err err;
		const eha_dim *dim = kind == EHA_FREQ_STIFFNESS ? &EHA_DIM_FORCE : &EHA_DIM_LENGTH;
		if (lx_quantity(L, -1, dim, 0, "bode: 'amplitude'", &v, &err) < 0)
			lx_error(L, "%s (%s)", err.msg, ex);
	}
	lua_pop(L, 1);
	if (!(v > 0.0) || !isfinite(v))
		lx_error(L, "bode: 'amplitude' = %g %s must be > 0 and finite (%s)", v,
		         kind == EHA_FREQ_STIFFNESS ? "N" : "m", ex);
	return v;
}

/* a whole number option in [lo, hi] */
static int read_count(lua_State *L, int t, const char *field, int def, int lo, int hi, const char *unit)
{
	return lx_opt_count(L, t, field, def, lo, hi, "bode", unit);
}

/* ------------------------------------------------------ the copies */

/* each worker's copy: lx_actuator_copy (l_copy.h), which the workbench's Frequency screen shares */

/* ------------------------------------------------------ the result */

static void set_array(lua_State *L, int res, const char *name, const eha_freq_result *r, size_t offset)
{
	lua_createtable(L, r->n, 0);
	for (int i = 0; i < r->n; i++) {
		lua_pushnumber(L, *(const double *)((const char *)&r->pt[i] + offset));
		lua_rawseti(L, -2, i + 1);
	}
	lua_setfield(L, res, name);
}

/* res[name] = the n integers of v */
static void set_integers(lua_State *L, int res, const char *name, const lua_Integer *v, int n)
{
	lua_createtable(L, n, 0);
	for (int i = 0; i < n; i++) {
		lua_pushinteger(L, v[i]);
		lua_rawseti(L, -2, i + 1);
	}
	lua_setfield(L, res, name);
}

static void push_result(lua_State *L, const eha_freq_result *r)
{
	lua_createtable(L, 0, 24);
	int res = lua_gettop(L);
	lua_pushstring(L, eha_freq_kind_name(r->kind));
	lua_setfield(L, res, "kind");
	lua_pushnumber(L, r->amplitude);
	lua_setfield(L, res, "amplitude");
	lua_pushnumber(L, r->around);
	lua_setfield(L, res, "around");
	lua_pushnumber(L, r->load);
	lua_setfield(L, res, "load");
	lua_pushinteger(L, r->workers);
	lua_setfield(L, res, "workers");
	lua_pushinteger(L, r->n);
	lua_setfield(L, res, "n");
	set_array(L, res, "frequency", r, offsetof(eha_freq_point, freq));
	set_array(L, res, "gain", r, offsetof(eha_freq_point, gain));
	set_array(L, res, "gain_db", r, offsetof(eha_freq_point, gain_db));
	set_array(L, res, "phase", r, offsetof(eha_freq_point, phase));
	set_array(L, res, "thd", r, offsetof(eha_freq_point, thd));
	set_array(L, res, "explained", r, offsetof(eha_freq_point, explained));
	set_array(L, res, "settled", r, offsetof(eha_freq_point, t_settle));
	set_array(L, res, "residual", r, offsetof(eha_freq_point, residual));
	lua_Integer counts[EHA_FREQ_MAX];
	for (int i = 0; i < r->n; i++)
		counts[i] = r->pt[i].periods;
	set_integers(L, res, "measured", counts, r->n);
	for (int i = 0; i < r->n; i++)
		counts[i] = r->pt[i].tries;
	set_integers(L, res, "tries", counts, r->n);
	for (int i = 0; i < r->n; i++)
		counts[i] = (lua_Integer)r->pt[i].stats.steps;
	set_integers(L, res, "steps", counts, r->n);
	if (r->kind == EHA_FREQ_STIFFNESS) {
		lua_createtable(L, r->n, 0);
		for (int i = 0; i < r->n; i++) {
			lua_pushnumber(L, 1.0 / r->pt[i].gain);
			lua_rawseti(L, -2, i + 1);
		}
		lua_setfield(L, res, "stiffness");
	}
	lua_pushnumber(L, r->ref_db);
	lua_setfield(L, res, "reference_db");
	lua_pushnumber(L, r->bandwidth);
	lua_setfield(L, res, "bandwidth");
	lua_pushnumber(L, r->f_phase90);
	lua_setfield(L, res, "f_phase90");
	lua_createtable(L, 0, 2);
	lua_pushnumber(L, r->peak_db);
	lua_setfield(L, -2, "gain_db");
	lua_pushnumber(L, r->peak_freq);
	lua_setfield(L, -2, "frequency");
	lua_setfield(L, res, "peak");
	lua_pushnumber(L, r->wall_time);
	lua_setfield(L, res, "wall_time");
	if (r->nfailed > 0) {
		lua_createtable(L, r->nfailed, 0);
		int k = 0;
		for (int i = 0; i < r->n; i++) {
			if (!r->pt[i].failed)
				continue;
			lua_createtable(L, 0, 2);
			lua_pushnumber(L, r->pt[i].freq);
			lua_setfield(L, -2, "frequency");
			lua_pushstring(L, r->pt[i].message);
			lua_setfield(L, -2, "message");
			lua_rawseti(L, -2, ++k);
		}
		lua_setfield(L, res, "failed");
	}
}

/*
** act:bode{ frequencies = {...} | { from =, to =, n = }, amplitude = ..., around = ..., load = ...,
**           kind = "position" | "stiffness", settle = 0, settle_time = "0.5 s", measure = 4,
**           measure_time = "1 s", workers = n, rtol = 1e-6, dt = ..., max_step = ... }
** Returns the table described in ehalab-lua(7) (BODE).
*/
static int act_bode(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	lx_no_nested_run(L, "act:bode");
	if (!lua_istable(L, 2))
		return lx_error(L, "bode: expected a table of options, e.g. act:bode{ frequencies = { from = \"0.1 Hz\", "
		                "to = \"30 Hz\", n = 25 }, amplitude = \"2 %%\" } (got a %s)", luaL_typename(L, 2));
	lua_settop(L, 2);
	lx_check_keys(L, 2, "bode", bode_known, 0);
	eha_freq_opts o;
	eha_freq_defaults(&o);

	lua_getfield(L, 2, "kind");
	const char *kind = lx_optcstring(L, -1, "position", "bode: 'kind'");
	if (strcmp(kind, "position") == 0)
		o.kind = EHA_FREQ_POSITION;
	else if (strcmp(kind, "stiffness") == 0)
		o.kind = EHA_FREQ_STIFFNESS;
	else
		return lx_error(L, "bode: 'kind' must be \"position\" (x over the position command) or \"stiffness\" "
		                "(x over a sine load force), got \"%s\"", kind);
	lua_pop(L, 1);

	double *freq;
	o.n = read_frequencies(L, 2, &freq);           /* 3: the frequencies */
	o.freq = freq;
	const eha_cylinder *cyl = &lx_actuator_rod(a)->cyl;
	const eha_pid *ctrl = lx_actuator_control(a);
	if (!a->lua_control && !(ctrl->kp > 0.0) && !(ctrl->ki > 0.0))
		return lx_error(L, "bode: this actuator has no position controller (its 'control'): a Bode needs the closed loop");
	o.amplitude = read_amplitude(L, 2, a, o.kind);
	o.around = lx_opt_field(L, 2, "around", &EHA_DIM_LENGTH, 0.5 * (cyl->x_min + cyl->x_max), "bode");
	o.load = lx_opt_field(L, 2, "load", &EHA_DIM_FORCE, 0.0, "bode");
	if (!(o.around >= cyl->x_min && o.around <= cyl->x_max))
		return lx_error(L, "bode: 'around' = %g mm is outside the stroke [%g, %g] mm", o.around * 1e3,
		                cyl->x_min * 1e3, cyl->x_max * 1e3);
	if (o.kind == EHA_FREQ_POSITION) {
		if (o.amplitude > cyl->stroke)
			return lx_error(L, "bode: 'amplitude' = %g mm is larger than the stroke (%g mm)", o.amplitude * 1e3,
			                cyl->stroke * 1e3);
		double room = fmin(o.around - cyl->x_min, cyl->x_max - o.around);
		if (o.amplitude > room)
			return lx_error(L, "bode: 'amplitude' = %g mm around %g mm leaves the stroke [%g, %g] mm: at most %g mm "
			                "here (the room to the nearer end stop)", o.amplitude * 1e3, o.around * 1e3,
			                cyl->x_min * 1e3, cyl->x_max * 1e3, room * 1e3);
	}
	o.settle = read_count(L, 2, "settle", o.settle, 0, 10000, "periods");
	o.measure = read_count(L, 2, "measure", o.measure, 1, 10000, "periods");
	o.settle_time = lx_opt_field(L, 2, "settle_time", &EHA_DIM_TIME, o.settle_time, "bode");
	o.measure_time = lx_opt_field(L, 2, "measure_time", &EHA_DIM_TIME, o.measure_time, "bode");
	o.settle_tol = lx_opt_field(L, 2, "settle_tol", &EHA_DIM_NONE, o.settle_tol, "bode");
	o.settle_max = lx_opt_field(L, 2, "settle_max", &EHA_DIM_TIME, o.settle_max, "bode");
	o.workers = read_count(L, 2, "workers", 0, 1, 256, "threads");
	o.rtol = lx_opt_field(L, 2, "rtol", &EHA_DIM_NONE, o.rtol, "bode");
	o.hmax = lx_opt_field(L, 2, "max_step", &EHA_DIM_TIME, 0.0, "bode");
	lua_getfield(L, 2, "dt");
	int has_dt = !lua_isnil(L, -1);
	lua_pop(L, 1);
	o.dt = lx_opt_field(L, 2, "dt", &EHA_DIM_TIME, 0.0, "bode");
	if (has_dt && !(o.dt > 0.0))
		return lx_error(L, "bode: 'dt' = %g s must be > 0 s (or absent: 1/%d of each period)", o.dt, EHA_FREQ_SAMPLES);
	eha_err err;
	if (eha_freq_check(&o, &err) < 0)
		return lx_raise(L, &err);

	/* copies on threads, unless the actuator calls Lua */
	lx_law law = { .L = L };
	eha_system *sys = lx_actuator_system(a);
	if (a->lua_control) {
		lx_law_push(L, 1, a, &law);
	} else {
		o.copy = lx_actuator_copy;
		o.copy_size = lx_actuator_copy_size();
		o.copy_user = a;
	}
	eha_lua_ctx *c = lx_ctx(L);
	o.abort_flag = c->abort_flag;
	o.should_stop = lx_should_stop;      /* reads the deadline and the flag only: safe on any thread */
	o.stop_user = c;

	/* the workers' sample buffers and copies, and the points: one userdata the memory budget sees */
	int nw = eha_freq_workers(&o);
	size_t len = eha_freq_buffer_len(sys->cls, &o);
	size_t copy_bytes = o.copy ? (lx_actuator_copy_size() + 15) / 16 * 16 : 0;
	size_t bytes = sizeof(eha_freq_point) * (size_t)o.n + (size_t)nw * (copy_bytes + sizeof(double) * len);
	char *mem = lua_newuserdatauv(L, bytes, 0);
	eha_freq_point *pts = (eha_freq_point *)mem;
	char *p = mem + sizeof(eha_freq_point) * (size_t)o.n;
	double *buffers[256];
	void *storage[256];
	for (int w = 0; w < nw; w++) {
		storage[w] = o.copy ? p : NULL;
		p += copy_bytes;
		buffers[w] = (double *)p;
		p += sizeof(double) * len;
	}

	if (a->lua_control) {
		sys->sample_fn = lx_law_sample;
		sys->fn_user = &law;
	}
	eha_freq_result r = { .pt = pts };
	int rc = eha_freq_response(sys, &o, buffers, storage, &r, &err);
	if (a->lua_control) {
		sys->sample_fn = NULL;
		sys->fn_user = NULL;
	}
	if (c->killed || (c->abort_flag && *c->abort_flag)) {
		if (c->abort_flag && *c->abort_flag)
			return lx_error(L, "script stopped: interrupted during a frequency response");
		lx_kill(L, "time limit exceeded");
		return lx_error(L, "script stopped: time limit of %g s exceeded (--time-limit) during a frequency response",
		                c->opts.time_limit);
	}
	if (law.failed) {
		lua_pushfstring(L, "%s (during the frequency response)", law.error);
		return lua_error(L);
	}
	if (rc < 0) {
		if (c->deadline > 0.0 && lx_now() > c->deadline) {
			lx_kill(L, "time limit exceeded");
			return lx_error(L, "script stopped: time limit of %g s exceeded (--time-limit) during a frequency "
			                "response", c->opts.time_limit);
		}
		return lx_raise(L, &err);
	}
	/* a start that is impossible at every frequency (no equilibrium under the load) is bad input */
	int bad = 0;
	for (int i = 0; i < r.n; i++)
		bad += r.pt[i].failed && r.pt[i].status == EHA_ODE_BADINPUT;
	if (bad == r.n) {
		const char *m = strstr(r.pt[0].message, ": ");
		return lx_error(L, "bode: %s", m ? m + 2 : r.pt[0].message);
	}
	/* runs the solver could not finish count as failed simulations (exit status 1); a rod that does not move does not */
	for (int i = 0; i < r.n; i++)
		if (r.pt[i].failed && r.pt[i].status != EHA_ODE_OK && c->opts.sim_failures)
			(*c->opts.sim_failures)++;
	push_result(L, &r);
	return 1;
}

const luaL_Reg lx_freq_methods[] = {
	{ "bode", act_bode },
	{ NULL, NULL }
};
