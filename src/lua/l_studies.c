/*
** l_studies.c -- the third paper's evaluations as actuator methods:
**
**   act:load_spectrum{...}   study/spectrum.h (Yang's Table 3 tests)
**   act:velocity_step{...}   study/vstep.h    (Table 4)
**   act:holding{...}         study/holding.h  (Fig 25)
**
** Each makes one run per condition; the runs are independent and go to the
** threads of study/batch.h, each on a copy of the actuator (l_copy.h), each
** into a result userdata of its own, which the study's table keeps as
** `result` (for plots, r:series, r:mean).  An actuator whose controller is
** a Lua law runs its conditions one after the other on itself (workers = 1).
** A condition that cannot start (no equilibrium under its load) or that the
** solver cannot finish gives its table an `error` and no numbers; the
** others are still reported.  Interrupts and the time limit stop the study.
*/
#include <math.h>
#include <string.h>

#include "study/batch.h"
#include "study/holding.h"
#include "study/spectrum.h"
#include "study/vstep.h"
#include "lua/l_actuator.h"
#include "lua/l_copy.h"
#include "lua/l_result.h"
#include "lua/lx.h"

#define PI 3.14159265358979323846
#define MAX_CONDITIONS 10000

/* the short key of each stage in a study's `stages` table (system.h eha_pw_stage) */
static const char *const stage_key[EHA_NSTAGES] = {
	[EHA_STAGE_DRIVE] = "drive", [EHA_STAGE_MOTOR] = "motor", [EHA_STAGE_PUMP] = "pump",
	[EHA_STAGE_LINES] = "lines", [EHA_STAGE_CYLINDER] = "cylinder", [EHA_STAGE_OTHER] = "other",
	[EHA_STAGE_OUTPUT] = "output",
};

/* a whole number option in [lo, hi] */
static int read_count(lua_State *L, int t, const char *field, int def, int lo, int hi, const char *what)
{
	return lx_opt_count(L, t, field, def, lo, hi, what, NULL);
}

/* the conditions list at t[field] (absent: one condition, the options themselves); its length */
static int read_conditions(lua_State *L, int t, const char *field, const char *what)
{
	lua_getfield(L, t, field);
	int n = 1;
	if (!lua_isnil(L, -1)) {
		if (!lua_istable(L, -1))
			lx_error(L, "%s: '%s' must be a list of tables, got a %s", what, field, luaL_typename(L, -1));
		lua_Integer len = luaL_len(L, -1);
		if (len < 1 || len > MAX_CONDITIONS)
			lx_error(L, "%s: '%s' has %lld entries (accepted: 1 .. %d)", what, field, (long long)len, MAX_CONDITIONS);
		for (lua_Integer i = 1; i <= len; i++)
			if (lua_geti(L, -1, i) != LUA_TTABLE)
				lx_error(L, "%s: %s[%lld] must be a table, got a %s", what, field, (long long)i, luaL_typename(L, -1));
			else
				lua_pop(L, 1);
		n = (int)len;
	}
	lua_pop(L, 1);
	return n;
}

/* push condition i (1-based) of t[field], or t itself when there is no list */
static void push_condition(lua_State *L, int t, const char *field, int i)
{
	lua_getfield(L, t, field);
	if (lua_isnil(L, -1)) {
		lua_pop(L, 1);
		lua_pushvalue(L, t);
		return;
	}
	lua_geti(L, -1, i);
	lua_remove(L, -2);
}

/*
** Condition i (1-based) of the options' list field `list` pushed (the
** options themselves without a list), its name for messages into w
** ("load_spectrum: conditions[2]"), its keys checked against known.
** Returns its stack slot.
*/
static int open_condition(lua_State *L, const char *list, int listed, int i, const char *const *known, const char *what,
                          char *w, size_t n)
{
	if (listed)
		snprintf(w, n, "%s: %s[%d]", what, list, i);
	else
		snprintf(w, n, "%s", what);
	push_condition(L, 2, list, i);
	int c = lua_gettop(L);
	if (!lua_rawequal(L, c, 2))
		lx_check_keys(L, c, w, known, 0);
	return c;
}

/* field of the condition at c, else of the options at t, as a quantity */
static double cond_field(lua_State *L, int c, int t, const char *field, const eha_dim *dim, double def,
                         const char *what)
{
	if (c != t) {
		lua_getfield(L, c, field);
		int has = !lua_isnil(L, -1);
		lua_pop(L, 1);
		if (has)
			return lx_opt_field(L, c, field, dim, def, what);
	}
	return lx_opt_field(L, t, field, dim, def, what);
}

/* push the condition's (or the options') field, nil when neither has it */
static void cond_get(lua_State *L, int c, int t, const char *field)
{
	lua_getfield(L, c, field);
	if (lua_isnil(L, -1) && c != t) {
		lua_pop(L, 1);
		lua_getfield(L, t, field);
	}
}

/* the condition's id: its `id` field as text, else its number */
static void push_id(lua_State *L, int c, int t, int i)
{
	if (lua_rawequal(L, c, t)) {
		lua_pushnil(L);
		return;
	}
	lua_getfield(L, c, "id");
	if (lua_isnil(L, -1)) {
		lua_pop(L, 1);
		lua_pushinteger(L, i);
	}
}

/*
** The source ahead of the actuator's input: a number (its efficiency), or
** { efficiency = ... } or { generation = ..., distribution = ... } (their
** product), with an optional name.  1 when absent.
*/
static const char *const source_known[] = { "efficiency", "generation", "distribution", "name", NULL };

static double read_source(lua_State *L, int t, const char *what)
{
	lua_getfield(L, t, "source");
	double eta = 1.0;
	if (lua_isnil(L, -1)) {
		lua_pop(L, 1);
		return 1.0;
	}
	char w[96];
	snprintf(w, sizeof w, "%s: source", what);
	if (lua_istable(L, -1)) {
		int s = lua_gettop(L);
		lx_check_keys(L, s, w, source_known, 0);
		lua_getfield(L, s, "efficiency");
		int has_eta = !lua_isnil(L, -1);
		lua_pop(L, 1);
		if (has_eta)
			eta = lx_opt_field(L, s, "efficiency", &EHA_DIM_NONE, 1.0, w);
		else {
			lua_getfield(L, s, "generation");
			lua_getfield(L, s, "distribution");
			if (lua_isnil(L, -1) && lua_isnil(L, -2))
				lx_error(L, "%s: give 'efficiency', or 'generation' and 'distribution' (fractions, e.g. 0.85)", w);
			lua_pop(L, 2);
			eta = lx_opt_field(L, s, "generation", &EHA_DIM_NONE, 1.0, w) *
			      lx_opt_field(L, s, "distribution", &EHA_DIM_NONE, 1.0, w);
		}
	} else {
		eha_err err;
		if (lx_quantity(L, -1, &EHA_DIM_NONE, 0, w, &eta, &err) < 0)
			lx_raise(L, &err);
	}
	lua_pop(L, 1);
	if (!(eta > 0.0 && eta <= 1.0))
		lx_error(L, "%s: efficiency %g is out of range (accepted: (0, 1], e.g. 0.85 for an engine-driven pump)", w, eta);
	return eta;
}

/* ------------------------------------------------------------ the runs */

/*
** Run the n jobs of a study on the actuator at slot 1: a result userdata
** per job pushed first (their slots from *first on), the batch on copies
** (or on the actuator with its Lua law).  Raises on an interrupt, the time
** limit or a failing law.
*/
static void run_jobs(lua_State *L, lx_actuator *a, eha_batch_job *jobs, int n, int workers, int *first,
                     int *used_workers)
{
	eha_system *sys = lx_actuator_system(a);
	*first = lua_gettop(L) + 1;
	for (int i = 0; i < n; i++)
		jobs[i].result = &lx_new_result(L, sys->cls, &jobs[i].run)->r;
	eha_lua_ctx *c = lx_ctx(L);
	eha_batch_opts o = { .workers = workers, .abort_flag = c->abort_flag, .should_stop = lx_should_stop,
	                     .stop_user = c };
	lx_law law = { .L = L };
	if (a->lua_control)
		lx_law_push(L, 1, a, &law);
	else {
		o.copy = lx_actuator_copy;
		o.copy_size = lx_actuator_copy_size();
		o.copy_user = a;
	}
	int nw = eha_batch_workers(&o, n);
	size_t copy_bytes = (o.copy_size + 15) / 16 * 16;
	char *mem = o.copy ? lua_newuserdatauv(L, copy_bytes * (size_t)nw, 0) : NULL;
	void *storage[EHA_BATCH_MAX_WORKERS];
	for (int w = 0; w < nw; w++)
		storage[w] = mem ? mem + copy_bytes * (size_t)w : NULL;
	if (a->lua_control) {
		sys->sample_fn = lx_law_sample;
		sys->fn_user = &law;
	}
	eha_err err;
	int rc = eha_batch_run(sys, jobs, n, &o, storage, &err);
	sys->sample_fn = NULL;
	sys->fn_user = NULL;
	*used_workers = nw;
	if (c->killed || (c->abort_flag && *c->abort_flag) || rc < 0) {
		if (c->abort_flag && *c->abort_flag)
			lx_error(L, "script stopped: interrupted during a study");
		lx_kill(L, "time limit exceeded");
		lx_error(L, "script stopped: time limit of %g s exceeded (--time-limit) during a study", c->opts.time_limit);
	}
	if (law.failed) {
		lua_pushfstring(L, "%s (during a study)", law.error);
		lua_error(L);
	}
	for (int i = 0; i < n; i++) {
		lx_result_own_class((lx_result *)((char *)jobs[i].result - offsetof(lx_result, r)));
		if (jobs[i].rc < 0 && jobs[i].result->status != EHA_ODE_BADINPUT && c->opts.sim_failures)
			(*c->opts.sim_failures)++;
	}
}

/* every job could not start: the first one's reason is the caller's error */
static void all_bad(lua_State *L, const eha_batch_job *jobs, int n, const char *what)
{
	for (int i = 0; i < n; i++)
		if (jobs[i].rc == 0 || jobs[i].result->status != EHA_ODE_BADINPUT)
			return;
	const char *m = strstr(jobs[0].err.msg, ": ");
	lx_error(L, "%s: %s", what, m ? m + 2 : jobs[0].err.msg);
}

/* t.terms = { name = W } of every term, t.losses of the loss terms, t.inputs of the input terms */
static void push_terms(lua_State *L, const eha_system_class *cls, const double *mean, const char *terms,
                       const char *losses, const char *inputs)
{
	int t = lua_gettop(L);
	lua_createtable(L, 0, cls->npower);
	lua_createtable(L, 0, cls->npower);
	lua_createtable(L, 0, 2);
	for (int k = 0; k < cls->npower; k++) {
		lua_pushnumber(L, mean[k]);
		lua_setfield(L, t + 1, cls->power[k].name);
		if (cls->power[k].kind == EHA_PW_LOSS) {
			lua_pushnumber(L, mean[k]);
			lua_setfield(L, t + 2, cls->power[k].name);
		}
		if (cls->power[k].kind == EHA_PW_INPUT) {
			lua_pushnumber(L, mean[k]);
			lua_setfield(L, t + 3, cls->power[k].name);
		}
	}
	lua_setfield(L, t, inputs);
	lua_setfield(L, t, losses);
	lua_setfield(L, t, terms);
}

/* the run's outcome in the condition's table at the top: result, and error when it failed */
static void set_outcome(lua_State *L, int slot, const eha_batch_job *j)
{
	lua_pushvalue(L, slot);
	lua_setfield(L, -2, "result");
	if (j->rc < 0) {
		lua_pushstring(L, j->result->message[0] ? j->result->message : j->err.msg);
		lua_setfield(L, -2, "error");
	}
}

/* a single condition's table, or the list with workers and wall_time */
static int finish(lua_State *L, int list, int n, int listed, int workers, double t0)
{
	if (!listed) {
		lua_geti(L, list, 1);
		return 1;
	}
	lua_pushvalue(L, list);
	lua_pushinteger(L, n);
	lua_setfield(L, -2, "n");
	lua_pushinteger(L, workers);
	lua_setfield(L, -2, "workers");
	lua_pushnumber(L, lx_now() - t0);
	lua_setfield(L, -2, "wall_time");
	return 1;
}

/* ------------------------------------------------------- load spectrum */

static const char *const spectrum_known[] = {
	"amplitude", "frequency", "around", "load", "settle", "periods", "samples", "rtol", "max_step", "source",
	"conditions", "workers", NULL
};
static const char *const condition_known[] = { "id", "amplitude", "frequency", "around", "load", NULL };
static const char *const load_known[] = { "amplitude", "phase", "offset", NULL };

/* the load of a condition: a force (its amplitude, Yang's 90 degree lead) or { amplitude, phase, offset } */
static void read_load(lua_State *L, int c, int t, eha_spectrum_opts *o, const char *what)
{
	cond_get(L, c, t, "load");
	int l = lua_gettop(L);
	o->load_amplitude = 0.0;
	o->load_phase = 0.5 * PI;
	o->load_offset = 0.0;
	char w[96];
	snprintf(w, sizeof w, "%s: load", what);
	if (lua_istable(L, l)) {
		lx_check_keys(L, l, w, load_known, 0);
		o->load_amplitude = lx_opt_field(L, l, "amplitude", &EHA_DIM_FORCE, 0.0, w);
		o->load_phase = lx_opt_field(L, l, "phase", &EHA_DIM_NONE, 0.5 * PI, w);
		o->load_offset = lx_opt_field(L, l, "offset", &EHA_DIM_FORCE, 0.0, w);
	} else if (!lua_isnil(L, l)) {
		eha_err err;
		if (lx_quantity(L, l, &EHA_DIM_FORCE, 0, w, &o->load_amplitude, &err) < 0)
			lx_raise(L, &err);
	}
	lua_pop(L, 1);
}

/*
** act:load_spectrum{ amplitude =, frequency =, around =, load = F0 | { amplitude =, phase =, offset = },
**                    settle = 1, periods = 2, samples = 2000, source = eta | {...}, rtol =, max_step =,
**                    conditions = { { id =, amplitude =, frequency =, load = }, ... }, workers = 0 }
*/
static int act_load_spectrum(lua_State *L)
{
	const char *what = "load_spectrum";
	lx_actuator *a = lx_check_actuator(L, 1);
	lx_no_nested_run(L, "act:load_spectrum");
	luaL_checktype(L, 2, LUA_TTABLE);
	lua_settop(L, 2);
	lx_check_keys(L, 2, what, spectrum_known, 0);
	const eha_pid *ctrl = lx_actuator_control(a);
	if (!a->lua_control && !(ctrl->kp > 0.0) && !(ctrl->ki > 0.0))
		return lx_error(L, "%s: this actuator has no position controller (its 'control'): the test tracks a "
		                "position command", what);
	const eha_cylinder *cyl = &lx_actuator_rod(a)->cyl;
	eha_spectrum_opts base;
	eha_spectrum_defaults(&base);
	base.settle = read_count(L, 2, "settle", base.settle, 0, 1000, what);
	base.periods = read_count(L, 2, "periods", base.periods, 1, 1000, what);
	base.samples = read_count(L, 2, "samples", base.samples, 16, 100000, what);
	base.rtol = lx_opt_field(L, 2, "rtol", &EHA_DIM_NONE, base.rtol, what);
	base.hmax = lx_opt_field(L, 2, "max_step", &EHA_DIM_TIME, 0.0, what);
	base.source_efficiency = read_source(L, 2, what);
	int workers = read_count(L, 2, "workers", 0, 0, EHA_BATCH_MAX_WORKERS, what);
	lua_getfield(L, 2, "conditions");
	const int listed = !lua_isnil(L, -1);
	lua_pop(L, 1);
	if (listed) {
		lua_getfield(L, 2, "id");
		if (!lua_isnil(L, -1))
			lx_error(L, "%s: 'id' belongs in each condition of 'conditions'", what);
		lua_pop(L, 1);
	}
	const int n = read_conditions(L, 2, "conditions", what);
	eha_spectrum_opts *opts = lua_newuserdatauv(L, sizeof *opts * (size_t)n, 0);
	eha_batch_job *jobs = lua_newuserdatauv(L, sizeof *jobs * (size_t)n, 0);
	memset(jobs, 0, sizeof *jobs * (size_t)n);
	for (int i = 0; i < n; i++) {
		char w[64];
		int c = open_condition(L, "conditions", listed, i + 1, condition_known, what, w, sizeof w);
		eha_spectrum_opts *o = &opts[i];
		*o = base;
		cond_get(L, c, 2, "amplitude");
		if (lua_isnil(L, -1))
			lx_error(L, "%s: 'amplitude' is required (the command's displacement amplitude, e.g. \"37.5 mm\")", w);
		lua_pop(L, 1);
		cond_get(L, c, 2, "frequency");
		if (lua_isnil(L, -1))
			lx_error(L, "%s: 'frequency' is required (e.g. \"0.1 Hz\")", w);
		lua_pop(L, 1);
		o->amplitude = cond_field(L, c, 2, "amplitude", &EHA_DIM_LENGTH, 0.0, w);
		o->frequency = cond_field(L, c, 2, "frequency", &EHA_DIM_FREQ, 0.0, w);
		o->around = cond_field(L, c, 2, "around", &EHA_DIM_LENGTH, 0.5 * (cyl->x_min + cyl->x_max), w);
		read_load(L, c, 2, o, w);
		eha_err err;
		if (eha_spectrum_check(o, &err) < 0)
			lx_error(L, "%s: %s", w, strncmp(err.msg, "load spectrum: ", 15) == 0 ? err.msg + 15 : err.msg);
		if (o->around - o->amplitude < cyl->x_min || o->around + o->amplitude > cyl->x_max)
			lx_error(L, "%s: 'amplitude' = %g mm around %g mm leaves the stroke [%g, %g] mm", w, o->amplitude * 1e3,
			         o->around * 1e3, cyl->x_min * 1e3, cyl->x_max * 1e3);
		lua_pop(L, 1);
		eha_spectrum_plan(o, &jobs[i].command, &jobs[i].load, &jobs[i].run);
	}
	double t0 = lx_now();
	int first, nw;
	run_jobs(L, a, jobs, n, workers, &first, &nw);
	all_bad(L, jobs, n, what);

	lua_createtable(L, n, 4);
	int list = lua_gettop(L);
	for (int i = 0; i < n; i++) {
		const eha_spectrum_opts *o = &opts[i];
		const eha_result *r = jobs[i].result;
		lua_createtable(L, 0, 32);
		push_condition(L, 2, "conditions", i + 1);
		push_id(L, lua_gettop(L), 2, i + 1);
		lua_setfield(L, -3, "id");
		lua_pop(L, 1);
		lx_set_number(L, "amplitude", o->amplitude);
		lx_set_number(L, "frequency", o->frequency);
		lx_set_number(L, "around", o->around);
		lx_set_number(L, "load_amplitude", o->load_amplitude);
		lx_set_number(L, "load_phase", o->load_phase);
		lx_set_number(L, "load_offset", o->load_offset);
		set_outcome(L, first + i, &jobs[i]);
		eha_spectrum_result s;
		eha_err err;
		if (jobs[i].rc == 0 && eha_spectrum_analyse(o, r, &s, &err) < 0) {
			lua_pushstring(L, err.msg);
			lua_setfield(L, -2, "error");
		} else if (jobs[i].rc == 0) {
			lua_createtable(L, 0, 2);
			lx_set_number(L, "from", s.t_from);
			lx_set_number(L, "to", s.t_to);
			lua_setfield(L, -2, "window");
			lx_set_number(L, "input", s.input);
			lx_set_number(L, "output", s.output);
			lx_set_number(L, "loss", s.loss);
			lx_set_number(L, "stored", s.stored);
			lx_set_number(L, "efficiency", s.efficiency);
			push_terms(L, r->cls, s.mean, "terms", "losses", "inputs");
			lua_createtable(L, 0, EHA_NSTAGES);
			for (int k = 0; k < EHA_NSTAGES; k++)
				if (k != EHA_STAGE_OUTPUT)
					lx_set_number(L, stage_key[k], s.stage_loss[k]);
			lua_setfield(L, -2, "stages");
			if (o->source_efficiency < 1.0) {
				lua_createtable(L, 0, 4);
				lx_set_number(L, "efficiency", o->source_efficiency);
				lx_set_number(L, "input", s.input_with_source);
				lx_set_number(L, "loss", s.source_loss);
				lua_setfield(L, -2, "source");
			}
			lx_set_number(L, "efficiency_with_source", s.efficiency_with_source);
			lua_createtable(L, 0, 6);
			lx_set_number(L, "amplitude_error", s.amplitude_error);
			lx_set_number(L, "phase_error", s.phase_error);
			lx_set_number(L, "max_error", s.max_error);
			lx_set_number(L, "x_amplitude", s.x_amplitude);
			lx_set_number(L, "ref_amplitude", s.ref_amplitude);
			lua_setfield(L, -2, "tracking");
			lx_set_number(L, "velocity_amplitude", s.v_amplitude);
			lx_set_number(L, "output_fundamental", s.output_fundamental);
			lx_set_number(L, "balance_relative", s.balance_relative);
		}
		lua_rawseti(L, list, i + 1);
	}
	return finish(L, list, n, listed, nw, t0);
}

/* ------------------------------------------------------- velocity step */

static const char *const vstep_known[] = {
	"from", "to", "load", "command", "at", "duration", "dt", "window", "levels", "rtol", "max_step", "steps",
	"workers", NULL
};
static const char *const step_known[] = { "id", "from", "to", "load", "command", NULL };
static const char *const command_known[] = { "from", "to", NULL };

/* the drive's command for v against F: the condition's `command` (a table
   { from, to } in the drive's units, or a function(v, F)), else the ideal one */
static double step_command(lua_State *L, int c, int t, lx_actuator *a, const char *end, double v, double F,
                           const char *what)
{
	cond_get(L, c, t, "command");
	int k = lua_gettop(L);
	double cmd = NAN;
	if (lua_isnil(L, k)) {
		eha_err err;
		if (eha_vstep_command(lx_actuator_system(a), v, F, &cmd, &err) < 0)
			lx_error(L, "%s: %s", what, strncmp(err.msg, "velocity step: ", 15) == 0 ? err.msg + 15 : err.msg);
	} else if (lua_isfunction(L, k)) {
		lua_pushvalue(L, k);
		lua_pushnumber(L, v);
		lua_pushnumber(L, F);
		lua_call(L, 2, 1);
		int isnum;
		cmd = lua_tonumberx(L, -1, &isnum);
		if (!isnum || !isfinite(cmd))
			lx_error(L, "%s: the command function must return a finite number for %g m/s against %g N, got %s", what,
			         v, F, isnum ? "a non-finite number" : luaL_typename(L, -1));
		lua_pop(L, 1);
	} else if (lua_istable(L, k)) {
		char w[96];
		snprintf(w, sizeof w, "%s: command", what);
		lx_check_keys(L, k, w, command_known, 0);
		lua_getfield(L, k, end);
		int isnum;
		cmd = lua_tonumberx(L, -1, &isnum);
		if (!isnum || !isfinite(cmd))
			lx_error(L, "%s.%s: the drive's command must be a finite number in its SI unit (rad/s, V, m^3/rad), "
			         "got %s", w, end, luaL_typename(L, -1));
		lua_pop(L, 1);
	} else
		lx_error(L, "%s: 'command' must be { from = ..., to = ... } (the drive's commands) or a function(v, F), "
		         "got a %s", what, luaL_typename(L, k));
	lua_pop(L, 1);
	return cmd;
}

/*
** act:velocity_step{ from =, to =, load =, command = { from =, to = } | function(v, F), at = "0.1 s",
**                    duration = "1.5 s", dt = "0.1 ms", window = "0.1 s", levels = { 0.1, 0.9 },
**                    steps = { { id =, from =, to =, load = }, ... }, workers =, rtol =, max_step = }
*/
static int act_velocity_step(lua_State *L)
{
	const char *what = "velocity_step";
	lx_actuator *a = lx_check_actuator(L, 1);
	lx_no_nested_run(L, "act:velocity_step");
	luaL_checktype(L, 2, LUA_TTABLE);
	lua_settop(L, 2);
	lx_check_keys(L, 2, what, vstep_known, 0);
	eha_vstep_opts base;
	eha_vstep_defaults(&base);
	base.at = lx_opt_field(L, 2, "at", &EHA_DIM_TIME, base.at, what);
	base.duration = lx_opt_field(L, 2, "duration", &EHA_DIM_TIME, base.duration, what);
	base.dt = lx_opt_field(L, 2, "dt", &EHA_DIM_TIME, base.dt, what);
	base.window = lx_opt_field(L, 2, "window", &EHA_DIM_TIME, base.window, what);
	base.rtol = lx_opt_field(L, 2, "rtol", &EHA_DIM_NONE, base.rtol, what);
	base.hmax = lx_opt_field(L, 2, "max_step", &EHA_DIM_TIME, 0.0, what);
	lua_getfield(L, 2, "levels");
	if (!lua_isnil(L, -1)) {
		if (!lua_istable(L, -1) || luaL_len(L, -1) != 2)
			lx_error(L, "%s: 'levels' must be { lo, hi }, the fractions of the change between which the response "
			         "time is taken (default { 0.1, 0.9 })", what);
		lua_geti(L, -1, 1);
		lua_geti(L, -2, 2);
		char wl[96], wh[96];
		snprintf(wl, sizeof wl, "%s: levels[1] (lo)", what);
		snprintf(wh, sizeof wh, "%s: levels[2] (hi)", what);
		base.rise_lo = lx_optnum(L, -2, NAN, wl);
		base.rise_hi = lx_optnum(L, -1, NAN, wh);
		if (isnan(base.rise_lo) || isnan(base.rise_hi))
			lx_error(L, "%s: 'levels' must be { lo, hi }: two numbers", what);
		lua_pop(L, 2);
	}
	lua_pop(L, 1);
	int workers = read_count(L, 2, "workers", 0, 0, EHA_BATCH_MAX_WORKERS, what);
	lua_getfield(L, 2, "steps");
	const int listed = !lua_isnil(L, -1);
	lua_pop(L, 1);
	const int n = read_conditions(L, 2, "steps", what);
	eha_vstep_opts *opts = lua_newuserdatauv(L, sizeof *opts * (size_t)n, 0);
	eha_batch_job *jobs = lua_newuserdatauv(L, sizeof *jobs * (size_t)n, 0);
	memset(jobs, 0, sizeof *jobs * (size_t)n);
	for (int i = 0; i < n; i++) {
		char w[64];
		int c = open_condition(L, "steps", listed, i + 1, step_known, what, w, sizeof w);
		eha_vstep_opts *o = &opts[i];
		*o = base;
		cond_get(L, c, 2, "from");
		cond_get(L, c, 2, "to");
		if (lua_isnil(L, -1) || lua_isnil(L, -2))
			lx_error(L, "%s: 'from' and 'to' are required (the velocities before and after the step, e.g. "
			         "\"0 mm/s\" and \"20 mm/s\")", w);
		lua_pop(L, 2);
		o->v0 = cond_field(L, c, 2, "from", &EHA_DIM_VELOCITY, 0.0, w);
		o->v1 = cond_field(L, c, 2, "to", &EHA_DIM_VELOCITY, 0.0, w);
		o->force = cond_field(L, c, 2, "load", &EHA_DIM_FORCE, 0.0, w);
		eha_err err;
		if (eha_vstep_check(o, &err) < 0)
			lx_error(L, "%s: %s", w, strncmp(err.msg, "velocity step: ", 15) == 0 ? err.msg + 15 : err.msg);
		o->cmd0 = step_command(L, c, 2, a, "from", o->v0, o->force, w);
		o->cmd1 = step_command(L, c, 2, a, "to", o->v1, o->force, w);
		lua_pop(L, 1);
		eha_vstep_plan(o, &jobs[i].command, &jobs[i].load, &jobs[i].run);
		jobs[i].open_loop = 1;
	}
	double t0 = lx_now();
	int first, nw;
	run_jobs(L, a, jobs, n, workers, &first, &nw);
	all_bad(L, jobs, n, what);

	char definition[160];
	snprintf(definition, sizeof definition, "%g %% to %g %% of the velocity change after the command step, linear "
	         "between samples", 100.0 * base.rise_lo, 100.0 * base.rise_hi);
	lua_createtable(L, n, 4);
	int list = lua_gettop(L);
	for (int i = 0; i < n; i++) {
		const eha_vstep_opts *o = &opts[i];
		lua_createtable(L, 0, 20);
		push_condition(L, 2, "steps", i + 1);
		push_id(L, lua_gettop(L), 2, i + 1);
		lua_setfield(L, -3, "id");
		lua_pop(L, 1);
		lx_set_number(L, "from", o->v0);
		lx_set_number(L, "to", o->v1);
		lx_set_number(L, "load", o->force);
		lua_createtable(L, 0, 2);
		lx_set_number(L, "from", o->cmd0);
		lx_set_number(L, "to", o->cmd1);
		lua_setfield(L, -2, "command");
		lua_pushstring(L, definition);
		lua_setfield(L, -2, "definition");
		set_outcome(L, first + i, &jobs[i]);
		eha_vstep_result s;
		eha_err err;
		if (jobs[i].rc == 0 && eha_vstep_analyse(o, jobs[i].result, &s, &err) < 0) {
			lua_pushstring(L, err.msg);
			lua_setfield(L, -2, "error");
		} else if (jobs[i].rc == 0) {
			lx_set_number(L, "v_start", s.v_start);
			lx_set_number(L, "terminal", s.terminal);
			if (isfinite(s.response_time)) {
				lx_set_number(L, "response_time", s.response_time);
				lx_set_number(L, "t_lo", s.t_lo);
				lx_set_number(L, "t_hi", s.t_hi);
			}
			lx_set_number(L, "power_end", s.power_end);
			lx_set_number(L, "balance_relative", s.balance_relative);
		}
		lua_rawseti(L, list, i + 1);
	}
	return finish(L, list, n, listed, nw, t0);
}

/* ------------------------------------------------------------- holding */

static const char *const holding_known[] = {
	"force", "forces", "at", "ramp", "hold", "window", "dt", "rtol", "max_step", "workers", "simulate", NULL
};

/*
** act:holding{ forces = { ... } | force =, at = <mid-stroke>, ramp = "0.5 s", hold = "1.5 s",
**              window = "0.5 s", dt = "1 ms", workers =, rtol =, max_step =, simulate = true }
** (simulate = false: the equilibria alone)
*/
static int act_holding(lua_State *L)
{
	const char *what = "holding";
	lx_actuator *a = lx_check_actuator(L, 1);
	lx_no_nested_run(L, "act:holding");
	luaL_checktype(L, 2, LUA_TTABLE);
	lua_settop(L, 2);
	lx_check_keys(L, 2, what, holding_known, 0);
	const eha_cylinder *cyl = &lx_actuator_rod(a)->cyl;
	eha_holding_opts o;
	eha_holding_defaults(&o);
	o.position = lx_opt_field(L, 2, "at", &EHA_DIM_LENGTH, 0.5 * (cyl->x_min + cyl->x_max), what);
	o.ramp = lx_opt_field(L, 2, "ramp", &EHA_DIM_TIME, o.ramp, what);
	o.hold = lx_opt_field(L, 2, "hold", &EHA_DIM_TIME, o.hold, what);
	o.window = lx_opt_field(L, 2, "window", &EHA_DIM_TIME, o.window, what);
	o.dt = lx_opt_field(L, 2, "dt", &EHA_DIM_TIME, o.dt, what);
	o.rtol = lx_opt_field(L, 2, "rtol", &EHA_DIM_NONE, o.rtol, what);
	o.hmax = lx_opt_field(L, 2, "max_step", &EHA_DIM_TIME, 0.0, what);
	int workers = read_count(L, 2, "workers", 0, 0, EHA_BATCH_MAX_WORKERS, what);
	lua_getfield(L, 2, "simulate");
	const int simulate = lua_isnil(L, -1) || lua_toboolean(L, -1);
	lua_pop(L, 1);
	eha_err err;
	if (eha_holding_check(&o, &err) < 0)
		lx_error(L, "%s", err.msg);
	if (!(o.position >= cyl->x_min && o.position <= cyl->x_max))
		lx_error(L, "%s: 'at' = %g mm is outside the stroke [%g, %g] mm", what, o.position * 1e3, cyl->x_min * 1e3,
		         cyl->x_max * 1e3);
	const eha_pid *ctrl = lx_actuator_control(a);
	if (!a->lua_control && !(ctrl->kp > 0.0) && !(ctrl->ki > 0.0))
		return lx_error(L, "%s: this actuator has no position controller (its 'control'): holding is closed loop", what);

	lua_getfield(L, 2, "forces");
	lua_getfield(L, 2, "force");
	if (lua_isnil(L, -1) == lua_isnil(L, -2))
		lx_error(L, "%s: give 'forces' (a list, e.g. { \"0 kN\", \"20 kN\" }) or 'force', one of them", what);
	int listed = !lua_isnil(L, -2);
	int n = 1;
	if (listed) {
		if (!lua_istable(L, -2))
			lx_error(L, "%s: 'forces' must be a list of forces, got a %s", what, luaL_typename(L, -2));
		lua_Integer len = luaL_len(L, -2);
		if (len < 1 || len > MAX_CONDITIONS)
			lx_error(L, "%s: 'forces' has %lld entries (accepted: 1 .. %d)", what, (long long)len, MAX_CONDITIONS);
		n = (int)len;
	}
	double *force = lua_newuserdatauv(L, sizeof(double) * (size_t)n, 0);
	for (int i = 0; i < n; i++) {
		char w[48];
		snprintf(w, sizeof w, listed ? "%s: forces[%d]" : "%s: force", what, i + 1);
		if (listed)
			lua_geti(L, -3, i + 1);
		else
			lua_pushvalue(L, -2);
		if (lx_quantity(L, -1, &EHA_DIM_FORCE, 0, w, &force[i], &err) < 0)
			lx_raise(L, &err);
		lua_pop(L, 1);
	}
	eha_holding_result *res = lua_newuserdatauv(L, sizeof *res * (size_t)n, 0);
	memset(res, 0, sizeof *res * (size_t)n);
	eha_batch_job *jobs = lua_newuserdatauv(L, sizeof *jobs * (size_t)n, 0);
	memset(jobs, 0, sizeof *jobs * (size_t)n);
	for (int i = 0; i < n; i++)
		eha_holding_plan(&o, force[i], &jobs[i].command, &jobs[i].load, &jobs[i].run);

	/* the equilibria, each on a copy (they change modes) */
	void *copy = lua_newuserdatauv(L, lx_actuator_copy_size(), 0);
	for (int i = 0; i < n; i++) {
		res[i].force = force[i];
		eha_system *s = lx_actuator_copy(a, lx_actuator_system(a), copy, &err);
		if (s == NULL)
			lx_raise(L, &err);
		eha_holding_equilibrium(s, &o, force[i], &res[i]);
	}
	lua_pop(L, 1);

	double t0 = lx_now();
	int first = 0, nw = 0;
	if (simulate) {
		run_jobs(L, a, jobs, n, workers, &first, &nw);
		all_bad(L, jobs, n, what);
	}

	lua_createtable(L, n, 4);
	int list = lua_gettop(L);
	for (int i = 0; i < n; i++) {
		eha_holding_result *h = &res[i];
		const eha_system_class *cls = lx_actuator_system(a)->cls;
		lua_createtable(L, 0, 16);
		lx_set_number(L, "force", h->force);
		lx_set_number(L, "at", o.position);
		if (simulate)
			set_outcome(L, first + i, &jobs[i]);
		if (simulate && jobs[i].rc == 0 && eha_holding_analyse(&o, jobs[i].result, h, &err) < 0) {
			lua_pushstring(L, err.msg);
			lua_setfield(L, -2, "error");
		} else if (simulate && jobs[i].rc == 0) {
			lx_set_number(L, "input", h->input);
			lx_set_number(L, "output", h->output);
			lx_set_number(L, "loss", h->loss);
			lx_set_number(L, "stored", h->stored);
			lx_set_number(L, "offset", h->offset);
			lx_set_number(L, "balance_relative", h->balance_relative);
			push_terms(L, cls, h->mean, "terms", "losses", "inputs");
		}
		if (h->has_equilibrium) {
			lua_createtable(L, 0, 4);
			lx_set_number(L, "input", h->eq_input);
			lx_set_number(L, "loss", h->eq_loss);
			push_terms(L, cls, h->eq_mean, "terms", "losses", "inputs");
			lua_setfield(L, -2, "equilibrium");
			lua_createtable(L, 0, 2);
			lx_set_number(L, "loss", h->yang);
			lua_createtable(L, 4, 0);
			int k = 0;
			for (int j = 0; j < cls->npower; j++)
				if (h->yang_terms & (1u << j)) {
					lua_pushstring(L, cls->power[j].name);
					lua_rawseti(L, -2, ++k);
				}
			lua_setfield(L, -2, "terms");
			lua_setfield(L, -2, "yang");
		} else {
			lua_pushstring(L, h->why);
			lua_setfield(L, -2, "equilibrium_error");
		}
		lua_rawseti(L, list, i + 1);
	}
	return finish(L, list, n, listed, nw, t0);
}

/*
** act:velocity_command(v, F) -> the drive's ideal open-loop command for the
** rod velocity v against the force F (system.h velocity_command), in the
** drive's SI unit: what act:velocity_step commands by default.
*/
static int act_velocity_command(lua_State *L)
{
	lx_actuator *a = lx_check_actuator(L, 1);
	double v, F = 0.0;
	eha_err err;
	if (lx_quantity(L, 2, &EHA_DIM_VELOCITY, 0, "velocity_command: velocity", &v, &err) < 0)
		return lx_raise(L, &err);
	if (!lua_isnoneornil(L, 3) && lx_quantity(L, 3, &EHA_DIM_FORCE, 0, "velocity_command: force", &F, &err) < 0)
		return lx_raise(L, &err);
	double cmd;
	if (eha_vstep_command(lx_actuator_system(a), v, F, &cmd, &err) < 0)
		return lx_error(L, "velocity_command: %s", strncmp(err.msg, "velocity step: ", 15) == 0 ? err.msg + 15 : err.msg);
	lua_pushnumber(L, cmd);
	return 1;
}

const luaL_Reg lx_studies_methods[] = {
	{ "velocity_command", act_velocity_command },
	{ "load_spectrum", act_load_spectrum },
	{ "velocity_step", act_velocity_step },
	{ "holding", act_holding },
	{ NULL, NULL }
};
