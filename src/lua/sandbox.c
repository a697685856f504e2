/*
** sandbox.c -- the Lua state a script runs in, and the one entry point for
** calling Lua.
**
** Every script gets a fresh state from lua_newstate() with a counting
** allocator (a hard memory budget, as mpv's mp_lua_alloc).  Sandboxed, it has
** base, table, string, math, utf8 and coroutine, a reduced os (clock, time,
** date, difftime), and the ehalab modules; no io, no debug, no
** os.execute/io.popen/package.loadlib, no binary chunks (load and require
** take text only: "maliciously crafted bytecode can crash the interpreter").
** `require` finds Lua modules next to the script and in ehalab's library.
** --trust restores the full standard library.
**
** Limits: a count hook (as in Redis' script_lua.c) checks the deadline and
** the abort flag set by SIGINT; once tripped it keeps raising on every
** instruction so that the script's own pcall cannot swallow the stop.
**
** The hook runs only between VM instructions, and never in a __gc
** finalizer (Lua clears allowhook while one runs, also in lua_close): a
** C function that does not return -- string.find with a backtracking
** pattern, table.sort of 10^8 numbers -- or a finalizer that loops would
** outlive every limit and Ctrl-C.  Lua's API has no bound on pattern
** backtracking, and wrapping the pattern functions would not cover
** table.sort, finalizers or the next slow C function, so the class fix is a
** watchdog: one thread per process that looks at every live state each
** WD_PERIOD.  When a state busy in a call is past its deadline (or its
** abort flag has been set) by WD_GRACE of its CPU time -- enough for the
** hook, or a simulation polling lx_should_stop, to have stopped it the
** orderly way (see wd_check) -- the script is stuck where nothing can
** interrupt it, and the watchdog ends
** the process: the temporaries of outputs being written are removed
** (plot/tmpreg.h), the message names the C function last entered (the
** slow ones are wrapped to record it) and the owner's stop function (the
** CLI prints its TAP verdict; the workbench restores the terminal) ends it
** with the status of a limit stop.  A thread and not a timer signal: the
** deadline moves (the workbench re-arms it per action, and moves it on
** while a run is played back), and a periodic signal would interrupt the
** program's system calls.  It does not arm the hook itself: the count hook
** already polls the deadline every HOOK_COUNT instructions, and from
** another thread lua_sethook would race with the interpreter.  A longjmp
** out of the stuck C function is not an option: it leaves the state
** inconsistent (see tui/session.c for what the workbench does).
**
** At lua_close the finalizers get a budget of their own: at most
** CLOSE_BUDGET s, less if less of the time limit is left (at least
** CLOSE_MIN); past it, a close that makes no progress (no allocator call:
** freeing is progress, a looping finalizer is not) is stuck.  Errors in
** finalizers, which Lua turns into warnings, are reported and make the run
** fail (eha_lua_close_status).  The script's own warn() does not go
** through the warning function, so it cannot forge a finalizer's error.
*/
#include "lua/sandbox.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <lualib.h>

#include "lua/lx.h"
#include "plot/tmpreg.h"

#define HOOK_COUNT 10000
#define WD_PERIOD 0.05          /* s between the watchdog's looks */
#define WD_GRACE 2.0            /* s past a limit before C code counts as stuck */
#define CLOSE_BUDGET 2.0        /* s for the finalizers at lua_close, at most */
#define CLOSE_MIN 0.5           /* ... and at least, even when the limit is used up */

double lx_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int lx_should_stop(void *p)
{
	eha_lua_ctx *c = p;
	if (c->abort_flag && *c->abort_flag)
		return 1;
	return c->deadline > 0.0 && lx_now() > c->deadline;
}

static void limit_hook(lua_State *L, lua_Debug *ar);

/* the hook of L at every instruction and line (lua_sethook is async-safe) */
static void arm_hook(lua_State *L)
{
	if (L != NULL && lua_gethookcount(L) != 1)
		lua_sethook(L, limit_hook, LUA_MASKCOUNT | LUA_MASKLINE, 1);
}

/*
** A limit tripped: the state stays killed and both the running thread and
** the main thread raise at their next instruction.  Before, a kill noted by
** a simulation (time limit) or by the allocator took effect only at the next
** count hook, HOOK_COUNT instructions later: a script that caught the error
** with pcall and ended before that finished with exit status 0.
*/
static void kill_ctx(eha_lua_ctx *c, lua_State *L, const char *reason)
{
	if (!c->killed) {
		c->killed = 1;
		c->kill_reason = reason;
	}
	arm_hook(L);
	if (c->main != L)
		arm_hook(c->main);
}

/* the message of a killed state */
static void kill_message(const eha_lua_ctx *c, char *msg, size_t n)
{
	/* snprintf: luaL_error's format knows no %g */
	if (c->kill_reason[0] == 't')
		snprintf(msg, n, "script stopped: time limit of %g s exceeded (--time-limit)", c->opts.time_limit);
	else if (c->kill_reason[0] == 'm')
		snprintf(msg, n, "script stopped: memory limit of %zu MiB exceeded (--memory-limit)",
		         c->opts.memory_limit >> 20);
	else
		snprintf(msg, n, "script stopped: %s", c->kill_reason);
}

/*
** The allocator: counts bytes, refuses growth past the budget.  Lua answers
** a refusal with an emergency collection and asks once more; a second
** refusal of that request means a "not enough memory" error is on its way.
** That error is catchable by the script's pcall, so the state is marked
** killed here and limit_hook turns it into a stop the script cannot swallow,
** as for the time limit.
*/
static void *count_alloc(void *ud, void *ptr, size_t osize, size_t nsize)
{
	eha_lua_ctx *c = ud;
	/* one writer: a plain load and store, no locked increment */
	atomic_store_explicit(&c->alloc_calls, atomic_load_explicit(&c->alloc_calls, memory_order_relaxed) + 1,
	                      memory_order_relaxed);
	if (ptr == NULL)
		osize = 0;    /* osize is a type tag when ptr is NULL */
	if (nsize == 0) {
		free(ptr);
		c->mem_used -= osize;
		return NULL;
	}
	if (c->opts.memory_limit > 0 && nsize > osize &&
	    c->mem_used - osize + nsize > c->opts.memory_limit) {
		/* arm the hook now: a script that catches the error and ends
		   within HOOK_COUNT instructions must not get away with it */
		if (c->mem_refused)
			kill_ctx(c, c->main, "memory limit exceeded");
		c->mem_refused = 1;
		c->refused_ptr = ptr;
		c->refused_size = nsize;
		return NULL;
	}
	void *np = realloc(ptr, nsize);
	if (np != NULL) {
		/* Lua retries only some requests (not those of luaL_Buffer, nor
		   during a collection): another growth after a refusal means the
		   refused one was final and "not enough memory" is on its way */
		if (c->mem_refused && nsize > osize && !(ptr == c->refused_ptr && nsize == c->refused_size))
			kill_ctx(c, c->main, "memory limit exceeded");
		c->mem_refused = 0;
		c->mem_used = c->mem_used - osize + nsize;
		if (c->mem_used > c->mem_peak)
			c->mem_peak = c->mem_used;
	}
	return np;
}

static void limit_hook(lua_State *L, lua_Debug *ar)
{
	eha_lua_ctx *c = lx_ctx(L);
	char msg[160];
	(void)ar;
	/* back in Lua: a name left by a C function that raised is stale */
	atomic_store_explicit(&c->cfunc, NULL, memory_order_relaxed);
	if (!c->killed) {
		if (c->mem_refused)           /* a refusal not retried (see count_alloc) */
			kill_ctx(c, L, "memory limit exceeded");
		else if (c->abort_flag && *c->abort_flag)
			kill_ctx(c, L, "interrupted");
		else if (c->deadline > 0.0 && lx_now() > c->deadline)
			kill_ctx(c, L, "time limit exceeded");
		else
			return;
	}
	/* from now on every instruction raises: no pcall can carry on (also
	   when the kill came from the allocator or a simulation) */
	kill_ctx(c, L, c->kill_reason);
	kill_message(c, msg, sizeof msg);
	luaL_error(L, "%s", msg);
}

size_t lx_budget_left(lua_State *L)
{
	eha_lua_ctx *c = lx_ctx(L);
	if (c->opts.memory_limit == 0)
		return SIZE_MAX;
	return c->mem_used < c->opts.memory_limit ? c->opts.memory_limit - c->mem_used : 1;
}

void lx_budget(lua_State *L, double bytes, const char *what)
{
	eha_lua_ctx *c = lx_ctx(L);
	if (c->opts.memory_limit > 0 && !(bytes <= (double)lx_budget_left(L)))
		lx_error(L, "%s: %.0f MiB of working memory would pass --memory-limit %zu MiB (%.0f MiB in use)", what,
		         bytes / 1048576.0, c->opts.memory_limit >> 20, (double)c->mem_used / 1048576.0);
}

void lx_kill(lua_State *L, const char *reason)
{
	kill_ctx(lx_ctx(L), L, reason);
}

/* ---------------------------------------------------------------- watchdog */

static pthread_mutex_t wd_lock = PTHREAD_MUTEX_INITIALIZER;
static eha_lua_ctx *wd_list;               /* every live state's context */
static int wd_running;                     /* the thread exists (in this process) */
/* the thread ends when the last state closes (joined there, so that none
   outlives the program's states: valgrind found one alive at exit); a new
   state starts a new one.  Each thread runs while wd_gen is the generation
   it was started in, so that a thread told to end never resumes because a
   new one was started before it woke. */
static pthread_cond_t wd_wake = PTHREAD_COND_INITIALIZER;
static pthread_t wd_thread;
static unsigned wd_gen;
static eha_lua_stop_fn wd_stop_fn;         /* how the owner ends the process */

void eha_lua_on_hard_stop(eha_lua_stop_fn fn)
{
	wd_stop_fn = fn;
}

/*
** The way out when a limit cannot stop the script in order: the message,
** the temporaries removed, the owner's stop function (which must not
** return), else the message on stderr and _exit.  Runs on the watchdog
** thread while the script's thread is stuck.
*/
static void hard_stop(eha_lua_ctx *c, int interrupted)
{
	char msg[640], where[200];
	const char *fn = atomic_load(&c->cfunc);
	int closing = atomic_load(&c->closing);
	if (closing)
		snprintf(where, sizeof where, "in a __gc finalizer at the end of the script (finalizers get %g s then)",
		         CLOSE_BUDGET);
	else if (fn != NULL)
		snprintf(where, sizeof where, "inside a C function (%s), which did not return within %g s", fn, WD_GRACE);
	else
		snprintf(where, sizeof where, "inside a C function or a __gc finalizer, which did not return within %g s",
		         WD_GRACE);
	if (closing && !interrupted)
		snprintf(msg, sizeof msg, "script stopped: a __gc finalizer at the end of the script ran past its time "
		         "(%g s at most, within --time-limit %g s); finalizers cannot be interrupted, so ehalab ends here",
		         CLOSE_BUDGET, c->opts.time_limit);
	else if (interrupted)
		snprintf(msg, sizeof msg, "script stopped: interrupted %s; C code and finalizers cannot be interrupted, "
		         "so ehalab ends here", where);
	else
		snprintf(msg, sizeof msg, "script stopped: time limit of %g s exceeded (--time-limit) %s; C code and "
		         "finalizers cannot be interrupted, so ehalab ends here", c->opts.time_limit, where);
	eha_tmpreg_unlink_all();
	int status = interrupted ? 130 : 2;
	if (wd_stop_fn != NULL)
		wd_stop_fn(msg, status);
	/* write(2), not stdio: the stuck thread may hold stderr's lock */
	static const char pre[] = "ehalab: ";
	if (write(STDERR_FILENO, pre, sizeof pre - 1) < 0 || write(STDERR_FILENO, msg, strlen(msg)) < 0 ||
	    write(STDERR_FILENO, "\n", 1) < 0)
		status = 2;
	_exit(status);
}

/*
** One look at every state.  A limit trips when the deadline passes or the
** abort flag is set; the script is stuck when, since then, its thread has
** used WD_GRACE s of CPU (the hook, or a simulation polling lx_should_stop,
** would have stopped it within far less) or WD_GRACE_WALL s have passed (a
** call blocked in the kernel uses no CPU).  CPU time and not wall time
** first, so that a machine too loaded to run the script is not taken for
** a stuck one.  In lua_close freeing a large state takes time too and is
** no finalizer: while the allocator is being called the close goes on; a
** finalizer that loops calls it not at all (the collector is stopped at
** close; one that allocates meets the memory limit and raises), so a close
** past its budget that has used CLOSE_STUCK_CPU s of CPU without an
** allocator call is stuck; CLOSE_BACKSTOP bounds even that.
*/
#define WD_GRACE_WALL 10.0
#define CLOSE_STUCK_CPU 0.5
#define CLOSE_BACKSTOP 30.0

static double thread_cpu(const eha_lua_ctx *c)
{
	struct timespec ts;
	if (!c->has_cpu_clock || clock_gettime(c->cpu_clock, &ts) != 0)
		return 0.0;
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void wd_check(double now)
{
	for (eha_lua_ctx *c = wd_list; c != NULL; c = c->wd_next) {
		if (atomic_load(&c->busy) == 0) {
			c->wd_trip_wall = 0.0;
			continue;
		}
		int closing = atomic_load(&c->closing);
		double cpu = thread_cpu(c);
		unsigned long calls = atomic_load_explicit(&c->alloc_calls, memory_order_relaxed);
		if (calls != c->wd_calls) {
			c->wd_calls = calls;
			c->wd_progress_cpu = cpu;
		}
		int aborted = c->abort_flag && *c->abort_flag;
		double dl = c->deadline;
		if (!aborted && !(dl > 0.0 && now > dl)) {
			c->wd_trip_wall = 0.0;       /* not tripped, or the deadline moved on */
			continue;
		}
		if (c->wd_trip_wall == 0.0) {
			c->wd_trip_wall = now;
			c->wd_trip_cpu = cpu;
			continue;
		}
		double wall = now - c->wd_trip_wall;
		int stuck;
		if (closing)
			stuck = cpu - fmax(c->wd_trip_cpu, c->wd_progress_cpu) > CLOSE_STUCK_CPU || wall > CLOSE_BACKSTOP;
		else
			stuck = cpu - c->wd_trip_cpu > WD_GRACE || wall > WD_GRACE_WALL;
		if (stuck)
			hard_stop(c, aborted);
	}
}

static void *wd_main(void *arg)
{
	unsigned gen = (unsigned)(uintptr_t)arg;
	pthread_mutex_lock(&wd_lock);
	while (gen == wd_gen) {
		struct timespec until;
		clock_gettime(CLOCK_REALTIME, &until);
		until.tv_nsec += (long)(WD_PERIOD * 1e9);
		if (until.tv_nsec >= 1000000000L) {
			until.tv_sec++;
			until.tv_nsec -= 1000000000L;
		}
		pthread_cond_timedwait(&wd_wake, &wd_lock, &until);
		if (gen != wd_gen)
			break;
		wd_check(lx_now());
	}
	pthread_mutex_unlock(&wd_lock);
	return NULL;
}

/*
** A forked child has no watchdog thread and may inherit the lock taken:
** it starts afresh (a sweep's workers are stopped by their parent, which
** polls its limits while it waits; l_sweep.c).
*/
static void wd_atfork_child(void)
{
	pthread_mutex_init(&wd_lock, NULL);
	pthread_cond_init(&wd_wake, NULL);
	wd_running = 0;
}

/* register c, starting the thread if this process has none; with wd_lock held */
static void wd_add(eha_lua_ctx *c)
{
	static int atfork_done;
	if (!atfork_done) {
		pthread_atfork(NULL, NULL, wd_atfork_child);
		atfork_done = 1;
	}
	c->wd_next = wd_list;
	wd_list = c;
	if (!wd_running) {
		/* the watchdog must not hold signals the program handles (SIGINT) */
		sigset_t all, old;
		sigfillset(&all);
		pthread_sigmask(SIG_SETMASK, &all, &old);
		if (pthread_create(&wd_thread, NULL, wd_main, (void *)(uintptr_t)wd_gen) == 0)
			wd_running = 1;
		pthread_sigmask(SIG_SETMASK, &old, NULL);
	}
}

static void wd_remove(eha_lua_ctx *c)
{
	pthread_mutex_lock(&wd_lock);
	for (eha_lua_ctx **p = &wd_list; *p != NULL; p = &(*p)->wd_next)
		if (*p == c) {
			*p = c->wd_next;
			break;
		}
	int last = wd_list == NULL && wd_running;
	pthread_t th = wd_thread;
	if (last) {                  /* the last state: its thread ends, and is joined */
		wd_gen++;
		wd_running = 0;
		pthread_cond_broadcast(&wd_wake);
	}
	pthread_mutex_unlock(&wd_lock);
	if (last && !pthread_equal(th, pthread_self()))
		pthread_join(th, NULL);
}

/* --------------------------------------------- slow C functions, named */

/*
** The library functions whose work in C can be long (a backtracking
** pattern, a sort of millions of values, a full collection running
** finalizers) are wrapped to record their name for the watchdog's message.
** The wrapper calls the original C function directly in its own frame, so
** argument errors read exactly as before ("bad argument #1 to 'find'");
** none of these originals uses upvalues.  gmatch's matching happens in the
** iterator it returns, which is wrapped in turn (it does use its upvalues,
** so it is called, not entered).
*/
static const char *const slow_names[] = {
	"string.find", "string.match", "string.gmatch", "string.gsub", "table.sort", "collectgarbage",
	"the iterator of string.gmatch"
};
enum { SLOW_GMATCH = 2, SLOW_GMATCH_ITER = 6 };

static int named_iter(lua_State *L)
{
	eha_lua_ctx *c = lx_ctx(L);
	const char *prev = atomic_exchange(&c->cfunc, slow_names[SLOW_GMATCH_ITER]);
	lua_settop(L, 0);
	lua_pushvalue(L, lua_upvalueindex(1));
	lua_call(L, 0, LUA_MULTRET);
	atomic_store(&c->cfunc, prev);
	return lua_gettop(L);
}

static int named_c(lua_State *L)
{
	eha_lua_ctx *c = lx_ctx(L);
	lua_CFunction f = lua_tocfunction(L, lua_upvalueindex(1));
	int k = (int)lua_tointeger(L, lua_upvalueindex(2));
	const char *prev = atomic_exchange(&c->cfunc, slow_names[k]);
	int n = f(L);
	atomic_store(&c->cfunc, prev);
	if (k == SLOW_GMATCH && n == 1) {
		lua_pushcclosure(L, named_iter, 1);
		return 1;
	}
	return n;
}

static void wrap_slow(lua_State *L)
{
	static const struct { const char *lib, *name; } fns[] = {
		{ "string", "find" }, { "string", "match" }, { "string", "gmatch" }, { "string", "gsub" },
		{ "table", "sort" }, { NULL, "collectgarbage" },
	};
	for (int k = 0; k < (int)(sizeof fns / sizeof fns[0]); k++) {
		if (fns[k].lib)
			lua_getglobal(L, fns[k].lib);
		else
			lua_pushglobaltable(L);
		if (!lua_istable(L, -1)) {
			lua_pop(L, 1);
			continue;
		}
		lua_getfield(L, -1, fns[k].name);              /* lib f */
		if (lua_tocfunction(L, -1) == NULL) {
			lua_pop(L, 2);
			continue;
		}
		lua_pushinteger(L, k);                         /* lib f k */
		lua_pushcclosure(L, named_c, 2);               /* lib wrapper */
		lua_setfield(L, -2, fns[k].name);
		lua_pop(L, 1);
	}
}

/* ------------------------------------------------------ warnings, __gc */

/* a finalizer's error, from Lua's warning "error in __gc (...)": reported, counted */
static void gc_error(eha_lua_ctx *c, const char *text)
{
	c->gc_errors++;
	if (c->gc_errors == 1)
		snprintf(c->gc_error, sizeof c->gc_error, "%s", text);
	char line[600];
	snprintf(line, sizeof line, "%s: the run fails (a finalizer's error cannot reach the script)", text);
	if (c->opts.print_fn)
		c->opts.print_fn(c->opts.ui_user, line);
	else {
		fflush(stdout);
		fprintf(stderr, "ehalab: %s\n", line);
	}
}

/*
** lua_WarnFunction: Lua warns, in pieces, of errors in __gc finalizers
** (and of nothing else, since warn() below does not go through it).
** Without one, lua_newstate's default is no function: the error vanished.
*/
static void on_warn(void *ud, const char *msg, int tocont)
{
	eha_lua_ctx *c = ud;
	size_t n = strlen(msg);
	if (c->warn_len + n >= sizeof c->warn_buf)
		n = sizeof c->warn_buf - 1 - c->warn_len;
	memcpy(c->warn_buf + c->warn_len, msg, n);
	c->warn_len += n;
	c->warn_buf[c->warn_len] = '\0';
	if (tocont)
		return;
	c->warn_len = 0;
	if (c->warn_buf[0] == '@')          /* a control message ("@on") */
		return;
	gc_error(c, c->warn_buf);
}

/* warn(msg1, ...): the script's own warnings, on stderr (or the console) */
static int safe_warn(lua_State *L)
{
	eha_lua_ctx *c = lx_ctx(L);
	int n = lua_gettop(L);
	luaL_checkstring(L, 1);
	for (int i = 2; i <= n; i++)
		luaL_checkstring(L, i);
	lua_concat(L, n);
	const char *s = lua_tostring(L, -1);
	if (n == 1 && s[0] == '@')          /* "@on", "@off": warnings are always on here */
		return 0;
	luaL_where(L, 1);
	lua_pushliteral(L, "warning: ");
	lua_pushvalue(L, -3);
	lua_concat(L, 3);
	if (c->opts.print_fn)
		c->opts.print_fn(c->opts.ui_user, lua_tostring(L, -1));
	else {
		fflush(stdout);
		fprintf(stderr, "ehalab: %s\n", lua_tostring(L, -1));
	}
	return 0;
}

/* print() in the workbench: the console shows the text */
static int ui_print(lua_State *L)
{
	eha_lua_ctx *c = lx_ctx(L);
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
	c->opts.print_fn(c->opts.ui_user, lua_tostring(L, -1));
	return 0;
}

/* print() in test mode: every line becomes a TAP comment */
static int tap_print(lua_State *L)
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
	size_t len;
	const char *s = lua_tolstring(L, -1, &len);
	lx_tap_comment(stdout, "# ", s, len);   /* l_test.c: each line a comment, control characters escaped */
	return 0;
}

/* load(chunk [, name [, mode [, env]]]) forced to text mode */
static int safe_load(lua_State *L)
{
	int n = lua_gettop(L);
	if (n >= 3) {
		lua_pushliteral(L, "t");
		lua_replace(L, 3);
	} else {
		lua_settop(L, 2);
		lua_pushliteral(L, "t");
	}
	lua_getfield(L, LUA_REGISTRYINDEX, "ehalab.rawload");   /* the original, see open_sandbox */
	lua_insert(L, 1);
	lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
	return lua_gettop(L);
}

/*
** Load the text chunk in the file at path, as luaL_loadfilex(L, path, "t")
** does (a first line starting with '#' and a UTF-8 BOM skipped), but only
** from a regular file: opening a FIFO for reading blocks in the kernel
** until a writer comes, and /dev/zero never ends -- both before any limit
** could act.  The file is opened non-blocking, checked with fstat, and read
** through a luaL_Buffer, so its size counts against --memory-limit.
** Returns a Lua status with the chunk or a message on the stack;
** LUA_ERRFILE with "cannot read ..." when it cannot be used.
*/
static int read_chunk_p(lua_State *L)
{
	int fd = (int)lua_tointeger(L, 1);
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	for (;;) {
		char *p = luaL_prepbuffer(&b);
		ssize_t n = read(fd, p, LUAL_BUFFERSIZE);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0)
			return luaL_error(L, "%s", strerror(errno));
		if (n == 0)
			break;
		luaL_addsize(&b, (size_t)n);
	}
	luaL_pushresult(&b);
	return 1;
}

int eha_lua_loadfile(lua_State *L, const char *path)
{
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	struct stat st;
	if (fd < 0) {
		lua_pushfstring(L, "cannot read '%s': %s", path, strerror(errno));
		return LUA_ERRFILE;
	}
	if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
		close(fd);
		lua_pushfstring(L, "cannot read '%s': not a regular file (a script or module is a plain text file)", path);
		return LUA_ERRFILE;
	}
	/* regular files never block; reading blocking again is plain */
	fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
	lua_pushcfunction(L, read_chunk_p);
	lua_pushinteger(L, fd);
	int status = lua_pcall(L, 1, 1, 0);
	close(fd);
	if (status != LUA_OK) {
		if (status != LUA_ERRMEM) {
			const char *m = lua_tostring(L, -1);
			lua_pushfstring(L, "cannot read '%s': %s", path, m ? m : "read error");
			lua_remove(L, -2);
			status = LUA_ERRFILE;
		}
		return status;
	}
	size_t len;
	const char *s = lua_tolstring(L, -1, &len);
	if (len >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0) {
		s += 3;
		len -= 3;
	}
	if (len > 0 && s[0] == '#') {      /* a #! line: skipped, its newline kept for the line numbers */
		while (len > 0 && s[0] != '\n') {
			s++;
			len--;
		}
	}
	lua_pushfstring(L, "@%s", path);
	int binary = len > 0 && s[0] == LUA_SIGNATURE[0];
	status = luaL_loadbufferx(L, s, len, lua_tostring(L, -1), "t");
	lua_remove(L, -2);                          /* chunk-or-message */
	lua_remove(L, -2);
	if (status == LUA_ERRSYNTAX && binary) {
		/* Lua's "attempt to load a binary chunk" names no file */
		lua_pushfstring(L, "%s: %s: scripts and modules are loaded as text only (bytecode can crash the "
		                "interpreter)", path, lua_tostring(L, -1));
		lua_remove(L, -2);
	}
	return status;
}

/* a module name becomes a relative path; only [A-Za-z0-9_] and dots */
static int module_path(const char *name, char *out, size_t n)
{
	size_t k = 0;
	if (!name[0])
		return -1;
	for (const char *p = name; *p; p++) {
		char ch = *p;
		if (ch == '.')
			ch = '/';
		else if (!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_'))
			return -1;
		if (k + 1 >= n)
			return -1;
		out[k++] = ch;
	}
	out[k] = '\0';
	return 0;
}

/*
** The searcher that replaces Lua's: <dir>/<name>.lua and <dir>/<name>/init.lua
** in the script's folder and ehalab's library, text chunks only.
*/
static int text_searcher(lua_State *L)
{
	eha_lua_ctx *c = lx_ctx(L);
	const char *name = luaL_checkstring(L, 1);
	char rel[256], path[4096];
	const char *dirs[2] = { c->opts.script_dir, c->opts.lib_dir };
	static const char *const pats[2] = { "%s/%s.lua", "%s/%s/init.lua" };
	if (module_path(name, rel, sizeof rel) < 0) {
		lua_pushfstring(L, "\n\tmodule name '%s' may only contain letters, digits, '_' and '.'", name);
		return 1;
	}
	luaL_Buffer tried;
	luaL_buffinit(L, &tried);
	for (int d = 0; d < 2; d++) {
		if (dirs[d] == NULL)
			continue;
		for (int k = 0; k < 2; k++) {
			snprintf(path, sizeof path, pats[k], dirs[d], rel);
			if (access(path, F_OK) != 0) {
				lua_pushfstring(L, "\n\tno file '%s'", path);
				luaL_addvalue(&tried);
				continue;
			}
			if (eha_lua_loadfile(L, path) != LUA_OK)
				return luaL_error(L, "error loading module '%s' from '%s':\n\t%s", name, path, lua_tostring(L, -1));
			lua_pushstring(L, path);
			return 2;
		}
	}
	luaL_pushresult(&tried);
	return 1;
}

static void set_searchers(lua_State *L)
{
	lua_getglobal(L, "package");
	lua_getfield(L, -1, "searchers");            /* package searchers */
	lua_rawgeti(L, -1, 1);                       /* package searchers preload */
	lua_newtable(L);                             /* ... preload new */
	lua_insert(L, -2);
	lua_rawseti(L, -2, 1);
	lua_pushcfunction(L, text_searcher);
	lua_rawseti(L, -2, 2);                       /* package searchers new */
	lua_setfield(L, -3, "searchers");
	lua_pop(L, 2);
}

/*
** __index of _G, os and package in the sandbox: a name the sandbox removed
** raises "os.execute is not available in the sandbox" instead of the puzzling
** "attempt to call a nil value (field 'execute')"; other absent names are nil
** as usual.  Upvalue 1: name -> message.
*/
static int denied_index(lua_State *L)
{
	lua_settop(L, 2);
	if (lua_rawget(L, lua_upvalueindex(1)) == LUA_TSTRING)
		return luaL_error(L, "%s", lua_tostring(L, -1));
	lua_pushnil(L);
	return 1;
}

/* the table at idx (a library, or _G when prefix is "") explains its removed names */
static void explain_denied(lua_State *L, int idx, const char *prefix, const char *const *names)
{
	idx = lua_absindex(L, idx);
	lua_newtable(L);                                            /* messages */
	for (const char *const *d = names; *d; d++) {
		lua_pushfstring(L, "%s%s%s is not available in ehalab's sandbox (ehalab --trust lifts it)",
		                prefix, prefix[0] ? "." : "", *d);
		lua_setfield(L, -2, *d);
	}
	lua_createtable(L, 0, 1);                                   /* messages meta */
	lua_insert(L, -2);                                          /* meta messages */
	lua_pushcclosure(L, denied_index, 1);
	lua_setfield(L, -2, "__index");
	lua_setmetatable(L, idx);
}

static void open_sandbox(lua_State *L)
{
	static const luaL_Reg libs[] = {
		{ LUA_GNAME, luaopen_base }, { LUA_LOADLIBNAME, luaopen_package },
		{ LUA_COLIBNAME, luaopen_coroutine }, { LUA_TABLIBNAME, luaopen_table },
		{ LUA_STRLIBNAME, luaopen_string }, { LUA_MATHLIBNAME, luaopen_math },
		{ LUA_UTF8LIBNAME, luaopen_utf8 }, { LUA_OSLIBNAME, luaopen_os }, { NULL, NULL }
	};
	for (const luaL_Reg *l = libs; l->func; l++) {
		luaL_requiref(L, l->name, l->func, 1);
		lua_pop(L, 1);
	}
	/* base: no file access, text-only load */
	static const char *const base_deny[] = { "dofile", "loadfile", NULL };
	for (const char *const *d = base_deny; *d; d++) {
		lua_pushnil(L);
		lua_setglobal(L, *d);
	}
	lua_getglobal(L, "load");
	lua_setfield(L, LUA_REGISTRYINDEX, "ehalab.rawload");
	lua_pushcfunction(L, safe_load);
	lua_setglobal(L, "load");
	/* os: only the clock and the calendar */
	lua_getglobal(L, "os");
	static const char *const os_deny[] = { "execute", "exit", "getenv", "remove", "rename", "setlocale", "tmpname", NULL };
	for (const char *const *d = os_deny; *d; d++) {
		lua_pushnil(L);
		lua_setfield(L, -2, *d);
	}
	lua_pop(L, 1);
	/* package: no C libraries */
	lua_getglobal(L, "package");
	lua_pushnil(L);
	lua_setfield(L, -2, "loadlib");
	lua_pushliteral(L, "");
	lua_setfield(L, -2, "cpath");
	lua_pushnil(L);
	lua_setfield(L, -2, "searchpath");
	static const char *const pkg_deny[] = { "loadlib", "searchpath", NULL };
	explain_denied(L, -1, "package", pkg_deny);
	lua_pop(L, 1);
	lua_getglobal(L, "os");
	explain_denied(L, -1, "os", os_deny);
	lua_pop(L, 1);
	static const char *const g_deny[] = { "io", "debug", "dofile", "loadfile", NULL };
	lua_pushglobaltable(L);
	explain_denied(L, -1, "", g_deny);
	lua_pop(L, 1);
	set_searchers(L);
}

static void open_trusted(lua_State *L, const eha_lua_opts *o)
{
	luaL_openlibs(L);
	lua_getglobal(L, "package");
	lua_pushfstring(L, "%s/?.lua;%s/?/init.lua;%s/?.lua;%s/?/init.lua;",
	                o->script_dir ? o->script_dir : ".", o->script_dir ? o->script_dir : ".",
	                o->lib_dir, o->lib_dir);
	lua_getfield(L, -2, "path");
	lua_concat(L, 2);
	lua_setfield(L, -2, "path");
	lua_pop(L, 1);
}

lua_State *eha_lua_new(const eha_lua_opts *o, volatile sig_atomic_t *abort_flag, char *errbuf, size_t errn)
{
	eha_lua_ctx *c = calloc(1, sizeof *c);
	if (c == NULL) {
		snprintf(errbuf, errn, "out of memory");
		return NULL;
	}
	c->opts = *o;
	c->abort_flag = abort_flag;
	c->kill_reason = "";
	lua_State *L = lua_newstate(count_alloc, c);
	if (L == NULL) {
		free(c);
		snprintf(errbuf, errn, "cannot create a Lua state (memory limit too small?)");
		return NULL;
	}
	*(eha_lua_ctx **)lua_getextraspace(L) = c;
	c->main = L;
	c->has_cpu_clock = pthread_getcpuclockid(pthread_self(), &c->cpu_clock) == 0;
	if (o->trust)
		open_trusted(L, o);
	else
		open_sandbox(L);
	/* ehalab's C core is preloaded; `require "ehalab"` is lua/ehalab/init.lua */
	luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
	lua_pushcfunction(L, luaopen_ehalab_core);
	lua_setfield(L, -2, "ehalab.core");
	lua_pop(L, 1);
	if (o->tap) {
		lua_pushcfunction(L, tap_print);
		lua_setglobal(L, "print");
	} else if (o->print_fn) {
		lua_pushcfunction(L, ui_print);
		lua_setglobal(L, "print");
	}
	wrap_slow(L);
	lua_pushcfunction(L, safe_warn);
	lua_setglobal(L, "warn");
	lua_setwarnf(L, on_warn, c);
	if (o->time_limit > 0.0)
		c->deadline = lx_now() + o->time_limit;
	lua_sethook(L, limit_hook, LUA_MASKCOUNT, HOOK_COUNT);
	pthread_mutex_lock(&wd_lock);
	wd_add(c);
	pthread_mutex_unlock(&wd_lock);
	return L;
}

int eha_lua_close_status(lua_State *L, char *errbuf, size_t errn)
{
	if (errn > 0)
		errbuf[0] = '\0';
	if (L == NULL)
		return 0;
	eha_lua_ctx *c = lx_ctx(L);
	/* the finalizers' budget (see the top); the watchdog ends a loop in one */
	if (c->opts.time_limit > 0.0) {
		double now = lx_now(), left = c->deadline - now;
		double budget = left < CLOSE_MIN ? CLOSE_MIN : left > CLOSE_BUDGET ? CLOSE_BUDGET : left;
		c->deadline = now + budget;
	}
	atomic_store(&c->closing, 1);
	atomic_fetch_add(&c->busy, 1);
	lua_close(L);
	wd_remove(c);
	int n = c->gc_errors;
	if (n > 0 && errn > 0)
		snprintf(errbuf, errn, "%s", c->gc_error);
	free(c);
	return n;
}

void eha_lua_collect(lua_State *L)
{
	eha_lua_ctx *c = lx_ctx(L);
	if (c->opts.time_limit > 0.0)
		c->deadline = lx_now() + CLOSE_BUDGET;
	atomic_fetch_add(&c->busy, 1);
	lua_gc(L, LUA_GCCOLLECT);
	atomic_fetch_sub(&c->busy, 1);
}

void eha_lua_close(lua_State *L)
{
	char msg[8];
	eha_lua_close_status(L, msg, sizeof msg);
}

void eha_lua_interrupt(lua_State *L)
{
	/* called from a signal handler: only set a hook, as lua.c's laction */
	lua_sethook(L, limit_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKLINE | LUA_MASKCOUNT, 1);
}

/*
** Message handler: the error with a traceback (not for LUA_ERRMEM).  An
** error value that is not a string carries no position (error() adds one
** to strings only): its text -- __tostring when it has one, else its type
** -- gets the place where it was raised, the first level that is a line of
** Lua (level 1 is error() itself, a C function).
*/
int lx_msghandler(lua_State *L)
{
	const char *msg = lua_tostring(L, 1);
	if (msg == NULL) {
		if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
			msg = lua_tostring(L, -1);
		else
			msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
		lua_Debug ar;
		for (int level = 1; lua_getstack(L, level, &ar); level++) {
			lua_getinfo(L, "Sl", &ar);
			if (ar.currentline > 0) {
				msg = lua_pushfstring(L, "%s:%d: %s", ar.short_src, ar.currentline, msg);
				break;
			}
		}
	}
	luaL_traceback(L, L, msg, 1);
	return 1;
}

int eha_lua_pcall(lua_State *L, int nargs, int nres, char *errbuf, size_t errn)
{
	int base = lua_gettop(L) - nargs;
	eha_lua_ctx *c = lx_ctx(L);
	lua_pushcfunction(L, lx_msghandler);
	lua_insert(L, base);
	atomic_fetch_add(&c->busy, 1);            /* the watchdog looks at busy states only */
	int status = lua_pcall(L, nargs, nres, base);
	atomic_fetch_sub(&c->busy, 1);
	lua_remove(L, base);
	if (c->mem_refused)                   /* the last refusal was final (see count_alloc) */
		kill_ctx(c, L, "memory limit exceeded");
	if (status == LUA_OK && c->killed) {
		/* a stop the script swallowed (pcall) and then ended: still a stop */
		lua_settop(L, base - 1);
		kill_message(c, errbuf, errn);
		return LUA_ERRRUN;
	}
	if (status != LUA_OK) {
		const char *msg = lua_tostring(L, -1);
		if (c->killed && (msg == NULL || strstr(msg, "script stopped") == NULL)) {
			/* e.g. luaL_Buffer's "not enough memory": say which limit */
			kill_message(c, errbuf, errn);
			if (msg != NULL && status != LUA_ERRMEM)
				snprintf(errbuf + strlen(errbuf), errn - strlen(errbuf), "\n%s", msg);
		} else if (status == LUA_ERRMEM)
			snprintf(errbuf, errn, "script stopped: memory limit of %zu MiB exceeded (--memory-limit)",
			         c->opts.memory_limit >> 20);
		else
			snprintf(errbuf, errn, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "(no message)");
		lua_pop(L, 1);
	}
	return status;
}

int eha_lua_dofile(lua_State *L, const char *path, int argc, char **argv, char *errbuf, size_t errn)
{
	int status = eha_lua_loadfile(L, path);
	if (status != LUA_OK) {
		if (status == LUA_ERRMEM)
			snprintf(errbuf, errn, "script stopped: memory limit exceeded while loading '%s'", path);
		else
			snprintf(errbuf, errn, "%s", lua_tostring(L, -1));
		lua_pop(L, 1);
		return status;
	}
	/* arg table as lua.c: arg[0] the script, arg[1..] its arguments; also passed as ...
	   (as many as the command line holds: the stack grows for them, as lua.c's does) */
	if (!lua_checkstack(L, argc + 8)) {
		snprintf(errbuf, errn, "too many script arguments (%d)", argc);
		lua_pop(L, 1);
		return LUA_ERRRUN;
	}
	lua_createtable(L, argc, 1);
	lua_pushstring(L, path);
	lua_rawseti(L, -2, 0);
	for (int i = 0; i < argc; i++) {
		lua_pushstring(L, argv[i]);
		lua_rawseti(L, -2, i + 1);
	}
	lua_setglobal(L, "arg");
	for (int i = 0; i < argc; i++)
		lua_pushstring(L, argv[i]);
	return eha_lua_pcall(L, argc, 0, errbuf, errn);
}
