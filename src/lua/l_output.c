/*
** l_output.c -- eha.write_text(path, text): a report file, written like every
** other output: below the output folder, to a temporary name, then renamed.
** eha.write_json(path, value) and eha.json_encode(value): Lua values as JSON
** (the text from plot/json.c, through jansson), with eha.json_null and
** eha.json_array(t).
*/
#include <ctype.h>
#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lua/lx.h"
#include "plot/gnuplot.h"
#include "plot/json.h"
#include "plot/outfile.h"

static int l_write_text(lua_State *L)
{
	size_t len, plen;
	const char *p = luaL_checklstring(L, 1, &plen);
	const char *text = luaL_checklstring(L, 2, &len);
	char path[4096];
	eha_outfile o;
	eha_err err;
	lx_output_path(L, p, plen, path, sizeof path);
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


/* ------------------------------------------------------------------ JSON */

/*
** eha.write_json(path, value) and eha.json_encode(value): a Lua value as
** JSON (plot/json.h writes the text).  Tables with the keys 1..n only
** (n >= 1) are arrays, every other table an object; eha.json_array(t) makes
** a table an array even when empty; eha.json_null is JSON's null.  Anything
** JSON cannot hold is refused with the key path where it was found
** ("results.load_spectrum.eha.a.input_W"), in Lua's own syntax.
**
** The jansson tree lives outside Lua's allocator, and the conversion raises
** on a bad value; so the root hangs from a userdata whose __gc frees it (the
** tree is never lost by an error), and every container is attached to its
** parent before it is filled.
*/
#define JSON_BOX "ehalab.json_box"
#define JSON_ARRAY_MT "ehalab.json_array"
#define JSON_MAX_DEPTH 64

/* eha.json_null: the address of this byte, as a light userdata */
static const char json_null_marker = 0;

typedef struct json_box {
	json_t *root;       /* the tree being built, or NULL */
	char *text;         /* json_encode's text while it is pushed, or NULL */
	const char *fn;     /* "write_json" or "json_encode", for messages */
	int depth;          /* tables open on the current path */
	size_t len;         /* strlen(path) */
	char path[400];     /* the key path to the value being converted */
} json_box;

static void json_box_clear(json_box *b)
{
	if (b->root != NULL)
		json_decref(b->root);
	free(b->text);
	b->root = NULL;
	b->text = NULL;
}

static int json_box_gc(lua_State *L)
{
	json_box_clear(luaL_checkudata(L, 1, JSON_BOX));
	return 0;
}

static json_box *json_box_new(lua_State *L, const char *fn)
{
	json_box *b = lua_newuserdatauv(L, sizeof *b, 0);
	memset(b, 0, sizeof *b);
	b->fn = fn;
	luaL_setmetatable(L, JSON_BOX);
	return b;
}

/* the path so far, for a message ("the value" at the top) */
static const char *json_where(const json_box *b)
{
	return b->len > 0 ? b->path : "the value";
}

/*
** Append one step to the path: ".name" for an identifier, "[3]" for an
** integer, ["a b"] for any other string (quotes, backslashes and
** non-printing bytes escaped, long keys cut).  A path that no longer fits
** ends in "..." (the message still says what was wrong).  Returns the old
** length, for json_path_pop.
*/
static size_t json_path_push(json_box *b, lua_State *L, int key)
{
	char seg[160];
	size_t old = b->len, n = 0;

	if (lua_type(L, key) == LUA_TNUMBER) {
		snprintf(seg, sizeof seg, "[%lld]", (long long)lua_tointeger(L, key));
	} else {
		size_t klen, i;
		const char *k = lua_tolstring(L, key, &klen);   /* a string: lua_next is not disturbed */
		int ident = klen > 0 && (isalpha((unsigned char)k[0]) || k[0] == '_');
		for (i = 0; ident && i < klen; i++)
			ident = isalnum((unsigned char)k[i]) || k[i] == '_';
		if (ident && klen < 80) {
			snprintf(seg, sizeof seg, "%s%s", old > 0 ? "." : "", k);
		} else {
			seg[n++] = '[';
			seg[n++] = '"';
			for (i = 0; i < klen && n < 100; i++) {
				unsigned char c = (unsigned char)k[i];
				if (c == '"' || c == '\\')
					n += (size_t)snprintf(seg + n, sizeof seg - n, "\\%c", c);
				else if (c < 0x20 || c >= 0x7f)
					n += (size_t)snprintf(seg + n, sizeof seg - n, "\\%u", c);
				else
					seg[n++] = (char)c;
			}
			snprintf(seg + n, sizeof seg - n, "%s\"]", i < klen ? "..." : "");
		}
	}
	n = strlen(seg);
	if (old + n + 4 < sizeof b->path) {
		memcpy(b->path + old, seg, n + 1);
		b->len = old + n;
	} else if (old + 4 <= sizeof b->path && (old < 3 || strcmp(b->path + old - 3, "...") != 0)) {
		memcpy(b->path + old, "...", 4);
		b->len = old + 3;
	}
	return old;
}

static void json_path_pop(json_box *b, size_t old)
{
	b->len = old;
	b->path[old] = '\0';
}

/* a key as a message shows it: "name", 3, 1.5, true, a table */
static void json_key_repr(lua_State *L, int key, char *buf, size_t n)
{
	switch (lua_type(L, key)) {
	case LUA_TSTRING:
		snprintf(buf, n, "\"%.60s\"", lua_tostring(L, key));
		break;
	case LUA_TNUMBER:
		if (lua_isinteger(L, key))
			snprintf(buf, n, "%lld", (long long)lua_tointeger(L, key));
		else
			snprintf(buf, n, "%.17g", lua_tonumber(L, key));
		break;
	case LUA_TBOOLEAN:
		snprintf(buf, n, "%s", lua_toboolean(L, key) ? "true" : "false");
		break;
	default:
		snprintf(buf, n, "a %s", luaL_typename(L, key));
	}
}

/* hang v (a new reference, stolen) from parent under key (an object), at
** the end (an array), or make it the root */
static void json_attach(lua_State *L, json_box *b, json_t *parent, const char *key, size_t klen, json_t *v)
{
	int r = 0;
	if (v == NULL)
		luaL_error(L, "%s: out of memory", b->fn);
	if (parent == NULL)
		b->root = v;
	else if (json_is_object(parent))
		r = json_object_setn_new_nocheck(parent, key, klen, v);   /* key checked by the caller */
	else
		r = json_array_append_new(parent, v);
	if (r != 0)
		luaL_error(L, "%s: out of memory", b->fn);
}

static void json_convert(lua_State *L, json_box *b, int vis, int idx, json_t *parent, const char *key, size_t klen);

/*
** A table: an array when marked by eha.json_array, or when its keys are
** exactly 1..n (n >= 1); an object otherwise.  vis maps each table open on
** the current path to the path length where it was entered, to name the
** first place of a cycle.
*/
static void json_table(lua_State *L, json_box *b, int vis, int idx, json_t *parent, const char *key, size_t klen)
{
	lua_Integer count = 0, maxk = 0;
	int allint = 1, marked = 0;

	luaL_checkstack(L, 10, "nesting too deep");
	if (b->depth >= JSON_MAX_DEPTH)
		lx_error(L, "%s: %s: tables nested deeper than %d levels", b->fn, json_where(b), JSON_MAX_DEPTH);
	lua_pushvalue(L, idx);
	if (lua_rawget(L, vis) != LUA_TNIL) {
		size_t at = (size_t)lua_tointeger(L, -1);
		char first[sizeof b->path];
		memcpy(first, b->path, at);
		first[at] = '\0';
		lx_error(L, "%s: %s is the table %s again (a cycle cannot be written as JSON)",
			b->fn, json_where(b), at > 0 ? first : "of the value itself");
	}
	lua_pop(L, 1);
	lua_pushvalue(L, idx);
	lua_pushinteger(L, (lua_Integer)b->len);
	lua_rawset(L, vis);

	if (lua_getmetatable(L, idx)) {
		luaL_getmetatable(L, JSON_ARRAY_MT);
		marked = lua_rawequal(L, -1, -2);
		lua_pop(L, 2);
	}
	lua_pushnil(L);
	while (lua_next(L, idx) != 0) {
		lua_Integer k;
		if (lua_isinteger(L, -2) && (k = lua_tointeger(L, -2)) >= 1) {
			if (k > maxk)
				maxk = k;
		} else {
			allint = 0;
		}
		count++;
		lua_pop(L, 1);
	}
	if (marked && !(allint && maxk == count)) {
		/* name the first key that is not one of 1..count */
		char kr[80] = "";
		lua_pushnil(L);
		while (lua_next(L, idx) != 0) {
			lua_pop(L, 1);
			if (!lua_isinteger(L, -1) || lua_tointeger(L, -1) < 1 || lua_tointeger(L, -1) > count) {
				json_key_repr(L, -1, kr, sizeof kr);
				lua_pop(L, 1);
				break;
			}
		}
		lx_error(L, "%s: %s is marked by eha.json_array but has the key %s (an array has the keys 1..n only)",
			b->fn, json_where(b), kr);
	}

	b->depth++;
	if (marked || (allint && count >= 1 && maxk == count)) {
		json_t *a = json_array();
		json_attach(L, b, parent, key, klen, a);
		for (lua_Integer i = 1; i <= count; i++) {
			lua_pushinteger(L, i);
			size_t old = json_path_push(b, L, -1);
			lua_pop(L, 1);
			lua_rawgeti(L, idx, i);
			json_convert(L, b, vis, -1, a, NULL, 0);
			lua_pop(L, 1);
			json_path_pop(b, old);
		}
	} else {
		json_t *o = json_object();
		json_attach(L, b, parent, key, klen, o);
		lua_pushnil(L);
		while (lua_next(L, idx) != 0) {
			char num[32], kr[80];
			const char *k = NULL;   /* lx_error does not return */
			size_t kl = 0;
			if (lua_isinteger(L, -2)) {
				kl = (size_t)snprintf(num, sizeof num, "%lld", (long long)lua_tointeger(L, -2));
				k = num;
			} else if (lua_type(L, -2) == LUA_TSTRING) {
				k = lua_tolstring(L, -2, &kl);
			} else {
				json_key_repr(L, -2, kr, sizeof kr);
				lx_error(L, "%s: %s has the key %s (JSON object keys are strings; integer keys are "
					"written as strings)", b->fn, json_where(b), kr);
			}
			size_t old = json_path_push(b, L, -2);
			if (!eha_json_utf8_ok(k, kl))
				lx_error(L, "%s: %s: the key is not valid UTF-8 (JSON text is UTF-8)", b->fn, json_where(b));
			if (json_object_getn(o, k, kl) != NULL)
				lx_error(L, "%s: %s: the integer key %.*s and the string key \"%.*s\" are the same JSON key",
					b->fn, json_where(b), (int)kl, k, (int)kl, k);
			json_convert(L, b, vis, -1, o, k, kl);
			json_path_pop(b, old);
			lua_pop(L, 1);
		}
	}
	b->depth--;

	lua_pushvalue(L, idx);
	lua_pushnil(L);
	lua_rawset(L, vis);
}

/* the value at idx, hung from parent (see json_attach); raises on what JSON cannot hold */
static void json_convert(lua_State *L, json_box *b, int vis, int idx, json_t *parent, const char *key, size_t klen)
{
	idx = lua_absindex(L, idx);
	switch (lua_type(L, idx)) {
	case LUA_TNIL:
		json_attach(L, b, parent, key, klen, json_null());
		return;
	case LUA_TBOOLEAN:
		json_attach(L, b, parent, key, klen, json_boolean(lua_toboolean(L, idx)));
		return;
	case LUA_TNUMBER:
		/* a Lua integer is exact as a JSON integer, even beyond 2^53 */
		json_attach(L, b, parent, key, klen, lua_isinteger(L, idx)
			? json_integer((json_int_t)lua_tointeger(L, idx))
			: eha_json_number(lua_tonumber(L, idx)));
		return;
	case LUA_TSTRING: {
		size_t len;
		const char *s = lua_tolstring(L, idx, &len);
		if (!eha_json_utf8_ok(s, len))
			lx_error(L, "%s: %s is a string that is not valid UTF-8 (JSON text is UTF-8)",
				b->fn, json_where(b));
		json_attach(L, b, parent, key, klen, json_stringn_nocheck(s, len));
		return;
	}
	case LUA_TTABLE:
		json_table(L, b, vis, idx, parent, key, klen);
		return;
	case LUA_TLIGHTUSERDATA:
		if (lua_touserdata(L, idx) == (void *)&json_null_marker) {
			json_attach(L, b, parent, key, klen, json_null());
			return;
		}
		break;
	default:
		break;
	}
	/* a function, a thread or a userdata: say which (a Result, an Actuator...) */
	const char *name = NULL;
	if (luaL_getmetafield(L, idx, "__name") != LUA_TNIL) {
		name = lua_tostring(L, -1);   /* kept alive by the metatable */
		lua_pop(L, 1);
	}
	lx_error(L, "%s: %s is a %s%s%s%s, which JSON cannot hold (numbers, strings, booleans, tables "
		"and eha.json_null only)", b->fn, json_where(b), luaL_typename(L, idx),
		name ? " (" : "", name ? name : "", name ? ")" : "");
}

/* convert the value at idx into a new box, left on the stack top; returns the box */
static json_box *json_build(lua_State *L, int idx, const char *fn)
{
	idx = lua_absindex(L, idx);
	json_box *b = json_box_new(L, fn);
	lua_newtable(L);                    /* box vis */
	json_convert(L, b, lua_gettop(L), idx, NULL, NULL, 0);
	lua_pop(L, 1);                      /* box */
	return b;
}

/* eha.write_json(path, value) -> path, or nil, message */
static int l_write_json(lua_State *L)
{
	size_t plen;
	const char *p = luaL_checklstring(L, 1, &plen);
	char path[4096];
	eha_err err;
	luaL_checkany(L, 2);
	json_box *b = json_build(L, 2, "write_json");
	lx_output_path(L, p, plen, path, sizeof path);
	int r = eha_json_write(path, b->root, &err);
	json_box_clear(b);
	if (r != 0) {
		lua_pushnil(L);
		lua_pushstring(L, err.msg);
		return 2;
	}
	lua_pushstring(L, path);
	return 1;
}

/* eha.json_encode(value) -> the JSON text (no final newline) */
static int l_json_encode(lua_State *L)
{
	eha_err err;
	luaL_checkany(L, 1);
	json_box *b = json_build(L, 1, "json_encode");
	b->text = eha_json_dumps(b->root, &err);
	if (b->text == NULL)
		return lx_error(L, "json_encode: %s", err.msg);
	lua_pushstring(L, b->text);
	json_box_clear(b);
	return 1;
}

/* eha.json_array([t]) -> t (or a new table), marked to be written as an array even when empty */
static int l_json_array(lua_State *L)
{
	if (lua_isnoneornil(L, 1)) {
		lua_settop(L, 0);
		lua_newtable(L);
	}
	luaL_checktype(L, 1, LUA_TTABLE);
	lua_settop(L, 1);
	if (lua_getmetatable(L, 1)) {
		luaL_getmetatable(L, JSON_ARRAY_MT);
		if (!lua_rawequal(L, -1, -2))
			return luaL_argerror(L, 1, "the table already has a metatable");
		lua_settop(L, 1);
		return 1;
	}
	luaL_setmetatable(L, JSON_ARRAY_MT);
	return 1;
}

/* ------------------------------------------------------------ eha.plot */

#define PLOT_PANELS 6
#define PLOT_SERIES 12
#define PLOT_POINTS 1000000
#define PLOT_XTICS 1000

/* series.x or series.y as doubles at *at (a number list of n entries); the count */
static int plot_list(lua_State *L, int series, const char *field, int p, int k, double *at, int max)
{
	lua_getfield(L, series, field);
	if (!lua_istable(L, -1))
		return lx_error(L, "plot: panel %d, series %d: '%s' must be a list of numbers", p, k, field);
	int n = (int)luaL_len(L, -1);
	if (n > max)
		return lx_error(L, "plot: panel %d, series %d: %d points, at most %d", p, k, n, max);
	for (int i = 1; i <= n; i++) {
		lua_rawgeti(L, -1, i);
		if (lua_type(L, -1) != LUA_TNUMBER)
			return lx_error(L, "plot: panel %d, series %d: %s[%d] is not a number", p, k, field, i);
		at[i - 1] = lua_tonumber(L, -1);
		lua_pop(L, 1);
	}
	lua_pop(L, 1);
	return n;
}

/* the length of t.field when it is a table, else 0 */
static size_t plot_len(lua_State *L, int t, const char *field)
{
	size_t n = lua_getfield(L, t, field) == LUA_TTABLE ? (size_t)luaL_len(L, -1) : 0;
	lua_pop(L, 1);
	return n;
}

/*
** The named x tics of panel p (at index pt) into at[0..max): 'categories'
** (names at 1..n) or 'xtics' (names at 1..n, or { position, name } pairs).
** The names are the table's own strings, kept alive by the option table.
** Returns the count (0: none).
*/
static int plot_xtics(lua_State *L, int pt, int p, eha_plot_xtic *at, int max)
{
	int has_c = lua_getfield(L, pt, "categories") != LUA_TNIL;
	int has_x = lua_getfield(L, pt, "xtics") != LUA_TNIL;
	if (has_c && has_x)
		return lx_error(L, "plot: panel %d: give 'categories' or 'xtics', not both", p);
	const char *field = has_c ? "categories" : "xtics";
	if (has_c)
		lua_pop(L, 1);                      /* xtics (nil): categories on top */
	else
		lua_remove(L, -2);                  /* categories (nil): xtics on top */
	if (!has_c && !has_x) {
		lua_pop(L, 1);
		return 0;
	}
	if (!lua_istable(L, -1))
		return lx_error(L, "plot: panel %d: '%s' must be a list of names {\"motor\", \"pump\", ...}%s, not a %s",
		                p, field, has_x ? " or of { position, name }" : "", luaL_typename(L, -1));
	int n = (int)luaL_len(L, -1);
	if (n < 1 || n > max)
		return lx_error(L, "plot: panel %d: '%s' has %d entries (1 to %d)", p, field, n, max);
	for (int i = 1; i <= n; i++) {
		int t = lua_rawgeti(L, -1, i);
		if (t == LUA_TSTRING) {
			at[i - 1] = (eha_plot_xtic){ (double)i, lx_checkcstring(L, -1, "plot: a category name", NULL) };
		} else if (t == LUA_TTABLE && has_x) {
			lua_rawgeti(L, -1, 1);
			lua_rawgeti(L, -2, 2);
			if (lua_type(L, -2) != LUA_TNUMBER || lua_type(L, -1) != LUA_TSTRING)
				return lx_error(L, "plot: panel %d: xtics[%d] must be { position (a number), name (a string) }",
				                p, i);
			at[i - 1] = (eha_plot_xtic){ lua_tonumber(L, -2), lx_checkcstring(L, -1, "plot: a tic name", NULL) };
			lua_pop(L, 2);
			if (!isfinite(at[i - 1].at))
				return lx_error(L, "plot: panel %d: xtics[%d] is at %g (a position must be finite)",
				                p, i, at[i - 1].at);
		} else {
			return lx_error(L, "plot: panel %d: %s[%d] is a %s: a %s is a name (a string%s)", p, field, i,
			                luaL_typename(L, -1), has_c ? "category" : "tic",
			                has_c ? ", e.g. \"2024\"" : ", or { position, name }");
		}
		lua_pop(L, 1);
	}
	lua_pop(L, 1);
	return n;
}

/*
** The text on the stack top (a string, a number or nil) as a C string that
** stays valid while the anchor table lives: a number's string is made here
** and would be collected once popped, so it is kept in the anchor.
*/
static const char *plot_text(lua_State *L, int anchor, const char *what)
{
	if (lua_type(L, -1) == LUA_TSTRING)        /* a string: kept alive by the option table */
		return lx_checkcstring(L, -1, what, NULL);   /* a NUL would cut the text: refused */
	if (lua_type(L, -1) != LUA_TNUMBER)
		return NULL;
	lua_pushvalue(L, -1);
	const char *s = lua_tostring(L, -1);
	lua_rawseti(L, anchor, (lua_Integer)luaL_len(L, anchor) + 1);
	return s;
}

/* series.style (and the older points = true) as EHA_PLOT_* */
static int plot_style(lua_State *L, int se, int p, int k)
{
	static const char *const names[] = { "lines", "points", "bars", NULL };
	int style = EHA_PLOT_LINES;
	lua_getfield(L, se, "points");
	int points = lua_toboolean(L, -1);
	if (lua_getfield(L, se, "style") != LUA_TNIL) {
		const char *s = lua_tostring(L, -1);
		int i = 0;
		while (s != NULL && lua_type(L, -1) == LUA_TSTRING && names[i] && strcmp(names[i], s) != 0)
			i++;
		if (s == NULL || lua_type(L, -1) != LUA_TSTRING || names[i] == NULL)
			return lx_error(L, "plot: panel %d, series %d: style '%s' (accepted: lines, points, bars)",
			                p, k, lua_type(L, -1) == LUA_TSTRING ? s : luaL_typename(L, -1));
		style = i;   /* the order of names is EHA_PLOT_LINES, _POINTS, _BARS */
		if (points && style != EHA_PLOT_POINTS)
			return lx_error(L, "plot: panel %d, series %d: points = true and style = '%s' disagree "
			                "(points = true is style = \"points\")", p, k, s);
	} else if (points) {
		style = EHA_PLOT_POINTS;
	}
	lua_pop(L, 2);
	return style;
}

/*
** eha.plot{ title =, xlabel =, logx = true, output = "bode.png", width =, height =,
**           panels = { { ylabel = "gain [dB]", categories = {...} or xtics = {...}, stacked = true,
**                        series = { { label =, x = {...}, y = {...}, style = "lines" | "points" | "bars" },
**                                   ... } }, ... } }
** -> the output path (true for a window), or nil, message.  Curves that are
** not a result's channels: a Bode, a bound, a sweep; bars of named items
** (loss shares, sensitivity indices), where x may be left out: the
** categories' positions.  A description that cannot be right raises; what
** gnuplot or the data refuse returns nil, message.
*/
static int l_plot(lua_State *L)
{
	eha_lua_ctx *c = lx_ctx(L);
	luaL_checktype(L, 1, LUA_TTABLE);
	static const char *const known[] = { "panels", "title", "xlabel", "logx", "output", "width", "height", NULL };
	static const char *const panel_keys[] = { "ylabel", "series", "categories", "xtics", "stacked", NULL };
	static const char *const series_keys[] = { "label", "x", "y", "style", "points", NULL };
	char what[64];
	lx_check_keys(L, 1, "plot", known, 0);
	lua_getfield(L, 1, "logx");
	int logx = lua_toboolean(L, -1);
	lua_pop(L, 1);
	lua_getfield(L, 1, "panels");
	if (!lua_istable(L, -1))
		return lx_error(L, "plot: 'panels' = { { ylabel = ..., series = { { label =, x = {...}, y = {...} } } }, ... }");
	int panels_t = lua_gettop(L), np = (int)luaL_len(L, panels_t);
	if (np < 1 || np > PLOT_PANELS)
		return lx_error(L, "plot: 'panels' lists 1 to %d panels, got %d", PLOT_PANELS, np);
	/* count the points and tics first: two userdata hold them all, collected even if gnuplot fails */
	size_t total = 0, ntics = 0;
	int ns[PLOT_PANELS];
	for (int p = 1; p <= np; p++) {
		lua_rawgeti(L, panels_t, p);
		if (!lua_istable(L, -1) || lua_getfield(L, -1, "series") != LUA_TTABLE)
			return lx_error(L, "plot: panel %d needs 'series' = { { label =, x = {...}, y = {...} }, ... }", p);
		snprintf(what, sizeof what, "plot: panel %d", p);
		lx_check_keys(L, -2, what, panel_keys, 0);
		ns[p - 1] = (int)luaL_len(L, -1);
		if (ns[p - 1] < 1 || ns[p - 1] > PLOT_SERIES)
			return lx_error(L, "plot: panel %d lists 1 to %d series, got %d", p, PLOT_SERIES, ns[p - 1]);
		size_t ptics = plot_len(L, -2, "categories") + plot_len(L, -2, "xtics");
		ntics += ptics;
		for (int k = 1; k <= ns[p - 1]; k++) {
			lua_rawgeti(L, -1, k);
			if (!lua_istable(L, -1))
				return lx_error(L, "plot: panel %d, series %d must be a table { label =, x =, y = }", p, k);
			snprintf(what, sizeof what, "plot: panel %d, series %d", p, k);
			lx_check_keys(L, -1, what, series_keys, 0);
			/* room for the longer of x and y, so that a mismatch is reported as one */
			size_t nx = plot_len(L, -1, "x"), ny = plot_len(L, -1, "y");
			if (lua_getfield(L, -1, "x") == LUA_TNIL)
				nx = ptics;     /* x left out: the categories' positions */
			lua_pop(L, 1);
			total += nx > ny ? nx : ny;
			lua_pop(L, 1);
		}
		lua_pop(L, 2);
	}
	if (total > PLOT_POINTS)
		return lx_error(L, "plot: %zu points in all, at most %d", total, PLOT_POINTS);
	double *data = lua_newuserdatauv(L, sizeof(double) * 2 * (total + 1), 0);
	eha_plot_xtic *tics = lua_newuserdatauv(L, sizeof *tics * (ntics + 1), 0);
	lua_newtable(L);
	int anchor = lua_gettop(L);
	eha_plot_series series[PLOT_PANELS][PLOT_SERIES];
	eha_plot_panel panels[PLOT_PANELS];
	size_t used = 0, tics_used = 0;
	for (int p = 1; p <= np; p++) {
		lua_rawgeti(L, panels_t, p);
		int pt = lua_gettop(L);
		eha_plot_xtic *pxt = tics + tics_used;
		int nxt = plot_xtics(L, pt, p, pxt, PLOT_XTICS);
		tics_used += (size_t)nxt;
		lua_getfield(L, pt, "stacked");
		int stacked = lua_toboolean(L, -1), bars = 0;
		lua_pop(L, 1);
		lua_getfield(L, pt, "series");
		int st = lua_gettop(L);
		for (int k = 1; k <= ns[p - 1]; k++) {
			lua_rawgeti(L, st, k);
			int se = lua_gettop(L);
			int style = plot_style(L, se, p, k);
			double *x = data + used, *y;
			int nx, ny;
			size_t room = 2 * (total + 1) - used;
			if (style == EHA_PLOT_BARS && logx)
				return lx_error(L, "plot: panel %d, series %d: style 'bars' on a logarithmic x axis "
				                "(logx = true): bars need a linear axis", p, k);
			bars |= style == EHA_PLOT_BARS;
			if (lua_getfield(L, se, "x") == LUA_TNIL && nxt > 0) {
				/* one value per category, at the categories' positions */
				lua_pop(L, 1);
				nx = nxt;
				if (2 * (size_t)nx > room)
					return lx_error(L, "plot: panel %d, series %d: out of room for %d points", p, k, nx);
				y = x + nx;
				ny = plot_list(L, se, "y", p, k, y, (int)(room - (size_t)nx));
				if (ny != nxt)
					return lx_error(L, "plot: panel %d, series %d: y has %d values, the panel has %d %s "
					                "(x left out: one y per category)", p, k, ny, nxt,
					                plot_len(L, pt, "categories") ? "categories" : "xtics");
				for (int i = 0; i < nx; i++)
					x[i] = pxt[i].at;
			} else {
				int isnil = lua_isnil(L, -1);
				lua_pop(L, 1);
				if (isnil)
					return lx_error(L, "plot: panel %d, series %d: 'x' must be a list of numbers (it may "
					                "be left out only when the panel has 'categories' or 'xtics')", p, k);
				nx = plot_list(L, se, "x", p, k, x, (int)room);
				y = x + nx;
				ny = plot_list(L, se, "y", p, k, y, (int)(room - (size_t)nx));
			}
			if (nx != ny)
				return lx_error(L, "plot: panel %d, series %d: x has %d points, y %d", p, k, nx, ny);
			used += 2 * (size_t)nx;
			lua_getfield(L, se, "label");
			const char *label = plot_text(L, anchor, "plot: a series' label");
			lua_pop(L, 2);
			series[p - 1][k - 1] = (eha_plot_series){ label, x, y, nx, style };
		}
		if (stacked && !bars)
			return lx_error(L, "plot: panel %d: stacked = true, but no series has style = \"bars\"", p);
		lua_getfield(L, pt, "ylabel");
		panels[p - 1] = (eha_plot_panel){ .ylabel = plot_text(L, anchor, "plot: 'ylabel'"), .nseries = ns[p - 1],
		                                  .series = series[p - 1], .nxtics = nxt, .xtics = pxt,
		                                  .stacked = stacked };
		lua_pop(L, 3);
	}
	lua_getfield(L, 1, "title");
	const char *title = lx_optcstring(L, -1, NULL, "plot: 'title'");
	lua_getfield(L, 1, "xlabel");
	const char *xlabel = lx_optcstring(L, -1, NULL, "plot: 'xlabel'");
	lua_getfield(L, 1, "output");
	size_t olen = 0;
	const char *output = lua_tolstring(L, -1, &olen);
	lua_getfield(L, 1, "width");
	int width = (int)luaL_optinteger(L, -1, 0);
	lua_getfield(L, 1, "height");
	int height = (int)luaL_optinteger(L, -1, 0);
	if (width < 0 || width > 10000 || height < 0 || height > 10000)
		return lx_error(L, "plot: width and height must be 0 .. 10000 pixels");
	char path[4096];
	if (output)
		output = lx_output_path(L, output, olen, path, sizeof path);
	eha_plot plot = { title, xlabel, np, panels, output, width, height, logx };
	eha_err err;
	/* gnuplot is killed at the script's own deadline (or interrupt) too */
	eha_plot_limits lim = { 0.0, lx_should_stop, c };
	if (eha_plot_run_limited(&plot, c->opts.plot_dump ? stdout : NULL, &lim, &err) < 0) {
		lua_pushnil(L);
		lua_pushstring(L, err.msg);
		return 2;
	}
	if (output)
		lua_pushstring(L, output);
	else
		lua_pushboolean(L, 1);
	return 1;
}

/*
** eha.format_number(x) -> the fewest digits that read back as x ("0.1",
** "1e300", "-2.5e-7"; an integer as it is; "nan", "inf", "-inf"): a
** number in a CSV or a report that loses nothing.  The shortening is
** json.c's, so JSON and CSV files write a number the same way.
*/
static int l_format_number(lua_State *L)
{
	char buf[64];
	luaL_checknumber(L, 1);
	if (lua_isinteger(L, 1)) {
		lua_pushfstring(L, "%I", (LUAI_UACINT)lua_tointeger(L, 1));
		return 1;
	}
	double x = lua_tonumber(L, 1);
	if (isnan(x)) {
		lua_pushliteral(L, "nan");
		return 1;
	}
	if (isinf(x)) {
		lua_pushstring(L, x > 0 ? "inf" : "-inf");
		return 1;
	}
	/* "%.17g" in the C locale reads back exactly; the shortening keeps that */
	locale_t cloc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
	if (cloc == (locale_t)0)
		return lx_error(L, "format_number: cannot select the C locale");
	locale_t old = uselocale(cloc);
	snprintf(buf, sizeof buf, "%.17g", x);
	eha_json_shorten_reals(buf);
	uselocale(old);
	freelocale(cloc);
	lua_pushstring(L, buf);
	return 1;
}

void lx_open_output(lua_State *L)
{
	lua_pushcfunction(L, l_write_text);
	lua_setfield(L, -2, "write_text");
	lua_pushcfunction(L, l_plot);
	lua_setfield(L, -2, "plot");
	lua_pushcfunction(L, l_format_number);
	lua_setfield(L, -2, "format_number");
	luaL_newmetatable(L, JSON_BOX);
	lua_pushcfunction(L, json_box_gc);
	lua_setfield(L, -2, "__gc");
	lua_pushliteral(L, "ehalab.json_box");
	lua_setfield(L, -2, "__metatable");
	lua_pop(L, 1);
	/* the array marker: getmetatable(t) shows its name, and it cannot be
	   swapped for another metatable by accident */
	luaL_newmetatable(L, JSON_ARRAY_MT);
	lua_pushliteral(L, "eha.json_array");
	lua_setfield(L, -2, "__metatable");
	lua_pop(L, 1);
	lua_pushcfunction(L, l_write_json);
	lua_setfield(L, -2, "write_json");
	lua_pushcfunction(L, l_json_encode);
	lua_setfield(L, -2, "json_encode");
	lua_pushcfunction(L, l_json_array);
	lua_setfield(L, -2, "json_array");
	lua_pushlightuserdata(L, (void *)&json_null_marker);
	lua_setfield(L, -2, "json_null");
}
