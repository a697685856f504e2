/*
** l_output.c -- eha.write_text(path, text): a report file, written like every
** other output: below the output folder, to a temporary name, then renamed.
*/
#include <string.h>

#include "lua/lx.h"
#include "plot/outfile.h"

static int l_write_text(lua_State *L)
{
	size_t len;
	const char *p = luaL_checkstring(L, 1);
	const char *text = luaL_checklstring(L, 2, &len);
	char path[4096];
	eha_outfile o;
	eha_err err;
	lx_output_path(L, p, path, sizeof path);
	if (eha_outfile_open(&o, path, &err) < 0)
		goto fail;
	if (fwrite(text, 1, len, o.fp) != len) {
		eha_outfile_abort(&o);
		eha_err_set(&err, "cannot write '%s'", path);
		goto fail;
	}
	if (eha_outfile_commit(&o, &err) < 0) {
		eha_outfile_abort(&o);
		goto fail;
	}
	lua_pushstring(L, path);
	return 1;
fail:
	lua_pushnil(L);
	lua_pushstring(L, err.msg);
	return 2;
}

void lx_open_output(lua_State *L)
{
	lua_pushcfunction(L, l_write_text);
	lua_setfield(L, -2, "write_text");
}
