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
/* async-signal-safe: make the running script stop at its next instruction */
void eha_lua_interrupt(lua_State *L);
/* lua_pcall with a traceback handler; on error the message (with traceback,
   except for memory errors) goes to errbuf and the status is returned */
int eha_lua_pcall(lua_State *L, int nargs, int nres, char *errbuf, size_t errn);
/* load a text chunk from path and run it with argv as `arg` and `...` */
int eha_lua_dofile(lua_State *L, const char *path, int argc, char **argv, char *errbuf, size_t errn);

#endif
