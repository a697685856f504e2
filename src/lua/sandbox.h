/*
** sandbox.h -- creating the Lua state a script runs in and calling into it
** (see sandbox.c).  This is what main.c and the workbench use.
*/
#ifndef EHA_SANDBOX_H
#define EHA_SANDBOX_H

#include <signal.h>
#include <stddef.h>

#include <lua.h>

#include "lua/lx.h"

/* a fresh state with the sandbox (or the full library with o->trust), the
   limits and the ehalab modules; NULL with a message in errbuf */
lua_State *eha_lua_new(const eha_lua_opts *o, volatile sig_atomic_t *abort_flag, char *errbuf, size_t errn);
void eha_lua_close(lua_State *L);
/* the same, and the number of errors raised in __gc finalizers during the
   state's life (each a failed run), the first one's message in errbuf */
int eha_lua_close_status(lua_State *L, char *errbuf, size_t errn);
/*
** How the owner ends the process when a limit cannot stop the script in an
** orderly way (stuck in C code or a finalizer: sandbox.c's watchdog).
** Called on the watchdog's thread, after the temporaries of outputs have
** been removed, with the message and the exit status (2, or 130 for an
** interrupt); it must not return (_exit).  NULL: the message on stderr.
*/
typedef void (*eha_lua_stop_fn)(const char *msg, int status);
/* a full collection outside any call (the workbench, after a stop): the
   finalizers it runs are watched, with the budget of those at close */
void eha_lua_collect(lua_State *L);
void eha_lua_on_hard_stop(eha_lua_stop_fn fn);
/* async-signal-safe: make the running script stop at its next instruction */
void eha_lua_interrupt(lua_State *L);
/* lua_pcall with a traceback handler; on error the message (with traceback,
   except for memory errors) goes to errbuf and the status is returned */
int eha_lua_pcall(lua_State *L, int nargs, int nres, char *errbuf, size_t errn);
/* luaL_loadfilex(L, path, "t") for regular files only (a FIFO would block,
   /dev/zero never end); the chunk or a message pushed, a Lua status
   (LUA_ERRFILE: "cannot read 'path': why") */
int eha_lua_loadfile(lua_State *L, const char *path);
/* load a text chunk from path and run it with argv as `arg` and `...` */
int eha_lua_dofile(lua_State *L, const char *path, int argc, char **argv, char *errbuf, size_t errn);

#endif
