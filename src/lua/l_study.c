/*
** l_study.c -- act:run{...} and act:step{...}: one simulation each.
**
** A run that the solver cannot finish returns nil, the reason (with the time)
** and the partial result, as io.open returns nil and a message; a run that is
** stopped by Ctrl-C or the time limit raises, because the script must stop.
*/
#include <math.h>
#include <string.h>

#include "core/metrics.h"
#include "study/step.h"
#include "lua/l_actuator.h"
#include "lua/l_result.h"
#include "lua/l_signal.h"
#include "lua/lx.h"

static void read_run_opts(lua_State *L, int t, const char *what, eha_run_opts *o)
{
	memset(o, 0, sizeof *o);
	o->duration = lx_opt_field(L, t, "duration", &EHA_DIM_TIME, 10.0, what);
	o->dt_out = lx_opt_field(L, t, "dt", &EHA_DIM_TIME, 1e-3, what);
	o->rtol = lx_opt_field(L, t, "rtol", &EHA_DIM_NONE, 1e-6, what);
	o->hmax = lx_opt_field(L, t, "max_step", &EHA_DIM_TIME, 0.0, what);
	eha_err err;
	char prefix[64];
	if (eha_run_check_opts(o, &err) < 0) {
		snprintf(prefix, sizeof prefix, "%s", what);
		lx_error(L, "%s: %s", prefix, err.msg + (strncmp(err.msg, "run: ", 5) == 0 ? 5 : 0));
	}
	if (o->hmax < 0.0)
		lx_error(L, "%s: 'max_step' = %g s must be >= 0 s", what, o->hmax);
}

/*
** start = { x = ..., pressure = ... }: a start other than the rest at the
** command (system.h).  Read into *st (nothing is set on the actuator, so an
** error leaves it as it was); x within the stroke, pressure only where the
** architecture has stated pressures (cva) and above the vapour pressure.
*/
typedef struct start_opts {
	int has_x, has_p;
	double x, p;
} start_opts;

static void read_start(lua_State *L, int t, const char *what, lx_actuator *a, start_opts *st)
{
	static const char *const known[] = { "x", "pressure", NULL };
	char w[48];
	memset(st, 0, sizeof *st);
	if (lua_getfield(L, t, "start") == LUA_TNIL) {
		lua_pop(L, 1);
		return;
	}
	if (!lua_istable(L, -1))
		lx_error(L, "%s: 'start' must be a table { x = ..., pressure = ... }, got a %s", what, luaL_typename(L, -1));
	int s = lua_gettop(L);
	snprintf(w, sizeof w, "%s: start", what);
	lx_check_plain(L, s, w);
	lx_check_keys(L, s, w, known, 0);
	const eha_cylinder *cyl = &lx_actuator_rod(a)->cyl;
	if (lua_getfield(L, s, "x") != LUA_TNIL) {
		st->has_x = 1;
		st->x = lx_opt_field(L, s, "x", &EHA_DIM_LENGTH, 0.0, w);
		if (!(st->x >= cyl->x_min && st->x <= cyl->x_max))
			lx_error(L, "%s: start: 'x' = %g m is out of range (accepted: the stroke, %g .. %g m)", what, st->x,
			         cyl->x_min, cyl->x_max);
	}
	lua_pop(L, 1);
	if (lua_getfield(L, s, "pressure") != LUA_TNIL) {
		if (!a->is_cva)
			lx_error(L, "%s: start: 'pressure' (every pressure node stated, no equilibrium) is for the cva "
			         "architecture; an EHA starts at rest (give start.x alone)", what);
		st->has_p = 1;
		st->p = lx_opt_field(L, s, "pressure", &EHA_DIM_PRESSURE, 0.0, w);
		const eha_fluid *f = &a->cva.fluid;
		double floor = f->vapour - f->ambient;
		if (!(st->p > floor))
			lx_error(L, "%s: start: 'pressure' = %g Pa is out of range (accepted: > %g Pa gauge, above the "
			         "fluid's vapour pressure)", what, st->p, floor);
	}
	lua_pop(L, 2);
}

/* the start on the actuator for one run; cleared when the run is over */
static void set_start(eha_system *sys, const start_opts *st)
{
	sys->has_start_x = st ? st->has_x : 0;
	sys->has_start_p = st ? st->has_p : 0;
	sys->start_x = st ? st->x : 0.0;
	sys->start_p = st ? st->p : 0.0;
}

/*
** The Lua functions of a run -- a command or load given as a function, a
** discrete controller's law -- are called from inside the solver.  They sit
** at fixed stack slots during the run; the first error (with its file:line
** and traceback) is kept and raised once the solver has stopped.
*/
typedef struct run_fns {
	lua_State *L;
	int msgh, command, load, law;      /* stack slots, 0 when absent */
	const eha_system_class *cls;
	int failed;
	char error[EHA_ERR_MSG];
} run_fns;


/* call the function at slot with nargs arguments already pushed; the number it returns */
static double call_number(run_fns *f, int slot, int nargs, const char *what, int *fail)
{
	lua_State *L = f->L;
	eha_lua_ctx *c = lx_ctx(L);
	lua_pushvalue(L, slot);
	lua_insert(L, -nargs - 1);
	/* a study started from here would replace this run's functions */
	const char *outer = c->in_sim_callback;
	c->in_sim_callback = strncmp(what, "the ", 4) == 0 ? what + 4 : what;
	int st = lua_pcall(L, nargs, 1, f->msgh);
	c->in_sim_callback = outer;
	if (st != LUA_OK) {
		if (!f->failed)
			snprintf(f->error, sizeof f->error, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "error");
		f->failed = 1;
		*fail = 1;
		lua_pop(L, 1);
		return NAN;
	}
	int isnum;
	double v = lua_tonumberx(L, -1, &isnum);
	if (!isnum || !isfinite(v)) {
		if (!f->failed) {
			lua_Debug ar;
			lua_pushvalue(L, slot);
			lua_getinfo(L, ">S", &ar);
			snprintf(f->error, sizeof f->error, "%s:%d: %s must return a finite number, got %s",
			         ar.short_src, ar.linedefined, what, isnum ? "a non-finite number" : luaL_typename(L, -1));
		}
		f->failed = 1;
		*fail = 1;
	}
	lua_pop(L, 1);
	return v;
}

static double fn_command(void *user, double t, int *fail)
{
	run_fns *f = user;
	lua_pushnumber(f->L, t);
	return call_number(f, f->command, 1, "the command function", fail);
}

static double fn_load(void *user, double t, double x, double v, int *fail)
{
	run_fns *f = user;
	lua_pushnumber(f->L, t);
	lua_pushnumber(f->L, x);
	lua_pushnumber(f->L, v);
	return call_number(f, f->load, 3, "the load function", fail);
}

/* the law gets t and a table of every output channel by name */
static int fn_law(void *user, double t, const double *out, double *u)
{
	run_fns *f = user;
	int fail = 0;
	lua_pushnumber(f->L, t);
	lua_createtable(f->L, 0, f->cls->noutputs);
	for (int k = 0; k < f->cls->noutputs; k++) {
		lua_pushnumber(f->L, out[k]);
		lua_setfield(f->L, -2, f->cls->outputs[k].name);
	}
	*u = call_number(f, f->law, 2, "control.lua law", &fail);
	return fail ? -1 : 0;
}

/*
** Run the actuator with the command s; push the result.  Returns 1 when the
** run completed, 0 when the solver failed (the reason is in res->r.message).
** Raises when the run was interrupted or a Lua function of the run failed.
*/
static int run_actuator(lua_State *L, lx_actuator *a, run_fns *fns, eha_run_opts *o, lx_result **out)
{
	eha_lua_ctx *c = lx_ctx(L);
	eha_err err;
	eha_system *sys = lx_actuator_system(a);
	lx_result *res = lx_new_result(L, sys->cls, o);
	o->abort_flag = c->abort_flag;
	o->should_stop = lx_should_stop;
	o->stop_user = c;
	o->progress = c->opts.progress;
	o->progress_user = c->opts.ui_user;
	o->progress_every = c->opts.progress_every;
	fns->L = L;
	fns->cls = sys->cls;
	lua_pushcfunction(L, lx_msghandler);
	fns->msgh = lua_gettop(L);
	sys->command_fn = fns->command ? fn_command : NULL;
	sys->load_fn = fns->load ? fn_load : NULL;
	sys->sample_fn = fns->law ? fn_law : NULL;
	sys->fn_user = fns;
	/* the run's C lists (output times, a discrete controller's sample
	   times) count against --memory-limit: 1 MHz over 10 s is 80 MB */
	double nsamples = fns->law ? o->duration / sys->sample_period : 0.0;
	lx_budget(L, sizeof(double) * ((double)eha_run_samples(o) + nsamples),
	          fns->law ? "run: the output times and the control.lua law's samples" : "run: the output times");
	int rc = eha_run(sys, o, &res->r, &err);
	set_start(sys, NULL);
	sys->command_fn = NULL;
	sys->load_fn = NULL;
	sys->sample_fn = NULL;
	sys->fn_user = NULL;
	lua_pop(L, 1);                     /* the handler */
	lx_result_own_class(res);
	*out = res;
	if (c->killed || (c->abort_flag && *c->abort_flag) || res->r.status == EHA_ODE_INTERRUPTED) {
		if (c->abort_flag && *c->abort_flag)
			lx_error(L, "script stopped: interrupted during a simulation at t = %g s", res->r.t_reached);
		/* lx_kill, not only the flag: a pcall around the run must not let the
		   script carry on (the hook would wait HOOK_COUNT instructions) */
		lx_kill(L, "time limit exceeded");
		lx_error(L, "script stopped: time limit of %g s exceeded (--time-limit) during a simulation at t = %g s",
		         c->opts.time_limit, res->r.t_reached);
	}
	if (fns->failed) {
		/* the message has the function's file:line already */
		lua_pushfstring(L, "%s (the run stopped at t = %f s)", fns->error, res->r.t_reached);
		return lua_error(L);
	}
	if (rc == 0)
		return 1;
	if (res->r.status == EHA_ODE_STOPPED)
		return 0;                      /* nil, "stopped at ...", the partial result; not a failure */
	if (res->r.status == EHA_ODE_BADINPUT)
		lx_error(L, "%s", err.msg);
	if (c->opts.sim_failures)
		(*c->opts.sim_failures)++;
	return 0;
}

/* the actuator's discrete controller, if it has one: spec.control.law at its sample rate */
static void push_law(lua_State *L, lx_actuator *a, run_fns *fns)
{
	if (!a->lua_control)
		return;
	lua_getiuservalue(L, 1, 1);
	lua_getfield(L, -1, "control");
	lua_getfield(L, -1, "law");
	lua_replace(L, -3);
	lua_pop(L, 1);
	fns->law = lua_gettop(L);
	lx_actuator_system(a)->sample_period = 1.0 / lx_actuator_control(a)->sample_rate;
}

static int push_outcome(lua_State *L, lx_result *res, int ok)
{
	if (ok)
		return 1;                      /* result */
	lua_pushnil(L);
	lua_pushstring(L, res->r.message);
	lua_rotate(L, -3, -1);             /* nil msg result */
	return 3;
}

static const char *const run_known[] = { "command", "mode", "load", "duration", "dt", "rtol", "max_step", "start", NULL };

/* the dimension of an open-loop command: what the drive takes */
static const eha_dim *open_loop_dim(const lx_actuator *a, const char **unit)
{
	if (a->is_cva) {
		*unit = "a servo valve command, e.g. \"2 V\"";
		return &EHA_DIM_VOLTAGE;
	}
	if (a->hyd.pump_ops->variable) {
		*unit = "a servopump displacement, e.g. \"1 cm3/rev\"";
		return &EHA_DIM_DISPLACEMENT;
	}
	if (a->hyd.motor_ops->input == EHA_MOTOR_VOLTAGE) {
		*unit = "a motor voltage, e.g. \"100 V\"";
		return &EHA_DIM_VOLTAGE;
	}
	*unit = "a motor speed, e.g. \"1000 rpm\"";
	return &EHA_DIM_FREQ;
}

/*
** act:run{ command = signal | number | function(t), mode = "position" | "open",
**          load = signal | number | function(t, x, v), duration = ..., dt = ...,
**          rtol = ..., max_step = ..., start = { x = ..., pressure = ... } }
*/
static int act_run(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	lx_no_nested_run(L, "act:run");
	luaL_checktype(L, 2, LUA_TTABLE);
	lx_check_keys(L, 2, "run", run_known, 0);
	eha_run_opts o;
	read_run_opts(L, 2, "run", &o);
	start_opts st;
	read_start(L, 2, "run", a, &st);
	eha_system *sys = lx_actuator_system(a);
	run_fns fns = { 0 };

	lua_getfield(L, 2, "mode");
	const char *mode = lx_optcstring(L, -1, "position", "run: 'mode'");
	if (strcmp(mode, "position") && strcmp(mode, "open"))
		return lx_error(L, "run: 'mode' must be \"position\" (closed loop, the command is a position) or "
		                "\"open\" (the command drives the motor or servopump directly), got \"%s\"", mode);
	sys->open_loop = strcmp(mode, "open") == 0;
	lua_pop(L, 1);
	const char *unit = "a position, e.g. \"10 mm\"";
	const eha_dim *dim = sys->open_loop ? open_loop_dim(a, &unit) : &EHA_DIM_LENGTH;

	double *buf = lua_newuserdatauv(L, sizeof(double) * 4 * LX_SIGNAL_MAXPWL, 0);
	lua_getfield(L, 2, "command");
	if (lua_isnil(L, -1))
		return lx_error(L, "run: 'command' is required (%s, a signal such as eha.signal.step{...}, or a function of t)", unit);
	if (lua_isfunction(L, -1)) {
		fns.command = lua_gettop(L);
		memset(&sys->command, 0, sizeof sys->command);
	} else {
		lx_to_signal(L, -1, dim, "run: command", &sys->command, buf, LX_SIGNAL_MAXPWL);
		lua_pop(L, 1);
	}
	lua_getfield(L, 2, "load");
	sys->has_load = 0;
	if (lua_isfunction(L, -1))
		fns.load = lua_gettop(L);
	else {
		if (!lua_isnil(L, -1)) {
			lx_to_signal(L, -1, &EHA_DIM_FORCE, "run: load", &sys->load, buf + 2 * LX_SIGNAL_MAXPWL, LX_SIGNAL_MAXPWL);
			sys->has_load = 1;
		}
		lua_pop(L, 1);
	}
	if (!sys->open_loop)       /* open loop: the command drives, the controller is out */
		push_law(L, a, &fns);
	lx_result *res;
	set_start(sys, &st);
	int ok = run_actuator(L, a, &fns, &o, &res);
	sys->open_loop = 0;
	sys->has_load = 0;
	return push_outcome(L, res, ok);
}

static const char *const step_known[] = { "to", "from", "at", "load", "duration", "dt", "rtol", "max_step",
                                          "settling", "settle_rule", "start", NULL };

/*
** act:step{ to = ..., from = 0, at = 0, duration = "10 s", dt = "1 ms", rtol = 1e-6,
**           settling = 0.02, settle_rule = "step" | "peak_error", start = { x = ..., pressure = ... } }
*/
static int act_step(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	lx_no_nested_run(L, "act:step");
	luaL_checktype(L, 2, LUA_TTABLE);
	lx_check_keys(L, 2, "step", step_known, 0);
	eha_run_opts o;
	read_run_opts(L, 2, "step", &o);
	lua_getfield(L, 2, "to");
	if (lua_isnil(L, -1))
		return lx_error(L, "step: 'to' is required (the commanded position, e.g. \"50 mm\")");
	lua_pop(L, 1);
	double to = lx_opt_field(L, 2, "to", &EHA_DIM_LENGTH, 0.0, "step");
	double from = lx_opt_field(L, 2, "from", &EHA_DIM_LENGTH, 0.0, "step");
	double at = lx_opt_field(L, 2, "at", &EHA_DIM_TIME, 0.0, "step");
	double frac = lx_opt_field(L, 2, "settling", &EHA_DIM_NONE, 0.02, "step");
	const eha_cylinder *cyl = &lx_actuator_rod(a)->cyl;
	if (!(to >= cyl->x_min && to <= cyl->x_max) || !(from >= cyl->x_min && from <= cyl->x_max))
		return lx_error(L, "step: from %g m to %g m leaves the stroke [%g, %g] m", from, to, cyl->x_min, cyl->x_max);
	if (to == from)
		return lx_error(L, "step: 'to' equals 'from' (%g m): the step size is zero", to);
	if (!(at >= 0.0 && at < o.duration))
		return lx_error(L, "step: 'at' = %g s must be within [0, duration) = [0, %g) s", at, o.duration);
	if (!(frac > 0.0 && frac < 1.0))
		return lx_error(L, "step: 'settling' = %g must be a fraction between 0 and 1 (0.02 for 2 %%)", frac);
	lua_getfield(L, 2, "settle_rule");
	static const char *const rules[] = { "step", "peak_error", NULL };
	int rule = 0;
	if (!lua_isnil(L, -1)) {
		const char *r = lua_tostring(L, -1);
		for (rule = 0; rules[rule] && (!r || strcmp(rules[rule], r)); rule++)
			;
		if (!rules[rule])
			return lx_error(L, "step: 'settle_rule' must be \"step\" (band = fraction of the step size) "
			                "or \"peak_error\" (fraction of the largest error)");
	}
	lua_pop(L, 1);
	start_opts st;
	read_start(L, 2, "step", a, &st);

	eha_system *sys = lx_actuator_system(a);
	run_fns fns = { 0 };
	sys->open_loop = 0;
	sys->command = (eha_signal){ .kind = EHA_SIG_STEP, .t0 = at, .y0 = from, .y1 = to };
	double *buf = lua_newuserdatauv(L, sizeof(double) * 2 * LX_SIGNAL_MAXPWL, 0);
	lua_getfield(L, 2, "load");
	sys->has_load = 0;
	if (lua_isfunction(L, -1))
		fns.load = lua_gettop(L);
	else {
		if (!lua_isnil(L, -1)) {
			lx_to_signal(L, -1, &EHA_DIM_FORCE, "step: load", &sys->load, buf, LX_SIGNAL_MAXPWL);
			sys->has_load = 1;
		}
		lua_pop(L, 1);
	}
	push_law(L, a, &fns);
	lx_result *res;
	set_start(sys, &st);
	int ok = run_actuator(L, a, &fns, &o, &res);
	sys->has_load = 0;
	res->step_from = from;
	res->step_to = to;
	res->step_at = at;
	eha_stepinfo_defaults(&res->step_opts);
	res->step_opts.settle_frac = frac;
	res->step_opts.rule = rule ? EHA_SETTLE_PEAK_ERROR : EHA_SETTLE_STEP;
	const eha_result *r = &res->r;
	eha_err err;
	if (eha_step_metrics(r, at, from, to, &res->step_opts, &res->step, &res->stepinfo, &err) == 0)
		res->has_step = 1;       /* both readings: study/step.h */
	else
		snprintf(res->step_error, sizeof res->step_error, "%s", err.msg);
	return push_outcome(L, res, ok);
}

const luaL_Reg lx_actuator_study_methods[] = {
	{ "run", act_run },
	{ "step", act_step },
	{ NULL, NULL }
};
