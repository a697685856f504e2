/*
** l_test.c -- the C half of the test framework: TAP lines and JUnit records.
**
** lua/ehalab/test.lua decides whether a check holds; these functions only
** report, so that numbering and the JUnit file span every test file of one
** `ehalab test` run even though each file runs in a fresh Lua state.
*/
#include <string.h>

#include "lua/lx.h"

/* TAP descriptions must stay on one line and must not contain '#' (a directive) */
static void tap_text(FILE *f, const char *s)
{
	for (; s && *s; s++)
		fputc(*s == '\n' || *s == '\r' ? ' ' : *s == '#' ? '_' : *s, f);
}

static void xml_text(FILE *f, const char *s)
{
	for (; s && *s; s++) {
		unsigned char ch = (unsigned char)*s;
		switch (ch) {
		case '<': fputs("&lt;", f); break;
		case '>': fputs("&gt;", f); break;
		case '&': fputs("&amp;", f); break;
		case '"': fputs("&quot;", f); break;
		case '\'': fputs("&apos;", f); break;
		default:
			if (ch < 0x20 && ch != '\n' && ch != '\t')
				fprintf(f, "&#%u;", 0xfffd);
			else
				fputc(ch, f);
		}
	}
}

static const char *field(lua_State *L, int t, const char *k)
{
	lua_getfield(L, t, k);
	const char *s = lua_tostring(L, -1);
	lua_pop(L, 1);            /* the record table keeps the string alive */
	return s ? s : "";
}

/* core._report{ procedure=, id=, what=, ok=, measured=, limit=, detail= } */
static int t_report(lua_State *L)
{
	eha_tap *tap = lx_ctx(L)->opts.tap;
	luaL_checktype(L, 1, LUA_TTABLE);
	lua_getfield(L, 1, "ok");
	int ok = lua_toboolean(L, -1);
	lua_pop(L, 1);
	const char *proc = field(L, 1, "procedure"), *id = field(L, 1, "id"), *what = field(L, 1, "what");
	const char *measured = field(L, 1, "measured"), *limit = field(L, 1, "limit"), *detail = field(L, 1, "detail");
	if (tap == NULL) {
		/* `ehalab run`: a readable line per check */
		printf("%s  %s  %s: %s (%s)\n", ok ? "PASS" : "FAIL", id, what, measured, limit);
		return 0;
	}
	tap->count++;
	tap->file_checks++;
	if (!ok)
		tap->failed++;
	printf("%s %d - ", ok ? "ok" : "not ok", tap->count);
	tap_text(stdout, id);
	fputs(": ", stdout);
	tap_text(stdout, what);
	fputs(": ", stdout);
	tap_text(stdout, measured);
	fputs(" (", stdout);
	tap_text(stdout, limit);
	fputs(")\n", stdout);
	if (!ok) {
		printf("#   requirement %s failed in procedure '%s': measured %s, limit %s\n", id, proc, measured, limit);
		if (detail[0])
			printf("#   %s\n", detail);
	}
	fflush(stdout);
	if (tap->junit) {
		fputs("    <testcase classname=\"", tap->junit);
		xml_text(tap->junit, tap->file);
		fputs(".", tap->junit);
		xml_text(tap->junit, proc);
		fputs("\" name=\"", tap->junit);
		xml_text(tap->junit, id);
		fputs(" ", tap->junit);
		xml_text(tap->junit, what);
		fputs("\">", tap->junit);
		if (!ok) {
			fputs("<failure message=\"measured ", tap->junit);
			xml_text(tap->junit, measured);
			fputs(", limit ", tap->junit);
			xml_text(tap->junit, limit);
			fputs("\">", tap->junit);
			xml_text(tap->junit, detail);
			fputs("</failure>", tap->junit);
		}
		fputs("</testcase>\n", tap->junit);
	}
	return 0;
}

/* core._error(procedure, message): a procedure raised instead of finishing */
static int t_error(lua_State *L)
{
	eha_tap *tap = lx_ctx(L)->opts.tap;
	const char *proc = luaL_checkstring(L, 1), *msg = luaL_checkstring(L, 2);
	if (tap == NULL) {
		printf("ERROR  procedure '%s': %s\n", proc, msg);
		return 0;
	}
	tap->count++;
	tap->errors++;
	printf("not ok %d - procedure '", tap->count);
	tap_text(stdout, proc);
	fputs("' raised an error\n", stdout);
	fputs("#   ", stdout);
	for (const char *s = msg; *s; s++) {
		putchar(*s);
		if (*s == '\n')
			fputs("#   ", stdout);
	}
	putchar('\n');
	fflush(stdout);
	lx_junit_error(tap, proc, "the procedure raised an error", msg);
	return 0;
}

void lx_junit_error(eha_tap *tap, const char *name, const char *what, const char *msg)
{
	if (tap == NULL || tap->junit == NULL)
		return;
	fputs("    <testcase classname=\"", tap->junit);
	xml_text(tap->junit, tap->file);
	fputs("\" name=\"", tap->junit);
	xml_text(tap->junit, name);
	fputs("\"><error message=\"", tap->junit);
	xml_text(tap->junit, what);
	fputs("\">", tap->junit);
	xml_text(tap->junit, msg);
	fputs("</error></testcase>\n", tap->junit);
}

/* core._testing() -> true under `ehalab test` */
static int t_testing(lua_State *L)
{
	lua_pushboolean(L, lx_ctx(L)->opts.tap != NULL);
	return 1;
}

/* core._traceback(msg): the message handler for the framework's xpcall (there is no debug library in the sandbox) */
static int t_traceback(lua_State *L)
{
	const char *msg = lua_tostring(L, 1);
	luaL_traceback(L, L, msg ? msg : "(error object is not a string)", 1);
	return 1;
}

void lx_open_test(lua_State *L)
{
	static const luaL_Reg f[] = { { "_report", t_report }, { "_error", t_error }, { "_testing", t_testing },
	                              { "_traceback", t_traceback }, { NULL, NULL } };
	luaL_setfuncs(L, f, 0);
}
