/*
** session.c -- the workbench's session (session.h): the Lua state of the
** loaded script, its actuators, the step runs, parameter edits, the console.
** No curses here: tests/c/test_session.c drives all of it without a terminal.
**
** Every piece of Lua work runs inside a protected C function (the *_p
** functions below) called through eha_lua_pcall, so that not even a memory
** error can reach lua_atpanic: the workbench must survive whatever the
** script or the console line does.  The state lives as long as the loaded
** script; its limits are per call: the deadline is re-armed before every
** call into Lua, and a state stopped by a limit or an interrupt is revived
** afterwards (sandbox.c keeps a killed state raising so that the *script*
** cannot swallow the stop; once control is back here, the stop has done its
** work).
**
** Results stay alive through registry references (run_ref, prev_ref); the
** eha_result pointers point into the result userdata, which Lua never moves.
*/
#include "tui/session.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/metrics.h"
#include "core/table.h"
#include "design/rating.h"
#include "lua/l_actuator.h"
#include "lua/l_copy.h"
#include "lua/l_result.h"
#include "lua/sandbox.h"

#define ERRN 8192
#define PROGRESS_EVERY 0.04      /* s between live redraws: 25 frames/s */

/* ------------------------------------------------------------------ log */

static void log_put(tui_session *s, int role, const char *p, size_t len)
{
	char *dst = s->log[s->log_head];
	if (len > TUI_LOG_WIDTH - 1)
		len = TUI_LOG_WIDTH - 1;
	memcpy(dst, p, len);
	dst[len] = '\0';
	s->log_role[s->log_head] = (unsigned char)role;
	s->log_head = (s->log_head + 1) % TUI_LOG_LINES;
	if (s->log_count < TUI_LOG_LINES)
		s->log_count++;
}

/*
** Lines longer than a log slot are wrapped, at a UTF-8 character boundary
** (a continuation byte 10xxxxxx never starts a piece); '\r' is dropped.
*/
void tui_session_log_as(tui_session *s, int role, const char *text)
{
	if (text == NULL)
		return;
	const char *p = text;
	for (;;) {
		const char *nl = strchr(p, '\n');
		size_t len = nl ? (size_t)(nl - p) : strlen(p);
		if (len > 0 && p[len - 1] == '\r')
			len--;
		do {
			size_t take = len;
			if (take > TUI_LOG_WIDTH - 1) {
				take = TUI_LOG_WIDTH - 1;
				while (take > 1 && ((unsigned char)p[take] & 0xC0) == 0x80)
					take--;
			}
			log_put(s, role, p, take);
			p += take;
			len -= take;
		} while (len > 0);
		if (nl == NULL)
			break;
		p = nl + 1;
		if (*p == '\0')
			break;
	}
}

void tui_session_log(tui_session *s, const char *text)
{
	tui_session_log_as(s, TUI_LOG_TEXT, text);
}

static int log_index(const tui_session *s, int k)
{
	if (k < 0 || k >= s->log_count)
		return -1;
	return ((s->log_head - 1 - k) % TUI_LOG_LINES + TUI_LOG_LINES) % TUI_LOG_LINES;
}

const char *tui_session_log_line(const tui_session *s, int k)
{
	int i = log_index(s, k);
	return i < 0 ? NULL : s->log[i];
}

int tui_session_log_role(const tui_session *s, int k)
{
	int i = log_index(s, k);
	return i < 0 ? TUI_LOG_TEXT : s->log_role[i];
}

/* an error: the log (all of it) and the status line (its first line) */
static void log_error(tui_session *s, const char *what, const char *msg, eha_err *err)
{
	char line[TUI_LOG_WIDTH * 4];
	snprintf(line, sizeof line, "%s%s%s", what ? what : "", what ? ": " : "", msg);
	tui_session_log_as(s, TUI_LOG_ERROR, line);
	size_t first = strcspn(line, "\n");
	snprintf(s->error, sizeof s->error, "%.*s", (int)first, line);
	if (err)
		eha_err_set(err, "%s", s->error);
}

static void history_push(tui_session *s, const char *line)
{
	if (line[0] == '\0' || (s->hist_count > 0 && strcmp(s->history[s->hist_count - 1], line) == 0))
		return;
	if (s->hist_count == TUI_HISTORY) {
		memmove(s->history[0], s->history[1], sizeof s->history[0] * (TUI_HISTORY - 1));
		s->hist_count--;
	}
	snprintf(s->history[s->hist_count++], sizeof s->history[0], "%s", line);
}

const char *tui_session_history(const tui_session *s, int k)
{
	if (k < 0 || k >= s->hist_count)
		return NULL;
	return s->history[s->hist_count - 1 - k];
}

/* ------------------------------------------------------------ the hooks */

static void session_print(void *user, const char *line)
{
	tui_session_log(user, line);
}

/*
** The run's progress: the partial result becomes s->run (only for the run
** tui_session_run started: a console line's run is not kept, so pointing
** at it would dangle), then the UI may redraw and read keys.
*/
static int session_progress(void *user, const eha_result *r)
{
	tui_session *s = user;
	if (s->running)
		s->run = r;
	int stop = 0;
	if (s->on_progress)
		stop = s->on_progress(s->ui, s);
	return stop || s->stop_request;
}

/* --------------------------------------------------------- calling Lua */

/* cut the traceback off a message (the console and the status line show the error itself) */
static void strip_traceback(char *msg)
{
	char *tb = strstr(msg, "\nstack traceback:");
	if (tb)
		*tb = '\0';
}

/*
** eha_lua_pcall with the per-call limits: the deadline starts now, and a
** state that a limit or an interrupt stopped is made usable again.
*/
static int session_pcall(tui_session *s, lua_State *L, int nargs, int nres, char *msg, size_t n)
{
	eha_lua_ctx *c = lx_ctx(L);
	c->deadline = c->opts.time_limit > 0.0 ? lx_now() + c->opts.time_limit : 0.0;
	msg[0] = '\0';
	int st = eha_lua_pcall(L, nargs, nres, msg, n);
	if (c->killed || c->mem_refused) {
		c->killed = 0;
		c->kill_reason = "";
		c->mem_refused = 0;
		s->interrupt = 0;
		if (s->limit_hook)
			lua_sethook(L, s->limit_hook, LUA_MASKCOUNT, s->limit_hook_count);
		eha_lua_collect(L);            /* finalizers run: under the watchdog */
	}
	return st;
}

/* require "ehalab.core" at the top */
static void push_core(lua_State *L)
{
	lua_getglobal(L, "require");
	lua_pushliteral(L, "ehalab.core");
	lua_call(L, 1, 1);
}

static int is_identifier(const char *name)
{
	static const char *const keywords[] = { "and", "break", "do", "else", "elseif", "end", "false", "for",
		"function", "goto", "if", "in", "local", "nil", "not", "or", "repeat", "return", "then", "true",
		"until", "while", NULL };
	if (!(isalpha((unsigned char)name[0]) || name[0] == '_'))
		return 0;
	for (const char *p = name; *p; p++)
		if (!(isalnum((unsigned char)*p) || *p == '_'))
			return 0;
	for (const char *const *k = keywords; *k; k++)
		if (strcmp(*k, name) == 0)
			return 0;
	return 1;
}

/* a whole text that is a plain number (a bare SI value) */
static int plain_number(const char *text, double *v)
{
	char *end;
	*v = strtod(text, &end);
	if (end == text)
		return 0;
	while (isspace((unsigned char)*end))
		end++;
	return *end == '\0';
}

/* ------------------------------------------------------------- loading */

/* what a load collects before it replaces the session's state */
typedef struct staging {
	tui_session *s;
	const char *path;
	tui_actuator act[TUI_MAX_ACTUATORS];
	int nact, skipped;
	tui_requirements req;
	char procs[TUI_MAX_PROCS][80];
	int nproc;
} staging;

static void req_defaults(tui_requirements *r)
{
	memset(r, 0, sizeof *r);
	r->step_to = NAN;
	r->step_duration = 1.0;
	r->settling_max = NAN;
	r->band = 0.02;
	r->rise_max = NAN;
	r->overshoot_max = NAN;
}

/* test.procedure wrapped: the name is noted (upvalue 2, a list), then the original (upvalue 1) */
static int note_procedure(lua_State *L)
{
	if (lua_type(L, 1) == LUA_TSTRING) {
		lua_pushvalue(L, 1);
		lua_rawseti(L, lua_upvalueindex(2), (lua_Integer)lua_rawlen(L, lua_upvalueindex(2)) + 1);
	}
	lua_pushvalue(L, lua_upvalueindex(1));
	lua_insert(L, 1);
	lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
	return lua_gettop(L);
}

static int wrap_procedures_p(lua_State *L)
{
	lua_getglobal(L, "require");
	lua_pushliteral(L, "ehalab.test");
	lua_call(L, 1, 1);                              /* test */
	lua_getfield(L, -1, "procedure");               /* test fn */
	lua_newtable(L);                                /* test fn names */
	lua_pushvalue(L, -1);
	lua_setfield(L, LUA_REGISTRYINDEX, "ehalab.tui.procedures");
	lua_pushcclosure(L, note_procedure, 2);         /* test wrapped */
	lua_setfield(L, -2, "procedure");
	return 0;
}

/* a quantity of the requirements table at t (number in SI or text with units) */
static double req_field(lua_State *L, int t, const char *field, const eha_dim *dim, double def, const char *where)
{
	double v = def;
	char what[96];
	eha_err err;
	lua_getfield(L, t, field);
	if (!lua_isnil(L, -1)) {
		snprintf(what, sizeof what, "%s.%s", where, field);
		if (lx_quantity(L, -1, dim, 0, what, &v, &err) < 0)
			luaL_error(L, "%s", err.msg);
		if (!isfinite(v))
			luaL_error(L, "%s: must be a finite number", what);
	}
	lua_pop(L, 1);
	return v;
}

/*
** The requirements of the table at t: op0/op1/op2 = { force, velocity } and
** step = { to, duration, settling, band } (session.h), and the examples'
** own names F_stall (OP0), F_1/v_1 or P_max/v_1 (OP1), v_max or v_2 (OP2).
*/
static void read_requirements(lua_State *L, int t, const char *where, tui_requirements *r)
{
	char w[64];
	static const char *const ops[3] = { "op0", "op1", "op2" };
	for (int i = 0; i < 3; i++) {
		if (lua_getfield(L, t, ops[i]) == LUA_TTABLE) {
			int o = lua_gettop(L);
			snprintf(w, sizeof w, "%s.%s", where, ops[i]);
			r->op[i].given = 1;
			r->op[i].force = req_field(L, o, "force", &EHA_DIM_FORCE, 0.0, w);
			r->op[i].velocity = req_field(L, o, "velocity", &EHA_DIM_VELOCITY, 0.0, w);
		}
		lua_pop(L, 1);
	}
	double F_stall = req_field(L, t, "F_stall", &EHA_DIM_FORCE, NAN, where);
	double F_1 = req_field(L, t, "F_1", &EHA_DIM_FORCE, NAN, where);
	double v_1 = req_field(L, t, "v_1", &EHA_DIM_VELOCITY, NAN, where);
	double P_max = req_field(L, t, "P_max", &EHA_DIM_POWER, NAN, where);
	double v_max = req_field(L, t, "v_max", &EHA_DIM_VELOCITY, NAN, where);
	if (isnan(v_max))
		v_max = req_field(L, t, "v_2", &EHA_DIM_VELOCITY, NAN, where);
	if (!r->op[0].given && !isnan(F_stall))
		r->op[0] = (tui_op){ 1, F_stall, 0.0 };
	if (isnan(F_1) && !isnan(P_max) && v_1 > 0.0)
		F_1 = P_max / v_1;
	if (!r->op[1].given && !isnan(F_1) && !isnan(v_1))
		r->op[1] = (tui_op){ 1, F_1, v_1 };
	if (!r->op[2].given && !isnan(v_max))
		r->op[2] = (tui_op){ 1, 0.0, v_max };
	if (lua_getfield(L, t, "step") == LUA_TTABLE) {
		int st = lua_gettop(L);
		snprintf(w, sizeof w, "%s.step", where);
		r->step_to = req_field(L, st, "to", &EHA_DIM_LENGTH, NAN, w);
		r->step_to_given = !isnan(r->step_to);
		r->step_duration = req_field(L, st, "duration", &EHA_DIM_TIME, r->step_duration, w);
		r->settling_max = req_field(L, st, "settling", &EHA_DIM_TIME, NAN, w);
		r->band = req_field(L, st, "band", &EHA_DIM_NONE, r->band, w);
		r->rise_max = req_field(L, st, "rise", &EHA_DIM_TIME, NAN, w);
		r->overshoot_max = req_field(L, st, "overshoot", &EHA_DIM_NONE, NAN, w);
		if (!isnan(r->overshoot_max) && !(r->overshoot_max >= 0.0))
			luaL_error(L, "%s.overshoot must be >= 0 (in %% of the step)", w);
		if (!(r->step_duration > 0.0))
			luaL_error(L, "%s.duration must be > 0 s", w);
		if (!(r->band > 0.0 && r->band < 1.0))
			luaL_error(L, "%s.band must be a fraction between 0 and 1 (0.02 for 2 %%)", w);
	}
	lua_pop(L, 1);
}

static int cmp_actuator(const void *a, const void *b)
{
	return strcmp(((const tui_actuator *)a)->name, ((const tui_actuator *)b)->name);
}

static void add_actuator(lua_State *L, staging *st, const char *name, int idx)
{
	if (st->nact == TUI_MAX_ACTUATORS) {
		st->skipped++;
		return;
	}
	tui_actuator *a = &st->act[st->nact++];
	snprintf(a->name, sizeof a->name, "%s", name);
	lua_pushvalue(L, idx);
	a->ref = luaL_ref(L, LUA_REGISTRYINDEX);
	a->design_ref = LUA_NOREF;
}

static void attach_design(lua_State *L, staging *st, int t, const char *prefix);

/* the string keys of the table at t, sorted, as a new array at the top */
static void sorted_keys(lua_State *L, int t)
{
	t = lua_absindex(L, t);
	lua_getglobal(L, "table");
	lua_getfield(L, -1, "sort");
	lua_remove(L, -2);                          /* sort */
	lua_newtable(L);                            /* sort keys */
	int n = 0;
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		if (lua_type(L, -1) == LUA_TSTRING) {
			lua_pushvalue(L, -1);
			lua_rawseti(L, -3, ++n);
		}
	}
	lua_pushvalue(L, -1);                       /* sort keys keys */
	lua_insert(L, -3);                          /* keys sort keys */
	lua_call(L, 1, 0);                          /* keys */
}

/*
** The script's value (arg 2) -> the staging's actuators: an actuator, or
** the fields of a table that are actuators, or tables of them (one level:
** "variants.light"), by name; then its requirements and procedures.
*/
static int collect_p(lua_State *L)
{
	staging *st = lua_touserdata(L, 1);
	if (luaL_testudata(L, 2, LX_ACTUATOR)) {
		const char *base = strrchr(st->path, '/');
		char name[64];
		snprintf(name, sizeof name, "%s", base ? base + 1 : st->path);
		char *dot = strrchr(name, '.');
		if (dot && strcmp(dot, ".lua") == 0)
			*dot = '\0';
		add_actuator(L, st, name, 2);
	} else if (lua_istable(L, 2)) {
		sorted_keys(L, 2);                          /* keys */
		int keys = lua_gettop(L);
		for (lua_Integer i = 1; lua_rawgeti(L, keys, i) == LUA_TSTRING; i++) {
			const char *key = lua_tostring(L, -1);
			lua_getfield(L, 2, key);                /* keys key value */
			if (luaL_testudata(L, -1, LX_ACTUATOR))
				add_actuator(L, st, key, -1);
			else if (lua_istable(L, -1) && strcmp(key, "requirements") && strcmp(key, "requirement") &&
			         strcmp(key, "design")) {
				sorted_keys(L, -1);                 /* keys key value subkeys */
				for (lua_Integer j = 1; lua_rawgeti(L, -1, j) == LUA_TSTRING; j++) {
					lua_getfield(L, -3, lua_tostring(L, -1));
					if (luaL_testudata(L, -1, LX_ACTUATOR)) {
						char name[64];
						snprintf(name, sizeof name, "%s.%s", key, lua_tostring(L, -2));
						add_actuator(L, st, name, -1);
					}
					lua_pop(L, 2);
				}
				lua_pop(L, 2);                      /* the nil and subkeys */
				attach_design(L, st, lua_gettop(L), key);
			}
			lua_pop(L, 2);
		}
		lua_pop(L, 1);                              /* the nil */
		attach_design(L, st, 2, "");
		qsort(st->act, (size_t)st->nact, sizeof st->act[0], cmp_actuator);
		/* the requirements: session.h's spelling first, the examples' second */
		if (lua_getfield(L, 2, "requirements") == LUA_TTABLE)
			read_requirements(L, lua_gettop(L), "requirements", &st->req);
		else if (lua_getfield(L, 2, "requirement") == LUA_TTABLE)
			read_requirements(L, lua_gettop(L), "requirement", &st->req);
	}
	if (st->nact == 0)
		return luaL_error(L, "%s returned %s: a workbench script returns an actuator, or a table "
		                  "whose fields are actuators (e.g. return { actuator = act })",
		                  st->path, luaL_typename(L, 2));
	lua_getfield(L, LUA_REGISTRYINDEX, "ehalab.tui.procedures");
	if (lua_istable(L, -1))
		for (lua_Integer i = 1; st->nproc < TUI_MAX_PROCS && lua_rawgeti(L, -1, i) == LUA_TSTRING; i++) {
			snprintf(st->procs[st->nproc++], sizeof st->procs[0], "%s", lua_tostring(L, -1));
			lua_pop(L, 1);
		}
	return 0;
}

static void script_dir_of(const char *path, char *out, size_t n)
{
	char full[PATH_MAX];
	if (realpath(path, full) == NULL)
		snprintf(full, sizeof full, "%s", path);
	char *slash = strrchr(full, '/');
	if (slash == full)
		snprintf(out, n, "/");
	else if (slash) {
		*slash = '\0';
		size_t len = strlen(full);
		if (len >= n)
			len = n - 1;            /* cut: require then finds nothing next to it */
		memcpy(out, full, len);
		out[len] = '\0';
	} else
		snprintf(out, n, ".");
}

static void default_step(tui_session *s)
{
	if (s->req.step_to_given || s->L == NULL || s->nact == 0)
		return;
	lua_rawgeti(s->L, LUA_REGISTRYINDEX, s->act[s->cur].ref);
	lx_actuator *a = luaL_testudata(s->L, -1, LX_ACTUATOR);
	if (a) {
		const eha_cylinder *c = &lx_actuator_rod(a)->cyl;
		/* in whole micrometres: 0.1 * 0.1 m is 0.010000000000000002 */
		s->req.step_to = round(1e6 * (0.5 * (c->x_min + c->x_max) + 0.1 * (c->x_max - c->x_min))) / 1e6;
	}
	lua_pop(s->L, 1);
}

int tui_session_load(tui_session *s, const char *path, eha_err *err)
{
	char msg[ERRN], olddir[sizeof s->script_dir];
	if (s->running)
		return log_error(s, "load", "a run is in progress", err), -1;
	s->interrupt = 0;                               /* one from before is not for this */
	memcpy(olddir, s->script_dir, sizeof olddir);
	/* the new state's options point at s->script_dir (restored on failure) */
	script_dir_of(path, s->script_dir, sizeof s->script_dir);
	lua_State *L = eha_lua_new(&s->opts, &s->interrupt, msg, sizeof msg);
	if (L == NULL) {
		memcpy(s->script_dir, olddir, sizeof olddir);
		return log_error(s, path, msg, err), -1;
	}
	if (s->limit_hook == NULL) {
		s->limit_hook = lua_gethook(L);
		s->limit_hook_count = lua_gethookcount(L);
	}
	staging *st = calloc(1, sizeof *st);
	if (st == NULL) {
		eha_lua_close(L);
		memcpy(s->script_dir, olddir, sizeof olddir);
		return log_error(s, path, "out of memory", err), -1;
	}
	st->s = s;
	st->path = path;
	req_defaults(&st->req);
	int status;
	lua_pushcfunction(L, wrap_procedures_p);
	if ((status = session_pcall(s, L, 0, 0, msg, sizeof msg)) != LUA_OK)
		goto fail;
	status = eha_lua_loadfile(L, path);     /* a FIFO or a device is refused, not waited on */
	if (status != LUA_OK) {
		if (status == LUA_ERRFILE)
			snprintf(msg, sizeof msg, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot read the file");
		else
			snprintf(msg, sizeof msg, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "cannot load the file");
		goto fail;
	}
	lua_createtable(L, 0, 1);                       /* chunk arg */
	lua_pushstring(L, path);
	lua_rawseti(L, -2, 0);
	lua_setglobal(L, "arg");
	if ((status = session_pcall(s, L, 0, 1, msg, sizeof msg)) != LUA_OK)
		goto fail;
	lua_pushcfunction(L, collect_p);                /* value collect */
	lua_insert(L, -2);
	lua_pushlightuserdata(L, st);
	lua_insert(L, -2);                              /* collect st value */
	if ((status = session_pcall(s, L, 2, 0, msg, sizeof msg)) != LUA_OK)
		goto fail;

	/* the new state replaces the old one, and its results with it */
	if (s->L)
		eha_lua_close(s->L);
	s->L = L;
	memcpy(s->act, st->act, sizeof s->act);
	s->nact = st->nact;
	s->cur = 0;
	s->req = st->req;
	memcpy(s->procs, st->procs, sizeof s->procs);
	s->nproc = st->nproc;
	s->run = s->prev = NULL;
	s->run_ref = s->prev_ref = LUA_NOREF;
	s->run_message[0] = '\0';
	s->error[0] = '\0';
	snprintf(s->script, sizeof s->script, "%s", path);
	s->loads++;
	default_step(s);
	char line[TUI_LOG_WIDTH];
	int k = snprintf(line, sizeof line, "loaded %s:", path);
	for (int i = 0; i < s->nact && k < (int)sizeof line; i++)
		k += snprintf(line + k, sizeof line - (size_t)k, "%s %s", i ? "," : "", s->act[i].name);
	if (k < (int)sizeof line && s->nproc)
		snprintf(line + k, sizeof line - (size_t)k, "; %d procedure%s", s->nproc, s->nproc > 1 ? "s" : "");
	tui_session_log(s, line);
	if (st->skipped)
		tui_session_log(s, "(only the first 16 actuators are kept)");
	free(st);
	return 0;

fail:
	eha_lua_close(L);
	free(st);
	memcpy(s->script_dir, olddir, sizeof olddir);
	strip_traceback(msg);
	log_error(s, s->L ? "load failed (the previous script stays loaded)" : "load failed", msg, err);
	return -1;
}

/* ------------------------------------------------------------- session */

int tui_session_init(tui_session *s, const eha_lua_opts *opts, eha_err *err)
{
	memset(s, 0, sizeof *s);
	if (opts)
		s->opts = *opts;
	snprintf(s->lib_dir, sizeof s->lib_dir, "%s", s->opts.lib_dir ? s->opts.lib_dir : "");
	snprintf(s->out_dir, sizeof s->out_dir, "%s", s->opts.out_dir ? s->opts.out_dir : ".");
	if (s->lib_dir[0] == '\0')
		return eha_err_set(err, "session: no Lua library folder (opts.lib_dir)");
	s->opts.lib_dir = s->lib_dir;
	s->opts.out_dir = s->out_dir;
	s->opts.script_dir = s->script_dir;
	s->opts.tap = NULL;
	s->opts.sim_failures = NULL;
	s->opts.print_fn = session_print;
	s->opts.progress = session_progress;
	s->opts.ui_user = s;
	if (!(s->opts.progress_every > 0.0))
		s->opts.progress_every = PROGRESS_EVERY;
	s->run_ref = s->prev_ref = LUA_NOREF;
	req_defaults(&s->req);
	snprintf(s->script_dir, sizeof s->script_dir, ".");
	return 0;
}

void tui_session_free(tui_session *s)
{
	if (s->L)
		eha_lua_close(s->L);
	s->L = NULL;
	s->nact = 0;
	s->run = s->prev = NULL;
	s->run_ref = s->prev_ref = LUA_NOREF;
}

void tui_session_push_actuator(tui_session *s)
{
	if (s->L == NULL)
		return;
	if (s->nact == 0)
		lua_pushnil(s->L);
	else
		lua_rawgeti(s->L, LUA_REGISTRYINDEX, s->act[s->cur].ref);
}

const eha_system *tui_session_system(const tui_session *s)
{
	/* the registry lookup and luaL_testudata push at most 3 values and call no Lua */
	if (s->L == NULL || s->nact == 0 || !lua_checkstack(s->L, 3))
		return NULL;
	lua_rawgeti(s->L, LUA_REGISTRYINDEX, s->act[s->cur].ref);
	lx_actuator *a = luaL_testudata(s->L, -1, LX_ACTUATOR);
	lua_pop(s->L, 1);
	/* a finalised actuator (its arrays freed) cannot be one the session holds; refuse it anyway */
	return a != NULL && a->arena != NULL ? lx_actuator_system(a) : NULL;
}

/* the selected actuator's userdata (no Lua runs), NULL when none */
static lx_actuator *selected_actuator(const tui_session *s)
{
	if (s->L == NULL || s->nact == 0 || !lua_checkstack(s->L, 3))
		return NULL;
	lua_rawgeti(s->L, LUA_REGISTRYINDEX, s->act[s->cur].ref);
	lx_actuator *a = luaL_testudata(s->L, -1, LX_ACTUATOR);
	lua_pop(s->L, 1);
	return a != NULL && a->arena != NULL ? a : NULL;
}

int tui_session_freq_target(tui_session *s, tui_freq_target *out, eha_err *err)
{
	memset(out, 0, sizeof *out);
	lx_actuator *a = selected_actuator(s);
	if (a == NULL)
		return eha_err_set(err, "no actuator loaded (l loads the script again)");
	const eha_cylinder *cyl = &lx_actuator_rod(a)->cyl;
	const eha_pid *ctrl = lx_actuator_control(a);
	out->x_min = cyl->x_min;
	out->x_max = cyl->x_max;
	out->stroke = cyl->stroke;
	out->lua_control = a->lua_control;
	out->sys = lx_actuator_system(a);
	/* as act:bode refuses it */
	if (!a->lua_control && !(ctrl->kp > 0.0) && !(ctrl->ki > 0.0))
		return eha_err_set(err, "this actuator has no position controller (its 'control'): a Bode needs the closed loop");
	if (!a->lua_control) {
		out->copy = lx_actuator_copy;
		out->copy_size = lx_actuator_copy_size();
		out->copy_user = a;
	}
	return 0;
}

/* ------------------------------------------------------ a frequency point */

typedef struct freq_ctx {
	tui_session *s;
	double f, amplitude, around;
	eha_freq_point *p;
} freq_ctx;

/* field `name`[1] of the table at idx, a number (NAN when absent) */
static double first_of(lua_State *L, int idx, const char *name)
{
	lua_getfield(L, idx, name);
	double v = NAN;
	if (lua_istable(L, -1)) {
		lua_rawgeti(L, -1, 1);
		if (lua_type(L, -1) == LUA_TNUMBER)
			v = lua_tonumber(L, -1);
		lua_pop(L, 1);
	}
	lua_pop(L, 1);
	return v;
}

/* act:bode{ frequencies = { f }, amplitude, around } (args: ctx); the point from its table */
static int freq_p(lua_State *L)
{
	freq_ctx *c = lua_touserdata(L, 1);
	eha_freq_point *p = c->p;
	lua_settop(L, 0);
	lua_rawgeti(L, LUA_REGISTRYINDEX, c->s->act[c->s->cur].ref);  /* act */
	lua_getfield(L, 1, "bode");                                    /* act bode */
	lua_insert(L, 1);                                              /* bode act */
	lua_createtable(L, 0, 3);
	lua_createtable(L, 1, 0);
	lua_pushnumber(L, c->f);
	lua_rawseti(L, -2, 1);
	lua_setfield(L, -2, "frequencies");
	lua_pushnumber(L, c->amplitude);
	lua_setfield(L, -2, "amplitude");
	lua_pushnumber(L, c->around);
	lua_setfield(L, -2, "around");
	lua_call(L, 2, 1);                                             /* b */
	if (!lua_istable(L, 1))
		return luaL_error(L, "bode returned no table");
	p->gain = first_of(L, 1, "gain");
	p->phase = first_of(L, 1, "phase");
	p->thd = first_of(L, 1, "thd");
	p->explained = first_of(L, 1, "explained");
	p->residual = first_of(L, 1, "residual");
	p->t_settle = first_of(L, 1, "settled");
	double v = first_of(L, 1, "measured");
	p->periods = isfinite(v) ? (int)v : 0;
	v = first_of(L, 1, "tries");
	p->tries = isfinite(v) ? (int)v : 0;
	v = first_of(L, 1, "steps");
	p->stats.steps = isfinite(v) ? (long)v : 0;
	lua_getfield(L, 1, "wall_time");
	p->wall_time = lua_tonumber(L, -1);
	lua_pop(L, 1);
	lua_getfield(L, 1, "failed");
	if (lua_istable(L, -1)) {
		lua_rawgeti(L, -1, 1);
		if (lua_istable(L, -1)) {
			lua_getfield(L, -1, "message");
			p->failed = 1;
			p->status = EHA_ODE_FAILED;
			snprintf(p->message, sizeof p->message, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "failed");
		}
	}
	return 0;
}

int tui_session_freq_point(tui_session *s, double f, double amplitude, double around, eha_freq_point *p)
{
	memset(p, 0, sizeof *p);
	p->freq = f;
	p->status = EHA_ODE_OK;
	p->gain = p->gain_db = p->phase = p->thd = p->explained = p->mean = p->residual = NAN;
	for (int k = 0; k < EHA_FREQ_HARMONICS; k++)
		p->harmonic[k] = NAN;
	if (s->L == NULL || s->nact == 0) {
		p->failed = 1;
		p->status = EHA_ODE_BADINPUT;
		snprintf(p->message, sizeof p->message, "at %g Hz: no actuator loaded", f);
		return -1;
	}
	char msg[ERRN];
	freq_ctx c = { s, f, amplitude, around, p };
	s->interrupt = 0;
	lua_pushcfunction(s->L, freq_p);
	lua_pushlightuserdata(s->L, &c);
	if (session_pcall(s, s->L, 1, 0, msg, sizeof msg) != LUA_OK) {
		strip_traceback(msg);
		p->failed = 1;
		p->status = EHA_ODE_FAILED;
		p->gain = p->phase = NAN;
		snprintf(p->message, sizeof p->message, "at %g Hz: %.500s", f, msg);
		return -1;
	}
	return p->failed ? -1 : 0;
}

int tui_session_select(tui_session *s, int i)
{
	if (i < 0 || i >= s->nact)
		return -1;
	s->cur = i;
	default_step(s);
	return 0;
}

/* ------------------------------------------------------------------ run */

/* act:step{ to, duration, settling } (args: session); returns its 1 to 3 values */
static int run_p(lua_State *L)
{
	tui_session *s = lua_touserdata(L, 1);
	lua_settop(L, 0);
	lua_rawgeti(L, LUA_REGISTRYINDEX, s->act[s->cur].ref);    /* act */
	lua_getfield(L, 1, "step");                               /* act step */
	lua_insert(L, 1);                                         /* step act */
	lua_createtable(L, 0, 3);
	lua_pushnumber(L, s->req.step_to);
	lua_setfield(L, -2, "to");
	lua_pushnumber(L, s->req.step_duration);
	lua_setfield(L, -2, "duration");
	lua_pushnumber(L, s->req.band);
	lua_setfield(L, -2, "settling");
	lua_call(L, 2, 3);                                        /* result | nil msg partial */
	int ri = lua_isnil(L, 1) ? 3 : 1;
	if (!luaL_testudata(L, ri, LX_RESULT))
		return luaL_error(L, "step returned no result");
	lua_pushvalue(L, ri);
	lua_pushinteger(L, luaL_ref(L, LUA_REGISTRYINDEX));
	lua_replace(L, 3);
	return 3;                                                 /* result|nil msg|nil ref */
}

static void log_metrics(tui_session *s)
{
	const eha_stepinfo *m = tui_session_stepinfo(s, 0);
	char line[TUI_LOG_WIDTH];
	if (m)
		snprintf(line, sizeof line, "step to %.4g mm: rise %.4g s, settling %.4g s, overshoot %.3g %%, "
		         "error %.3g mm; %d steps, %.1f ms",
		         s->req.step_to * 1e3, m->rise_time, m->settling_time, m->overshoot,
		         m->steady_state_error * 1e3, (int)s->run->stats.steps, s->run_wall * 1e3);
	else
		snprintf(line, sizeof line, "step to %.4g mm: %d samples, %.1f ms%s%.150s", s->req.step_to * 1e3,
		         s->run ? s->run->n : 0, s->run_wall * 1e3, s->run_message[0] ? "; " : "", s->run_message);
	tui_session_log(s, line);
}

int tui_session_run(tui_session *s, eha_err *err)
{
	char msg[ERRN];
	if (s->L == NULL || s->nact == 0)
		return log_error(s, "run", "no actuator loaded", err), -1;
	if (s->running)
		return log_error(s, "run", "a run is in progress", err), -1;
	default_step(s);
	s->interrupt = 0;
	lua_State *L = s->L;
	int top = lua_gettop(L);
	int old_prev_ref = s->prev_ref;
	const eha_result *old_prev = s->prev;
	s->prev_ref = s->run_ref;
	s->prev = s->run;
	s->run_ref = LUA_NOREF;
	s->run = NULL;
	s->running = 1;
	s->stop_request = 0;
	s->run_message[0] = '\0';
	lx_ctx(L)->opts.progress_every = s->opts.progress_every;   /* the UI may change the rate */
	double t0 = lx_now();
	lua_pushcfunction(L, run_p);
	lua_pushlightuserdata(L, s);
	int st = session_pcall(s, L, 1, 3, msg, sizeof msg);
	s->running = 0;
	s->stop_request = 0;
	s->run_wall = lx_now() - t0;
	if (st != LUA_OK) {
		/* nothing new: the results are as before */
		s->run_ref = s->prev_ref;
		s->run = s->prev;
		s->prev_ref = old_prev_ref;
		s->prev = old_prev;
		lua_settop(L, top);
		strip_traceback(msg);
		return log_error(s, "run", msg, err), -1;
	}
	s->run_ref = (int)lua_tointeger(L, -1);
	lua_rawgeti(L, LUA_REGISTRYINDEX, s->run_ref);
	s->run = &((lx_result *)lua_touserdata(L, -1))->r;
	luaL_unref(L, LUA_REGISTRYINDEX, old_prev_ref);
	int rc = 0;
	if (lua_isnil(L, top + 1)) {
		snprintf(s->run_message, sizeof s->run_message, "%s", lua_tostring(L, top + 2) ? lua_tostring(L, top + 2) : "stopped");
		rc = 1;
	}
	if (s->run->wall_time > 0.0)
		s->run_wall = s->run->wall_time;
	lua_settop(L, top);
	log_metrics(s);
	return rc;
}

const eha_stepinfo *tui_session_stepinfo(const tui_session *s, int which)
{
	const eha_result *r = which ? s->prev : s->run;
	if (r == NULL || (which == 0 && s->running))
		return NULL;
	const lx_result *lr = (const lx_result *)(const void *)((const char *)r - offsetof(lx_result, r));
	return lr->has_step ? &lr->step : NULL;
}

const double *tui_session_series(const tui_session *s, int which, const char *channel, int *n)
{
	const eha_result *r = which ? s->prev : s->run;
	if (n)
		*n = 0;
	if (r == NULL || r->cls == NULL)
		return NULL;
	int c = eha_result_find(r->cls, channel);
	if (c < 0)
		return NULL;
	if (n)
		*n = r->n;
	return eha_result_series(r, c);
}

/* ----------------------------------------------------------- parameters */

typedef struct params_ctx {
	tui_param *out;
	int max, n;
} params_ctx;

/* the power flow's order: source to load, then the controller */
static const char *const slot_order[] = { "fluid", "supply", "motor", "pump", "pressure_line", "return_line",
	"valve", "relief", "check", "shuttle", "reservoir", "cylinder", "damper", "load", "control", NULL };

static tui_param *new_row(params_ctx *c, const char *slot, const char *kind, const char *name)
{
	if (c->n >= c->max) {
		c->n++;
		return NULL;
	}
	tui_param *p = &c->out[c->n++];
	memset(p, 0, sizeof *p);
	snprintf(p->slot, sizeof p->slot, "%s", slot);
	snprintf(p->kind, sizeof p->kind, "%s", kind);
	snprintf(p->name, sizeof p->name, "%s", name);
	p->value = NAN;
	return p;
}

/* a string field of the table at t into buf ("" when absent) */
static void field_text(lua_State *L, int t, const char *field, char *buf, size_t n)
{
	lua_getfield(L, t, field);
	snprintf(buf, n, "%s", lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "");
	lua_pop(L, 1);
}

/* push eha.describe(kind), or nil when it has none */
static void push_describe(lua_State *L, const char *kind)
{
	push_core(L);
	lua_getfield(L, -1, "describe");
	lua_remove(L, -2);
	lua_pushstring(L, kind);
	if (lua_pcall(L, 1, 1, 0) != LUA_OK || !lua_istable(L, -1)) {
		lua_pop(L, 1);
		lua_pushnil(L);
	}
}

/* the describe list at d has a parameter called name */
static int described(lua_State *L, int d, const char *name)
{
	if (!lua_istable(L, d))
		return 0;
	for (lua_Integer i = 1; lua_rawgeti(L, d, i) == LUA_TTABLE; i++) {
		lua_getfield(L, -1, "name");
		int eq = lua_type(L, -1) == LUA_TSTRING && strcmp(lua_tostring(L, -1), name) == 0;
		lua_pop(L, 2);
		if (eq)
			return 1;
	}
	lua_pop(L, 1);
	return 0;
}

/* a table without kind whose keys are all parameters of the describe list at d (a LuGre set) */
static int is_param_set(lua_State *L, int t, int d)
{
	int any = 0, ok = 1;
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		if (lua_type(L, -1) != LUA_TSTRING || !described(L, d, lua_tostring(L, -1)))
			ok = 0;
		any = 1;
	}
	return ok && any;
}

/*
** The rows of the component table at t in slot (kind: its own, or the
** parent's for a parameter set): the described parameters first, then its
** other fields -- nested components (cylinder.friction) and parameter sets
** as their own slots, tables and functions as one read-only row each.
*/
static void add_component(lua_State *L, params_ctx *c, const char *slot, int t, const char *kind_of_set)
{
	t = lua_absindex(L, t);
	char kind[40];
	field_text(L, t, "kind", kind, sizeof kind);
	if (!kind[0] && kind_of_set)
		snprintf(kind, sizeof kind, "%s", kind_of_set);
	push_describe(L, kind);
	int d = lua_gettop(L);
	/* a LuGre law with positive and negative sets: its values live in the sets */
	int has_sets = 0;
	if (lua_istable(L, d)) {
		lua_pushnil(L);
		while (lua_next(L, t)) {
			if (lua_type(L, -2) == LUA_TSTRING && lua_istable(L, -1)) {
				lua_getfield(L, -1, "kind");
				if (lua_isnil(L, -1) && is_param_set(L, lua_absindex(L, -2), d))
					has_sets = 1;
				lua_pop(L, 1);
			}
			lua_pop(L, 1);
		}
	}
	if (lua_istable(L, d) && !has_sets)
		for (lua_Integer i = 1; lua_rawgeti(L, d, i) == LUA_TTABLE; i++) {
			int row = lua_gettop(L);
			char name[40];
			field_text(L, row, "name", name, sizeof name);
			tui_param *p = new_row(c, slot, kind, name);
			if (p) {
				field_text(L, row, "unit", p->unit, sizeof p->unit);
				field_text(L, row, "doc", p->doc, sizeof p->doc);
				field_text(L, row, "range", p->range, sizeof p->range);
				lua_getfield(L, t, name);
				if (lua_type(L, -1) == LUA_TNUMBER)
					p->value = lua_tonumber(L, -1);
				lua_pop(L, 1);
				p->editable = 1;
			}
			lua_pop(L, 1);
		}
	if (lua_istable(L, d) && !has_sets)
		lua_pop(L, 1);                           /* what ended the list */
	sorted_keys(L, t);                               /* ... d keys */
	int keys = lua_gettop(L);
	for (lua_Integer i = 1; lua_rawgeti(L, keys, i) == LUA_TSTRING; i++) {
		const char *key = lua_tostring(L, -1);
		if (strcmp(key, "kind") == 0 || described(L, d, key)) {
			lua_pop(L, 1);
			continue;
		}
		lua_getfield(L, t, key);
		int v = lua_gettop(L);
		char sub[64];
		snprintf(sub, sizeof sub, "%s.%s", slot, key);
		int has_kind = 0;
		if (lua_istable(L, v)) {
			lua_getfield(L, v, "kind");
			has_kind = lua_type(L, -1) == LUA_TSTRING;
			lua_pop(L, 1);
		}
		if (has_kind)
			add_component(L, c, sub, v, NULL);
		else if (lua_istable(L, v) && is_param_set(L, v, d))
			add_component(L, c, sub, v, kind);
		else {
			tui_param *p = new_row(c, slot, kind, key);
			if (p) {
				if (lua_type(L, v) == LUA_TNUMBER) {
					p->value = lua_tonumber(L, v);
					snprintf(p->text, sizeof p->text, "%.6g", p->value);
				} else if (lua_type(L, v) == LUA_TSTRING)
					snprintf(p->text, sizeof p->text, "%s", lua_tostring(L, v));
				else
					snprintf(p->text, sizeof p->text, "(%s)", luaL_typename(L, v));
				snprintf(p->doc, sizeof p->doc, "shown only: edit it in the script");
			}
		}
		lua_pop(L, 2);
	}
	lua_pop(L, 3);                                   /* the nil, keys, d */
}

static int params_p(lua_State *L)
{
	tui_session *s = lua_touserdata(L, 1);
	params_ctx *c = lua_touserdata(L, 2);
	lua_settop(L, 0);
	lua_rawgeti(L, LUA_REGISTRYINDEX, s->act[s->cur].ref);
	lua_getfield(L, 1, "spec");
	lua_pushvalue(L, 1);
	lua_call(L, 1, 1);                               /* act spec */
	if (!lua_istable(L, 2))
		return 0;
	tui_param *p = new_row(c, "actuator", "actuator", "architecture");
	if (p) {
		field_text(L, 2, "architecture", p->text, sizeof p->text);
		snprintf(p->doc, sizeof p->doc, "the architecture (shown only)");
	}
	lua_getfield(L, 2, "motor_speed");
	if (lua_tonumber(L, -1) > 0.0 && (p = new_row(c, "actuator", "actuator", "motor_speed"))) {
		p->value = lua_tonumber(L, -1);
		p->editable = 1;
		snprintf(p->unit, sizeof p->unit, "rad/s");
		snprintf(p->range, sizeof p->range, "> 0 rad/s");
		snprintf(p->doc, sizeof p->doc, "constant motor speed of the variable-displacement pump");
	}
	lua_pop(L, 1);
	for (const char *const *slot = slot_order; *slot; slot++) {
		if (lua_getfield(L, 2, *slot) == LUA_TTABLE)
			add_component(L, c, *slot, -1, NULL);
		lua_pop(L, 1);
	}
	/* slots of architectures added later */
	sorted_keys(L, 2);
	for (lua_Integer i = 1; lua_rawgeti(L, -1, i) == LUA_TSTRING; i++) {
		const char *key = lua_tostring(L, -1);
		int known = 0;
		for (const char *const *slot = slot_order; *slot; slot++)
			known |= strcmp(*slot, key) == 0;
		if (!known) {
			if (lua_getfield(L, 2, key) == LUA_TTABLE)
				add_component(L, c, key, -1, NULL);
			lua_pop(L, 1);
		}
		lua_pop(L, 1);
	}
	return 0;
}

int tui_session_params(tui_session *s, tui_param *out, int max)
{
	char msg[ERRN];
	if (s->L == NULL || s->nact == 0 || s->running || max <= 0)
		return 0;
	params_ctx c = { out, max, 0 };
	lua_pushcfunction(s->L, params_p);
	lua_pushlightuserdata(s->L, s);
	lua_pushlightuserdata(s->L, &c);
	if (session_pcall(s, s->L, 2, 0, msg, sizeof msg) != LUA_OK) {
		strip_traceback(msg);
		log_error(s, "parameters", msg, NULL);
	}
	return c.n < max ? c.n : max;
}

/* ----------------------------------------------------------------- edit */

typedef struct edit_ctx {
	tui_session *s;
	const char *slot, *name, *text;
	double old_value, new_value;
	int new_ref;
	char warning[512];                 /* the new value is valid but implausible (model/param.h), or "" */
} edit_ctx;

/*
** The selected actuator rebuilt with one parameter changed, the way a
** script does it: act:with{ ["slot.name"] = value } (src/lua/l_with.c)
** with the value as the engineer typed it (a plain number is SI).  The
** component's constructor reads the units with the parameter's dimension and
** checks the range (the messages scripts get), derived parameters follow
** (a symmetric cylinder stays symmetric), eha.actuator checks the whole.
** The new actuator's ref goes to ctx; raises on any refusal.
*/
static int edit_p(lua_State *L)
{
	edit_ctx *e = lua_touserdata(L, 1);
	tui_session *s = e->s;
	lua_settop(L, 0);
	char path[160];
	if (strcmp(e->slot, "actuator") == 0)
		snprintf(path, sizeof path, "%s", e->name);
	else
		snprintf(path, sizeof path, "%s.%s", e->slot, e->name);
	lua_rawgeti(L, LUA_REGISTRYINDEX, s->act[s->cur].ref);     /* act */
	lx_path lp;
	lx_resolve_path(L, 1, path, &lp);
	e->old_value = lp.value;
	lua_pushcfunction(L, lx_with_p);
	lua_pushvalue(L, 1);
	lua_createtable(L, 0, 1);
	double v;
	if (plain_number(e->text, &v))
		lua_pushnumber(L, v);
	else
		lua_pushstring(L, e->text);
	lua_setfield(L, -2, path);
	lua_call(L, 2, 1);                                          /* act act2 */
	lx_resolve_path(L, 2, path, &lp);                           /* the value as the rebuilt spec holds it (SI) */
	e->new_value = lp.value;
	if (lp.desc && lp.param && !eha_param_implausible(lp.desc, lp.param, lp.value, e->warning, sizeof e->warning))
		e->warning[0] = '\0';
	e->new_ref = luaL_ref(L, LUA_REGISTRYINDEX);
	return 0;
}

int tui_session_edit(tui_session *s, const char *slot, const char *name, const char *text, eha_err *err)
{
	char msg[ERRN], what[160];
	snprintf(what, sizeof what, "edit %s.%s", slot, name);
	if (s->L == NULL || s->nact == 0)
		return log_error(s, what, "no actuator loaded", err), -1;
	if (s->running)
		return log_error(s, what, "a run is in progress", err), -1;
	while (isspace((unsigned char)*text))
		text++;
	if (*text == '\0')
		return log_error(s, what, "no value given (e.g. \"25 MPa\", or a number in SI)", err), -1;
	edit_ctx e = { s, slot, name, text, NAN, NAN, LUA_NOREF, "" };
	s->interrupt = 0;
	lua_pushcfunction(s->L, edit_p);
	lua_pushlightuserdata(s->L, &e);
	if (session_pcall(s, s->L, 1, 0, msg, sizeof msg) != LUA_OK) {
		strip_traceback(msg);
		return log_error(s, what, msg, err), -1;
	}
	luaL_unref(s->L, LUA_REGISTRYINDEX, s->act[s->cur].ref);
	s->act[s->cur].ref = e.new_ref;
	s->edits++;
	default_step(s);
	char line[TUI_LOG_WIDTH];
	snprintf(line, sizeof line, "%s.%s = %s (%.6g in SI, was %.6g)", slot, name, text, e.new_value, e.old_value);
	tui_session_log(s, line);
	s->error[0] = '\0';
	if (e.warning[0]) {
		char wline[sizeof e.warning + 16];      /* the whole warning: the log wraps it */
		snprintf(wline, sizeof wline, "warning: %s", e.warning);
		tui_session_log(s, wline);
		eha_err_set(err, "%s", e.warning);
		return 1;
	}
	return 0;
}

/* -------------------------------------------------------------- console */

/* the loaded actuators as globals by their names, and `act` the selected one */
static int globals_p(lua_State *L)
{
	tui_session *s = lua_touserdata(L, 1);
	for (int i = 0; i < s->nact; i++)
		if (is_identifier(s->act[i].name)) {
			lua_rawgeti(L, LUA_REGISTRYINDEX, s->act[i].ref);
			lua_setglobal(L, s->act[i].name);
		}
	if (s->nact > 0) {
		lua_rawgeti(L, LUA_REGISTRYINDEX, s->act[s->cur].ref);
		lua_setglobal(L, "act");
	}
	return 0;
}

/* the values on the stack, tostring'ed and joined by tabs */
static int join_p(lua_State *L)
{
	int n = lua_gettop(L);
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	for (int i = 1; i <= n; i++) {
		if (i > 1)
			luaL_addchar(&b, '\t');
		luaL_tolstring(L, i, NULL);
		luaL_addvalue(&b);
	}
	luaL_pushresult(&b);
	return 1;
}

void tui_session_eval(tui_session *s, const char *line)
{
	char msg[ERRN];
	while (isspace((unsigned char)*line))
		line++;
	if (*line == '\0')
		return;
	history_push(s, line);
	char echo[TUI_LINE_MAX + 4];          /* the whole line: the log wraps it */
	snprintf(echo, sizeof echo, "> %s", line);
	tui_session_log_as(s, TUI_LOG_INPUT, echo);
	if (s->L == NULL) {
		log_error(s, NULL, "no script is loaded", NULL);
		return;
	}
	if (s->running) {
		log_error(s, NULL, "a run is in progress", NULL);
		return;
	}
	lua_State *L = s->L;
	int top = lua_gettop(L);
	s->interrupt = 0;
	lua_pushcfunction(L, globals_p);
	lua_pushlightuserdata(L, s);
	if (session_pcall(s, L, 1, 0, msg, sizeof msg) != LUA_OK) {
		log_error(s, NULL, msg, NULL);
		return;
	}
	size_t len = strlen(line);
	char *ret = malloc(len + 8);
	if (ret == NULL) {
		log_error(s, NULL, "out of memory", NULL);
		return;
	}
	memcpy(ret, "return ", 7);
	memcpy(ret + 7, line, len + 1);
	/* an expression first, then a statement: "1+1" and "x = 1" both work */
	int st = luaL_loadbufferx(L, ret, len + 7, "=console", "t");
	free(ret);
	if (st != LUA_OK) {
		lua_pop(L, 1);
		st = luaL_loadbufferx(L, line, len, "=console", "t");
	}
	if (st != LUA_OK) {
		snprintf(msg, sizeof msg, "%s", st == LUA_ERRMEM ? "not enough memory" : lua_tostring(L, -1));
		lua_settop(L, top);
		log_error(s, NULL, msg, NULL);
		return;
	}
	if (session_pcall(s, L, 0, LUA_MULTRET, msg, sizeof msg) != LUA_OK) {
		lua_settop(L, top);
		strip_traceback(msg);
		log_error(s, NULL, msg, NULL);
		return;
	}
	int n = lua_gettop(L) - top;
	if (n > 0) {
		lua_pushcfunction(L, join_p);
		lua_insert(L, top + 1);
		if (session_pcall(s, L, n, 1, msg, sizeof msg) != LUA_OK) {
			strip_traceback(msg);
			log_error(s, NULL, msg, NULL);
		} else
			tui_session_log(s, lua_tostring(L, -1));
	}
	lua_settop(L, top);
	s->error[0] = '\0';
}

/* ---------------------------------------------------------- formatting */

typedef struct shown_unit {
	const char *si;          /* the parameter's SI unit */
	const char *unit;        /* shown in */
	double factor;           /* SI value of one shown unit */
	double from, to;         /* |value| range in SI where it is used */
} shown_unit;

static const shown_unit shown[] = {
	{ "m", "mm", 1e-3, 0.0, 1.0 },
	{ "m^2", "cm^2", 1e-4, 0.0, 1.0 },
	{ "m^3", "cm^3", 1e-6, 0.0, 1e-3 },
	{ "m^3", "L", 1e-3, 1e-3, INFINITY },
	{ "m^3/rad", "cm^3/rev", 1e-6 / (2.0 * 3.14159265358979323846), 0.0, INFINITY },
	{ "m^3/s", "L/min", 1e-3 / 60.0, 0.0, INFINITY },
	{ "Pa", "MPa", 1e6, 1e6, INFINITY },
	{ "Pa", "bar", 1e5, 1e4, 1e6 },
	{ "N", "kN", 1e3, 1e3, INFINITY },
	{ "W", "kW", 1e3, 1e3, INFINITY },
	{ "H", "mH", 1e-3, 0.0, 1.0 },
	{ "s", "ms", 1e-3, 0.0, 0.1 },
	{ "m/s", "mm/s", 1e-3, 0.0, 1.0 },
};

const char *tui_session_format(double value, const char *unit, char *buf, size_t n)
{
	if (isnan(value)) {
		snprintf(buf, n, "(not set)");
		return buf;
	}
	if (unit == NULL)
		unit = "";
	double a = fabs(value);
	for (size_t i = 0; i < sizeof shown / sizeof shown[0]; i++)
		if (strcmp(shown[i].si, unit) == 0 && value != 0.0 && a >= shown[i].from && a < shown[i].to) {
			snprintf(buf, n, "%.6g %s", value / shown[i].factor, shown[i].unit);
			return buf;
		}
	snprintf(buf, n, "%.6g%s%s", value, unit[0] ? " " : "", unit);
	return buf;
}

/* -------------------------------------------- the design (Design screen) */

/* an eha.design result: a sheet, and the methods with and actuator (lua/ehalab/design.lua) */
static int is_design(lua_State *L, int idx)
{
	idx = lua_absindex(L, idx);
	if (!lua_istable(L, idx))
		return 0;
	int ok = lua_getfield(L, idx, "sheet") == LUA_TTABLE;
	ok = lua_getfield(L, idx, "with") == LUA_TFUNCTION && ok;
	ok = lua_getfield(L, idx, "actuator") == LUA_TFUNCTION && ok;
	lua_pop(L, 3);
	return ok;
}

/* the actuator `name` was collected from the table of prefix ("": the script's own) */
static int from_table(const char *name, const char *prefix)
{
	if (prefix[0] == '\0')
		return strchr(name, '.') == NULL;
	size_t l = strlen(prefix);
	return strncmp(name, prefix, l) == 0 && name[l] == '.' && strchr(name + l + 1, '.') == NULL;
}

/*
** The field `design` of the table at t (the script's table, prefix "", or
** its sub-table `prefix`) becomes the design of that table's actuator
** `actuator`, else of its only actuator (session.h); anything else there
** is the script's mistake and stops the load, saying what is expected.
*/
static void attach_design(lua_State *L, staging *st, int t, const char *prefix)
{
	const char *dot = prefix[0] ? "." : "";
	if (lua_getfield(L, t, "design") == LUA_TNIL) {
		lua_pop(L, 1);
		return;
	}
	char who[96];
	if (prefix[0])
		snprintf(who, sizeof who, "the field %s.design", prefix);
	else
		snprintf(who, sizeof who, "the script's design");
	if (!is_design(L, -1))
		luaL_error(L, "%s is a %s, not an eha.design result: a workbench script gives its design as "
		           "{ actuator = d:actuator{...}, design = d }", who, luaL_typename(L, -1));
	char want[80];
	snprintf(want, sizeof want, "%s%sactuator", prefix, dot);
	int found = -1, only = -1, count = 0;
	for (int i = 0; i < st->nact; i++) {
		if (strcmp(st->act[i].name, want) == 0)
			found = i;
		if (from_table(st->act[i].name, prefix))
			count++, only = i;
	}
	if (found < 0 && count == 1)
		found = only;
	if (found < 0)
		luaL_error(L, "%s has no actuator to belong to: it is the design of the field '%s' beside it "
		           "({ actuator = d:actuator{...}, design = d }), or of the table's only actuator", who, want);
	luaL_unref(L, LUA_REGISTRYINDEX, st->act[found].design_ref);
	st->act[found].design_ref = luaL_ref(L, LUA_REGISTRYINDEX);
}

int tui_design_verdict(double margin)
{
	/* a point exactly on its rating (safety 1) computes limit / need - 1
	   as a rounding error either side of 0: that is tight, not a failure */
	if (!(margin >= -1e-9))
		return TUI_VERDICT_FAILS;
	return margin < TUI_VERDICT_TIGHT_BELOW ? TUI_VERDICT_TIGHT : TUI_VERDICT_OK;
}

const char *tui_design_verdict_text(int verdict)
{
	return verdict == TUI_VERDICT_OK ? "ok" : verdict == TUI_VERDICT_TIGHT ? "tight" : "FAILS";
}

/* a normalised curve at x (clamped, linear), 1 without one */
static double norm_curve(const double *x, const double *y, int n, double at)
{
	if (n < 2)
		return 1.0;
	eha_table1 c = { n, x, y };
	return eha_table1_eval(&c, at);
}

double tui_design_torque(const tui_design *d, int peak, double n)
{
	if (strcmp(d->architecture, "vpfs") == 0) {
		if (!(d->n_syn > 0.0) || !(d->s_k > 0.0) || !isfinite(d->M_k))
			return NAN;
		return d->M_k * eha_kloss(1.0 - n / d->n_syn, d->s_k);
	}
	if (!(d->n_max > 0.0))
		return NAN;
	double x = n / d->n_max;
	return peak ? d->M_peak * norm_curve(d->peak_x, d->peak_y, d->npeak, x)
	            : d->M_cont * norm_curve(d->cont_x, d->cont_y, d->ncont, x);
}

static void add_margin(tui_design *d, const char *what, double need, double limit, const char *unit)
{
	if (d->nmargin == TUI_DESIGN_MARGINS || !isfinite(need) || !isfinite(limit) || !(need > 0.0))
		return;
	tui_design_margin *m = &d->margin[d->nmargin++];
	snprintf(m->what, sizeof m->what, "%s", what);
	snprintf(m->unit, sizeof m->unit, "%s", unit);
	m->need = need;
	m->limit = limit;
	m->margin = limit / need - 1.0;
	m->verdict = tui_design_verdict(m->margin);
}

/* the margins (session.h, tui_design) from what design_p read */
static void design_margins(tui_design *d)
{
	int vpfs = strcmp(d->architecture, "vpfs") == 0;
	char what[32];
	d->nmargin = 0;
	for (int k = 1; k <= 2; k++) {
		if (k == 2 && d->op2_is_op1_motor)
			break;
		const tui_design_op *o = &d->op[k];
		const char *name = k == 1 && d->op2_is_op1_motor ? "OP1,2" : k == 1 ? "OP1" : "OP2";
		snprintf(what, sizeof what, "%s torque / %s", name, vpfs ? "M_kipp" : "continuous");
		add_margin(d, what, o->torque, vpfs ? d->M_k : tui_design_torque(d, 0, o->speed), "N m");
	}
	if (!vpfs) {
		add_margin(d, "OP0 torque / peak", d->op[0].torque, tui_design_torque(d, 1, d->op[0].speed), "N m");
		if (d->k_m > 0.0)
			add_margin(d, "OP0 current / i_max", d->op[0].torque / d->k_m, d->i_max, "A");
	}
	int same_p = d->op[2].pressure == d->op[1].pressure;
	for (int k = 1; k <= 2; k++) {
		if (k == 2 && same_p)
			break;
		snprintf(what, sizeof what, "%s pressure / p_max", k == 1 && same_p ? "OP1,2" : k == 1 ? "OP1" : "OP2");
		add_margin(d, what, d->op[k].pressure * 1e-6, d->p_max * 1e-6, "MPa");
	}
}

/* field k of the table at t, a number, else NAN */
static double num_field(lua_State *L, int t, const char *k)
{
	lua_getfield(L, t, k);
	double v = lua_type(L, -1) == LUA_TNUMBER ? lua_tonumber(L, -1) : NAN;
	lua_pop(L, 1);
	return v;
}

/* element i of the table at t as text ("" when it is neither a string nor a number) */
static void text_at(lua_State *L, int t, lua_Integer i, const char *name, char *buf, size_t n)
{
	if (lua_geti(L, t, i) == LUA_TNIL) {
		lua_pop(L, 1);
		lua_getfield(L, t, name);
	}
	const char *v = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
	snprintf(buf, n, "%s", v);
	lua_pop(L, 1);
}

/* a normalised curve { x = {...}, y = {...} } of the table at t's field k */
static int read_norm_curve(lua_State *L, int t, const char *k, double *x, double *y)
{
	int n = 0;
	if (lua_getfield(L, t, k) == LUA_TTABLE) {
		int c = lua_gettop(L);
		lua_getfield(L, c, "x");
		lua_getfield(L, c, "y");
		if (lua_istable(L, -2) && lua_istable(L, -1))
			for (lua_Integer i = 1; n < TUI_DESIGN_CURVE; i++) {
				int tx = lua_geti(L, c + 1, i), ty = lua_geti(L, c + 2, i);
				if (tx != LUA_TNUMBER || ty != LUA_TNUMBER) {
					lua_pop(L, 2);
					break;
				}
				x[n] = lua_tonumber(L, -2);
				y[n] = lua_tonumber(L, -1);
				n++;
				lua_pop(L, 2);
			}
		lua_pop(L, 2);
	}
	lua_pop(L, 1);
	return n;
}

/* the requirement a sheet row states: the quantity's start, and "requirement" as its origin */
static void row_requirement(tui_design_row *r)
{
	static const struct { const char *quantity, *req; } map[] = {
		{ "stall load", "stall" }, { "OP1 load", "op1.force" }, { "OP1 speed v1", "op1.velocity" },
		{ "OP2 load", "op2.force" }, { "OP2 speed v2", "op2.velocity" }, { "largest pressure", "p_max" },
		{ "settling: largest step", "settling.step" }, { "settling: time", "settling.time" },
	};
	r->req[0] = '\0';
	if (strncmp(r->from, "requirement", 11) != 0)
		return;
	for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
		if (strncmp(r->quantity, map[i].quantity, strlen(map[i].quantity)) == 0) {
			snprintf(r->req, sizeof r->req, "%s", map[i].req);
			return;
		}
}

typedef struct design_ctx {
	tui_session *s;
	tui_design *d;
} design_ctx;

/* the selected actuator's design into ctx->d (a table at the registry ref; args: ctx) */
static int design_p(lua_State *L)
{
	design_ctx *c = lua_touserdata(L, 1);
	tui_session *s = c->s;
	tui_design *d = c->d;
	lua_settop(L, 0);
	lua_rawgeti(L, LUA_REGISTRYINDEX, s->act[s->cur].design_ref);     /* 1 d */
	field_text(L, 1, "architecture", d->architecture, sizeof d->architecture);
	if (lua_getfield(L, 1, "sheet") != LUA_TTABLE)                    /* 2 sheet */
		return luaL_error(L, "the design has no sheet");
	for (lua_Integer i = 1; d->nrows < TUI_DESIGN_ROWS && lua_geti(L, 2, i) == LUA_TTABLE; i++) {
		tui_design_row *r = &d->rows[d->nrows++];
		int row = lua_gettop(L);
		text_at(L, row, 1, "quantity", r->quantity, sizeof r->quantity);
		text_at(L, row, 3, "unit", r->unit, sizeof r->unit);
		text_at(L, row, 4, "from", r->from, sizeof r->from);
		if (lua_geti(L, row, 2) == LUA_TNIL) {
			lua_pop(L, 1);
			lua_getfield(L, row, "value");
		}
		r->value = lua_type(L, -1) == LUA_TNUMBER ? lua_tonumber(L, -1) : NAN;
		lua_pop(L, 2);
		row_requirement(r);
	}
	lua_settop(L, 1);
	if (lua_getfield(L, 1, "op") == LUA_TTABLE)                        /* 2 op */
		for (int k = 0; k < 3; k++) {
			tui_design_op *o = &d->op[k];
			if (lua_geti(L, 2, k) == LUA_TTABLE) {
				o->force = num_field(L, -1, "force");
				o->velocity = num_field(L, -1, "velocity");
				o->pressure = num_field(L, -1, "pressure");
				o->speed = num_field(L, -1, "speed");
				o->torque = num_field(L, -1, "torque");
			} else
				o->force = o->velocity = o->pressure = o->speed = o->torque = NAN;
			lua_pop(L, 1);
		}
	lua_settop(L, 1);
	d->op2_is_op1 = d->op[2].force == d->op[1].force && d->op[2].velocity == d->op[1].velocity;
	/* vpfs: the same load and speed at the rod is another point of the motor
	   (the servopump at OP2's share of its displacement, eq 4) */
	d->op2_is_op1_motor = d->op2_is_op1 && d->op[2].speed == d->op[1].speed && d->op[2].torque == d->op[1].torque;
	d->area = num_field(L, 1, "area");
	d->displacement = num_field(L, 1, "displacement");
	lua_getfield(L, 1, "rating");                                      /* 2 rating */
	if (lua_istable(L, 2)) {
		d->M_k = num_field(L, 2, "M_k");
		d->M_cont = num_field(L, 2, "M_cont");
		d->M_peak = num_field(L, 2, "M_peak");
	}
	lua_getfield(L, 1, "inputs");                                      /* 3 inputs */
	if (lua_istable(L, 3)) {
		d->p_max = num_field(L, 3, "p_max");
		d->n_syn = num_field(L, 3, "n_syn");
		d->s_k = num_field(L, 3, "s_k");
		d->n_max = num_field(L, 3, "n_max");
		d->ncont = read_norm_curve(L, 3, "cont", d->cont_x, d->cont_y);
		d->npeak = read_norm_curve(L, 3, "peak", d->peak_x, d->peak_y);
	}
	lua_settop(L, 0);
	/* the actuator's own motor: its k_m and the drive's current limit */
	lua_rawgeti(L, LUA_REGISTRYINDEX, s->act[s->cur].ref);            /* 1 act */
	lua_getfield(L, 1, "spec");
	lua_pushvalue(L, 1);
	lua_call(L, 1, 1);                                                 /* 1 act 2 spec */
	if (lua_istable(L, 2) && lua_getfield(L, 2, "motor") == LUA_TTABLE) {
		d->k_m = num_field(L, -1, "k_m");
		d->i_max = num_field(L, -1, "i_max");
	}
	return 0;
}

int tui_session_design(tui_session *s, tui_design *out, eha_err *err)
{
	char msg[ERRN];
	memset(out, 0, sizeof *out);
	out->k_m = out->i_max = NAN;
	if (s->L == NULL || s->nact == 0 || s->act[s->cur].design_ref == LUA_NOREF)
		return 0;
	if (s->running)
		return eha_err_set(err, "the design is read when the run has ended");
	design_ctx c = { s, out };
	lua_pushcfunction(s->L, design_p);
	lua_pushlightuserdata(s->L, &c);
	if (session_pcall(s, s->L, 1, 0, msg, sizeof msg) != LUA_OK) {
		strip_traceback(msg);
		log_error(s, "design", msg, err);
		return -1;
	}
	design_margins(out);
	return 1;
}

typedef struct design_edit_ctx {
	tui_session *s;
	const tui_design_row *row;
	const char *text;
	double value;                  /* SI, as read */
	double area, displacement;     /* of the new design */
	int act_ref, design_ref;
} design_edit_ctx;

/* the dimension of a requirement (tui_design_row.req) */
static const eha_dim *req_dim(const char *req)
{
	const char *f = strchr(req, '.') ? strchr(req, '.') + 1 : req;
	if (strcmp(f, "force") == 0 || strcmp(f, "stall") == 0)
		return &EHA_DIM_FORCE;
	if (strcmp(f, "velocity") == 0)
		return &EHA_DIM_VELOCITY;
	if (strcmp(f, "p_max") == 0)
		return &EHA_DIM_PRESSURE;
	if (strcmp(f, "step") == 0)
		return &EHA_DIM_LENGTH;
	return &EHA_DIM_TIME;
}

/* requirements.<table>.<field> is given in the spec of the design at d */
static int spec_has(lua_State *L, int d, const char *table, const char *field)
{
	int top = lua_gettop(L), has = 0;
	if (lua_getfield(L, d, "spec") == LUA_TTABLE && lua_getfield(L, -1, "requirements") == LUA_TTABLE &&
	    lua_getfield(L, -1, table) == LUA_TTABLE)
		has = lua_getfield(L, -1, field) != LUA_TNIL;
	lua_settop(L, top);
	return has;
}

/*
** The requirement of ctx->row set to ctx->text, re-sized and rebuilt (args:
** ctx): d:with{ requirements = { ... } } (lua/ehalab/design.lua: merged
** one level deep into the design's requirements), then its :actuator().
** Called from C, so the errors that d:with raises at its caller carry no
** position of ours.  The new actuator's and design's refs go to ctx.
*/
static int design_edit_p(lua_State *L)
{
	design_edit_ctx *e = lua_touserdata(L, 1);
	tui_session *s = e->s;
	const char *req = e->row->req;
	lua_settop(L, 0);
	lua_rawgeti(L, LUA_REGISTRYINDEX, s->act[s->cur].design_ref);   /* 1 d */
	/* the value: a bare number is in the unit the sheet shows it in */
	double v;
	if (plain_number(e->text, &v) && e->row->unit[0])
		lua_pushfstring(L, "%s %s", e->text, e->row->unit);
	else if (plain_number(e->text, &v))
		lua_pushnumber(L, v);
	else
		lua_pushstring(L, e->text);                                 /* 2 the value */
	eha_err err;
	if (lx_quantity(L, 2, req_dim(req), 0, e->row->quantity, &v, &err) < 0)
		return luaL_error(L, "%s", err.msg);
	if (!isfinite(v))
		return luaL_error(L, "%s: %s is not a finite number", e->row->quantity, e->text);
	e->value = v;
	/* { requirements = { field = v } } or { requirements = { table = { field = v, ... } } } */
	char table[16];
	const char *dot = strchr(req, '.');
	snprintf(table, sizeof table, "%.*s", dot ? (int)(dot - req) : (int)strlen(req), req);
	lua_createtable(L, 0, 1);                                       /* 3 changes */
	lua_createtable(L, 0, 1);                                       /* 4 requirements */
	if (dot == NULL) {
		lua_pushnumber(L, v);
		lua_setfield(L, 4, req);
	} else {
		const char *field = dot + 1;
		int power = strcmp(table, "op1") == 0 && spec_has(L, 1, "op1", "power");
		int op2_speed = strcmp(req, "op2.velocity") == 0 && !spec_has(L, 1, "op2", "force");
		lua_getfield(L, 1, "inputs");                               /* the loads as rated, without the damper */
		double F1 = num_field(L, -1, "F1"), v1 = num_field(L, -1, "v1"), F2 = num_field(L, -1, "F2");
		lua_pop(L, 1);
		lua_createtable(L, 0, 2);                                   /* 5 the sub-table */
		if (power && strcmp(field, "force") == 0) {
			/* OP1 stated as a power stays one: the load F1 at v1 is the power F1 v1 */
			lx_set_number(L, "power", v * v1);
		} else if (power) {
			lx_set_number(L, "velocity", v);
			lx_set_number(L, "power", F1 * v);                      /* F1 kept */
		} else {
			lx_set_number(L, field, v);
			/* a speed without a force would make OP2 unloaded: OP2's load is kept */
			if (op2_speed)
				lx_set_number(L, "force", F2);
		}
		lua_setfield(L, 4, table);
	}
	lua_setfield(L, 3, "requirements");                             /* 3 changes */
	lua_getfield(L, 1, "with");
	lua_pushvalue(L, 1);
	lua_pushvalue(L, 3);
	lua_call(L, 2, 1);                                              /* 4 d2 */
	if (!is_design(L, 4))
		return luaL_error(L, "design:with returned no design");
	e->area = num_field(L, 4, "area");
	e->displacement = num_field(L, 4, "displacement");
	lua_getfield(L, 4, "actuator");
	lua_pushvalue(L, 4);
	lua_call(L, 1, 1);                                              /* 5 act2 */
	if (!luaL_testudata(L, 5, LX_ACTUATOR))
		return luaL_error(L, "the re-sized design's :actuator() returned a %s, not an actuator", luaL_typename(L, 5));
	e->act_ref = luaL_ref(L, LUA_REGISTRYINDEX);
	e->design_ref = luaL_ref(L, LUA_REGISTRYINDEX);
	return 0;
}

int tui_session_design_edit(tui_session *s, const tui_design_row *row, const char *text, eha_err *err)
{
	char msg[ERRN], what[96];
	snprintf(what, sizeof what, "design: %s", row->quantity);
	if (s->L == NULL || s->nact == 0 || s->act[s->cur].design_ref == LUA_NOREF)
		return log_error(s, what, "the selected actuator has no design", err), -1;
	if (s->running)
		return log_error(s, what, "a run is in progress", err), -1;
	if (row->req[0] == '\0')
		return log_error(s, what, "a sized value, not a requirement: edit a requirement row", err), -1;
	while (isspace((unsigned char)*text))
		text++;
	if (*text == '\0')
		return log_error(s, what, "no value given (e.g. \"25 MPa\", or a number in the row's unit)", err), -1;
	design_edit_ctx e = { s, row, text, NAN, NAN, NAN, LUA_NOREF, LUA_NOREF };
	s->interrupt = 0;
	lua_pushcfunction(s->L, design_edit_p);
	lua_pushlightuserdata(s->L, &e);
	if (session_pcall(s, s->L, 1, 0, msg, sizeof msg) != LUA_OK) {
		strip_traceback(msg);
		/* the design's messages start "design: ", which `what` says already */
		const char *m = strncmp(msg, "design: ", 8) == 0 ? msg + 8 : msg;
		log_error(s, what, m, NULL);
		eha_err_set(err, "%s", m);
		return -1;
	}
	tui_actuator *a = &s->act[s->cur];
	luaL_unref(s->L, LUA_REGISTRYINDEX, a->ref);
	luaL_unref(s->L, LUA_REGISTRYINDEX, a->design_ref);
	a->ref = e.act_ref;
	a->design_ref = e.design_ref;
	s->edits++;
	default_step(s);
	char line[TUI_LOG_WIDTH];
	snprintf(line, sizeof line, "design: %s = %s (%.6g in SI): re-sized, piston area %.6g cm^2, displacement "
	         "%.6g cm^3/rev; the actuator rebuilt", row->quantity, text, e.value, e.area * 1e4,
	         e.displacement * 2.0 * 3.14159265358979323846 * 1e6);
	tui_session_log(s, line);
	s->error[0] = '\0';
	return 0;
}
