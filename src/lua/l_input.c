/*
** l_input.c -- eha.read_csv(path): measured data into a script.
**
** The only file a sandboxed script can read besides its modules: a CSV
** file below the script's folder or the current folder (no absolute path,
** no ".."; --trust lifts that), read-only.  The whole file is read into a
** userdata before any parsing, and parsed in C with the C locale into a
** second one; Lua tables are made only after the file is closed and the
** locale restored, so an error (or a memory limit) never leaks either.
*/
#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "lua/lx.h"

#define CSV_MAX_BYTES ((size_t)1 << 30)
#define CSV_MAX_COLS 256

/* the file's text, pushed as a userdata of *len + 1 bytes (NUL-terminated); raises */
static char *slurp(lua_State *L, const char *path, const char *what, size_t *len)
{
	eha_lua_ctx *c = lx_ctx(L);
	char full[4096];
	const char *tried[2] = { NULL, NULL };
	if (!c->opts.trust && lx_leaves_folder(path))
		lx_error(L, "%s: '%s' leaves the script's folder: sandboxed scripts read files only below the "
		         "script's folder or the current folder (use a relative path, or run with --trust)", what, path);
	struct stat st;
	int found = 0;
	/* the script's folder first (where its data sit), then the current folder */
	if (path[0] != '/' && c->opts.script_dir && c->opts.script_dir[0]) {
		snprintf(full, sizeof full, "%s/%s", c->opts.script_dir, path);
		tried[0] = c->opts.script_dir;
		found = stat(full, &st) == 0;
	}
	if (!found) {
		snprintf(full, sizeof full, "%s", path);
		tried[1] = ".";
		found = stat(full, &st) == 0;
	}
	if (!found)
		lx_error(L, "%s: cannot open '%s' (%s; looked in %s%s%s)", what, path, strerror(errno),
		         tried[0] ? tried[0] : "", tried[0] ? " and " : "", "the current folder");
	if (!S_ISREG(st.st_mode))
		lx_error(L, "%s: '%s' is not a regular file", what, path);
	/* sandboxed: the file as its links resolve must stay below the folder
	   it was found in (a link in the script's folder to /etc/passwd is not
	   a file of the script's) */
	if (!c->opts.trust) {
		char base_real[PATH_MAX], file_real[PATH_MAX];
		const char *base = tried[1] ? "." : tried[0];
		if (realpath(base, base_real) == NULL || realpath(full, file_real) == NULL)
			lx_error(L, "%s: cannot resolve '%s' (%s)", what, path, strerror(errno));
		size_t nb = strlen(base_real);
		if (!(strncmp(file_real, base_real, nb) == 0 && (file_real[nb] == '/' || (nb == 1 && base_real[0] == '/'))))
			lx_error(L, "%s: '%s' leads out of the %s through a symbolic link: sandboxed scripts read files only "
			         "below the script's folder or the current folder (run with --trust to follow it)", what, path,
			         tried[1] ? "current folder" : "script's folder");
	}
	if ((size_t)st.st_size > CSV_MAX_BYTES)
		lx_error(L, "%s: '%s' has %lld bytes, more than the %zu MB a CSV may have", what, path,
		         (long long)st.st_size, CSV_MAX_BYTES >> 20);
	char *buf = lua_newuserdatauv(L, (size_t)st.st_size + 1, 0);
	FILE *f = fopen(full, "rb");
	if (f == NULL)
		lx_error(L, "%s: cannot open '%s' (%s)", what, path, strerror(errno));
	size_t n = fread(buf, 1, (size_t)st.st_size, f);
	int bad = ferror(f);
	fclose(f);
	if (bad)
		lx_error(L, "%s: cannot read '%s'", what, path);
	buf[n] = '\0';
	if (memchr(buf, '\0', n) != NULL)
		lx_error(L, "%s: '%s' is not a text file (it has a NUL byte)", what, path);
	*len = n;
	return buf;
}

typedef struct csv_parse {
	int ncols, nrows;
	char *names[CSV_MAX_COLS];    /* into the text, NUL-terminated in place */
	double *cells;                /* row-major */
	size_t cap;                   /* cells */
	/* the first error, raised once the locale is back */
	int err_line, err_col;
	char err[160];
} csv_parse;

/* one field starting at *p (up to ',' or the end of the line, which is NUL): trimmed, unquoted, in place */
static char *field(char **p, int *quoted_bad)
{
	char *s = *p;
	while (*s == ' ' || *s == '\t')
		s++;
	char *out = s, *w = s;
	if (*s == '"') {
		s++;
		for (;;) {
			if (*s == '\0') {
				*quoted_bad = 1;
				break;
			}
			if (*s == '"' && s[1] == '"') {
				*w++ = '"';
				s += 2;
			} else if (*s == '"') {
				s++;
				break;
			} else
				*w++ = *s++;
		}
		while (*s == ' ' || *s == '\t')
			s++;
		if (*s && *s != ',')
			*quoted_bad = 1;
	} else {
		while (*s && *s != ',')
			*w++ = *s++;
		while (w > out && (w[-1] == ' ' || w[-1] == '\t'))
			w--;
	}
	if (*s == ',')
		s++;
	else if (*s)
		s += strlen(s);
	int more = s > *p && s[-1] == ',';
	*w = '\0';
	*p = more ? s : NULL;
	return out;
}

/* parse text (modified in place) into cp; the numbers with strtod in the C locale */
static void parse(char *text, csv_parse *cp)
{
	int line = 0;
	char *s = text;
	while (s && *s && !cp->err[0]) {
		char *nl = strchr(s, '\n'), *next = nl ? nl + 1 : NULL;
		if (nl)
			*nl = '\0';
		size_t len = strlen(s);
		if (len && s[len - 1] == '\r')
			s[--len] = '\0';
		line++;
		char *t = s;
		while (*t == ' ' || *t == '\t')
			t++;
		if (*t == '\0' || *t == '#') {          /* blank lines and comments */
			s = next;
			continue;
		}
		int bad = 0;
		if (cp->ncols == 0) {
			for (char *p = s; p && !bad; ) {
				if (cp->ncols == CSV_MAX_COLS) {
					snprintf(cp->err, sizeof cp->err, "more than %d columns", CSV_MAX_COLS);
					break;
				}
				cp->names[cp->ncols++] = field(&p, &bad);
			}
			if (bad)
				snprintf(cp->err, sizeof cp->err, "an unterminated quoted header");
			for (int c = 0; c < cp->ncols && !cp->err[0]; c++) {
				if (!cp->names[c][0])
					snprintf(cp->err, sizeof cp->err, "header column %d has no name", c + 1);
				for (int k = 0; k < c && !cp->err[0]; k++)
					if (strcmp(cp->names[k], cp->names[c]) == 0)
						snprintf(cp->err, sizeof cp->err, "the header names column '%s' twice", cp->names[c]);
			}
			cp->err_line = line;
		} else {
			int c = 0;
			for (char *p = s; p && !cp->err[0]; c++) {
				char *f = field(&p, &bad), *end;
				if (c >= cp->ncols) {
					snprintf(cp->err, sizeof cp->err, "more fields than the %d header columns", cp->ncols);
					break;
				}
				errno = 0;
				double v = strtod(f, &end);
				if (bad || !f[0] || *end != '\0') {
					snprintf(cp->err, sizeof cp->err, "column '%s': '%.40s' is not a number", cp->names[c], f);
					cp->err_col = c + 1;
					break;
				}
				if (errno == ERANGE && isinf(v)) {      /* 1e999: not a measured value, an overflow */
					snprintf(cp->err, sizeof cp->err, "column '%s': '%.40s' is beyond the range of a double "
					         "(about 1.8e308)", cp->names[c], f);
					cp->err_col = c + 1;
					break;
				}
				if ((size_t)cp->nrows * (size_t)cp->ncols + (size_t)c >= cp->cap) {
					snprintf(cp->err, sizeof cp->err, "too many values");
					break;
				}
				cp->cells[(size_t)cp->nrows * (size_t)cp->ncols + (size_t)c] = v;
			}
			if (!cp->err[0] && c < cp->ncols)
				snprintf(cp->err, sizeof cp->err, "%d fields, the header has %d columns", c, cp->ncols);
			if (!cp->err[0])
				cp->nrows++;
			cp->err_line = line;
		}
		s = next;
	}
	if (!cp->err[0] && cp->ncols == 0)
		snprintf(cp->err, sizeof cp->err, "no header line (the first line names the columns)");
}

void lx_push_csv(lua_State *L, const char *path, const char *what)
{
	size_t len;
	int top = lua_gettop(L);
	char *text = slurp(L, path, what, &len);
	/* at most one value per separator, plus one */
	size_t cap = 1;
	for (size_t i = 0; i < len; i++)
		cap += text[i] == ',' || text[i] == '\n';
	csv_parse *cp = lua_newuserdatauv(L, sizeof *cp, 0);
	memset(cp, 0, sizeof *cp);
	cp->cells = lua_newuserdatauv(L, sizeof(double) * cap, 0);
	cp->cap = cap;
	locale_t cloc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
	if (cloc == (locale_t)0)
		lx_error(L, "%s: cannot select the C locale to read numbers", what);
	locale_t old = uselocale(cloc);
	parse(text, cp);
	uselocale(old);
	freelocale(cloc);
	if (cp->err[0])
		lx_error(L, "%s: %s:%d: %s", what, path, cp->err_line, cp->err);
	lua_createtable(L, 0, cp->ncols);
	for (int c = 0; c < cp->ncols; c++) {
		lua_createtable(L, cp->nrows, 0);
		for (int r = 0; r < cp->nrows; r++) {
			lua_pushnumber(L, cp->cells[(size_t)r * (size_t)cp->ncols + (size_t)c]);
			lua_rawseti(L, -2, r + 1);
		}
		lua_setfield(L, -2, cp->names[c]);
	}
	lua_replace(L, top + 1);
	lua_settop(L, top + 1);
}

/* eha.read_csv(path) -> { [column name] = { numbers... }, ... } */
static int l_read_csv(lua_State *L)
{
	const char *path = luaL_checkstring(L, 1);
	lx_push_csv(L, path, "read_csv");
	return 1;
}

void lx_open_input(lua_State *L)
{
	lua_pushcfunction(L, l_read_csv);
	lua_setfield(L, -2, "read_csv");
}
