/*
** l_sweep.c -- eha.sweep{...}: evaluate a Lua function over a design of
** parameter values, on all cores, and keep every run's outputs or error
** (the design, the table of runs and its files are src/study/sweep.c).
**
**   eha.sweep { parameters = { { name = "pump.displacement", values = {...} },
**                              { name = "control.kp", range = { lo, hi } }, ... },
**               design = "grid" | "list" | "lhs", samples = n, seed = s,
**               evaluate = function(values, index) return { out = number, ... } end,
**               workers = 0, progress = nil }
**
** There is one lua_State and evaluate is Lua, so the workers are processes:
** fork() after the design is made, each child evaluates the run indices the
** parent sends it over a pipe and answers with one JSON line per run
** (jansson), then _exit()s when the pipe closes.  The parent hands out the
** runs as the children finish them (two ahead each), and holds the results
** by index, so the result does not depend on the scheduling.  Children get
** SIGKILL when the parent dies (PR_SET_PDEATHSIG) and from the parent on
** every way out (an error, --time-limit, Ctrl-C: the parent polls its
** limits every 0.1 s while it waits); a child's own runaway evaluate is
** stopped by the limits it inherited (the same deadline, the same hook).
**
** A child's stdout goes to a temporary file, read after each run and sent
** with the result; the parent prints it in the order of the runs, so
** print() in evaluate shows the same text in the same order for any number
** of workers.  stderr is let through.  stdout is flushed before each fork so
** that nothing buffered is written twice.  Side effects of evaluate on the
** script's state stay in the child: evaluate should depend on its arguments
** only.  Inside the workbench, in a worker, or when fork() fails, the runs
** are evaluated here, one after the other (workers = 1).
**
** The progress bar (stderr on a terminal only) shows runs done of total,
** the rate and the time left, redrawn at most 10 times a second and cleared
** at the end.
*/
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <stdarg.h>
#include <stdio.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "lua/lx.h"
#include "plot/json.h"
#include "study/sweep.h"

#define LX_SWEEP "ehalab.Sweep"
#define POOL_MT "ehalab.sweep_pool"
#define CAPTURE_MT "ehalab.sweep_capture"
#define DEPTH_MT "ehalab.sweep_depth"
#define MAX_WORKERS 1024
#define AHEAD 2                 /* runs sent to a worker before it answers: it never waits for the next */
#define POLL_MS 100             /* the limits are checked this often while waiting */
#define BAR_EVERY 0.1           /* s between redraws of the progress bar */

/* set in a worker process: a sweep inside evaluate runs in it, without a bar */
static int in_worker;
/* sweeps running in this process (a nested one draws no bar) */
static int depth;

typedef struct sweep_ud {
	eha_sweep s;
	double wall_time;
	int workers;
} sweep_ud;

static sweep_ud *check_sweep(lua_State *L, int i)
{
	return luaL_checkudata(L, i, LX_SWEEP);
}

static int sweep_gc(lua_State *L)
{
	sweep_ud *u = luaL_checkudata(L, 1, LX_SWEEP);
	eha_sweep_free(&u->s);        /* zeroes it: a second call frees nothing */
	return 0;
}

/* ---------------------------------------------------------- the options */

static const char *const opts_known[] = { "parameters", "design", "samples", "seed", "evaluate", "workers",
	                                      "progress", NULL };
static const char *const param_known[] = { "name", "values", "range", NULL };

/* a whole number field of the table at t in lo..hi, or def when absent */
static lua_Integer opt_integer(lua_State *L, int t, const char *field, lua_Integer def, lua_Integer lo,
                               lua_Integer hi, const char *meaning)
{
	lua_Integer v = def;
	if (lua_getfield(L, t, field) != LUA_TNIL) {
		int isint;
		v = lua_tointegerx(L, -1, &isint);
		if (!isint || lua_type(L, -1) != LUA_TNUMBER || v < lo || v > hi)
			lx_error(L, "sweep: %s = %s must be %s, a whole number from %lld to %lld", field,
			         luaL_tolstring(L, -1, NULL), meaning, (long long)lo, (long long)hi);
	}
	lua_pop(L, 1);
	return v;
}

/* the quantity at idx into *v; dim and has_dim carry the first dimension given, later ones must match */
static void read_quantity(lua_State *L, int idx, const char *what, double *v, eha_dim *dim, int *has_dim,
                          const char **first)
{
	eha_dim d = { 0 };
	if (lx_quantity_any(L, idx, what, v, &d)) {
		if (!*has_dim) {
			*dim = d;
			*has_dim = 1;
			*first = lua_tostring(L, idx);
		} else if (memcmp(dim, &d, sizeof d) != 0)
			lx_error(L, "%s '%s' has another dimension than '%s'", what, lua_tostring(L, idx), *first);
	}
}

/* the list of parameters at t into s->p (names and values copied) */
static void read_parameters(lua_State *L, int t, eha_sweep *s)
{
	lua_Integer n = luaL_len(L, t);
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > n) {
			const char *key = lua_type(L, -1) == LUA_TSTRING || lua_type(L, -1) == LUA_TNUMBER
			                  ? luaL_tolstring(L, -1, NULL) : luaL_typename(L, -1);
			lx_error(L, "sweep: 'parameters' must be an ordered list { { name = \"pump.displacement\", values = {...} }, "
			         "... }: it has the key '%s'", key);
		}
	}
	if (n == 0)
		lx_error(L, "sweep: 'parameters' is empty: give at least one { name = ..., values = {...} } "
		         "or { name = ..., range = { lo, hi } }");
	if (n > 10000)
		lx_error(L, "sweep: %lld parameters are more than the 10000 a sweep may have", (long long)n);
	s->p = calloc((size_t)n, sizeof *s->p);
	if (s->p == NULL)
		lx_error(L, "sweep: out of memory");
	s->np = (int)n;
	for (int j = 0; j < s->np; j++) {
		eha_sweep_param *p = &s->p[j];
		char what[256];
		int e = (lua_rawgeti(L, t, j + 1), lua_gettop(L));
		if (!lua_istable(L, e))
			lx_error(L, "sweep: parameter %d must be a table { name = ..., values = {...} } or { name = ..., "
			         "range = { lo, hi } }, got a %s", j + 1, luaL_typename(L, e));
		snprintf(what, sizeof what, "sweep: parameter %d", j + 1);
		lx_check_keys(L, e, what, param_known, 0);
		size_t len;
		if (lua_getfield(L, e, "name") != LUA_TSTRING)
			lx_error(L, "sweep: parameter %d: 'name' must be a string such as \"pump.displacement\", got a %s", j + 1,
			         luaL_typename(L, -1));
		const char *name = lua_tolstring(L, -1, &len);
		if (!eha_sweep_name_ok(name, len))
			lx_error(L, "sweep: parameter %d: 'name' must be a non-empty UTF-8 string without NUL", j + 1);
		if ((p->name = strdup(name)) == NULL)
			lx_error(L, "sweep: out of memory");
		lua_pop(L, 1);
		snprintf(what, sizeof what, "sweep: parameter '%s'", p->name);
		eha_dim dim = { 0 };
		int has_dim = 0;
		const char *first = NULL;
		int vt = lua_getfield(L, e, "values");
		if (vt != LUA_TNIL) {
			if (vt != LUA_TTABLE)
				lx_error(L, "%s: 'values' must be a list { v1, v2, ... }, got a %s", what, luaL_typename(L, -1));
			lua_Integer nv = luaL_len(L, -1);
			if (nv < 1)
				lx_error(L, "%s: 'values' is empty", what);
			if (nv > EHA_SWEEP_MAX_RUNS)
				lx_error(L, "%s: %lld values are more than the %ld runs a sweep may have", what, (long long)nv,
				         EHA_SWEEP_MAX_RUNS);
			if ((p->values = malloc(sizeof *p->values * (size_t)nv)) == NULL)
				lx_error(L, "sweep: out of memory");
			for (lua_Integer k = 1; k <= nv; k++) {
				char w[300];
				snprintf(w, sizeof w, "%s: value %lld", what, (long long)k);
				lua_rawgeti(L, -1, k);
				read_quantity(L, -1, w, &p->values[k - 1], &dim, &has_dim, &first);
				p->nvalues = (int)k;
				lua_pop(L, 1);
			}
		}
		lua_pop(L, 1);
		int rt = lua_getfield(L, e, "range");
		if (rt != LUA_TNIL) {
			int r = lua_gettop(L), nkeys = 0;
			if (rt == LUA_TTABLE) {
				lua_pushnil(L);
				while (lua_next(L, r)) {
					lua_pop(L, 1);
					nkeys++;
				}
			}
			if (rt != LUA_TTABLE || nkeys != 2 || lua_rawgeti(L, r, 1) == LUA_TNIL || lua_rawgeti(L, r, 2) == LUA_TNIL)
				lx_error(L, "%s: 'range' must be { lo, hi }: two values and nothing else", what);
			lua_settop(L, r);
			char w0[300], w1[300];
			snprintf(w0, sizeof w0, "%s: range lo", what);
			snprintf(w1, sizeof w1, "%s: range hi", what);
			lua_rawgeti(L, r, 1);
			read_quantity(L, -1, w0, &p->lo, &dim, &has_dim, &first);
			lua_rawgeti(L, r, 2);
			read_quantity(L, -1, w1, &p->hi, &dim, &has_dim, &first);
			p->has_range = 1;
			lua_settop(L, r);
		}
		lua_settop(L, e - 1);
	}
}

/* ---------------------------------------------------- evaluating a run */

typedef struct evaluator {
	lua_State *L;
	int fn;                      /* evaluate, on the stack */
	eha_sweep *s;
	char where[300];             /* "file:line: " of evaluate's definition */
} evaluator;

/*
** Evaluate run `index` into r: its outputs, or its error.  Returns 0, or
** -1 when a limit stopped the script (the message in msg): that is not the
** run's failure but the end of the sweep.  The stack is as before.
*/
static int eval_run(evaluator *ev, long index, eha_sweep_run *r, char *msg, size_t msgn)
{
	lua_State *L = ev->L;
	const eha_sweep *s = ev->s;
	int top = lua_gettop(L);
	eha_err err;
	lua_pushvalue(L, ev->fn);
	lua_createtable(L, 0, s->np);
	for (int j = 0; j < s->np; j++) {
		lua_pushnumber(L, s->x[(index - 1) * s->np + j]);
		lua_setfield(L, -2, s->p[j].name);
	}
	lua_pushinteger(L, index);
	int status = lua_pcall(L, 2, 1, 0);
	eha_lua_ctx *c = lx_ctx(L);
	if (c->killed || (c->abort_flag && *c->abort_flag)) {
		const char *m = status != LUA_OK ? lua_tostring(L, -1) : NULL;
		snprintf(msg, msgn, "%s", m && strstr(m, "script stopped") ? strstr(m, "script stopped")
		         : c->abort_flag && *c->abort_flag ? "script stopped: interrupted" : "script stopped");
		lua_settop(L, top);
		return -1;
	}
	if (status != LUA_OK) {
		size_t len;
		const char *m;
		if (lua_type(L, -1) == LUA_TSTRING || lua_type(L, -1) == LUA_TNUMBER)
			m = lua_tolstring(L, -1, &len);
		else
			m = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, -1)), len = strlen(m);
		eha_sweep_run_fail(r, m, len);
		lua_settop(L, top);
		return 0;
	}
	int t = lua_gettop(L);
	char bad[EHA_ERR_MSG + 400];
	bad[0] = '\0';
	if (!lua_istable(L, t))
		snprintf(bad, sizeof bad, "%sevaluate returned a %s, not a table of named numbers { output = number, ... }",
		         ev->where, luaL_typename(L, t));
	else {
		lua_pushnil(L);
		while (!bad[0] && lua_next(L, t)) {
			size_t len;
			if (lua_type(L, -2) != LUA_TSTRING)
				snprintf(bad, sizeof bad, "%sevaluate returned a %s key: outputs are named, { settling_time = ..., ... }",
				         ev->where, luaL_typename(L, -2));
			else {
				const char *k = lua_tolstring(L, -2, &len);
				if (!eha_sweep_name_ok(k, len))
					snprintf(bad, sizeof bad, "%sevaluate returned an output name that is empty or not UTF-8", ev->where);
				else if (lua_type(L, -1) != LUA_TNUMBER)
					snprintf(bad, sizeof bad, "%soutput '%s' is a %s, not a number", ev->where, k, luaL_typename(L, -1));
				else if (!isfinite(lua_tonumber(L, -1)))
					snprintf(bad, sizeof bad, "%soutput '%s' = %g is not a finite number", ev->where, k, lua_tonumber(L, -1));
				else if (eha_sweep_run_output(r, k, lua_tonumber(L, -1), &err) < 0)
					snprintf(bad, sizeof bad, "%s%s", ev->where, err.msg);
			}
			lua_pop(L, 1);
		}
	}
	if (bad[0])
		eha_sweep_run_fail(r, bad, strlen(bad));
	lua_settop(L, top);
	return 0;
}

/* ------------------------------------------------------ stdout capture */

/*
** stdout into an unlinked temporary file while a run is evaluated, so that
** the text can be printed in the order of the runs (and not across the
** progress bar).  fd is that file; saved the real stdout while capturing
** in this process (-1 in a worker, whose stdout stays on the file).
*/
typedef struct capture {
	int fd, saved;
} capture;

static int capture_open(capture *k)
{
	k->fd = k->saved = -1;
	FILE *f = tmpfile();
	if (f == NULL)
		return -1;
	k->fd = dup(fileno(f));
	fclose(f);
	return k->fd < 0 ? -1 : 0;
}

static void capture_begin(capture *k, int keep)
{
	fflush(stdout);
	if (!keep)
		k->saved = dup(STDOUT_FILENO);
	dup2(k->fd, STDOUT_FILENO);
}

/* what was written since capture_begin (malloc'd, *len bytes; NULL when nothing) */
static char *capture_take(capture *k, size_t *len)
{
	fflush(stdout);
	*len = 0;
	off_t end = lseek(k->fd, 0, SEEK_CUR);
	char *buf = NULL;
	if (end > 0 && (buf = malloc((size_t)end)) != NULL) {
		ssize_t got = pread(k->fd, buf, (size_t)end, 0);
		*len = got > 0 ? (size_t)got : 0;
	}
	if (ftruncate(k->fd, 0) != 0) {
		/* the next run's text follows this one's: only repeated text, nothing lost */
	}
	lseek(k->fd, 0, SEEK_SET);
	return buf;
}

static void capture_end(capture *k)
{
	if (k->saved >= 0) {
		fflush(stdout);
		dup2(k->saved, STDOUT_FILENO);
		close(k->saved);
		k->saved = -1;
	}
}

/* __close/__gc of the capture box: the real stdout back, the file closed */
static int capture_close(lua_State *L)
{
	capture *k = luaL_checkudata(L, 1, CAPTURE_MT);
	capture_end(k);
	if (k->fd >= 0)
		close(k->fd);
	k->fd = -1;
	return 0;
}

/* -------------------------------------------------------- progress bar */

typedef struct bar {
	int on, shown;
	long total, done;
	double t0, last;
} bar;

static void bar_hide(bar *b)
{
	if (b->shown) {
		fputs("\r\033[K", stderr);
		b->shown = 0;
	}
}

static void fmt_left(double s, char *buf, size_t n)
{
	if (!isfinite(s))
		snprintf(buf, n, "--");
	else if (s < 1)
		snprintf(buf, n, "<1 s");
	else if (s < 120)
		snprintf(buf, n, "%.0f s", s);
	else if (s < 7200)
		snprintf(buf, n, "%.0f min %02.0f s", floor(s / 60), fmod(s, 60));
	else
		snprintf(buf, n, "%.0f h %02.0f min", floor(s / 3600), floor(fmod(s, 3600) / 60));
}

/* draw when BAR_EVERY has passed since the last time (or force) */
static void bar_draw(bar *b, int force)
{
	if (!b->on)
		return;
	double now = lx_now();
	if (!force && now - b->last < BAR_EVERY)
		return;
	b->last = now;
	double el = now - b->t0, rate = b->done > 0 && el > 0 ? (double)b->done / el : NAN;
	char left[40];
	fmt_left(b->done > 0 ? (double)(b->total - b->done) / rate : NAN, left, sizeof left);
	int width = 24, fill = b->total > 0 ? (int)(width * b->done / b->total) : 0;
	char gauge[32];
	for (int k = 0; k < width; k++)
		gauge[k] = k < fill ? '#' : '.';
	gauge[width] = '\0';
	if (isfinite(rate))
		fprintf(stderr, "\rsweep [%s] %ld/%ld runs, %.3g runs/s, %s left\033[K", gauge, b->done, b->total, rate, left);
	else
		fprintf(stderr, "\rsweep [%s] %ld/%ld runs\033[K", gauge, b->done, b->total);
	b->shown = 1;
}

/* a run's printed text, in run order: the bar goes away while it is written */
static void show_text(bar *b, const char *text, size_t len)
{
	if (len == 0)
		return;
	bar_hide(b);
	fwrite(text, 1, len, stdout);
	fflush(stdout);
}

/* ------------------------------------------------------------ workers */

typedef struct worker {
	pid_t pid;                   /* 0: no process */
	int cmd, res;                /* the parent's ends: indices out, results in */
	char *buf;                   /* received, not yet handled */
	size_t len, cap;
	long sent[AHEAD];            /* positions (in the run list) sent, oldest first */
	int nsent;
} worker;

typedef struct pool {
	int nw;
	worker *w;
	int sigpipe_saved;           /* SIGPIPE ignored while the workers run: old_pipe to restore */
	struct sigaction old_pipe;
	char **text;                 /* per position: the printed text of a run done, until shown */
	size_t *tlen;
	long m;
} pool;

static void worker_close(worker *w, int sig)
{
	if (w->pid > 0) {
		if (sig)
			kill(w->pid, sig);
		while (waitpid(w->pid, NULL, 0) < 0 && errno == EINTR) {
		}
		w->pid = 0;
	}
	if (w->cmd >= 0)
		close(w->cmd);
	if (w->res >= 0)
		close(w->res);
	w->cmd = w->res = -1;
	free(w->buf);
	w->buf = NULL;
	w->len = w->cap = 0;
}

/* __close/__gc: every worker still there is killed and reaped */
static int pool_close(lua_State *L)
{
	pool *p = luaL_checkudata(L, 1, POOL_MT);
	for (int i = 0; i < p->nw && p->w; i++)
		worker_close(&p->w[i], SIGKILL);
	free(p->w);
	p->w = NULL;
	if (p->sigpipe_saved)
		sigaction(SIGPIPE, &p->old_pipe, NULL);
	p->sigpipe_saved = 0;
	for (long i = 0; i < p->m && p->text; i++)
		free(p->text[i]);
	free(p->text);
	free(p->tlen);
	p->text = NULL;
	p->tlen = NULL;
	p->nw = 0;
	return 0;
}

static int write_all(int fd, const char *b, size_t n)
{
	while (n > 0) {
		ssize_t k = write(fd, b, n);
		if (k < 0 && errno == EINTR)
			continue;
		if (k <= 0)
			return -1;
		b += k;
		n -= (size_t)k;
	}
	return 0;
}

/* a worker's answer for one run, or its report of a stop: the JSON line and the text it printed */
static void child_send(int fd, json_t *j, const char *text, size_t tlen)
{
	json_object_set_new(j, "stdout_bytes", json_integer((json_int_t)tlen));
	char *line = json_dumps(j, JSON_COMPACT | JSON_REAL_PRECISION(17));
	json_decref(j);
	if (line == NULL || write_all(fd, line, strlen(line)) < 0 || write_all(fd, "\n", 1) < 0 ||
	    (tlen > 0 && write_all(fd, text, tlen) < 0))
		_exit(4);              /* the parent is gone, or no memory: nothing to report to */
	free(line);
}

/* the loop of a worker process (see child_main) */
typedef struct child_args {
	evaluator ev;
	const long *runs;
	int cmd, res;
} child_args;

static int child_loop(lua_State *L)
{
	child_args *a = lua_touserdata(L, 2);
	evaluator *ev = &a->ev;
	const long *runs = a->runs;
	int cmd = a->cmd, res = a->res;
	eha_lua_ctx *c = lx_ctx(L);
	ev->fn = 1;                  /* evaluate, in this function's frame */
	capture k;
	int captured = capture_open(&k) == 0;
	if (captured)
		capture_begin(&k, 1);
	char in[256];
	size_t have = 0;
	for (;;) {
		char *nl = memchr(in, '\n', have);
		if (nl == NULL) {
			if (have == sizeof in)
				_exit(5);
			ssize_t got = read(cmd, in + have, sizeof in - have);
			if (got < 0 && errno == EINTR)
				continue;
			if (got <= 0)
				_exit(0);      /* no more runs */
			have += (size_t)got;
			continue;
		}
		*nl = '\0';
		long pos = strtol(in, NULL, 10);
		size_t used = (size_t)(nl - in) + 1;
		memmove(in, in + used, have - used);
		have -= used;
		long index = runs[pos];
		int checks = c->opts.tap ? c->opts.tap->count : 0;
		int sims = c->opts.sim_failures ? *c->opts.sim_failures : 0;
		eha_sweep_run r = { .index = index };
		char msg[EHA_ERR_MSG];
		int rc = eval_run(ev, index, &r, msg, sizeof msg);
		size_t tlen = 0;
		char *text = captured ? capture_take(&k, &tlen) : NULL;
		if (rc < 0) {
			json_t *j = json_pack("{s:s, s:s, s:I}", "killed", c->kill_reason && c->kill_reason[0] ? c->kill_reason
			                      : "interrupted", "message", msg, "index", (json_int_t)index);
			if (j)
				child_send(res, j, text, tlen);
			_exit(3);
		}
		if (c->opts.tap && c->opts.tap->count != checks) {
			/* its "ok N" lines would break the TAP numbering of the parent */
			char m[EHA_ERR_MSG];
			snprintf(m, sizeof m, "%sevaluate made test checks (t:...), which a worker process cannot report: "
			         "check the sweep's result after it (or use workers = 1)", ev->where);
			eha_sweep_run_fail(&r, m, strlen(m));
			tlen = 0;
		}
		json_t *j = json_object(), *rj = eha_sweep_run_json(ev->s, &r);
		if (j == NULL || rj == NULL || json_object_set_new(j, "run", rj) < 0)
			_exit(4);
		json_object_set_new(j, "sim_failures",
		                    json_integer(c->opts.sim_failures ? *c->opts.sim_failures - sims : 0));
		child_send(res, j, text, tlen);
		free(text);
		for (int q = 0; q < r.nout; q++)
			free(r.out[q].name);
		free(r.out);
		free(r.error);
	}
	return 0;
}

/*
** The worker process: evaluate each run index that arrives on cmd (one
** position in the run list a line) and answer on res, until cmd closes;
** then _exit (no atexit handlers, no buffers of the parent flushed twice).
** Everything runs under a pcall: an error must never unwind into the
** script, which would go on running after the sweep in this process.
*/
static void child_main(evaluator *ev, const long *runs, int cmd, int res, pid_t parent)
{
	lua_State *L = ev->L;
	eha_lua_ctx *c = lx_ctx(L);
	prctl(PR_SET_PDEATHSIG, SIGKILL);
	if (getppid() != parent)     /* the parent died before prctl */
		_exit(1);
	signal(SIGPIPE, SIG_IGN);
	in_worker = 1;
	child_args a = { *ev, runs, cmd, res };
	lua_pushcfunction(L, child_loop);
	lua_pushvalue(L, ev->fn);
	lua_pushlightuserdata(L, &a);
	if (lua_pcall(L, 2, 0, 0) != LUA_OK) {
		const char *m = lua_tostring(L, -1);
		json_t *j = c->killed ? json_pack("{s:s, s:s, s:I}", "killed", c->kill_reason, "message",
		                                  m ? m : "script stopped", "index", (json_int_t)0)
		                      : json_pack("{s:s}", "fatal", m ? m : "(no message)");
		if (j)
			child_send(res, j, NULL, 0);
		_exit(6);
	}
	_exit(0);
}

/* start worker i of the pool; 0, or -1 when pipe() or fork() failed */
static int spawn(pool *p, int i, evaluator *ev, const long *runs)
{
	int cmd[2], res[2];
	if (pipe(cmd) < 0)
		return -1;
	if (pipe(res) < 0) {
		close(cmd[0]);
		close(cmd[1]);
		return -1;
	}
	fflush(NULL);                /* nothing buffered may be written by the child too */
	pid_t parent = getpid();
	pid_t pid = fork();
	if (pid < 0) {
		close(cmd[0]); close(cmd[1]); close(res[0]); close(res[1]);
		return -1;
	}
	if (pid == 0) {
		for (int q = 0; q < p->nw; q++) {
			if (p->w[q].cmd >= 0)
				close(p->w[q].cmd);
			if (p->w[q].res >= 0)
				close(p->w[q].res);
		}
		close(cmd[1]);
		close(res[0]);
		child_main(ev, runs, cmd[0], res[1], parent);
		_exit(0);
	}
	close(cmd[0]);
	close(res[1]);
	worker *w = &p->w[i];
	w->pid = pid;
	w->cmd = cmd[1];
	w->res = res[0];
	w->len = 0;
	w->nsent = 0;
	return 0;
}

/* the state of a sweep on workers, for the loop below */
typedef struct run_state {
	lua_State *L;
	evaluator *ev;
	pool *p;
	bar *b;
	const long *runs;            /* the run indices to evaluate, ascending */
	long m;                      /* how many */
	long next;                   /* the next position not yet sent */
	long *requeue;               /* positions to send again (a worker died before them) */
	long nrequeue;
	long done, shown;            /* runs in; positions whose text was printed */
	char *have;                  /* per position: 1 once its result is in */
	int respawns;
} run_state;

/*
** Before raising a stop: Ctrl-C set a call hook (eha_lua_interrupt) that
** would raise "interrupted" again inside the __close metamethods that run
** while this error unwinds, replacing its message; the count and line hook
** the kill needs is kept.
*/
static void quiet_call_hook(lua_State *L)
{
	if (lua_gethookmask(L) & (LUA_MASKCALL | LUA_MASKRET))
		lua_sethook(L, lua_gethook(L), LUA_MASKCOUNT | LUA_MASKLINE, 1);
}

/* stop every worker and raise msg (a limit, or a protocol error) */
static int fail_all(run_state *st, const char *reason, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fail_all(run_state *st, const char *reason, const char *fmt, ...)
{
	char msg[EHA_ERR_MSG + 200];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	for (int i = 0; i < st->p->nw; i++)
		worker_close(&st->p->w[i], SIGKILL);
	bar_hide(st->b);
	if (reason) {
		lx_kill(st->L, reason);
		quiet_call_hook(st->L);
	}
	return lx_error(st->L, "%s", msg);
}

static void send_next(run_state *st, worker *w)
{
	while (w->pid > 0 && w->nsent < AHEAD && (st->nrequeue > 0 || st->next < st->m)) {
		long pos = st->nrequeue > 0 ? st->requeue[--st->nrequeue] : st->next++;
		char line[32];
		int n = snprintf(line, sizeof line, "%ld\n", pos);
		if (write_all(w->cmd, line, (size_t)n) < 0) {
			st->requeue[st->nrequeue++] = pos;   /* it died: its EOF comes on res */
			return;
		}
		w->sent[w->nsent++] = pos;
	}
}

/* print the texts of the runs done, in order, as far as they are contiguous */
static void flush_texts(run_state *st)
{
	while (st->shown < st->m && st->have[st->shown]) {
		show_text(st->b, st->p->text[st->shown], st->p->tlen[st->shown]);
		free(st->p->text[st->shown]);
		st->p->text[st->shown] = NULL;
		st->shown++;
	}
}

/* the limits, checked while the parent waits (its Lua hook does not run then) */
static void check_limits(run_state *st)
{
	eha_lua_ctx *c = lx_ctx(st->L);
	if (c->abort_flag && *c->abort_flag)
		fail_all(st, "interrupted", "script stopped: interrupted during a sweep (%ld of %ld runs done)", st->done, st->m);
	if (c->killed || (c->deadline > 0 && lx_now() > c->deadline))
		fail_all(st, "time limit exceeded", "script stopped: time limit of %g s exceeded (--time-limit) during a sweep "
		         "(%ld of %ld runs done)", c->opts.time_limit, st->done, st->m);
}

/* one complete message of worker w at w->buf (line and text); returns the bytes used, 0 when incomplete */
static size_t handle_message(run_state *st, worker *w)
{
	char *nl = memchr(w->buf, '\n', w->len);
	if (nl == NULL)
		return 0;
	size_t head = (size_t)(nl - w->buf) + 1;
	json_error_t jerr;
	json_t *j = json_loadb(w->buf, head - 1, 0, &jerr);
	if (j == NULL)
		fail_all(st, NULL, "sweep: a worker process sent a line that is not JSON: %s", jerr.text);
	json_int_t tlen = json_integer_value(json_object_get(j, "stdout_bytes"));
	if (tlen < 0 || head + (size_t)tlen > w->len) {
		json_decref(j);
		return 0;                /* its printed text is still on its way */
	}
	const char *text = w->buf + head;
	const json_t *killed = json_object_get(j, "killed");
	if (killed) {
		/* a limit stopped the worker: the same limit stops the sweep */
		static const char *const reasons[] = { "time limit exceeded", "memory limit exceeded", "interrupted" };
		const char *why = reasons[2];
		for (int k = 0; k < 3; k++)
			if (strcmp(json_string_value(killed) ? json_string_value(killed) : "", reasons[k]) == 0)
				why = reasons[k];
		show_text(st->b, text, (size_t)tlen);
		char msg[EHA_ERR_MSG];
		snprintf(msg, sizeof msg, "%s", json_string_value(json_object_get(j, "message")) ?
		         json_string_value(json_object_get(j, "message")) : "script stopped");
		long index = (long)json_integer_value(json_object_get(j, "index"));
		json_decref(j);
		fail_all(st, why, "%s (in a sweep's worker process, at run %ld; %ld of %ld runs done)", msg, index, st->done,
		         st->m);
	}
	const json_t *fatal = json_object_get(j, "fatal");
	if (fatal) {
		char msg[EHA_ERR_MSG];
		snprintf(msg, sizeof msg, "%s", json_string_value(fatal) ? json_string_value(fatal) : "(no message)");
		json_decref(j);
		fail_all(st, NULL, "sweep: a worker process failed: %s", msg);
	}
	eha_err err;
	if (w->nsent == 0 || eha_sweep_run_from_json(st->ev->s, json_object_get(j, "run"), "sweep: a worker's result",
	                                              &err) < 0) {
		json_decref(j);
		fail_all(st, NULL, "%s", w->nsent == 0 ? "sweep: a worker process answered a run it was not given" : err.msg);
	}
	long pos = w->sent[0];
	if (st->ev->s->runs[st->ev->s->nruns - 1].index != st->runs[pos]) {
		json_decref(j);
		fail_all(st, NULL, "sweep: a worker process answered run %ld, it was given run %ld",
		         st->ev->s->runs[st->ev->s->nruns - 1].index, st->runs[pos]);
	}
	eha_lua_ctx *c = lx_ctx(st->L);
	if (c->opts.sim_failures)
		*c->opts.sim_failures += (int)json_integer_value(json_object_get(j, "sim_failures"));
	json_decref(j);
	memmove(w->sent, w->sent + 1, sizeof w->sent[0] * (size_t)(w->nsent - 1));
	w->nsent--;
	if (tlen > 0 && (st->p->text[pos] = malloc((size_t)tlen)) != NULL) {
		memcpy(st->p->text[pos], text, (size_t)tlen);
		st->p->tlen[pos] = (size_t)tlen;
	}
	st->have[pos] = 1;
	st->done++;
	st->b->done = st->done;
	return head + (size_t)tlen;
}

/*
** Worker w ended (its pipe closed): the run it was on is recorded as failed
** with how it ended, the runs sent after it go to the others, and a new
** worker takes its place while runs remain.
*/
static void worker_died(run_state *st, int i)
{
	worker *w = &st->p->w[i];
	int status = 0;
	pid_t pid = w->pid;
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
	}
	w->pid = 0;
	check_limits(st);            /* a child killed by Ctrl-C: the sweep stops, it does not go on */
	if (w->nsent > 0) {
		long pos = w->sent[0];
		char msg[600];
		if (WIFSIGNALED(status))
			snprintf(msg, sizeof msg, "%sthe worker process (pid %ld) evaluating this run was killed by signal %d (%s)",
			         st->ev->where, (long)pid, WTERMSIG(status), strsignal(WTERMSIG(status)));
		else
			snprintf(msg, sizeof msg, "%sthe worker process (pid %ld) evaluating this run exited with status %d "
			         "before it answered", st->ev->where, (long)pid, WEXITSTATUS(status));
		eha_sweep_run *r = eha_sweep_add_run(st->ev->s, st->runs[pos]);
		if (r == NULL || eha_sweep_run_fail(r, msg, strlen(msg)) < 0)
			fail_all(st, NULL, "sweep: out of memory");
		st->have[pos] = 1;
		st->done++;
		st->b->done = st->done;
		for (int k = w->nsent - 1; k >= 1; k--)
			st->requeue[st->nrequeue++] = w->sent[k];
		w->nsent = 0;
	}
	worker_close(w, 0);
	if ((st->nrequeue > 0 || st->next < st->m) && st->respawns < st->m) {
		st->respawns++;
		if (spawn(st->p, i, st->ev, st->runs) == 0)
			send_next(st, w);
	}
}

/* the runs on nw worker processes; returns how many were started (0: none, evaluate here) */
static int run_workers(lua_State *L, evaluator *ev, const long *runs, long m, int nw, bar *b)
{
	pool *p = lua_newuserdatauv(L, sizeof *p, 0);
	memset(p, 0, sizeof *p);
	luaL_setmetatable(L, POOL_MT);
	lua_toclose(L, -1);           /* killed and reaped however this function ends */
	int pool_idx = lua_gettop(L);
	p->m = m;
	p->w = calloc((size_t)nw, sizeof *p->w);
	p->text = calloc((size_t)m, sizeof *p->text);
	p->tlen = calloc((size_t)m, sizeof *p->tlen);
	run_state st = { .L = L, .ev = ev, .p = p, .b = b, .runs = runs, .m = m };
	st.have = lua_newuserdatauv(L, (size_t)m, 0);
	memset(st.have, 0, (size_t)m);
	st.requeue = lua_newuserdatauv(L, sizeof *st.requeue * (size_t)(m + AHEAD * nw + 1), 0);
	if (p->w == NULL || p->text == NULL || p->tlen == NULL)
		return lx_error(L, "sweep: out of memory for %d workers", nw);
	for (int i = 0; i < nw; i++)
		p->w[i].cmd = p->w[i].res = -1;
	/* a worker that dies makes the next write to its pipe EPIPE, not the parent's death */
	struct sigaction ign = { 0 };
	ign.sa_handler = SIG_IGN;
	sigemptyset(&ign.sa_mask);
	p->sigpipe_saved = sigaction(SIGPIPE, &ign, &p->old_pipe) == 0;
	int started = 0;
	for (int i = 0; i < nw; i++) {
		p->nw = i;               /* the child closes the ends of the workers before it */
		if (spawn(p, i, ev, runs) < 0)
			break;
		started++;
	}
	p->nw = started;
	if (started == 0) {
		lua_settop(L, pool_idx - 1);
		return 0;
	}
	for (int i = 0; i < started; i++)
		send_next(&st, &p->w[i]);
	struct pollfd *fds = lua_newuserdatauv(L, sizeof *fds * (size_t)started, 0);
	while (st.done < m) {
		int nf = 0;
		for (int i = 0; i < started; i++) {
			fds[i].fd = p->w[i].pid > 0 ? p->w[i].res : -1;   /* poll skips negative fds */
			fds[i].events = POLLIN;
			fds[i].revents = 0;
			nf += p->w[i].pid > 0;
		}
		if (nf == 0)
			fail_all(&st, NULL, "sweep: every worker process ended, %ld of %ld runs done", st.done, m);
		int r = poll(fds, (nfds_t)started, POLL_MS);
		check_limits(&st);
		if (r < 0 && errno != EINTR)
			fail_all(&st, NULL, "sweep: poll: %s", strerror(errno));
		for (int i = 0; r > 0 && i < started; i++) {
			worker *w = &p->w[i];
			if (w->pid <= 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR)))
				continue;
			if (w->cap - w->len < 65536) {
				size_t cap = w->cap ? 2 * w->cap : 131072;
				char *nb = realloc(w->buf, cap);
				if (nb == NULL)
					fail_all(&st, NULL, "sweep: out of memory for a worker's results");
				w->buf = nb;
				w->cap = cap;
			}
			ssize_t got = read(w->res, w->buf + w->len, w->cap - w->len);
			if (got < 0 && errno == EINTR)
				continue;
			if (got <= 0) {
				worker_died(&st, i);
				continue;
			}
			w->len += (size_t)got;
			size_t used, off = 0;
			while (off < w->len) {
				/* handle_message reads from w->buf: shift what is handled out first */
				if (off > 0) {
					memmove(w->buf, w->buf + off, w->len - off);
					w->len -= off;
					off = 0;
				}
				if ((used = handle_message(&st, w)) == 0)
					break;
				off = used;
			}
			if (off > 0) {
				memmove(w->buf, w->buf + off, w->len - off);
				w->len -= off;
			}
			send_next(&st, w);
		}
		flush_texts(&st);
		bar_draw(b, 0);
	}
	flush_texts(&st);
	/* done: closing the command pipes lets every worker _exit */
	for (int i = 0; i < started; i++) {
		if (p->w[i].cmd >= 0)
			close(p->w[i].cmd);
		p->w[i].cmd = -1;
	}
	for (int i = 0; i < started; i++)
		worker_close(&p->w[i], 0);
	lua_settop(L, pool_idx - 1);  /* closes the pool (nothing left to kill) */
	return started;
}

/* the runs here, one after the other */
static void run_here(lua_State *L, evaluator *ev, const long *runs, long m, bar *b)
{
	int base = lua_gettop(L);
	capture *k = NULL;
	if (b->on) {
		/* the text a run prints is held back and written off the bar */
		k = lua_newuserdatauv(L, sizeof *k, 0);
		k->fd = k->saved = -1;
		luaL_setmetatable(L, CAPTURE_MT);
		lua_toclose(L, -1);
		if (capture_open(k) < 0)
			k = NULL;
	}
	for (long i = 0; i < m; i++) {
		eha_sweep_run *r = eha_sweep_add_run(ev->s, runs[i]);
		if (r == NULL)
			lx_error(L, "sweep: out of memory");
		char msg[EHA_ERR_MSG];
		if (k)
			capture_begin(k, 0);
		int rc = eval_run(ev, runs[i], r, msg, sizeof msg);
		size_t tlen = 0;
		char *text = k ? capture_take(k, &tlen) : NULL;
		if (k)
			capture_end(k);
		show_text(b, text, tlen);
		free(text);
		if (rc < 0) {
			bar_hide(b);
			quiet_call_hook(L);
			lx_error(L, "%s (during a sweep, at run %ld; %ld of %ld runs done)", msg, runs[i], i, m);
		}
		b->done = i + 1;
		bar_draw(b, 0);
	}
	lua_settop(L, base);         /* closes the capture */
}

/* --------------------------------------------------------- the result */

/* the fields of the result at idx into its user value (all but runs, made on demand) */
static void set_fields(lua_State *L, int idx)
{
	sweep_ud *u = check_sweep(L, idx);
	const eha_sweep *s = &u->s;
	lua_createtable(L, 0, 12);
	lua_createtable(L, s->np, 0);
	for (int j = 0; j < s->np; j++) {
		lua_pushstring(L, s->p[j].name);
		lua_rawseti(L, -2, j + 1);
	}
	lua_setfield(L, -2, "parameters");
	lua_createtable(L, s->nout, 0);
	for (int k = 0; k < s->nout; k++) {
		lua_pushstring(L, s->outputs[k]);
		lua_rawseti(L, -2, k + 1);
	}
	lua_setfield(L, -2, "outputs");
	lua_pushinteger(L, s->n);
	lua_setfield(L, -2, "n");
	lua_pushstring(L, s->id);
	lua_setfield(L, -2, "id");
	lua_pushinteger(L, s->failed);
	lua_setfield(L, -2, "failed");
	lx_set_number(L, "wall_time", u->wall_time);
	lua_pushinteger(L, u->workers);
	lua_setfield(L, -2, "workers");
	lua_pushstring(L, eha_sweep_design_names[s->design]);
	lua_setfield(L, -2, "design");
	lua_pushinteger(L, (lua_Integer)s->seed);
	lua_setfield(L, -2, "seed");
	if (s->samples) {
		lua_pushinteger(L, s->samples);
		lua_setfield(L, -2, "samples");
	}
	if (s->shard_n > 0) {
		lua_createtable(L, 2, 0);
		lua_pushinteger(L, s->shard_k);
		lua_rawseti(L, -2, 1);
		lua_pushinteger(L, s->shard_n);
		lua_rawseti(L, -2, 2);
		lua_setfield(L, -2, "shard");
	}
	lua_setiuservalue(L, idx, 1);
}

/* result.runs: { { index, values = { name = SI }, outputs = { name = number }, error = msg|nil }, ... } */
static void push_runs(lua_State *L, const eha_sweep *s)
{
	lua_createtable(L, (int)s->nruns, 0);
	for (long i = 0; i < s->nruns; i++) {
		const eha_sweep_run *r = &s->runs[i];
		lua_createtable(L, 0, 4);
		lua_pushinteger(L, r->index);
		lua_setfield(L, -2, "index");
		lua_createtable(L, 0, s->np);
		for (int j = 0; j < s->np; j++)
			lx_set_number(L, s->p[j].name, s->x[(r->index - 1) * s->np + j]);
		lua_setfield(L, -2, "values");
		lua_createtable(L, 0, r->nout);
		for (int k = 0; k < r->nout; k++)
			lx_set_number(L, r->out[k].name, r->out[k].value);
		lua_setfield(L, -2, "outputs");
		if (r->error) {
			lua_pushstring(L, r->error);
			lua_setfield(L, -2, "error");
		}
		lua_rawseti(L, -2, i + 1);
	}
}

static int sweep_index(lua_State *L)
{
	check_sweep(L, 1);
	lua_settop(L, 2);
	if (lua_getiuservalue(L, 1, 1) != LUA_TTABLE)    /* 3: the fields */
		return 0;
	lua_pushvalue(L, 2);
	if (lua_rawget(L, 3) != LUA_TNIL)
		return 1;
	lua_pop(L, 1);
	if (lua_type(L, 2) == LUA_TSTRING && strcmp(lua_tostring(L, 2), "runs") == 0) {
		push_runs(L, &check_sweep(L, 1)->s);
		lua_pushvalue(L, -1);
		lua_setfield(L, 3, "runs");                     /* made once */
		return 1;
	}
	luaL_getmetafield(L, 1, "methods");
	lua_pushvalue(L, 2);
	lua_rawget(L, -2);
	return 1;
}

/* sweep:column(name): the values of a parameter or an output (NaN where a run has none), or the indices */
static int sweep_column(lua_State *L)
{
	const eha_sweep *s = &check_sweep(L, 1)->s;
	const char *name = luaL_checkstring(L, 2);
	lua_createtable(L, (int)s->nruns, 0);
	int j = -1, o = -1;
	for (int q = 0; q < s->np && j < 0; q++)
		if (strcmp(s->p[q].name, name) == 0)
			j = q;
	if (j < 0)
		o = eha_sweep_output_index(s, name);
	if (j < 0 && o < 0 && strcmp(name, "index") != 0) {
		luaL_Buffer b;
		luaL_buffinit(L, &b);
		for (int q = 0; q < s->np; q++) {
			luaL_addstring(&b, q ? ", " : "");
			luaL_addstring(&b, s->p[q].name);
		}
		luaL_addstring(&b, "; outputs: ");
		for (int q = 0; q < s->nout; q++) {
			luaL_addstring(&b, q ? ", " : "");
			luaL_addstring(&b, s->outputs[q]);
		}
		if (s->nout == 0)
			luaL_addstring(&b, "none");
		luaL_pushresult(&b);
		return lx_error(L, "sweep:column: no column '%s' (index; parameters: %s)", name, lua_tostring(L, -1));
	}
	for (long i = 0; i < s->nruns; i++) {
		const eha_sweep_run *r = &s->runs[i];
		if (j >= 0)
			lua_pushnumber(L, s->x[(r->index - 1) * s->np + j]);
		else if (o >= 0) {
			double v = NAN;
			for (int k = 0; k < r->nout; k++)
				if (r->out[k].oid == o)
					v = r->out[k].value;
			lua_pushnumber(L, v);
		} else
			lua_pushinteger(L, r->index);
		lua_rawseti(L, -2, i + 1);
	}
	return 1;
}

static int write_file(lua_State *L, int json)
{
	const eha_sweep *s = &check_sweep(L, 1)->s;
	char path[4096];
	eha_err err;
	size_t plen;
	const char *p = luaL_checklstring(L, 2, &plen);
	lx_output_path(L, p, plen, path, sizeof path);
	if ((json ? eha_sweep_write_json(s, path, &err) : eha_sweep_write_csv(s, path, &err)) < 0) {
		lua_pushnil(L);
		lua_pushstring(L, err.msg);
		return 2;
	}
	lua_pushstring(L, path);
	return 1;
}

static int sweep_write_json(lua_State *L)
{
	return write_file(L, 1);
}

static int sweep_write_csv(lua_State *L)
{
	return write_file(L, 0);
}

static int sweep_tostring(lua_State *L)
{
	sweep_ud *u = check_sweep(L, 1);
	if (u->s.shard_n > 0)
		lua_pushfstring(L, "sweep %s: %s, %d runs of %d (shard %d/%d), %d failed", u->s.id,
		                eha_sweep_design_names[u->s.design], (int)u->s.nruns, (int)u->s.n, u->s.shard_k, u->s.shard_n,
		                (int)u->s.failed);
	else
		lua_pushfstring(L, "sweep %s: %s, %d runs, %d failed", u->s.id, eha_sweep_design_names[u->s.design],
		                (int)u->s.n, (int)u->s.failed);
	return 1;
}

/* ------------------------------------------------------------ eha.sweep */

static int l_sweep(lua_State *L)
{
	if (!lua_istable(L, 1))
		return lx_error(L, "sweep: expected a table { parameters = {...}, evaluate = function(values, index) ... end }, "
		                "got a %s", luaL_typename(L, 1));
	lua_settop(L, 1);
	lx_check_keys(L, 1, "sweep", opts_known, 0);
	eha_lua_ctx *c = lx_ctx(L);

	sweep_ud *u = lua_newuserdatauv(L, sizeof *u, 1);             /* 2: the result, empty and valid */
	memset(u, 0, sizeof *u);
	luaL_setmetatable(L, LX_SWEEP);
	eha_sweep *s = &u->s;

	if (lua_getfield(L, 1, "design") != LUA_TNIL) {               /* 3 */
		const char *d = lua_type(L, 3) == LUA_TSTRING ? lua_tostring(L, 3) : NULL;
		int di = -1;
		for (int k = 0; d && eha_sweep_design_names[k]; k++)
			if (strcmp(d, eha_sweep_design_names[k]) == 0)
				di = k;
		if (di < 0)
			return lx_error(L, "sweep: design = '%s' is not a design: \"grid\" (full factorial), \"list\" (the i-th "
			                "values together) or \"lhs\" (Latin hypercube)", luaL_tolstring(L, 3, NULL));
		s->design = (eha_sweep_design)di;
	}
	lua_pop(L, 1);
	if (lua_getfield(L, 1, "parameters") != LUA_TTABLE)
		return lx_error(L, "sweep: 'parameters' is required: a list { { name = \"pump.displacement\", values = {...} }, "
		                "... }, got a %s", luaL_typename(L, -1));
	read_parameters(L, lua_gettop(L), s);
	lua_pop(L, 1);
	s->samples = (long)opt_integer(L, 1, "samples", 0, 1, EHA_SWEEP_MAX_RUNS, "the number of points");
	s->seed = (uint64_t)opt_integer(L, 1, "seed", 1, 0, (lua_Integer)EHA_JSON_INT_LIMIT, "the seed of the lhs design");
	int workers = (int)opt_integer(L, 1, "workers", 0, 0, MAX_WORKERS, "the number of processes (0: one per core)");
	int progress = 1;
	if (lua_getfield(L, 1, "progress") != LUA_TNIL) {
		if (!lua_isboolean(L, -1))
			return lx_error(L, "sweep: progress must be true, false or nil (a bar on a terminal), got a %s",
			                luaL_typename(L, -1));
		progress = lua_toboolean(L, -1);
	}
	lua_pop(L, 1);
	if (lua_getfield(L, 1, "evaluate") != LUA_TFUNCTION)          /* 3 */
		return lx_error(L, "sweep: 'evaluate' must be a function(values, index) returning { output = number, ... }, "
		                "got a %s", luaL_typename(L, 3));
	eha_err err;
	s->max_bytes = lx_budget_left(L);
	if (eha_sweep_init(s, &err) < 0)
		return lx_error(L, "%s", err.msg);
	s->shard_k = c->opts.shard_k;
	s->shard_n = c->opts.shard_n;

	evaluator ev = { .L = L, .fn = 3, .s = s };
	lua_Debug ar;
	lua_pushvalue(L, 3);
	lua_getinfo(L, ">S", &ar);
	snprintf(ev.where, sizeof ev.where, "%s:%d: ", ar.short_src, ar.linedefined);

	/* the runs of this shard */
	long m = 0;
	for (long i = 1; i <= s->n; i++)
		m += eha_sweep_in_shard(i, s->shard_k, s->shard_n);
	long *runs = lua_newuserdatauv(L, sizeof *runs * (size_t)(m ? m : 1), 0);   /* 4 */
	for (long i = 1, k = 0; i <= s->n; i++)
		if (eha_sweep_in_shard(i, s->shard_k, s->shard_n))
			runs[k++] = i;

	int nw = workers;
	if (nw == 0) {
		long cores = sysconf(_SC_NPROCESSORS_ONLN);
		nw = cores > 0 ? (cores < MAX_WORKERS ? (int)cores : MAX_WORKERS) : 1;
	}
	if (nw > m)
		nw = (int)m;
	if (c->opts.print_fn || in_worker)
		nw = 1;                  /* the workbench, or a sweep inside a worker: here */

	bar b = { .on = progress && !c->opts.print_fn && !in_worker && depth == 0 && isatty(STDERR_FILENO),
	          .total = m, .t0 = lx_now() };
	double t0 = lx_now();
	int *guard = lua_newuserdatauv(L, sizeof *guard, 0);        /* 5 */
	*guard = 1;
	luaL_setmetatable(L, DEPTH_MT);
	lua_toclose(L, -1);
	depth++;
	bar_draw(&b, 1);
	int used = 1;
	if (nw > 1)
		used = run_workers(L, &ev, runs, m, nw, &b);
	if (nw <= 1 || used == 0) {
		used = 1;
		run_here(L, &ev, runs, m, &b);
	}
	lua_settop(L, 4);            /* closes the guard: depth-- */
	if (b.on) {
		b.done = m;
		bar_draw(&b, 1);
		bar_hide(&b);
	}
	u->wall_time = lx_now() - t0;
	u->workers = used;
	if (eha_sweep_finish(s, &err) < 0)
		return lx_error(L, "%s", err.msg);
	set_fields(L, 2);
	lua_settop(L, 2);
	return 1;
}

/* __close of the depth guard: a sweep that ends by an error leaves depth as it was */
static int depth_close(lua_State *L)
{
	int *d = luaL_checkudata(L, 1, DEPTH_MT);
	if (*d) {
		depth--;
		*d = 0;
	}
	return 0;
}

void lx_open_sweep(lua_State *L)
{
	static const luaL_Reg methods[] = {
		{ "write_csv", sweep_write_csv }, { "write_json", sweep_write_json }, { "column", sweep_column },
		{ NULL, NULL }
	};
	static const luaL_Reg meta[] = {
		{ "__index", sweep_index }, { "__gc", sweep_gc }, { "__tostring", sweep_tostring }, { NULL, NULL }
	};
	luaL_newmetatable(L, LX_SWEEP);
	luaL_setfuncs(L, meta, 0);
	luaL_newlib(L, methods);
	lua_setfield(L, -2, "methods");
	lua_pop(L, 1);
	luaL_newmetatable(L, POOL_MT);
	lua_pushcfunction(L, pool_close);
	lua_setfield(L, -2, "__close");
	lua_pushcfunction(L, pool_close);
	lua_setfield(L, -2, "__gc");
	lua_pop(L, 1);
	luaL_newmetatable(L, CAPTURE_MT);
	lua_pushcfunction(L, capture_close);
	lua_setfield(L, -2, "__close");
	lua_pushcfunction(L, capture_close);
	lua_setfield(L, -2, "__gc");
	lua_pop(L, 1);
	luaL_newmetatable(L, DEPTH_MT);
	lua_pushcfunction(L, depth_close);
	lua_setfield(L, -2, "__close");
	lua_pop(L, 1);
	lua_pushcfunction(L, l_sweep);
	lua_setfield(L, -2, "sweep");
}
