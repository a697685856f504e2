/*
** l_test.c -- the C half of the test framework: TAP lines and JUnit records.
**
** lua/ehalab/test.lua decides whether a check holds; these functions only
** report, so that numbering and the JUnit file span every test file of one
** `ehalab test` run even though each file runs in a fresh Lua state.
**
** The verdicts are what CI reads, so no text of a script may forge one: a
** check's text, an id, a procedure's or a file's name with a newline would
** otherwise start a line of its own ("ok 7", "Bail out!").  Every text is
** written through tap_text (one line) or tap_comment (each line a comment),
** and through xml_text into JUnit (valid UTF-8 XML whatever the bytes).
*/
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "lua/lx.h"
#include "plot/outfile.h"

/* the errno of the first failed write to stdout, for lx_stdout_finish */
static int stdout_errno;

static void tap_flush(void)
{
	if (fflush(stdout) != 0 && stdout_errno == 0)
		stdout_errno = errno ? errno : EIO;
}

/* a control character as an escape ("\n", "\x1b"), so that it shows */
static void tap_escape(FILE *f, unsigned char c)
{
	switch (c) {
	case '\n': fputs("\\n", f); break;
	case '\r': fputs("\\r", f); break;
	case '\t': fputs("\\t", f); break;
	default: fprintf(f, "\\x%02x", c);
	}
}

/*
** A TAP description: on its one line; '#' would start a directive (SKIP,
** TODO) and is written "\#" as TAP says, '\' as "\\" so that escapes read
** back; control characters escaped.
*/
static void tap_text(FILE *f, const char *s, size_t len)
{
	for (size_t i = 0; s && i < len; i++) {
		unsigned char c = (unsigned char)s[i];
		if (c == '#' || c == '\\') {
			fputc('\\', f);
			fputc(c, f);
		} else if (c < 0x20 || c == 0x7f) {
			tap_escape(f, c);
		} else {
			fputc(c, f);
		}
	}
}

/* a text on one line for a person (`ehalab run`): control characters escaped only */
static void line_text(FILE *f, const char *s, size_t len)
{
	for (size_t i = 0; s && i < len; i++) {
		unsigned char c = (unsigned char)s[i];
		if (c < 0x20 || c == 0x7f)
			tap_escape(f, c);
		else
			fputc(c, f);
	}
}

void lx_tap_comment(FILE *f, const char *prefix, const char *s, size_t len)
{
	fputs(prefix, f);
	for (size_t i = 0; s && i < len; i++) {
		unsigned char c = (unsigned char)s[i];
		if (c == '\n') {
			if (i + 1 == len)
				break;		/* a final newline ends the last line */
			fputc('\n', f);
			fputs(prefix, f);	/* every line a comment */
		} else if ((c < 0x20 && c != '\t') || c == 0x7f) {
			tap_escape(f, c);
		} else {
			fputc(c, f);
		}
	}
	fputc('\n', f);
}

/* the length of the UTF-8 sequence at s (n bytes left), 0 if it is not valid */
static size_t utf8_len(const unsigned char *s, size_t n)
{
	unsigned char c = s[0];
	size_t k, need;
	unsigned long cp;

	if (c < 0x80)
		return 1;
	if (c >= 0xc2 && c <= 0xdf)
		need = 2, cp = c & 0x1f;
	else if (c >= 0xe0 && c <= 0xef)
		need = 3, cp = c & 0x0f;
	else if (c >= 0xf0 && c <= 0xf4)
		need = 4, cp = c & 0x07;
	else
		return 0;	/* a continuation byte, C0/C1 (overlong) or F5..FF */
	if (n < need)
		return 0;
	for (k = 1; k < need; k++) {
		if ((s[k] & 0xc0) != 0x80)
			return 0;
		cp = (cp << 6) | (s[k] & 0x3f);
	}
	/* overlong, surrogates, beyond U+10FFFF, and U+FFFE/U+FFFF (not XML characters) */
	if ((need == 3 && cp < 0x800) || (need == 4 && cp < 0x10000) || (cp >= 0xd800 && cp <= 0xdfff) ||
	    cp > 0x10ffff || cp == 0xfffe || cp == 0xffff)
		return 0;
	return need;
}

/*
** Text for JUnit: markup escaped; what XML 1.0 cannot hold (bytes that are
** not UTF-8, control characters other than tab, newline and CR) becomes
** U+FFFD.  In an attribute (attr) tab, newline and CR are written as
** character references, which attribute normalisation keeps.
*/
static void xml_text_n(FILE *f, const char *str, size_t len, int attr)
{
	const unsigned char *s = (const unsigned char *)str;
	size_t i = 0;

	while (s && i < len) {
		unsigned char ch = s[i];
		size_t k = utf8_len(s + i, len - i);
		if (k == 0) {
			fputs("\xef\xbf\xbd", f);	/* U+FFFD */
			i++;
			continue;
		}
		if (k > 1) {
			fwrite(s + i, 1, k, f);
			i += k;
			continue;
		}
		switch (ch) {
		case '<': fputs("&lt;", f); break;
		case '>': fputs("&gt;", f); break;
		case '&': fputs("&amp;", f); break;
		case '"': fputs("&quot;", f); break;
		case '\'': fputs("&apos;", f); break;
		case '\n': case '\t': case '\r':
			if (attr)
				fprintf(f, "&#%u;", ch);
			else
				fputc(ch, f);
			break;
		default:
			if (ch < 0x20 || ch == 0x7f)
				fputs("\xef\xbf\xbd", f);
			else
				fputc(ch, f);
		}
		i++;
	}
}

static void xml_attr(FILE *f, const char *s)
{
	xml_text_n(f, s, s ? strlen(s) : 0, 1);
}

/* a field of the record as text and its length (a Lua string may hold NUL) */
static const char *field(lua_State *L, int t, const char *k, size_t *len)
{
	lua_getfield(L, t, k);
	const char *s = lua_tolstring(L, -1, len);
	lua_pop(L, 1);            /* the record table keeps the string alive */
	if (s == NULL) {
		*len = 0;
		return "";
	}
	return s;
}

/* seconds since the last testcase (or the file's start), for JUnit's time */
static double case_time(eha_tap *tap)
{
	double now = lx_now(), t = tap->last > 0.0 ? now - tap->last : 0.0;
	tap->last = now;
	return t > 0.0 ? t : 0.0;
}

/* core._report{ procedure=, id=, what=, ok=, measured=, limit=, detail= } */
static int t_report(lua_State *L)
{
	eha_tap *tap = lx_ctx(L)->opts.tap;
	size_t lp, li, lw, lm, ll, ld;
	luaL_checktype(L, 1, LUA_TTABLE);
	lua_getfield(L, 1, "ok");
	int ok = lua_toboolean(L, -1);
	lua_pop(L, 1);
	const char *proc = field(L, 1, "procedure", &lp), *id = field(L, 1, "id", &li), *what = field(L, 1, "what", &lw);
	const char *measured = field(L, 1, "measured", &lm), *limit = field(L, 1, "limit", &ll);
	const char *detail = field(L, 1, "detail", &ld);
	if (tap == NULL) {
		/* `ehalab run`: a readable line per check, on one line too */
		fputs(ok ? "PASS  " : "FAIL  ", stdout);
		line_text(stdout, id, li);
		fputs("  ", stdout);
		line_text(stdout, what, lw);
		fputs(": ", stdout);
		line_text(stdout, measured, lm);
		fputs(" (", stdout);
		line_text(stdout, limit, ll);
		fputs(")\n", stdout);
		return 0;
	}
	tap->count++;
	tap->file_checks++;
	if (!ok)
		tap->failed++;
	printf("%s %d - ", ok ? "ok" : "not ok", tap->count);
	tap_text(stdout, id, li);
	fputs(": ", stdout);
	tap_text(stdout, what, lw);
	fputs(": ", stdout);
	tap_text(stdout, measured, lm);
	fputs(" (", stdout);
	tap_text(stdout, limit, ll);
	fputs(")\n", stdout);
	if (!ok) {
		luaL_Buffer b;
		luaL_buffinit(L, &b);
		luaL_addstring(&b, "requirement ");
		luaL_addlstring(&b, id, li);
		luaL_addstring(&b, " failed in procedure '");
		luaL_addlstring(&b, proc, lp);
		luaL_addstring(&b, "': measured ");
		luaL_addlstring(&b, measured, lm);
		luaL_addstring(&b, ", limit ");
		luaL_addlstring(&b, limit, ll);
		luaL_pushresult(&b);
		size_t n;
		const char *s = lua_tolstring(L, -1, &n);
		lx_tap_comment(stdout, "#   ", s, n);
		lua_pop(L, 1);
		if (ld > 0)
			lx_tap_comment(stdout, "#   ", detail, ld);
	}
	tap_flush();
	if (tap->junit) {
		FILE *j = tap->junit;
		fputs("    <testcase classname=\"", j);
		xml_attr(j, tap->file);
		fputs(".", j);
		xml_text_n(j, proc, lp, 1);
		fputs("\" name=\"", j);
		xml_text_n(j, id, li, 1);
		fputs(" ", j);
		xml_text_n(j, what, lw, 1);
		fprintf(j, "\" time=\"%.6f\">", case_time(tap));
		if (!ok) {
			fputs("<failure message=\"measured ", j);
			xml_text_n(j, measured, lm, 1);
			fputs(", limit ", j);
			xml_text_n(j, limit, ll, 1);
			fputs("\">", j);
			xml_text_n(j, detail, ld, 0);
			fputs("</failure>", j);
		}
		fputs("</testcase>\n", j);
	}
	return 0;
}

/* core._error(procedure, message): a procedure raised instead of finishing */
static int t_error(lua_State *L)
{
	eha_tap *tap = lx_ctx(L)->opts.tap;
	size_t lp, lm;
	const char *proc = luaL_checklstring(L, 1, &lp), *msg = luaL_checklstring(L, 2, &lm);
	if (tap == NULL) {
		fputs("ERROR  procedure '", stdout);
		line_text(stdout, proc, lp);
		fputs("': ", stdout);
		fwrite(msg, 1, lm, stdout);	/* `ehalab run`: the message as it is, for a person */
		fputc('\n', stdout);
		return 0;
	}
	tap->count++;
	tap->errors++;
	printf("not ok %d - procedure '", tap->count);
	tap_text(stdout, proc, lp);
	fputs("' raised an error\n", stdout);
	lx_tap_comment(stdout, "#   ", msg, lm);
	tap_flush();
	lx_junit_error(tap, proc, "the procedure raised an error", msg);
	return 0;
}

void lx_junit_error(eha_tap *tap, const char *name, const char *what, const char *msg)
{
	if (tap == NULL || tap->junit == NULL)
		return;
	fputs("    <testcase classname=\"", tap->junit);
	xml_attr(tap->junit, tap->file);
	fputs("\" name=\"", tap->junit);
	xml_attr(tap->junit, name);
	fprintf(tap->junit, "\" time=\"%.6f\"><error message=\"", case_time(tap));
	xml_attr(tap->junit, what);
	fputs("\">", tap->junit);
	xml_text_n(tap->junit, msg, msg ? strlen(msg) : 0, 0);
	fputs("</error></testcase>\n", tap->junit);
}

void lx_tap_file(eha_tap *tap, const char *path)
{
	double now = lx_now();
	if (tap->start <= 0.0)
		tap->start = now;
	tap->file_start = tap->last = now;
	tap->file = path;
	tap->file_checks = 0;
	lx_tap_comment(stdout, "# ", path, strlen(path));
	tap_flush();
}

void lx_tap_file_failed(eha_tap *tap, const char *path, const char *msg)
{
	tap->count++;
	tap->errors++;
	printf("not ok %d - ", tap->count);
	tap_text(stdout, path, strlen(path));
	fputs(": the script failed\n", stdout);
	lx_junit_error(tap, path, "the script failed", msg);
	lx_tap_comment(stdout, "#   ", msg, strlen(msg));
	tap_flush();
}

int lx_tap_finish(eha_tap *tap, int status)
{
	if (tap->count == 0 && tap->nothing_to_test) {
		fputs("1..0 # SKIP ", stdout);
		tap_text(stdout, tap->skip_reason, strlen(tap->skip_reason));
		fputc('\n', stdout);
	} else if (tap->count == 0) {
		/*
		** A test run that tests nothing is a failure: a file whose
		** procedures were lost (a typo, a refactoring) would otherwise
		** pass CI for ever.  "1..0" alone is a skip to prove, so the
		** stream says "not ok" too.
		*/
		const char *msg = "no test procedure was found (none registered, or they made no check): "
			"register one with test.procedure(name, function(t) ... end), or say "
			"test.nothing_to_test(\"why\") when the file has nothing to test";
		fprintf(stderr, "ehalab: test: %s\n", msg);
		tap->count++;
		tap->errors++;
		printf("not ok 1 - no test procedure was found\n");
		lx_tap_comment(stdout, "#   ", msg, strlen(msg));
		lx_junit_error(tap, "no test procedure", "no test procedure was found", msg);
		printf("1..1\n");
		if (status == 0)
			status = 1;
	} else {
		printf("1..%d\n", tap->count);
		if (tap->failed || tap->errors)
			printf("# %d of %d checks failed, %d errors\n", tap->failed, tap->count, tap->errors);
	}
	tap_flush();
	return status;
}

int lx_junit_write(const char *path, eha_tap *tap, eha_err *err)
{
	eha_outfile o;
	char buf[4096];
	size_t n;
	double total = tap->start > 0.0 ? lx_now() - tap->start : 0.0;

	if (eha_outfile_open(&o, path, err) < 0)
		return -1;
	fprintf(o.fp, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	        "<testsuites tests=\"%d\" failures=\"%d\" errors=\"%d\" time=\"%.6f\">\n"
	        "  <testsuite name=\"ehalab\" tests=\"%d\" failures=\"%d\" errors=\"%d\" time=\"%.6f\">\n",
	        tap->count, tap->failed, tap->errors, total, tap->count, tap->failed, tap->errors, total);
	if (fflush(tap->junit) != 0 || ferror(tap->junit)) {
		eha_outfile_abort(&o);
		return eha_err_set(err, "cannot write '%s': the temporary file of its test cases failed: %s",
			path, strerror(errno));
	}
	rewind(tap->junit);
	while ((n = fread(buf, 1, sizeof buf, tap->junit)) > 0)
		fwrite(buf, 1, n, o.fp);
	if (ferror(tap->junit)) {
		eha_outfile_abort(&o);
		return eha_err_set(err, "cannot write '%s': reading its test cases back failed", path);
	}
	fputs("  </testsuite>\n</testsuites>\n", o.fp);
	return eha_outfile_commit(&o, err);	/* removes the temporary on error */
}

void lx_stdio_guard(void)
{
	for (int fd = 0; fd <= 2; fd++) {
		if (fcntl(fd, F_GETFD) != -1 || errno != EBADF)
			continue;
		/* O_RDONLY on stdout and stderr: every write fails with EBADF, as
		   it would have, but the slot is taken */
		int n = open("/dev/null", O_RDONLY);
		if (n >= 0 && n != fd) {
			dup2(n, fd);
			close(n);
		}
	}
}

int lx_stdout_finish(int status)
{
	int e = stdout_errno;
	if (fflush(stdout) != 0 && e == 0)
		e = errno ? errno : EIO;
	if (ferror(stdout) && e == 0)
		e = EIO;
	if (fclose(stdout) != 0 && e == 0)
		e = errno ? errno : EIO;
	if (e == 0)
		return status;
	fprintf(stderr, "ehalab: cannot write to standard output: %s (the output, and any test verdicts in it, "
	        "are lost)\n", strerror(e));
	return status == 130 ? status : 2;
}

/* is the Lua function `level` up the stack the test file's own code (not a module it requires)? */
static int called_by_test_file(lua_State *L, const eha_tap *tap, int level)
{
	lua_Debug ar;
	if (tap->file == NULL || !lua_getstack(L, level, &ar) || !lua_getinfo(L, "S", &ar))
		return 0;
	return ar.source[0] == '@' && strcmp(ar.source + 1, tap->file) == 0;
}

/*
** core._nothing_to_test(reason): a file that says it has nothing to test.
** Only the test file itself can say so (level 2: the caller of
** test.nothing_to_test): a data module that declares it, required by a test
** file whose procedures were lost, must not turn that file's run into a skip.
*/
static int t_nothing(lua_State *L)
{
	eha_tap *tap = lx_ctx(L)->opts.tap;
	size_t len;
	const char *why = luaL_checklstring(L, 1, &len);
	if (len == 0)
		return lx_error(L, "test.nothing_to_test(reason): say why the file has nothing to test");
	if (tap != NULL && !tap->nothing_to_test && called_by_test_file(L, tap, 2)) {
		tap->nothing_to_test = 1;
		if (len >= sizeof tap->skip_reason)
			len = sizeof tap->skip_reason - 1;
		memcpy(tap->skip_reason, why, len);
		tap->skip_reason[len] = '\0';
		for (size_t i = 0; i < len; i++)	/* NUL would cut it: shown as a space */
			if (tap->skip_reason[i] == '\0')
				tap->skip_reason[i] = ' ';
	}
	return 0;
}

#define DIMS_KEY "ehalab.dims"
#define DIMS_MAX 4096

void lx_note_unit(lua_State *L, double v, const char *unit, const char *source)
{
	eha_quantity q;
	eha_err err;
	char text[96], dim[48];
	if (!isfinite(v) || v == floor(v) || unit == NULL)
		return;
	snprintf(text, sizeof text, "1 %s", unit);
	if (eha_units_parse(text, &q, &err) < 0)
		return;
	eha_dim_format(q.dim, dim, sizeof dim);
	luaL_checkstack(L, 4, NULL);
	if (lua_getfield(L, LUA_REGISTRYINDEX, DIMS_KEY) != LUA_TTABLE || luaL_len(L, -1) > DIMS_MAX) {
		/* a new table, also when full: the values of the latest runs are the ones checked */
		lua_pop(L, 1);
		lua_newtable(L);
		lua_pushvalue(L, -1);
		lua_setfield(L, LUA_REGISTRYINDEX, DIMS_KEY);
	}
	lua_pushnumber(L, v);
	if (lua_rawget(L, -2) == LUA_TSTRING) {
		const char *old = lua_tostring(L, -1);
		size_t n = strcspn(old, "\t");
		int same = strlen(dim) == n && strncmp(old, dim, n) == 0;
		lua_pop(L, 1);
		if (!same) {
			lua_pushnumber(L, v);
			lua_pushboolean(L, 0);
			lua_rawset(L, -3);
		}
	} else if (lua_isnil(L, -1)) {
		lua_pop(L, 1);
		lua_pushnumber(L, v);
		lua_pushfstring(L, "%s\t%s", dim, source);
		lua_rawset(L, -3);
		/* a count in the array part (the keys noted are not integers), so
		   that the table is renewed when it grows too big */
		lua_Integer n = luaL_len(L, -1) + 1;
		lua_pushboolean(L, 1);
		lua_rawseti(L, -2, n);
	} else {
		lua_pop(L, 1);       /* false: seen with two dimensions */
	}
	lua_pop(L, 1);
}

/* core._unit_of(v) -> the SI unit ("s", "kg") and where v came from, or nil */
static int t_unit_of(lua_State *L)
{
	if (lua_type(L, 1) != LUA_TNUMBER || lua_getfield(L, LUA_REGISTRYINDEX, DIMS_KEY) != LUA_TTABLE)
		return 0;
	lua_pushvalue(L, 1);
	if (lua_rawget(L, -2) != LUA_TSTRING)
		return 0;
	const char *s = lua_tostring(L, -1), *tab = strchr(s, '\t');
	lua_pushlstring(L, s, tab ? (size_t)(tab - s) : strlen(s));
	lua_pushstring(L, tab ? tab + 1 : "");
	return 2;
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
	                              { "_traceback", t_traceback }, { "_nothing_to_test", t_nothing },
	                              { "_unit_of", t_unit_of },
	                              { NULL, NULL } };
	luaL_setfuncs(L, f, 0);
}
