/*
** test_session.c -- the workbench's session without a terminal: loading a
** script, its actuators and requirements, a step run with live progress,
** parameter edits (accepted and refused), the console, and a script error
** that keeps the previous state.
**
** The repository is found from EHALAB_TOP, else the current folder (make
** check runs from the top), else this file's path.
*/
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/metrics.h"
#include "lua/sandbox.h"
#include "tui/session.h"
#include "tap.h"

static char top[PATH_MAX], tmp[PATH_MAX];

static void find_top(void)
{
	const char *env = getenv("EHALAB_TOP");
	if (env && *env) {
		snprintf(top, sizeof top, "%s", env);
		return;
	}
	if (access("examples/frischemeier_eha_sm.lua", R_OK) == 0) {
		if (getcwd(top, sizeof top) == NULL)
			snprintf(top, sizeof top, ".");
		return;
	}
	snprintf(top, sizeof top, "%s", __FILE__);
	char *p = strstr(top, "/tests/c/test_session.c");
	if (p)
		*p = '\0';
	else
		snprintf(top, sizeof top, ".");
}

static void write_file(const char *name, const char *text)
{
	char path[PATH_MAX + 64];
	snprintf(path, sizeof path, "%s/%s", tmp, name);
	FILE *f = fopen(path, "w");
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

static void copy_file(const char *from, const char *name)
{
	char path[PATH_MAX + 64], buf[8192];
	snprintf(path, sizeof path, "%s/%s", tmp, name);
	FILE *in = fopen(from, "r"), *out = fopen(path, "w");
	size_t n;
	while (in && out && (n = fread(buf, 1, sizeof buf, in)) > 0)
		fwrite(buf, 1, n, out);
	if (in)
		fclose(in);
	if (out)
		fclose(out);
}

/* evaluate a Lua expression in the session's state; its number (NAN on error) */
static double lua_number(tui_session *s, const char *expr)
{
	char code[512], msg[1024];
	snprintf(code, sizeof code, "return %s", expr);
	lua_State *L = s->L;
	tui_session_push_actuator(s);
	lua_setglobal(L, "A");
	if (luaL_loadstring(L, code) != LUA_OK) {
		lua_pop(L, 1);
		return NAN;
	}
	if (eha_lua_pcall(L, 0, 1, msg, sizeof msg) != LUA_OK) {
		printf("# %s: %s\n", expr, msg);
		return NAN;
	}
	double v = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : NAN;
	lua_pop(L, 1);
	return v;
}

static int progress_calls, progress_had_run, stop_after, interrupt_at;

static int on_progress(void *ui, tui_session *s)
{
	(void)ui;
	progress_calls++;
	if (s->run != NULL && s->running && s->run->n > 0)
		progress_had_run++;
	if (interrupt_at > 0 && progress_calls == interrupt_at)
		s->interrupt = 1;                       /* as a SIGINT handler would */
	return stop_after > 0 && progress_calls >= stop_after;
}

static const tui_param *find_param(const tui_param *p, int n, const char *slot, const char *name)
{
	for (int i = 0; i < n; i++)
		if (strcmp(p[i].slot, slot) == 0 && strcmp(p[i].name, name) == 0)
			return &p[i];
	return NULL;
}

static const char *newest(const tui_session *s)
{
	const char *l = tui_session_log_line(s, 0);
	return l ? l : "";
}

/* the direct run: a fresh plain state, the example's actuator, act:step in Lua */
static int direct_step(const eha_lua_opts *base, double *m, int *n)
{
	char dir[PATH_MAX + 16], msg[4096];
	snprintf(dir, sizeof dir, "%s/examples", top);
	eha_lua_opts o = *base;
	o.script_dir = dir;
	lua_State *L = eha_lua_new(&o, NULL, msg, sizeof msg);
	if (L == NULL)
		return -1;
	const char *code =
		"local sm = require 'frischemeier_eha_sm'\n"
		"local r = assert(sm.actuator:step { to = 0.01, duration = 1 })\n"
		"local m = r.metrics\n"
		"return m.rise_time, m.settling_time, m.overshoot, m.peak, m.steady_state_error, r.n\n";
	int rc = -1;
	if (luaL_loadstring(L, code) == LUA_OK && eha_lua_pcall(L, 0, 6, msg, sizeof msg) == LUA_OK) {
		for (int i = 0; i < 5; i++)
			m[i] = lua_tonumber(L, i + 1);
		*n = (int)lua_tointeger(L, 6);
		rc = 0;
	} else
		printf("# direct run: %s\n", lua_tostring(L, -1) ? lua_tostring(L, -1) : msg);
	eha_lua_close(L);
	return rc;
}

int main(void)
{
	find_top();
	snprintf(tmp, sizeof tmp, "%s/ehalab-session.XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
	if (mkdtemp(tmp) == NULL) {
		printf("Bail out! no temporary folder\n");
		return 1;
	}
	char lib[PATH_MAX + 16], path[PATH_MAX + 64];
	snprintf(lib, sizeof lib, "%s/lua", top);
	eha_lua_opts opts = { 0 };
	opts.lib_dir = lib;
	opts.out_dir = tmp;
	opts.time_limit = 1.0;                  /* per call: a runaway console line is stopped in 1 s */
	opts.memory_limit = (size_t)512 << 20;

	tui_session *s = malloc(sizeof *s);
	eha_err err;
	tap_ok(tui_session_init(s, &opts, &err) == 0, "session initialised");
	s->on_progress = on_progress;
	tap_ok(tui_session_run(s, &err) == -1, "a run before any load is refused");
	tap_contains(err.msg, "no actuator", "... saying why");

	/* ---- load */
	snprintf(path, sizeof path, "%s/examples/frischemeier_eha_sm.lua", top);
	int rc = tui_session_load(s, path, &err);
	if (!tap_ok(rc == 0, "frischemeier_eha_sm.lua loads"))
		printf("# %s\n", err.msg);
	tap_ok(s->nact == 2, "two actuators found (%d)", s->nact);
	tap_ok(s->nact == 2 && strcmp(s->act[0].name, "actuator") == 0 && strcmp(s->act[1].name, "damped") == 0,
	       "sorted by name: actuator, damped");
	tap_ok(s->nproc == 3, "its 3 procedures are listed, not run (%d)", s->nproc);
	tap_ok(s->req.op[0].given && s->req.op[0].force == 102e3 && s->req.op[0].velocity == 0.0,
	       "requirement.F_stall is OP0 (102 kN, 0 m/s)");
	tap_ok(s->req.op[1].given, "requirement.F_1 / v_1 are OP1");
	tap_near(s->req.op[1].force, 48750.0, 1e-6, "OP1 force");
	tap_near(s->req.op[1].velocity, 0.08, 1e-12, "OP1 velocity");
	tap_ok(!s->req.op[2].given, "no OP2 stated");
	tap_near(s->req.step_to, 0.01, 1e-12, "default step: 10 % of the 0.1 m stroke above mid-stroke");
	tap_near(s->req.step_duration, 1.0, 0, "default step duration 1 s");

	/* ---- run */
	progress_calls = progress_had_run = stop_after = 0;
	rc = tui_session_run(s, &err);
	if (!tap_ok(rc == 0, "the step runs to the end"))
		printf("# %s\n", err.msg);
	tap_ok(progress_calls > 0 && progress_had_run == progress_calls,
	       "the UI hook saw the partial result in s->run on every call (%d of %d)", progress_had_run, progress_calls);
	tap_ok(s->run != NULL && s->run->n == 1001, "the result has its 1001 samples (%d)", s->run ? s->run->n : -1);
	tap_ok(s->prev == NULL, "no previous result after the first run");
	tap_ok(!s->running && s->run_message[0] == '\0', "not running, no message");
	const eha_stepinfo *m = tui_session_stepinfo(s, 0);
	double want[5];
	int want_n = 0;
	if (tap_ok(m != NULL, "step metrics computed") && tap_ok(direct_step(&opts, want, &want_n) == 0, "the direct act:step ran")) {
		tap_near(m->rise_time, want[0], 1e-9, "rise time as a direct act:step");
		tap_near(m->settling_time, want[1], 1e-9, "settling time as a direct act:step");
		tap_near(m->overshoot, want[2], 1e-9, "overshoot as a direct act:step");
		tap_near(m->peak, want[3], 1e-9, "peak as a direct act:step");
		tap_near(m->steady_state_error, want[4], 1e-9, "steady-state error as a direct act:step");
		tap_ok(want_n == s->run->n, "same sample count");
	}
	int n = 0;
	const double *x = tui_session_series(s, 0, "x", &n);
	tap_ok(x != NULL && n == 1001, "series x of the latest result");
	if (x)
		tap_near(x[n - 1], 0.01, 2e-4, "x ends at the command");
	tap_ok(tui_session_series(s, 1, "x", &n) == NULL, "no previous series yet");
	tap_ok(tui_session_series(s, 0, "no_such", &n) == NULL, "an unknown channel is NULL");
	const eha_result *first = s->run;

	/* ---- parameters */
	tui_param *p = calloc(400, sizeof *p);
	int np = tui_session_params(s, p, 400);
	tap_ok(np > 40, "parameters listed (%d)", np);
	const tui_param *area = find_param(p, np, "cylinder", "area");
	tap_ok(area && strcmp(area->kind, "cylinder") == 0 && strcmp(area->unit, "m^2") == 0 && area->editable,
	       "cylinder area: kind, unit m^2, editable");
	if (area)
		tap_near(area->value, 102e3 / 20.7e6, 1e-15, "cylinder area value (SI)");
	tap_ok(area && strstr(area->range, "> 0") != NULL, "its range is shown (%s)", area ? area->range : "");
	const tui_param *fric = find_param(p, np, "cylinder.friction", "coulomb");
	tap_ok(fric && strcmp(fric->kind, "friction.coulomb") == 0 && fabs(fric->value - 1000.0) < 1e-9,
	       "the nested friction law is its own slot: cylinder.friction coulomb = 1 kN");
	const tui_param *arch = find_param(p, np, "actuator", "architecture");
	tap_ok(arch && !arch->editable && strcmp(arch->text, "fpvs") == 0, "architecture shown read-only");
	tap_ok(find_param(p, np, "motor", "k_m") && find_param(p, np, "control", "voltage_gain"),
	       "motor and control parameters listed");

	/* ---- edits */
	rc = tui_session_edit(s, "cylinder", "area", "45 cm2", &err);
	if (!tap_ok(rc == 0, "edit cylinder area = 45 cm2"))
		printf("# %s\n", err.msg);
	tap_near(lua_number(s, "A:spec().cylinder.area"), 45e-4, 1e-15, "the rebuilt actuator's spec has area 4.5e-3 m^2");
	tap_near(lua_number(s, "A:spec().cylinder.area_b"), 45e-4, 1e-15, "area_b follows (it was the same: symmetric)");
	tap_near(lua_number(s, "A:spec().cylinder.friction.coulomb"), 1000.0, 1e-9, "the rest of the spec is kept");
	int ref = s->act[0].ref;
	rc = tui_session_edit(s, "cylinder", "area", "45 cm", &err);
	tap_ok(rc == -1, "a wrong unit (45 cm) is refused");
	tap_contains(err.msg, "area", "the reason names the parameter");
	tap_contains(err.msg, "45 cm", "... and the value");
	tap_contains(err.msg, "length", "... and what is wrong with it");
	tap_ok(s->act[0].ref == ref, "the actuator is unchanged");
	tap_near(lua_number(s, "A:spec().cylinder.area"), 45e-4, 1e-15, "the area is still 45 cm2");
	rc = tui_session_edit(s, "cylinder", "area", "-5 cm2", &err);
	tap_ok(rc == -1, "an out-of-range value (-5 cm2) is refused");
	tap_contains(err.msg, "cylinder", "the reason names the component");
	tap_contains(err.msg, "'area'", "... the parameter");
	tap_contains(err.msg, "> 0", "... and the range");
	tap_ok(s->act[0].ref == ref, "the actuator is unchanged");
	tap_near(lua_number(s, "A:spec().cylinder.area"), 45e-4, 1e-15, "the area is still 45 cm2");
	tap_ok(tui_session_edit(s, "cylinder", "aera", "1", &err) == -1, "an unknown parameter is refused");
	tap_contains(err.msg, "aera", "... naming it");
	tap_ok(tui_session_edit(s, "cylinder", "area", "   ", &err) == -1, "an empty value is refused");
	rc = tui_session_edit(s, "cylinder.friction", "coulomb", "1.2 kN", &err);
	if (!tap_ok(rc == 0, "edit the nested friction law: coulomb = 1.2 kN"))
		printf("# %s\n", err.msg);
	tap_near(lua_number(s, "A:spec().cylinder.friction.coulomb"), 1200.0, 1e-9, "friction coulomb is 1200 N");
	tap_near(lua_number(s, "A:spec().cylinder.area"), 45e-4, 1e-15, "and the earlier edit stays");
	rc = tui_session_edit(s, "control", "voltage_gain", "30000", &err);
	tap_ok(rc == 0, "a bare number is SI (control voltage_gain = 30000)");
	tap_near(lua_number(s, "A:spec().control.voltage_gain"), 30000.0, 1e-9, "voltage_gain is 30000");
	rc = tui_session_edit(s, "cylinder", "stroke", "0.12 m", &err);
	tap_ok(rc == 0, "edit the stroke (its limits follow)");
	tap_near(lua_number(s, "A:spec().cylinder.x_max"), 0.06, 1e-12, "x_max = stroke / 2");
	tap_near(s->req.step_to, 0.012, 1e-12, "the default step follows the new stroke");
	tap_ok(tui_session_edit(s, "cylinder", "stroke", "0.1 m", &err) == 0, "stroke back to 0.1 m");

	/* ---- re-run: the previous result is kept for the overlay */
	rc = tui_session_run(s, &err);
	tap_ok(rc == 0, "re-run after the edits");
	tap_ok(s->prev == first, "the previous result is the first run");
	tap_ok(s->run != first && s->run != NULL, "a new latest result");
	tap_ok(tui_session_series(s, 1, "x", &n) != NULL && n == 1001, "previous series available");
	tap_ok(tui_session_stepinfo(s, 1) != NULL, "previous metrics available");
	lua_gc(s->L, LUA_GCCOLLECT);
	x = tui_session_series(s, 1, "x", &n);
	tap_near(x ? x[n - 1] : NAN, 0.01, 2e-4, "the previous result survives a full collection");

	/* ---- a stopped run keeps its partial result */
	progress_calls = 0;
	s->opts.progress_every = 0.0;      /* a call per sample: the stop comes at the 3rd */
	stop_after = 3;
	rc = tui_session_run(s, &err);
	stop_after = 0;
	s->opts.progress_every = 0.04;
	tap_ok(rc == 1, "a run the UI stops returns 1 (%d progress calls)", progress_calls);
	tap_ok(s->run && s->run->n > 0 && s->run->n < 1001, "the partial result is kept (%d samples)", s->run ? s->run->n : -1);
	tap_contains(s->run_message, "stop", "run_message says it was stopped");

	/* ---- console */
	tui_session_eval(s, "1+1");
	tap_ok(strcmp(newest(s), "2") == 0, "console: 1+1 -> 2 (%s)", newest(s));
	tap_ok(strcmp(tui_session_log_line(s, 1), "> 1+1") == 0 && tui_session_log_role(s, 1) == TUI_LOG_INPUT,
	       "the line is echoed as input");
	tui_session_eval(s, "act.architecture");
	tap_ok(strcmp(newest(s), "fpvs") == 0, "console: act.architecture -> fpvs");
	tui_session_eval(s, "damped.architecture, 3");
	tap_ok(strcmp(newest(s), "fpvs\t3") == 0, "the actuators are globals by name; results tab-separated");
	tui_session_eval(s, "1 +");
	tap_ok(tui_session_log_role(s, 0) == TUI_LOG_ERROR, "a syntax error is logged as an error");
	tap_contains(newest(s), "console:1:", "... with its line");
	tui_session_eval(s, "error('boom')");
	tap_ok(tui_session_log_role(s, 0) == TUI_LOG_ERROR, "a runtime error is logged");
	tap_contains(newest(s), "boom", "... with its message");
	tui_session_eval(s, "x = 6 * 7");
	tui_session_eval(s, "x");
	tap_ok(strcmp(newest(s), "42") == 0, "statements run, globals persist");
	tui_session_eval(s, "print('hello', 1)");
	tap_ok(strcmp(newest(s), "hello\t1") == 0, "print() goes to the log");
	tui_session_eval(s, "while true do end");
	tap_contains(newest(s), "time limit", "a runaway line is stopped by the time limit");
	tui_session_eval(s, "2*3");
	tap_ok(strcmp(newest(s), "6") == 0, "the state works again after the stop");
	s->interrupt = 1;
	tui_session_eval(s, "2*4");
	tap_ok(strcmp(newest(s), "8") == 0, "an interrupt from before a line does not stop it");
	progress_calls = 0;
	interrupt_at = 3;
	s->opts.progress_every = 0.0;
	lx_ctx(s->L)->opts.progress_every = 0.0;
	tui_session_eval(s, "act:step { to = 0.01, duration = 1 }; while true do end");
	interrupt_at = 0;
	tap_contains(newest(s), "interrupted", "an interrupt stops a line (during its run)");
	tui_session_eval(s, "3*3");
	tap_ok(strcmp(newest(s), "9") == 0, "and the state works again");
	tap_ok(strcmp(tui_session_history(s, 0), "3*3") == 0 && strstr(tui_session_history(s, 1), "while true") != NULL,
	       "history: newest first");
	tui_session_eval(s, "3*3");
	tap_ok(strstr(tui_session_history(s, 1), "while true") != NULL, "a repeated line is kept once");
	tap_ok(tui_session_run(s, &err) == 0, "a run still works after the console errors");

	/* ---- script errors keep the previous state */
	write_file("bad.lua", "local eha = require 'ehalab'\nlocal x = = 1\n");
	snprintf(path, sizeof path, "%s/bad.lua", tmp);
	const eha_result *before = s->run;
	int loads = s->loads;
	rc = tui_session_load(s, path, &err);
	tap_ok(rc == -1, "a script with a syntax error does not load");
	tap_contains(err.msg, "bad.lua:2:", "the message has file:line");
	tap_ok(tui_session_log_role(s, 0) == TUI_LOG_ERROR, "it is logged as an error");
	tap_ok(s->nact == 2 && strcmp(s->act[0].name, "actuator") == 0 && s->run == before && s->loads == loads,
	       "the previous actuators and results stay");
	tap_contains(s->script, "frischemeier_eha_sm.lua", "the previous script stays loaded");
	tui_session_eval(s, "act.architecture");
	tap_ok(strcmp(newest(s), "fpvs") == 0, "the console still works");
	write_file("runtime.lua", "local t = {}\nreturn t.x.y\n");
	snprintf(path, sizeof path, "%s/runtime.lua", tmp);
	tap_ok(tui_session_load(s, path, &err) == -1, "a runtime error in a script");
	tap_contains(err.msg, "runtime.lua:2:", "... with file:line");
	write_file("none.lua", "return 42\n");
	snprintf(path, sizeof path, "%s/none.lua", tmp);
	tap_ok(tui_session_load(s, path, &err) == -1, "a script that returns no actuator");
	tap_contains(err.msg, "returned number", "... says what it returned");
	snprintf(path, sizeof path, "%s/missing.lua", tmp);
	tap_ok(tui_session_load(s, path, &err) == -1, "a missing file");
	tap_ok(s->nact == 2 && tui_session_run(s, &err) == 0, "the session still runs");

	/* ---- session.h's requirements, nested tables of actuators */
	snprintf(path, sizeof path, "%s/examples/frischemeier_eha_sm.lua", top);
	copy_file(path, "frischemeier_eha_sm.lua");
	write_file("two.lua",
	           "local sm = require 'frischemeier_eha_sm'\n"
	           "return { b = sm.actuator, group = { a = sm.damped, n = 1 },\n"
	           "  requirements = { op1 = { force = '48.75 kN', velocity = '80 mm/s' },\n"
	           "    op2 = { force = 0, velocity = '100 mm/s' },\n"
	           "    step = { to = '12.5 mm', duration = '0.5 s', settling = '0.35 s', band = 0.05 } } }\n");
	snprintf(path, sizeof path, "%s/two.lua", tmp);
	rc = tui_session_load(s, path, &err);
	if (!tap_ok(rc == 0, "a script with `requirements` loads"))
		printf("# %s\n", err.msg);
	tap_ok(s->nact == 2 && strcmp(s->act[0].name, "b") == 0 && strcmp(s->act[1].name, "group.a") == 0,
	       "actuators one level deep: b, group.a");
	tap_ok(s->run == NULL && s->prev == NULL, "a new script starts without results");
	tap_ok(!s->req.op[0].given && s->req.op[1].given && s->req.op[2].given, "op1 and op2 given, op0 not");
	tap_near(s->req.op[1].force, 48750.0, 1e-9, "op1 force from '48.75 kN'");
	tap_near(s->req.op[2].velocity, 0.1, 1e-12, "op2 velocity from '100 mm/s'");
	tap_near(s->req.step_to, 0.0125, 1e-12, "step.to '12.5 mm'");
	tap_near(s->req.step_duration, 0.5, 1e-12, "step.duration");
	tap_near(s->req.settling_max, 0.35, 1e-12, "step.settling");
	tap_near(s->req.band, 0.05, 0, "step.band");
	tap_ok(tui_session_select(s, 1) == 0 && s->cur == 1, "select the second actuator");
	tap_ok(tui_session_select(s, 5) == -1 && s->cur == 1, "selecting past the end is refused");
	rc = tui_session_run(s, &err);
	tap_ok(rc == 0 && s->run && s->run->n == 501, "the requirement's step runs (0.5 s, 501 samples)");
	tui_session_eval(s, "group");
	tap_ok(tui_session_log_role(s, 0) != TUI_LOG_ERROR, "nested names are not globals (no error either)");
	write_file("badreq.lua", "local sm = require 'frischemeier_eha_sm'\n"
	                         "return { a = sm.actuator, requirements = { op0 = { force = '5 m' } } }\n");
	snprintf(path, sizeof path, "%s/badreq.lua", tmp);
	tap_ok(tui_session_load(s, path, &err) == -1, "a requirement with a wrong unit does not load");
	tap_contains(err.msg, "requirements.op0.force", "... naming it");

	/* ---- a pump map is one read-only row */
	snprintf(path, sizeof path, "%s/examples/eha_study_20kN.lua", top);
	rc = tui_session_load(s, path, &err);
	tap_ok(rc == 0 && s->nact == 1 && strcmp(s->act[0].name, "eha_study_20kN") == 0,
	       "a script returning one actuator: named after the file");
	np = tui_session_params(s, p, 400);
	const tui_param *fm = find_param(p, np, "pump", "flow_map");
	tap_ok(fm && !fm->editable && strcmp(fm->text, "(table)") == 0, "pump flow_map: one read-only row (table)");
	tap_ok(tui_session_edit(s, "pump", "flow_map", "1", &err) == -1, "and it cannot be edited");
	const tui_param *fc = find_param(p, np, "cylinder.friction.positive", "Fc");
	tap_ok(fc && fc->editable && strcmp(fc->kind, "friction.lugre") == 0 && find_param(p, np, "cylinder.friction.negative", "Fc"),
	       "LuGre parameter sets are their own slots");
	tap_ok(find_param(p, np, "cylinder.friction", "Fc") == NULL, "... and the law itself lists no unset copies of them");
	rc = tui_session_edit(s, "cylinder.friction.positive", "Fc", "300 N", &err);
	if (!tap_ok(rc == 0, "edit a LuGre set: positive Fc = 300 N"))
		printf("# %s\n", err.msg);
	tap_near(lua_number(s, "A:spec().cylinder.friction.positive.Fc"), 300.0, 1e-9, "positive Fc is 300 N");
	tap_near(lua_number(s, "A:spec().cylinder.friction.negative.Fc"), fc ? 235.29 : NAN, 0.01, "negative Fc unchanged");
	ref = s->act[0].ref;
	rc = tui_session_edit(s, "cylinder.friction.positive", "Fc", "-1 N", &err);
	tap_ok(rc == -1 && s->act[0].ref == ref, "a negative Fc is refused");
	tap_contains(err.msg, "Fc", "... naming the parameter");
	tap_near(lua_number(s, "A:spec().cylinder.friction.positive.Fc"), 300.0, 1e-9, "positive Fc still 300 N");
	rc = tui_session_edit(s, "cylinder", "area", "20 cm2", &err);
	tap_ok(rc == 0, "a cylinder edit rebuilds the actuator with its pump maps");
	tap_ok(tui_session_run(s, &err) == 0 && s->run->n == 1001, "and it runs (the step of the requirements default)");
	tap_ok(tui_session_edit(s, "motor", "wn", "10 Hz", &err) == -1, "an angular rate in Hz is refused");
	tap_contains(err.msg, "angular rate", "... saying why");
	rc = tui_session_edit(s, "pump", "displacement", "10 cm3/rev", &err);
	if (!tap_ok(rc == 0, "pump displacement = 10 cm3/rev"))
		printf("# %s\n", err.msg);
	tap_near(lua_number(s, "A:spec().pump.displacement"), 10e-6 / (2 * 3.14159265358979323846), 1e-15, "in m^3/rad");
	tap_ok(tui_session_edit(s, "pump", "displacement", "10 cm3", &err) == -1, "a displacement without an angle is refused");
	tap_contains(err.msg, "angle", "... saying so");

	/* ---- formatting, the log ring */
	char buf[64];
	tap_ok(strcmp(tui_session_format(45e-4, "m^2", buf, sizeof buf), "45 cm^2") == 0, "45e-4 m^2 shown as 45 cm^2 (%s)", buf);
	double back = 0;
	tap_ok(eha_units_convert(buf, EHA_DIM_AREA, &back, &err) == 0 && fabs(back - 45e-4) < 1e-15,
	       "... which the units parser reads back");
	tap_ok(strcmp(tui_session_format(20.7e6, "Pa", buf, sizeof buf), "20.7 MPa") == 0, "20.7e6 Pa shown as 20.7 MPa");
	tap_ok(strcmp(tui_session_format(NAN, "m", buf, sizeof buf), "(not set)") == 0, "NAN shown as not set");
	for (int i = 0; i < 500; i++) {
		snprintf(buf, sizeof buf, "line %d", i);
		tui_session_log(s, buf);
	}
	tap_ok(s->log_count == TUI_LOG_LINES && strcmp(newest(s), "line 499") == 0 &&
	       strcmp(tui_session_log_line(s, TUI_LOG_LINES - 1), "line 100") == 0 &&
	       tui_session_log_line(s, TUI_LOG_LINES) == NULL, "the log is a ring of the last 400 lines");
	char longline[600];
	memset(longline, 'a', sizeof longline - 1);
	longline[sizeof longline - 1] = '\0';
	tui_session_log(s, longline);
	tap_ok(strlen(tui_session_log_line(s, 0)) == 599 - 2 * (TUI_LOG_WIDTH - 1) &&
	       strlen(tui_session_log_line(s, 2)) == TUI_LOG_WIDTH - 1, "long lines wrap");
	tui_session_log(s, "one\ntwo\n");
	tap_ok(strcmp(newest(s), "two") == 0 && strcmp(tui_session_log_line(s, 1), "one") == 0, "text splits at newlines");

	tui_session_free(s);
	free(s);
	free(p);
	char cmd[PATH_MAX + 16];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", tmp);
	return tap_done();
}
