/*
** fuzz_writers.c -- the writers that put script text into CI reports and
** other programs' input: TAP lines and JUnit records (core._report,
** core._error of lua/ehalab/test.lua), CSV headers and rows
** (eha_csv_write), gnuplot strings and command streams (eha_gp_quote,
** eha_plot_write) and JSON strings (eha_json_string).
**
** The input is a flags byte and up to six length-prefixed strings.  For any
** strings:
**  - TAP: a check is exactly one line "ok N - ..." / "not ok N - ..." with no
**    bare '#' (a directive; "\#" is TAP's escaped '#') in it, and every further line is a comment "#...";
**    nothing can start a line with "ok", "1..", or "Bail out!";
**  - JUnit: the records inside <testsuite> are well-formed XML 1.0 in UTF-8
**    (valid encoding, only XML characters, every '&' a reference);
**  - CSV: the file reads back per RFC 4180 as the same names and numbers;
**  - gnuplot: a quoted string unquotes to the text, refused only for a
**    control character, and a plot stream with the strings in every label
**    has, outside its single-quoted strings, exactly the commands of the same
**    plot with plain labels (text cannot add or change a command);
**  - JSON: a string literal parses back (jansson) to the same text.
*/
#define _GNU_SOURCE
#include <ctype.h>
#include <fcntl.h>
#include <math.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <jansson.h>

#include "fuzz.h"
#include "plot/csv.h"
#include "plot/gnuplot.h"

static lua_State *LS;
static eha_tap TAP;
static int out_fd = -1, saved_fd = -1;
static char csv_dir[256];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc; (void)argv;
	TAP.file = "fuzz.lua";
	LS = fuzz_state(64, 1L << 40, 0.0, &TAP);
	lua_getglobal(LS, "require");
	lua_pushliteral(LS, "ehalab.core");
	char err[512];
	if (eha_lua_pcall(LS, 1, 1, err, sizeof err) != LUA_OK)
		FUZZ_FAIL("setup: %s", err);
	lua_setglobal(LS, "core");
	/* stdout of the checks goes to a memory file */
	out_fd = memfd_create("fuzz-tap", 0);
	saved_fd = dup(1);
	if (out_fd < 0 || saved_fd < 0)
		FUZZ_FAIL("memfd/dup");
	const char *base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
	snprintf(csv_dir, sizeof csv_dir, "%s/ehalab-fuzz-csv.%ld", base, (long)getpid());
	mkdir(csv_dir, 0700);
	return 0;
}

/* -------------------------------------------------- a small XML checker */

/* one UTF-8 character at *p (n bytes left): its code point, or -1 */
static long utf8_char(const unsigned char **p, size_t n)
{
	const unsigned char *s = *p;
	long c;
	int len;
	if (s[0] < 0x80) { c = s[0]; len = 1; }
	else if ((s[0] & 0xe0) == 0xc0) { c = s[0] & 0x1f; len = 2; }
	else if ((s[0] & 0xf0) == 0xe0) { c = s[0] & 0x0f; len = 3; }
	else if ((s[0] & 0xf8) == 0xf0) { c = s[0] & 0x07; len = 4; }
	else return -1;
	if ((size_t)len > n)
		return -1;
	for (int i = 1; i < len; i++) {
		if ((s[i] & 0xc0) != 0x80)
			return -1;
		c = c << 6 | (s[i] & 0x3f);
	}
	static const long least[5] = { 0, 0, 0x80, 0x800, 0x10000 };
	if (c < least[len] || c > 0x10ffff || (c >= 0xd800 && c <= 0xdfff))
		return -1;
	*p = s + len;
	return c;
}

static int xml_char(long c)
{
	return c == 0x9 || c == 0xa || c == 0xd || (c >= 0x20 && c <= 0xd7ff) ||
	       (c >= 0xe000 && c <= 0xfffd) || (c >= 0x10000 && c <= 0x10ffff);
}

typedef struct xml {
	const unsigned char *p, *end;
	const char *why;
} xml;

static int xfail(xml *x, const char *why) { x->why = why; return -1; }

static int xname(xml *x, const unsigned char **name, size_t *len)
{
	const unsigned char *s = x->p;
	if (x->p >= x->end || !(isalpha(*x->p) || *x->p == '_'))
		return xfail(x, "bad name");
	while (x->p < x->end && (isalnum(*x->p) || *x->p == '_' || *x->p == '-' || *x->p == '.' || *x->p == ':'))
		x->p++;
	*name = s;
	*len = (size_t)(x->p - s);
	return 0;
}

/* characters up to stop ('<' for text, '"' for an attribute value) */
static int xchars(xml *x, int stop)
{
	while (x->p < x->end && *x->p != stop) {
		if (*x->p == '<')
			return xfail(x, "'<' in text or attribute");
		if (*x->p == '&') {
			const unsigned char *s = x->p + 1, *semi = memchr(s, ';', (size_t)(x->end - s));
			if (semi == NULL)
				return xfail(x, "'&' without ';'");
			size_t n = (size_t)(semi - s);
			if (n > 0 && s[0] == '#') {
				char digits[16];
				if (n < 2 || n > 10)
					return xfail(x, "bad character reference");
				memcpy(digits, s + 1, n - 1);
				digits[n - 1] = '\0';
				char *e;
				long c = digits[0] == 'x' ? strtol(digits + 1, &e, 16) : strtol(digits, &e, 10);
				if (*e != '\0' || !xml_char(c))
					return xfail(x, "character reference to a non-XML character");
			} else if (!((n == 2 && !memcmp(s, "lt", 2)) || (n == 2 && !memcmp(s, "gt", 2)) ||
			             (n == 3 && !memcmp(s, "amp", 3)) || (n == 4 && !memcmp(s, "quot", 4)) ||
			             (n == 4 && !memcmp(s, "apos", 4))))
				return xfail(x, "unknown entity");
			x->p = semi + 1;
			continue;
		}
		if (stop == '<' && x->end - x->p >= 3 && !memcmp(x->p, "]]>", 3))
			return xfail(x, "']]>' in text");
		long c = utf8_char(&x->p, (size_t)(x->end - x->p));
		if (c < 0)
			return xfail(x, "invalid UTF-8");
		if (!xml_char(c))
			return xfail(x, "a character XML 1.0 does not allow");
	}
	return 0;
}

static void xws(xml *x)
{
	while (x->p < x->end && (*x->p == ' ' || *x->p == '\n' || *x->p == '\t' || *x->p == '\r'))
		x->p++;
}

static int xelement(xml *x, int depth)
{
	const unsigned char *name;
	size_t len;
	if (depth > 50)
		return xfail(x, "too deep");
	if (x->p >= x->end || *x->p != '<')
		return xfail(x, "expected '<'");
	x->p++;
	if (xname(x, &name, &len) < 0)
		return -1;
	for (;;) {
		xws(x);
		if (x->p >= x->end)
			return xfail(x, "unterminated tag");
		if (*x->p == '/') {
			if (x->end - x->p < 2 || x->p[1] != '>')
				return xfail(x, "bad '/'");
			x->p += 2;
			return 0;
		}
		if (*x->p == '>') {
			x->p++;
			break;
		}
		const unsigned char *an;
		size_t al;
		if (xname(x, &an, &al) < 0)
			return -1;
		if (x->p >= x->end || *x->p != '=' || x->p + 1 >= x->end || x->p[1] != '"')
			return xfail(x, "attribute without =\"");
		x->p += 2;
		if (xchars(x, '"') < 0)
			return -1;
		if (x->p >= x->end)
			return xfail(x, "unterminated attribute");
		x->p++;
	}
	for (;;) {
		if (xchars(x, '<') < 0)
			return -1;
		if (x->p >= x->end)
			return xfail(x, "unterminated element");
		if (x->end - x->p >= 2 && x->p[1] == '/') {
			x->p += 2;
			const unsigned char *cn;
			size_t cl;
			if (xname(x, &cn, &cl) < 0)
				return -1;
			if (cl != len || memcmp(cn, name, len))
				return xfail(x, "mismatched end tag");
			xws(x);
			if (x->p >= x->end || *x->p != '>')
				return xfail(x, "bad end tag");
			x->p++;
			return 0;
		}
		if (xelement(x, depth + 1) < 0)
			return -1;
	}
}

static const char *xml_check(const char *s, size_t n)
{
	xml x = { (const unsigned char *)s, (const unsigned char *)s + n, NULL };
	if (xelement(&x, 0) < 0)
		return x.why;
	xws(&x);
	return x.p == x.end ? NULL : "text after the root element";
}

/* -------------------------------------------------------- TAP and JUnit */

static char *grab_stdout(size_t *n)
{
	fflush(stdout);
	off_t len = lseek(out_fd, 0, SEEK_END);
	char *s = malloc((size_t)len + 1);
	if (s == NULL || pread(out_fd, s, (size_t)len, 0) != len)
		FUZZ_FAIL("cannot read the captured stdout");
	s[len] = '\0';
	*n = (size_t)len;
	return s;
}

static void tap_junit(const char *f[6], size_t flen[6], unsigned flags)
{
	char *junit = NULL;
	size_t jlen = 0;
	TAP.junit = open_memstream(&junit, &jlen);
	TAP.file = f[5];
	fflush(stdout);
	if (ftruncate(out_fd, 0) != 0 || lseek(out_fd, 0, SEEK_SET) != 0 || dup2(out_fd, 1) < 0)
		FUZZ_FAIL("redirect");
	lua_settop(LS, 0);
	lua_getglobal(LS, "core");
	if (flags & 2) {
		lua_getfield(LS, 1, "_error");
		lua_pushlstring(LS, f[0], flen[0]);
		lua_pushlstring(LS, f[1], flen[1]);
	} else {
		lua_getfield(LS, 1, "_report");
		lua_createtable(LS, 0, 7);
		static const char *keys[] = { "procedure", "id", "what", "measured", "limit", "detail" };
		for (int i = 0; i < 5; i++) {
			lua_pushlstring(LS, f[i], flen[i]);
			lua_setfield(LS, -2, keys[i]);
		}
		lua_pushlstring(LS, f[4], flen[4]);
		lua_setfield(LS, -2, keys[5]);
		lua_pushboolean(LS, flags & 1);
		lua_setfield(LS, -2, "ok");
	}
	char err[1024];
	int st = eha_lua_pcall(LS, flags & 2 ? 2 : 1, 0, err, sizeof err);
	size_t n;
	char *out = grab_stdout(&n);
	dup2(saved_fd, 1);
	fclose(TAP.junit);
	TAP.junit = NULL;
	if (st != LUA_OK) {
		/* a string with a NUL may be refused; that is an answer, not a finding */
		free(out);
		free(junit);
		return;
	}
	/* TAP */
	if (n == 0 || out[n - 1] != '\n')
		FUZZ_FAIL("TAP output does not end in a newline: '%s'", out);
	if (memchr(out, '\0', n))
		FUZZ_FAIL("TAP output holds a NUL byte");
	char *nl = strchr(out, '\n');
	*nl = '\0';
	if (strncmp(out, "ok ", 3) && strncmp(out, "not ok ", 7))
		FUZZ_FAIL("TAP line does not start with ok/not ok: '%s'", out);
	/* TAP::Parser reads "\\x" as an escaped x: only a bare '#' starts a directive */
	for (const char *c = out; *c; c++) {
		if (*c == '\\' && c[1])
			c++;
		else if (*c == '#')
			FUZZ_FAIL("TAP line holds a bare '#' (a directive): '%s'", out);
	}
	if (strchr(out, '\r'))
		FUZZ_FAIL("TAP line holds a CR: '%s'", out);
	for (char *line = nl + 1; *line; line = strchr(line, '\n') + 1)
		if (line[0] != '#')
			FUZZ_FAIL("a TAP line after the check is not a comment: '%.80s'", line);
	/* JUnit */
	if (!fuzz_skip("junit")) {
		size_t wn = jlen + 64;
		char *doc = malloc(wn);
		int k = snprintf(doc, wn, "<testsuite>%s</testsuite>", junit ? junit : "");
		const char *why = xml_check(doc, (size_t)k);
		if (why)
			FUZZ_FAIL("JUnit record is not well-formed XML (%s): %s", why, doc);
		free(doc);
	}
	free(out);
	free(junit);
}

/* ------------------------------------------------------------------ CSV */

/* the next RFC 4180 field of s at *p into out; 1 at the end of the record, 0 after a comma, -1 bad */
static int csv_field(const char *s, size_t n, size_t *p, char *out, size_t outn)
{
	size_t o = 0;
	if (*p < n && s[*p] == '"') {
		(*p)++;
		for (;;) {
			if (*p >= n)
				return -1;
			if (s[*p] == '"') {
				if (*p + 1 < n && s[*p + 1] == '"') {
					if (o + 1 < outn) out[o++] = '"';
					*p += 2;
					continue;
				}
				(*p)++;
				break;
			}
			if (o + 1 < outn) out[o++] = s[*p];
			(*p)++;
		}
	} else {
		while (*p < n && s[*p] != ',' && s[*p] != '\n' && s[*p] != '\r') {
			if (s[*p] == '"')
				return -1;
			if (o + 1 < outn) out[o++] = s[*p];
			(*p)++;
		}
	}
	out[o] = '\0';
	if (*p >= n)
		return -1;     /* every record ends in "\n" */
	if (s[*p] == ',') {
		(*p)++;
		return 0;
	}
	if (s[*p] == '\n') {
		(*p)++;
		return 1;
	}
	return -1;         /* a CR outside quotes: a broken record */
}

static void csv(const char *f[6], fuzz_rd *r)
{
	int ncols = 1 + (int)(fuzz_u8(r) % 4), nrows = (int)(fuzz_u8(r) % 4);
	const char *names[4];
	double data[16];
	for (int c = 0; c < ncols; c++)
		names[c] = f[c];
	for (int k = 0; k < ncols * nrows; k++)
		data[k] = fuzz_num(r);
	char path[400];
	snprintf(path, sizeof path, "%s/t.csv", csv_dir);
	eha_err err;
	if (eha_csv_write(path, ncols, names, data, nrows, &err) != 0)
		return;        /* refused (a name it cannot write): an answer */
	FILE *fp = fopen(path, "rb");
	if (fp == NULL)
		FUZZ_FAIL("csv written but not there");
	char s[8192];
	size_t n = fread(s, 1, sizeof s, fp), p = 0;
	fclose(fp);
	unlink(path);
	char field[2048];
	for (int c = 0; c < ncols; c++) {
		int e = csv_field(s, n, &p, field, sizeof field);
		if (e < 0 || e != (c == ncols - 1))
			FUZZ_FAIL("CSV header does not read back as %d fields (column %d)", ncols, c + 1);
		if (strlen(names[c]) < sizeof field - 1 && strcmp(field, names[c]))
			FUZZ_FAIL("CSV header field %d reads back as '%s', written '%s'", c + 1, field, names[c]);
	}
	for (int row = 0; row < nrows; row++)
		for (int c = 0; c < ncols; c++) {
			int e = csv_field(s, n, &p, field, sizeof field);
			if (e < 0 || e != (c == ncols - 1))
				FUZZ_FAIL("CSV row %d does not read back as %d fields", row + 1, ncols);
			double v = strtod(field, NULL), want = data[row * ncols + c];
			if (!(v == want || (isnan(v) && isnan(want))))
				FUZZ_FAIL("CSV row %d column %d reads back as %.17g, written %.17g", row + 1, c + 1, v, want);
		}
	if (p != n)
		FUZZ_FAIL("CSV has more than the header and %d rows", nrows);
}

/* -------------------------------------------------------------- gnuplot */

/* s without its gnuplot single-quoted strings ('' inside one is a quote) */
static char *skeleton(const char *s)
{
	char *out = malloc(strlen(s) + 1), *o = out;
	int inq = 0;
	for (; *s; s++) {
		if (inq) {
			if (*s == '\'') {
				if (s[1] == '\'')
					s++;
				else {
					inq = 0;
					*o++ = 'Q';
				}
			}
		} else if (*s == '\'')
			inq = 1;
		else
			*o++ = *s;
	}
	*o = '\0';
	return out;
}

static char *plot_stream(const char *title, const char *xlabel, const char *ylabel, const char *label,
	const char *output, int *rc)
{
	static const double x[3] = { 0, 1, 2 }, y[3] = { 1, 0.5, 0.25 };
	eha_plot_series ser = { label, x, y, 3, EHA_PLOT_LINES };
	eha_plot_panel pan;
	memset(&pan, 0, sizeof pan);
	pan.ylabel = ylabel;
	pan.nseries = 1;
	pan.series = &ser;
	eha_plot p;
	memset(&p, 0, sizeof p);
	p.title = title;
	p.xlabel = xlabel;
	p.npanels = 1;
	p.panels = &pan;
	p.output = output;
	char *s = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&s, &n);
	eha_err err;
	*rc = eha_plot_write(f, &p, NULL, &err);
	fclose(f);
	return s;
}

static void gnuplot(const char *f[6], size_t flen[6])
{
	char q[1024];
	eha_err err;
	const char *s = f[0];
	size_t len = strlen(s);
	int ctl = 0;
	for (size_t i = 0; i < len; i++)
		ctl |= (unsigned char)s[i] < 0x20 || s[i] == 0x7f;
	if (eha_gp_quote(s, q, sizeof q, &err) == 0) {
		if (ctl)
			FUZZ_FAIL("gnuplot quote let a control character through");
		size_t qn = strlen(q);
		if (qn < 2 || q[0] != '\'' || q[qn - 1] != '\'')
			FUZZ_FAIL("gnuplot quote is not single-quoted: %s", q);
		char back[1024], *b = back;
		for (size_t i = 1; i + 1 < qn; i++) {
			if (q[i] == '\'') {
				if (q[i + 1] != '\'' || i + 2 >= qn)
					FUZZ_FAIL("a lone quote inside the gnuplot string: %s", q);
				i++;
			}
			*b++ = q[i];
		}
		*b = '\0';
		if (strcmp(back, s))
			FUZZ_FAIL("gnuplot string unquotes to '%s', not '%s'", back, s);
	} else if (!ctl && 2 * len + 3 <= sizeof q)
		FUZZ_FAIL("gnuplot quote refused a plain text: '%s' (%s)", s, err.msg);

	/* a whole stream: the text in every label and the output name */
	char outname[600];
	snprintf(outname, sizeof outname, "%s.txt", f[4]);
	int rc_ref, rc;
	char *ref = plot_stream("t", "x", "y", "l", "o.txt", &rc_ref);
	char *got = plot_stream(f[0], f[1], f[2], f[3], outname, &rc);
	if (rc_ref != 0)
		FUZZ_FAIL("the reference plot fails");
	if (rc == 0) {
		char *a = skeleton(ref), *b = skeleton(got);
		if (strcmp(a, b))
			FUZZ_FAIL("the labels changed the gnuplot commands:\n%s\n---- reference:\n%s", got, ref);
		free(a);
		free(b);
	}
	free(ref);
	free(got);
	(void)flen;
}

/* ----------------------------------------------------------------- JSON */

static void json(const char *f[6], size_t flen[6])
{
	char *s = NULL;
	size_t n = 0;
	FILE *fp = open_memstream(&s, &n);
	eha_json_string(fp, f[0]);
	fclose(fp);
	json_error_t je;
	json_t *j = json_loadb(s, n, JSON_DECODE_ANY, &je);
	if (j == NULL) {
		if (!fuzz_skip("json"))
			FUZZ_FAIL("JSON string literal does not parse (%s): %s", je.text, s);
	} else {
		if (!json_is_string(j) || strcmp(json_string_value(j), f[0]))
			FUZZ_FAIL("JSON string reads back as something else: %s", s);
		json_decref(j);
	}
	free(s);
	(void)flen;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_rd r = { data, size };
	unsigned flags = fuzz_u8(&r);
	char *f[6];
	size_t flen[6];
	for (int i = 0; i < 6; i++) {
		size_t n = fuzz_u8(&r);
		if (n > r.n)
			n = r.n;
		f[i] = fuzz_cstr(r.p, n);
		flen[i] = n;
		r.p += n;
		r.n -= n;
	}
	const char **cf = (const char **)f;
	switch ((flags >> 2) % 4) {
	case 0: tap_junit(cf, flen, flags); break;
	case 1: csv(cf, &r); break;
	case 2: gnuplot(cf, flen); break;
	default: json(cf, flen); break;
	}
	for (int i = 0; i < 6; i++)
		free(f[i]);
	return 0;
}
