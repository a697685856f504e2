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
*/
#include "lua/sandbox.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lualib.h>

#include "lua/lx.h"

#define HOOK_COUNT 10000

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

void lx_kill(lua_State *L, const char *reason)
{
	kill_ctx(lx_ctx(L), L, reason);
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
	const char *s = lua_tostring(L, -1);
	fputs("# ", stdout);
	for (; *s; s++) {
		putchar(*s);
		if (*s == '\n' && s[1])
			fputs("# ", stdout);
	}
	putchar('\n');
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
			FILE *f = fopen(path, "r");
			if (f == NULL) {
				lua_pushfstring(L, "\n\tno file '%s'", path);
				luaL_addvalue(&tried);
				continue;
			}
			fclose(f);
			if (luaL_loadfilex(L, path, "t") != LUA_OK)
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
	if (o->time_limit > 0.0)
		c->deadline = lx_now() + o->time_limit;
	lua_sethook(L, limit_hook, LUA_MASKCOUNT, HOOK_COUNT);
	return L;
}

void eha_lua_close(lua_State *L)
{
	if (L == NULL)
		return;
	eha_lua_ctx *c = lx_ctx(L);
	lua_close(L);
	free(c);
}

void eha_lua_interrupt(lua_State *L)
{
	/* called from a signal handler: only set a hook, as lua.c's laction */
	lua_sethook(L, limit_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKLINE | LUA_MASKCOUNT, 1);
}

/* message handler: the error with a traceback (not for LUA_ERRMEM) */
static int msghandler(lua_State *L)
{
	const char *msg = lua_tostring(L, 1);
	if (msg == NULL) {
		if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
			return 1;
		msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
	}
	luaL_traceback(L, L, msg, 1);
	return 1;
}

int eha_lua_pcall(lua_State *L, int nargs, int nres, char *errbuf, size_t errn)
{
	int base = lua_gettop(L) - nargs;
	lua_pushcfunction(L, msghandler);
	lua_insert(L, base);
	int status = lua_pcall(L, nargs, nres, base);
	lua_remove(L, base);
	eha_lua_ctx *c = lx_ctx(L);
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
	int status = luaL_loadfilex(L, path, "t");
	if (status != LUA_OK) {
		if (status == LUA_ERRMEM)
			snprintf(errbuf, errn, "script stopped: memory limit exceeded while loading '%s'", path);
		else if (status == LUA_ERRFILE)
			snprintf(errbuf, errn, "cannot read '%s': %s", path, strerror(errno));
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
