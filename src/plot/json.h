/*
** json.h -- JSON text through jansson (Debian libjansson-dev), the way every
** ehalab JSON file is written: two-space indent, keys sorted (byte order) so
** that the same value always gives the same text, numbers that read back
** exactly, and the file written atomically (plot/outfile.h).
**
** The caller builds the value as a jansson tree (json_object, json_array,
** json_stringn, eha_json_number, ...); this layer knows nothing of Lua.
*/
#ifndef EHA_JSON_H
#define EHA_JSON_H

#include <jansson.h>

#include "core/err.h"

/* the jansson flags of every dump; reals are shortened afterwards (json.c) */
#define EHA_JSON_FLAGS (JSON_INDENT(2) | JSON_SORT_KEYS | JSON_ENCODE_ANY | JSON_REAL_PRECISION(17))

/* the largest magnitude written as a JSON integer: 2^53, below which every
** integer is a double, so that readers that hold numbers as doubles (most of
** them) read the same value */
#define EHA_JSON_INT_LIMIT 9007199254740992.0

/*
** A number as JSON (a new reference, NULL only when out of memory):
** null for NaN and +-inf (JSON has no spelling for them), an integer when x
** is integral and |x| < 2^53, a real otherwise.  A real is written with the
** fewest significant digits (1..17) that read back as the same double, and
** always with a "." or an exponent, so that it stays a real.
*/
json_t *eha_json_number(double x);

/*
** The text of v (any JSON value, not only objects and arrays), without a
** final newline.  Returns a malloc'd string the caller frees with free(), or
** NULL with a message in err.  Independent of the process locale: a German
** LC_NUMERIC still gives "0.5".
*/
char *eha_json_dumps(const json_t *v, eha_err *err);

/*
** The text of v and a newline, written to path through a temporary file that
** is renamed over path only when complete.  0, or -1 with a message in err
** (nothing is left behind: the old file stays, or there is none).
*/
int eha_json_write(const char *path, const json_t *v, eha_err *err);

/*
** 1 when the n bytes at s are UTF-8 as JSON needs it (RFC 3629: no overlong
** forms, no surrogates U+D800..DFFF, nothing above U+10FFFF), else 0.  NUL
** bytes are allowed (jansson writes them as \u0000).  jansson checks the same
** and refuses the string; checking first lets the caller say where it was.
*/
int eha_json_utf8_ok(const char *s, size_t n);

/*
** In place, the shortest form of every real number of a JSON text (numbers
** with a "." or an exponent outside strings; integers are left alone): the
** fewest of 1..17 significant digits that strtod reads back as the same
** double, the exponent without "+" and leading zeros, ".0" added when the
** digits alone would read as an integer.  The text never grows.  Call it in
** the C locale (eha_json_dumps does).  Exposed for the unit test.
*/
void eha_json_shorten_reals(char *text);

#endif
