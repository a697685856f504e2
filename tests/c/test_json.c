/*
** test_json.c -- src/plot/json.c: numbers (null, integer, real), the exact
** text of a nested value (indent 2, sorted keys, shortest reals), that every
** real reads back bit for bit (jansson's own parser reads 20000 of them
** back), the shortening pass on its own, UTF-8 checking, the locale, and the
** atomic file.
*/
#include <dirent.h>
#include <locale.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot/json.h"
#include "files.h"
#include "tap.h"

static char dir[64];



/* the dump of v (consumed) compared with want */
static int text_is(json_t *v, const char *want, const char *name)
{
	eha_err err;
	char *got = eha_json_dumps(v, &err);
	int ok = got != NULL && strcmp(got, want) == 0;
	tap_ok(ok, "%s", name);
	if (!ok)
		printf("#   got:  %s\n#   want: %s\n", got ? got : err.msg, want);
	free(got);
	json_decref(v);
	return ok;
}

static void test_number(void)
{
	json_t *v;
	tap_ok(json_is_null(v = eha_json_number(NAN)), "NaN is null");
	json_decref(v);
	tap_ok(json_is_null(v = eha_json_number(INFINITY)), "+inf is null");
	json_decref(v);
	tap_ok(json_is_null(v = eha_json_number(-INFINITY)), "-inf is null");
	json_decref(v);
	v = eha_json_number(3.0);
	tap_ok(json_is_integer(v) && json_integer_value(v) == 3, "3.0 is the integer 3");
	json_decref(v);
	v = eha_json_number(-(EHA_JSON_INT_LIMIT - 1));
	tap_ok(json_is_integer(v) && json_integer_value(v) == -9007199254740991LL, "-(2^53 - 1) is an integer");
	json_decref(v);
	v = eha_json_number(EHA_JSON_INT_LIMIT);
	tap_ok(json_is_real(v), "2^53 is a real (beyond it not every integer is a double)");
	json_decref(v);
	v = eha_json_number(0.5);
	tap_ok(json_is_real(v) && json_real_value(v) == 0.5, "0.5 is a real");
	json_decref(v);

	text_is(eha_json_number(0.1), "0.1", "0.1 is written 0.1 (not 0.10000000000000001)");
	text_is(eha_json_number(1.0 / 3.0), "0.3333333333333333", "1/3: 16 digits are enough");
	text_is(eha_json_number(0.1 + 0.2), "0.30000000000000004", "0.1 + 0.2 needs 17 digits");
	text_is(eha_json_number(1e-7), "1e-7", "1e-7: exponent without leading zeros");
	text_is(eha_json_number(-2.5e300), "-2.5e300", "-2.5e300: exponent without +");
	text_is(eha_json_number(1e16), "1e16", "1e16 (an integral real beyond 2^53)");
	text_is(eha_json_number(EHA_JSON_INT_LIMIT), "9007199254740992.0", "2^53 stays a real: .0");
	text_is(eha_json_number(-0.0), "0", "-0.0 is the integer 0");
	text_is(eha_json_number(592.3), "592.3", "592.3");
	text_is(eha_json_number(5e-324), "5e-324", "the smallest subnormal");
	text_is(eha_json_number(1.7976931348623157e308), "1.7976931348623157e308", "the largest double");
}

static void test_text(void)
{
	json_t *o = json_object(), *a = json_array(), *in = json_object();
	json_object_set_new(o, "b", a);
	json_array_append_new(a, eha_json_number(1));
	json_array_append_new(a, eha_json_number(0.1));
	json_array_append_new(a, eha_json_number(NAN));
	json_array_append_new(a, json_true());
	json_object_set_new(o, "a", in);
	json_object_set_new(in, "z", json_string("\xc3\xa9 \"q\" \\ \n"));
	json_object_set_new(in, "y", eha_json_number(971.2));
	json_object_set_new(in, "10", json_integer(10));
	json_object_set_new(in, "9", json_integer(9));
	json_object_set_new(o, "c", json_object());
	json_object_set_new(o, "d", json_array());
	text_is(o,
		"{\n"
		"  \"a\": {\n"
		"    \"10\": 10,\n"
		"    \"9\": 9,\n"
		"    \"y\": 971.2,\n"
		"    \"z\": \"\xc3\xa9 \\\"q\\\" \\\\ \\n\"\n"
		"  },\n"
		"  \"b\": [\n"
		"    1,\n"
		"    0.1,\n"
		"    null,\n"
		"    true\n"
		"  ],\n"
		"  \"c\": {},\n"
		"  \"d\": []\n"
		"}",
		"nested value: indent 2, keys in byte order, shortest reals, UTF-8 passed through, {} and []");
	text_is(json_string("0.10000000000000001"), "\"0.10000000000000001\"", "a number inside a string is left alone");
}

/* the shortening pass on text jansson did not write */
static void test_shorten(void)
{
	char t[256];
	strcpy(t, "{\"k\\\"0.10000000000000001\": 0.10000000000000001, \"s\": \"1.50000000000000000\\\\\", "
		"\"i\": -12345678901234567, \"r\": [2.9999999999999999e-3, 9007199254740990.0, 1.0]}");
	eha_json_shorten_reals(t);
	if (!tap_ok(strcmp(t, "{\"k\\\"0.10000000000000001\": 0.1, \"s\": \"1.50000000000000000\\\\\", "
		"\"i\": -12345678901234567, \"r\": [0.003, 9007199254740990.0, 1.0]}") == 0,
		"shorten: reals only, strings and escaped quotes skipped, integers kept, never longer"))
		printf("#   got: %s\n", t);
}

/* 20000 doubles of every magnitude read back exactly, and none is longer than 17 digits */
static void test_round_trip(void)
{
	json_t *a = json_array(), *back;
	json_error_t jerr;
	eha_err err;
	char *text;
	size_t i, n = 20000, bad = 0, reals = 0, longest = 0;
	unsigned long long x = 0x9e3779b97f4a7c15ULL;
	double *vals = malloc(n * sizeof *vals);

	for (i = 0; i < n; i++) {
		double v;
		x ^= x << 13;
		x ^= x >> 7;
		x ^= x << 17;
		if (i % 2 == 0) {
			memcpy(&v, &x, sizeof v);	/* any bit pattern */
			if (!isfinite(v))
				v = (double)i;
		} else {
			v = ((double)(x >> 11) / 9007199254740992.0 - 0.5) * pow(10.0, (double)(i % 41) - 20.0);
		}
		vals[i] = v;
		json_array_append_new(a, eha_json_number(v));
	}
	text = eha_json_dumps(a, &err);
	back = text ? json_loads(text, JSON_DECODE_ANY, &jerr) : NULL;
	tap_ok(back != NULL && json_array_size(back) == n, "jansson reads the text back (%zu numbers)", n);
	for (i = 0; back != NULL && i < json_array_size(back); i++) {
		json_t *e = json_array_get(back, i);
		double got = json_is_integer(e) ? (double)json_integer_value(e) : json_real_value(e);
		reals += json_is_real(e);
		if (memcmp(&got, &vals[i], sizeof got) != 0 && !(got == 0 && vals[i] == 0))
			bad++;
	}
	/* the longest token: at most 17 digits, a sign, ".", "e-", 3 exponent digits */
	for (const char *s = text; s && *s; ) {
		size_t len = strcspn(s, ",\n");
		if (len > longest && strspn(s, " ") < len)
			longest = len - strspn(s, " ");
		s += len + (s[len] != '\0');
	}
	tap_ok(bad == 0, "every number reads back bit for bit (%zu differ, %zu reals)", bad, reals);
	tap_ok(longest <= 24, "no number is longer than 24 characters (longest %zu)", longest);
	free(text);
	free(vals);
	json_decref(a);
	json_decref(back);
}

static void test_utf8(void)
{
	tap_ok(eha_json_utf8_ok("a \xc3\xa9 \xe2\x82\xac \xf0\x9d\x84\x9e", 13), "UTF-8: 1- to 4-byte characters");
	tap_ok(eha_json_utf8_ok("a\0b", 3), "UTF-8: a NUL byte is allowed (written \\u0000)");
	tap_ok(!eha_json_utf8_ok("\xff", 1), "UTF-8: 0xff refused");
	tap_ok(!eha_json_utf8_ok("\x80", 1), "UTF-8: a lone continuation byte refused");
	tap_ok(!eha_json_utf8_ok("\xc0\xaf", 2), "UTF-8: overlong 2-byte form refused");
	tap_ok(!eha_json_utf8_ok("\xe0\x80\xaf", 3), "UTF-8: overlong 3-byte form refused");
	tap_ok(!eha_json_utf8_ok("\xed\xa0\x80", 3), "UTF-8: a surrogate refused");
	tap_ok(!eha_json_utf8_ok("\xf4\x90\x80\x80", 4), "UTF-8: above U+10FFFF refused");
	tap_ok(!eha_json_utf8_ok("\xe2\x82", 2), "UTF-8: a truncated character refused");
}

/* a decimal comma locale, if the machine has one: the text keeps "." */
static void test_locale(void)
{
	static const char *const names[] = { "de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8", "nl_NL.UTF-8", NULL };
	const char *got = NULL;
	for (int i = 0; names[i] != NULL && got == NULL; i++)
		got = setlocale(LC_NUMERIC, names[i]);
	if (got == NULL || strcmp(localeconv()->decimal_point, ".") == 0) {
		tap_ok(1, "# SKIP no decimal-comma locale installed");
		setlocale(LC_NUMERIC, "C");
		return;
	}
	text_is(eha_json_number(0.5), "0.5", "a decimal-comma locale still gives 0.5");
	setlocale(LC_NUMERIC, "C");
}

static void test_write(void)
{
	char path[128], bad[160];
	struct stat st1, st2;
	eha_err err;
	json_t *v = json_object();
	json_object_set_new(v, "x", eha_json_number(0.25));

	snprintf(path, sizeof path, "%s/r.json", dir);
	tap_ok(eha_json_write(path, v, &err) == 0, "eha_json_write returns 0");
	tap_ok(strcmp(slurp(path, NULL), "{\n  \"x\": 0.25\n}\n") == 0, "the file is the text and a newline");
	tap_ok(count_tmp(dir) == 0, "no temporary file remains");
	stat(path, &st1);
	json_object_set_new(v, "y", json_null());
	tap_ok(eha_json_write(path, v, &err) == 0, "written again");
	stat(path, &st2);
	tap_ok(st1.st_ino != st2.st_ino, "replaced by a rename (new inode), not rewritten in place");
	tap_ok(strcmp(slurp(path, NULL), "{\n  \"x\": 0.25,\n  \"y\": null\n}\n") == 0, "the new text");
	snprintf(bad, sizeof bad, "%s/missing/r.json", dir);
	tap_ok(eha_json_write(bad, v, &err) != 0, "a folder that does not exist: an error");
	tap_contains(err.msg, "cannot write", "... that says so");
	tap_ok(eha_json_dumps(NULL, &err) == NULL, "no value: NULL and a message");
	json_decref(v);
	unlink(path);
}

int main(void)
{
	strcpy(dir, "/tmp/ehalab_json_XXXXXX");
	if (mkdtemp(dir) == NULL) {
		tap_ok(0, "mkdtemp");
		return tap_done();
	}
	test_number();
	test_text();
	test_shorten();
	test_round_trip();
	test_utf8();
	test_locale();
	test_write();
	rmdir(dir);
	return tap_done();
}
