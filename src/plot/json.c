/*
** json.c -- JSON text through jansson.  jansson builds the tree, escapes the
** strings, sorts the keys and indents; it writes every real with one fixed
** precision (here 17 digits, which always reads back exactly but shows 0.1
** as 0.10000000000000001), so the text is passed once more to shorten each
** real to the fewest digits that still read back as the same double.
*/
#include "plot/json.h"

#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot/outfile.h"

json_t *eha_json_number(double x)
{
	if (!isfinite(x))
		return json_null();
	if (x == floor(x) && fabs(x) < EHA_JSON_INT_LIMIT)
		return json_integer((json_int_t)x);
	return json_real(x);
}

/*
** The shortest "%.*g" of x that reads back as x, normalised the way jansson
** writes reals: no "+" and no leading zeros in the exponent, ".0" when there
** is neither a "." nor an exponent.  Returns its length (< n).
*/
static size_t shortest_real(double x, char *buf, size_t n)
{
	char tmp[40];
	size_t len = 0;
	int p;

	for (p = 1; p <= 17; p++) {
		snprintf(tmp, sizeof tmp, "%.*g", p, x);
		if (strtod(tmp, NULL) == x)
			break;
	}
	/* copy, dropping the exponent's "+" and leading zeros */
	for (const char *s = tmp; *s && len + 1 < n; s++) {
		buf[len++] = *s;
		if (*s == 'e' || *s == 'E') {
			s++;
			if (*s == '-')
				buf[len++] = *s++;
			else if (*s == '+')
				s++;
			while (*s == '0' && s[1] >= '0' && s[1] <= '9')
				s++;
			s--;	/* the loop's s++ lands on the first kept digit */
		}
	}
	buf[len] = '\0';
	if (strpbrk(buf, ".eE") == NULL && len + 2 < n) {
		buf[len++] = '.';
		buf[len++] = '0';
		buf[len] = '\0';
	}
	return len;
}

/*
** One pass over the text: strings are copied as they are (a "\"" inside
** one does not end it); a number token outside strings that has a "." or an
** exponent is a real, and is replaced by its shortest form when that is
** shorter -- so the write position never passes the read position.
*/
void eha_json_shorten_reals(char *text)
{
	char *r = text, *w = text;

	while (*r) {
		if (*r == '"') {
			*w++ = *r++;
			while (*r && *r != '"') {
				if (*r == '\\' && r[1])
					*w++ = *r++;
				*w++ = *r++;
			}
			if (*r)
				*w++ = *r++;
		} else if (*r == '-' || (*r >= '0' && *r <= '9')) {
			const char *start = r;
			size_t tok;
			int real = 0;
			while (*r == '-' || *r == '+' || *r == '.' || *r == 'e' || *r == 'E' ||
			       (*r >= '0' && *r <= '9')) {
				real |= *r == '.' || *r == 'e' || *r == 'E';
				r++;
			}
			tok = (size_t)(r - start);
			if (real && tok < 40) {
				char num[40], best[40];
				size_t len;
				memcpy(num, start, tok);
				num[tok] = '\0';
				len = shortest_real(strtod(num, NULL), best, sizeof best);
				if (len < tok) {
					memcpy(w, best, len);
					w += len;
					continue;
				}
			}
			memmove(w, start, tok);
			w += tok;
		} else {
			*w++ = *r++;
		}
	}
	*w = '\0';
}

char *eha_json_dumps(const json_t *v, eha_err *err)
{
	locale_t cloc, old;
	char *text;

	if (v == NULL) {
		eha_err_set(err, "JSON: no value");
		return NULL;
	}
	cloc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
	if (cloc == (locale_t)0) {
		eha_err_set(err, "JSON: cannot select the C locale");
		return NULL;
	}
	old = uselocale(cloc);
	text = json_dumps(v, EHA_JSON_FLAGS);
	if (text != NULL)
		eha_json_shorten_reals(text);
	uselocale(old);
	freelocale(cloc);
	if (text == NULL)
		eha_err_set(err, "JSON: out of memory");
	return text;
}

int eha_json_write(const char *path, const json_t *v, eha_err *err)
{
	eha_outfile o;
	char *text = eha_json_dumps(v, err);
	size_t len;

	if (text == NULL)
		return -1;
	if (eha_outfile_open(&o, path, err) != 0) {
		free(text);
		return -1;
	}
	len = strlen(text);
	/* a short write sets the stream's error flag, which commit reports */
	fwrite(text, 1, len, o.fp);
	putc('\n', o.fp);
	free(text);
	return eha_outfile_commit(&o, err);
}

int eha_json_utf8_ok(const char *s, size_t n)
{
	const unsigned char *p = (const unsigned char *)s, *end = p + n;

	while (p < end) {
		unsigned c = *p++;
		unsigned long cp;
		int more;
		if (c < 0x80)
			continue;
		if (c >= 0xc2 && c <= 0xdf) {
			more = 1;
			cp = c & 0x1f;
		} else if (c >= 0xe0 && c <= 0xef) {
			more = 2;
			cp = c & 0x0f;
		} else if (c >= 0xf0 && c <= 0xf4) {
			more = 3;
			cp = c & 0x07;
		} else {
			return 0;	/* a continuation byte, 0xc0/0xc1 (overlong) or > 0xf4 */
		}
		if (end - p < more)
			return 0;
		for (int k = 0; k < more; k++) {
			if ((p[k] & 0xc0) != 0x80)
				return 0;
			cp = (cp << 6) | (p[k] & 0x3f);
		}
		p += more;
		if ((more == 2 && cp < 0x800) || (more == 3 && cp < 0x10000) ||
		    (cp >= 0xd800 && cp <= 0xdfff) || cp > 0x10ffff)
			return 0;
	}
	return 1;
}
