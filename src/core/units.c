/*
** units.c -- the units parser.  An explicit table of symbols rather than
** generic SI-prefix parsing: "min" is minutes, "mm" millimetres, "mPa" a
** millipascal, and nothing unexpected is ever accepted by composition.
** The parser reads only up to the terminating NUL and never writes outside
** its own fixed buffers, whatever the input.
*/
#include "core/units.h"
#include "core/suggest.h"

#include <locale.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* dimension initialisers: {m, kg, s, A, K} */
#define D_NONE		{ 0, 0, 0, 0, 0 }
#define D_LENGTH	{ 1, 0, 0, 0, 0 }
#define D_AREA		{ 2, 0, 0, 0, 0 }
#define D_VOLUME	{ 3, 0, 0, 0, 0 }
#define D_MASS		{ 0, 1, 0, 0, 0 }
#define D_TIME		{ 0, 0, 1, 0, 0 }
#define D_FREQ		{ 0, 0, -1, 0, 0 }
#define D_VELOCITY	{ 1, 0, -1, 0, 0 }
#define D_ACCEL		{ 1, 0, -2, 0, 0 }
#define D_FORCE		{ 1, 1, -2, 0, 0 }
#define D_PRESSURE	{ -1, 1, -2, 0, 0 }
#define D_FLOW		{ 3, 0, -1, 0, 0 }
#define D_POWER		{ 2, 1, -3, 0, 0 }
#define D_ENERGY	{ 2, 1, -2, 0, 0 }
#define D_STIFFNESS	{ 0, 1, -2, 0, 0 }
#define D_DAMPING	{ 0, 1, -1, 0, 0 }
#define D_LEAK		{ 4, -1, 1, 0, 0 }
#define D_DENSITY	{ -3, 1, 0, 0, 0 }
#define D_VISC_DYN	{ -1, 1, -1, 0, 0 }
#define D_VISC_KIN	{ 2, 0, -1, 0, 0 }
#define D_VOLTAGE	{ 2, 1, -3, -1, 0 }
#define D_CURRENT	{ 0, 0, 0, 1, 0 }
#define D_RESISTANCE	{ 2, 1, -3, -2, 0 }
#define D_INDUCTANCE	{ 2, 1, -2, -2, 0 }
#define D_FLUX		{ 2, 1, -2, -1, 0 }
#define D_TEMPERATURE	{ 0, 0, 0, 0, 1 }
#define D_INERTIA	{ 2, 1, 0, 0, 0 }
#define D_ROT_DAMPING	{ 2, 1, -1, 0, 0 }

const eha_dim EHA_DIM_NONE = D_NONE, EHA_DIM_LENGTH = D_LENGTH, EHA_DIM_AREA = D_AREA,
	EHA_DIM_VOLUME = D_VOLUME, EHA_DIM_MASS = D_MASS, EHA_DIM_TIME = D_TIME,
	EHA_DIM_FREQ = D_FREQ, EHA_DIM_VELOCITY = D_VELOCITY, EHA_DIM_ACCEL = D_ACCEL,
	EHA_DIM_FORCE = D_FORCE, EHA_DIM_PRESSURE = D_PRESSURE, EHA_DIM_FLOW = D_FLOW,
	EHA_DIM_POWER = D_POWER, EHA_DIM_ENERGY = D_ENERGY, EHA_DIM_TORQUE = D_ENERGY,
	EHA_DIM_STIFFNESS = D_STIFFNESS, EHA_DIM_DAMPING = D_DAMPING, EHA_DIM_LEAK = D_LEAK,
	EHA_DIM_DISPLACEMENT = D_VOLUME, EHA_DIM_DENSITY = D_DENSITY,
	EHA_DIM_VISCOSITY_DYN = D_VISC_DYN, EHA_DIM_VISCOSITY_KIN = D_VISC_KIN,
	EHA_DIM_VOLTAGE = D_VOLTAGE, EHA_DIM_CURRENT = D_CURRENT,
	EHA_DIM_RESISTANCE = D_RESISTANCE, EHA_DIM_INDUCTANCE = D_INDUCTANCE,
	EHA_DIM_FLUX = D_FLUX, EHA_DIM_TEMPERATURE = D_TEMPERATURE,
	EHA_DIM_INERTIA = D_INERTIA, EHA_DIM_ROT_DAMPING = D_ROT_DAMPING,
	EHA_DIM_FLOW_GAIN = D_VISC_KIN;

#define EHA_PI 3.14159265358979323846
#define EHA_SYM_MAX 32		/* longest symbol looked up; longer is unknown */
#define EHA_EXP_MAX 99		/* largest exponent written on one factor */
#define EHA_TEXT_SHOW 80	/* how much of the input a message quotes */

typedef struct eha_unit {
	const char *sym;	/* ASCII spelling (see normalise_symbol) */
	double factor;		/* SI value of one unit */
	eha_dim dim;
	int hz;			/* 1: a cycles-per-second unit (Hz), 2: an angle (rad, rev, deg, rpm) */
	const char *refuse;	/* non-NULL: known but refused, with this reason */
} eha_unit;

static const eha_unit eha_units[] = {
	/* length */
	{ "m", 1.0, D_LENGTH, 0, NULL }, { "mm", 1e-3, D_LENGTH, 0, NULL },
	{ "cm", 1e-2, D_LENGTH, 0, NULL }, { "um", 1e-6, D_LENGTH, 0, NULL },
	{ "km", 1e3, D_LENGTH, 0, NULL }, { "in", 0.0254, D_LENGTH, 0, NULL },
	/* volume */
	{ "L", 1e-3, D_VOLUME, 0, NULL }, { "l", 1e-3, D_VOLUME, 0, NULL },
	{ "mL", 1e-6, D_VOLUME, 0, NULL }, { "ml", 1e-6, D_VOLUME, 0, NULL },
	{ "cc", 1e-6, D_VOLUME, 0, NULL },
	/* mass */
	{ "kg", 1.0, D_MASS, 0, NULL }, { "g", 1e-3, D_MASS, 0, NULL },
	{ "t", 1e3, D_MASS, 0, NULL },
	/* time */
	{ "s", 1.0, D_TIME, 0, NULL }, { "ms", 1e-3, D_TIME, 0, NULL },
	{ "us", 1e-6, D_TIME, 0, NULL }, { "min", 60.0, D_TIME, 0, NULL },
	{ "h", 3600.0, D_TIME, 0, NULL },
	/* force */
	{ "N", 1.0, D_FORCE, 0, NULL }, { "kN", 1e3, D_FORCE, 0, NULL },
	{ "MN", 1e6, D_FORCE, 0, NULL }, { "lbf", 4.4482216152605, D_FORCE, 0, NULL },
	/* pressure */
	{ "Pa", 1.0, D_PRESSURE, 0, NULL }, { "kPa", 1e3, D_PRESSURE, 0, NULL },
	{ "MPa", 1e6, D_PRESSURE, 0, NULL }, { "GPa", 1e9, D_PRESSURE, 0, NULL },
	{ "mPa", 1e-3, D_PRESSURE, 0, NULL }, { "bar", 1e5, D_PRESSURE, 0, NULL },
	{ "mbar", 1e2, D_PRESSURE, 0, NULL }, { "psi", 6894.757293168361, D_PRESSURE, 0, NULL },
	/* power, energy, torque */
	{ "W", 1.0, D_POWER, 0, NULL }, { "kW", 1e3, D_POWER, 0, NULL },
	{ "MW", 1e6, D_POWER, 0, NULL },
	{ "hp", 0.0, D_POWER, 0, "'hp' is ambiguous (mechanical or metric horsepower); give the power in W or kW" },
	{ "J", 1.0, D_ENERGY, 0, NULL }, { "kJ", 1e3, D_ENERGY, 0, NULL },
	{ "mJ", 1e-3, D_ENERGY, 0, NULL }, { "uJ", 1e-6, D_ENERGY, 0, NULL },
	{ "MJ", 1e6, D_ENERGY, 0, NULL }, { "Wh", 3600.0, D_ENERGY, 0, NULL },
	{ "kWh", 3.6e6, D_ENERGY, 0, NULL }, { "Nm", 1.0, D_ENERGY, 0, NULL },
	/* angle (dimensionless), speed, frequency */
	{ "rad", 1.0, D_NONE, 2, NULL }, { "deg", EHA_PI / 180.0, D_NONE, 2, NULL },
	{ "rev", 2.0 * EHA_PI, D_NONE, 2, NULL }, { "rpm", 2.0 * EHA_PI / 60.0, D_FREQ, 2, NULL },
	{ "krpm", 2.0 * EHA_PI * 1e3 / 60.0, D_FREQ, 2, NULL },
	{ "Hz", 1.0, D_FREQ, 1, NULL }, { "kHz", 1e3, D_FREQ, 1, NULL },
	{ "%", 0.01, D_NONE, 0, NULL },
	/* electric, magnetic */
	{ "V", 1.0, D_VOLTAGE, 0, NULL }, { "kV", 1e3, D_VOLTAGE, 0, NULL },
	{ "mV", 1e-3, D_VOLTAGE, 0, NULL },
	{ "A", 1.0, D_CURRENT, 0, NULL }, { "mA", 1e-3, D_CURRENT, 0, NULL },
	{ "kA", 1e3, D_CURRENT, 0, NULL },
	{ "ohm", 1.0, D_RESISTANCE, 0, NULL }, { "Ohm", 1.0, D_RESISTANCE, 0, NULL },
	{ "mohm", 1e-3, D_RESISTANCE, 0, NULL },
	{ "H", 1.0, D_INDUCTANCE, 0, NULL }, { "mH", 1e-3, D_INDUCTANCE, 0, NULL },
	{ "uH", 1e-6, D_INDUCTANCE, 0, NULL },
	{ "Wb", 1.0, D_FLUX, 0, NULL }, { "mWb", 1e-3, D_FLUX, 0, NULL },
	/* flux density (iron losses) */
	{ "T", 1.0, { 0, 1, -2, -1, 0 }, 0, NULL }, { "mT", 1e-3, { 0, 1, -2, -1, 0 }, 0, NULL },
	/* temperature: degC only as the whole unit, handled before the table */
	{ "K", 1.0, D_TEMPERATURE, 0, NULL },
	{ "degC", 0.0, D_TEMPERATURE, 0, "degC / °C is accepted only as the whole unit (e.g. '40 degC'); use K in a compound unit" },
	/* viscosity */
	{ "cP", 1e-3, D_VISC_DYN, 0, NULL }, { "cSt", 1e-6, D_VISC_KIN, 0, NULL },
};
#define EHA_NUNITS ((int)(sizeof eha_units / sizeof eha_units[0]))

/* the dimensions with a name, in priority order for dimensions that coincide */
static const struct { eha_dim d; const char *name, *unit; } eha_named[] = {
	{ D_NONE, "dimensionless number", "1" },
	{ D_LENGTH, "length", "m" }, { D_AREA, "area", "m^2" },
	{ D_VOLUME, "volume", "m^3" }, { D_MASS, "mass", "kg" },
	{ D_TIME, "time", "s" }, { D_FREQ, "frequency or angular velocity", "1/s" },
	{ D_VELOCITY, "velocity", "m/s" }, { D_ACCEL, "acceleration", "m/s^2" },
	{ D_FORCE, "force", "N" }, { D_PRESSURE, "pressure", "Pa" },
	{ D_FLOW, "volume flow", "m^3/s" }, { D_POWER, "power", "W" },
	{ D_ENERGY, "energy or torque", "J" }, { D_STIFFNESS, "stiffness", "N/m" },
	{ D_DAMPING, "damping coefficient", "N s/m" },
	{ D_LEAK, "leakage coefficient", "m^3/(Pa s)" }, { D_DENSITY, "density", "kg/m^3" },
	{ D_VISC_DYN, "dynamic viscosity", "Pa s" },
	{ D_VISC_KIN, "kinematic viscosity or flow gain", "m^2/s" },
	{ D_VOLTAGE, "voltage", "V" }, { D_CURRENT, "current", "A" },
	{ D_RESISTANCE, "resistance", "ohm" }, { D_INDUCTANCE, "inductance", "H" },
	{ D_FLUX, "magnetic flux or motor constant", "Wb" },
	{ D_TEMPERATURE, "temperature", "K" }, { D_INERTIA, "moment of inertia", "kg m^2" },
	{ D_ROT_DAMPING, "rotary damping coefficient", "N m s" },
};
#define EHA_NNAMED ((int)(sizeof eha_named / sizeof eha_named[0]))

int eha_dim_eq(eha_dim a, eha_dim b)
{
	return a.m == b.m && a.kg == b.kg && a.s == b.s && a.A == b.A && a.K == b.K;
}

const char *eha_dim_name(eha_dim d)
{
	for (int i = 0; i < EHA_NNAMED; i++)
		if (eha_dim_eq(d, eha_named[i].d))
			return eha_named[i].name;
	return NULL;
}

/* append to buf[n] at *len, always NUL-terminated, silently truncated */
static void put(char *buf, size_t n, size_t *len, const char *s)
{
	while (*s != '\0' && *len + 1 < n)
		buf[(*len)++] = *s++;
	buf[*len] = '\0';
}

/*
** Base-unit spelling for a dimension no name covers: positive exponents in
** the numerator, negative ones after a single '/', parenthesised when the
** denominator has more than one factor, so that the result parses back.
*/
static void format_base(eha_dim d, char *buf, size_t n)
{
	static const char *sym[5] = { "kg", "m", "s", "A", "K" };
	int e[5] = { d.kg, d.m, d.s, d.A, d.K };
	size_t len = 0;
	int nnum = 0, nden = 0;
	char tmp[16];

	buf[0] = '\0';
	for (int k = 0; k < 5; k++) {
		nnum += e[k] > 0;
		nden += e[k] < 0;
	}
	if (nnum == 0)
		put(buf, n, &len, "1");
	for (int sign = 1; sign >= -1; sign -= 2) {
		int first = 1;
		if (sign < 0 && nden > 0)
			put(buf, n, &len, nden > 1 ? "/(" : "/");
		for (int k = 0; k < 5; k++) {
			int x = e[k] * sign;
			if (x <= 0)
				continue;
			if (!first)
				put(buf, n, &len, " ");
			first = 0;
			put(buf, n, &len, sym[k]);
			if (x != 1) {
				snprintf(tmp, sizeof tmp, "^%d", x);
				put(buf, n, &len, tmp);
			}
		}
	}
	if (nden > 1)
		put(buf, n, &len, ")");
}

void eha_dim_format(eha_dim d, char *buf, size_t n)
{
	size_t len = 0;
	if (buf == NULL || n == 0)
		return;
	for (int i = 0; i < EHA_NNAMED; i++)
		if (eha_dim_eq(d, eha_named[i].d)) {
			buf[0] = '\0';
			put(buf, n, &len, eha_named[i].unit);
			return;
		}
	format_base(d, buf, n);
}

/* ---- parsing ---------------------------------------------------------- */

typedef struct eha_parser {
	const char *text;	/* the whole input, for messages */
	const char *p;		/* cursor */
	int e[5];		/* m, kg, s, A, K accumulated */
	double f;		/* SI factor accumulated */
	int hz;
	eha_err *err;
} eha_parser;

static int is_alpha(unsigned char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

static int is_digit(unsigned char c)
{
	return c >= '0' && c <= '9';
}

static int skip_ws(eha_parser *ps)
{
	const char *p0 = ps->p;
	while (*ps->p == ' ' || *ps->p == '\t' || *ps->p == '\n' || *ps->p == '\r')
		ps->p++;
	return ps->p != p0;
}

/* UTF-8 sequences with a grammatical meaning, never part of a symbol */
static int utf8_operator(const char *p)
{
	const unsigned char *u = (const unsigned char *)p;
	if (u[0] == 0xC2 && (u[1] == 0xB7 || u[1] == 0xB2 || u[1] == 0xB3 || u[1] == 0xB9))
		return 2;		/* · ² ³ ¹ */
	if (u[0] == 0xE2 && u[1] == 0x81 && u[2] == 0xBB)
		return 3;		/* ⁻ */
	if (u[0] == 0xE2 && u[1] == 0x8B && u[2] == 0x85)
		return 3;		/* ⋅ */
	return 0;
}

/* length of a middle dot (· or ⋅) at p, 0 if none */
static int utf8_dot(const char *p)
{
	const unsigned char *u = (const unsigned char *)p;
	if (u[0] == 0xC2 && u[1] == 0xB7)
		return 2;
	if (u[0] == 0xE2 && u[1] == 0x8B && u[2] == 0x85)
		return 3;
	return 0;
}

/* length of the symbol character at p, 0 if none; stops at NUL */
static int symbol_char(const char *p)
{
	const unsigned char *u = (const unsigned char *)p;
	int len = 1;
	if (is_alpha(u[0]) || u[0] == '%')
		return 1;
	if (u[0] < 0x80 || utf8_operator(p))
		return 0;
	if (u[0] >= 0xC0)	/* lead byte: take its continuation bytes */
		while (len < 4 && u[len] >= 0x80 && u[len] < 0xC0)
			len++;
	return len;
}

/*
** Map the Unicode spellings onto the ASCII table: µ and μ (micro, Greek mu)
** to 'u', Ω (and the ohm sign) to "ohm", ° to "deg" (so °C is degC).
** Returns 0 when the result does not fit: such a symbol is unknown anyway.
*/
static int normalise_symbol(const char *s, int len, char *out, size_t n)
{
	size_t k = 0;
	for (int i = 0; i < len;) {
		const unsigned char *u = (const unsigned char *)s + i;
		const char *rep = NULL;
		int skip = 1;
		if ((u[0] == 0xC2 && u[1] == 0xB5) || (u[0] == 0xCE && u[1] == 0xBC))
			rep = "u", skip = 2;
		else if (u[0] == 0xCE && u[1] == 0xA9)
			rep = "ohm", skip = 2;
		else if (u[0] == 0xE2 && u[1] == 0x84 && u[2] == 0xA6)
			rep = "ohm", skip = 3;
		else if (u[0] == 0xC2 && u[1] == 0xB0)
			rep = "deg", skip = 2;
		if (skip > len - i)
			rep = NULL, skip = 1;
		if (rep == NULL) {
			if (k + 1 >= n)
				return 0;
			out[k++] = s[i];
		} else {
			for (; *rep != '\0'; rep++) {
				if (k + 1 >= n)
					return 0;
				out[k++] = *rep;
			}
		}
		i += skip;
	}
	out[k] = '\0';
	return 1;
}

static int lower(int c)
{
	return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c;
}

static int strcaseeq(const char *a, const char *b)
{
	for (; *a != '\0' && *b != '\0'; a++, b++)
		if (lower((unsigned char)*a) != lower((unsigned char)*b))
			return 0;
	return *a == *b;
}

static int split_product(const char *sym, char *out, size_t n);

/*
** The nearest known symbol, for "did you mean": a case-insensitive match
** first (the usual slip is "Mpa"), else the closest by edit distance when
** it is close enough to be a plausible typo rather than a guess.
*/
static const char *suggest(const char *sym, char *split, size_t n)
{
	int best = 1000, len = (int)strlen(sym);
	const char *hit = NULL;
	for (int i = 0; i < EHA_NUNITS; i++)
		if (strcaseeq(sym, eha_units[i].sym))
			return eha_units[i].sym;
	if (split_product(sym, split, n))
		return split;
	for (int i = 0; i < EHA_NUNITS; i++) {
		int d = eha_edit_distance(sym, eha_units[i].sym);
		if (d < best)
			best = d, hit = eha_units[i].sym;
	}
	if (best <= (len <= 3 ? 1 : 2) && best < len)
		return hit;
	return NULL;
}

static const eha_unit *lookup(const char *sym)
{
	for (int i = 0; i < EHA_NUNITS; i++)
		if (strcmp(sym, eha_units[i].sym) == 0)
			return &eha_units[i];
	return NULL;
}

/* a known symbol that may stand in a product (not a refused one) */
static const eha_unit *lookup_usable(const char *sym, size_t len)
{
	char buf[EHA_SYM_MAX + 1];
	if (len == 0 || len > EHA_SYM_MAX)
		return NULL;
	memcpy(buf, sym, len);
	buf[len] = '\0';
	const eha_unit *u = lookup(buf);
	return u && !u->refuse ? u : NULL;
}

/*
** "kNm" is almost always kN times m written without the space: a product
** of two or three known symbols is a better guess than the nearest single
** symbol ("km").  The longest first symbol wins ("mms": "mm s", not
** "m ms"); out gets the symbols joined by spaces.  1 when found.
*/
static int split_product(const char *sym, char *out, size_t n)
{
	size_t len = strlen(sym);
	for (size_t a = len - 1; a >= 1 && a < len; a--) {
		if (!lookup_usable(sym, a))
			continue;
		if (lookup_usable(sym + a, len - a)) {
			snprintf(out, n, "%.*s %s", (int)a, sym, sym + a);
			return 1;
		}
		for (size_t b = len - a - 1; b >= 1 && a + b < len; b--)
			if (lookup_usable(sym + a, b) && lookup_usable(sym + a + b, len - a - b)) {
				snprintf(out, n, "%.*s %.*s %s", (int)a, sym, (int)b, sym + a, sym + a + b);
				return 1;
			}
	}
	return 0;
}

/* the exponent after a symbol: ^n, ^-n, -n, n, or superscripts; 1 if none */
static int parse_exponent(eha_parser *ps, int *ex)
{
	const unsigned char *u;
	int sign = 1, val = 0, caret = 0, digits = 0;

	if (*ps->p == '^')
		caret = 1, ps->p++;
	if (caret && (*ps->p == '+' || *ps->p == '-')) {
		sign = *ps->p == '-' ? -1 : 1;
		ps->p++;
	} else if (!caret && *ps->p == '-' && is_digit((unsigned char)ps->p[1])) {
		sign = -1;
		ps->p++;
	}
	while (is_digit((unsigned char)*ps->p)) {
		val = val * 10 + (*ps->p - '0');
		ps->p++;
		if (val > EHA_EXP_MAX)
			return eha_err_set(ps->err, "exponent too large in '%.*s' (at most %d)",
					   EHA_TEXT_SHOW, ps->text, EHA_EXP_MAX);
		digits++;
	}
	if (digits) {
		*ex = sign * val;
		return 0;
	}
	if (caret)
		return eha_err_set(ps->err, "missing exponent after '^' in '%.*s'",
				   EHA_TEXT_SHOW, ps->text);
	/* superscripts: an optional ⁻ then one of ¹ ² ³ */
	u = (const unsigned char *)ps->p;
	if (u[0] == 0xE2 && u[1] == 0x81 && u[2] == 0xBB)
		sign = -1, u += 3;
	if (u[0] == 0xC2 && (u[1] == 0xB9 || u[1] == 0xB2 || u[1] == 0xB3)) {
		*ex = sign * (u[1] == 0xB9 ? 1 : u[1] == 0xB2 ? 2 : 3);
		ps->p = (const char *)u + 2;
		return 0;
	}
	if (sign < 0)
		return eha_err_set(ps->err, "missing exponent after '⁻' in '%.*s'",
				   EHA_TEXT_SHOW, ps->text);
	*ex = 1;
	return 0;
}

/* one unit symbol with its exponent, multiplied in with sign +1 or -1 */
static int parse_factor(eha_parser *ps, int sign)
{
	const char *s = ps->p;
	char norm[EHA_SYM_MAX + 1];
	const eha_unit *u = NULL;
	int len = 0, c, ex = 0, e[5];

	while ((c = symbol_char(s + len)) > 0)
		len += c;
	if (len == 0) {
		if (*s == '\0')
			return eha_err_set(ps->err, "missing unit at the end of '%.*s'",
					   EHA_TEXT_SHOW, ps->text);
		return eha_err_set(ps->err, "expected a unit symbol at '%.20s' in '%.*s'",
				   s, EHA_TEXT_SHOW, ps->text);
	}
	/* a symbol whose normalised form does not fit is unknown, and has no suggestion: norm
	   holds only what normalise_symbol terminated */
	int fits = normalise_symbol(s, len, norm, sizeof norm);
	if (fits)
		u = lookup(norm);
	if (u == NULL) {
		char split[3 * EHA_SYM_MAX + 3];
		const char *hint = fits ? suggest(norm, split, sizeof split) : NULL;
		if (hint != NULL)
			return eha_err_set(ps->err, "unknown unit '%.*s' in '%.*s' (did you mean '%s'?)",
					   len > EHA_SYM_MAX ? EHA_SYM_MAX : len, s,
					   EHA_TEXT_SHOW, ps->text, hint);
		return eha_err_set(ps->err, "unknown unit '%.*s' in '%.*s'",
				   len > EHA_SYM_MAX ? EHA_SYM_MAX : len, s,
				   EHA_TEXT_SHOW, ps->text);
	}
	if (u->refuse != NULL)
		return eha_err_set(ps->err, "'%.*s': %s", EHA_TEXT_SHOW, ps->text, u->refuse);
	ps->p = s + len;
	if (parse_exponent(ps, &ex))
		return -1;
	ex *= sign;
	e[0] = u->dim.m, e[1] = u->dim.kg, e[2] = u->dim.s, e[3] = u->dim.A, e[4] = u->dim.K;
	for (int k = 0; k < 5; k++) {
		ps->e[k] += ex * e[k];
		if (ps->e[k] > 127 || ps->e[k] < -127)
			return eha_err_set(ps->err, "exponent overflow in '%.*s'",
					   EHA_TEXT_SHOW, ps->text);
	}
	ps->f *= pow(u->factor, ex);
	ps->hz |= u->hz;
	return 0;
}

/*
** Factors joined by '*', '.', a middle dot, or whitespace.  Stops (without
** error) at the first thing that cannot continue the product: '/', ')',
** the end, or garbage that the caller reports with its context.
*/
static int parse_product(eha_parser *ps, int sign)
{
	for (;;) {
		int ws, op;
		if (parse_factor(ps, sign))
			return -1;
		ws = skip_ws(ps);
		if (*ps->p == '*' || *ps->p == '.') {
			ps->p++;
			skip_ws(ps);
			continue;
		}
		op = utf8_dot(ps->p);
		if (op > 0) {
			ps->p += op;
			skip_ws(ps);
			continue;
		}
		if (ws && symbol_char(ps->p) > 0)
			continue;
		return 0;
	}
}

/* the unit expression at ps->p: [product | 1] [ '/' (product | '(' product ')') ] */
static int parse_expression(eha_parser *ps)
{
	const char *p = ps->p;
	if (*p == '1') {	/* "1/s" */
		p++;
		while (*p == ' ' || *p == '\t')
			p++;
	}
	if (*ps->p == '1' && *p == '/')
		ps->p = p;
	else if (parse_product(ps, 1))
		return -1;
	skip_ws(ps);
	if (*ps->p == '/') {
		ps->p++;
		skip_ws(ps);
		if (*ps->p == '(') {
			ps->p++;
			skip_ws(ps);
			if (parse_product(ps, -1))
				return -1;
			skip_ws(ps);
			if (*ps->p != ')')
				return eha_err_set(ps->err, "missing ')' in '%.*s'",
						   EHA_TEXT_SHOW, ps->text);
			ps->p++;
		} else if (parse_product(ps, -1)) {
			return -1;
		}
		skip_ws(ps);
		if (*ps->p == '/')
			return eha_err_set(ps->err, "more than one '/' in '%.*s': "
					   "put the denominator in parentheses, e.g. 'm^5/(N*s)'",
					   EHA_TEXT_SHOW, ps->text);
	}
	if (*ps->p != '\0' && symbol_char(ps->p) > 0)
		return eha_err_set(ps->err, "missing '*' or space before '%.20s' in '%.*s'",
				   ps->p, EHA_TEXT_SHOW, ps->text);
	if (*ps->p != '\0')
		return eha_err_set(ps->err, "unexpected '%.20s' in '%.*s'",
				   ps->p, EHA_TEXT_SHOW, ps->text);
	return 0;
}

/* is [p, end) exactly "degC" or "°C" followed by nothing but whitespace? */
static int whole_degc(const char *p)
{
	const char *rest = NULL;
	if (strncmp(p, "degC", 4) == 0)
		rest = p + 4;
	else if (strncmp(p, "\xC2\xB0" "C", 3) == 0)
		rest = p + 3;
	if (rest == NULL)
		return 0;
	while (*rest == ' ' || *rest == '\t' || *rest == '\n' || *rest == '\r')
		rest++;
	return *rest == '\0';
}

/*
** The "C" locale for numbers, made once: strtod follows LC_NUMERIC, and
** after a front end's setlocale(LC_ALL, "") a German locale would read
** "0.5 m" as 0 and refuse it (or "0,5" as 0.5).  Numbers in ehalab's text
** are always written with '.'.
*/
static locale_t c_numeric;
static pthread_once_t c_numeric_once = PTHREAD_ONCE_INIT;

static void make_c_numeric(void)
{
	c_numeric = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
}

static double strtod_c(const char *s, char **end)
{
	pthread_once(&c_numeric_once, make_c_numeric);
	if (c_numeric == (locale_t)0)
		return strtod(s, end);     /* no memory for a locale: the process's own */
	locale_t old = uselocale(c_numeric);
	double v = strtod(s, end);
	uselocale(old);
	return v;
}

int eha_units_parse(const char *text, eha_quantity *q, eha_err *err)
{
	eha_parser ps = { text, text, { 0, 0, 0, 0, 0 }, 1.0, 0, err };
	eha_quantity r = { 0.0, D_NONE, 0, 0, 0 };
	char *end;
	double v;

	if (text == NULL)
		return eha_err_set(err, "no value given");
	skip_ws(&ps);
	if (*ps.p == '\0')
		return eha_err_set(err, "empty value: expected a number with an optional unit, e.g. '28 MPa'");
	v = strtod_c(ps.p, &end);
	if (end == ps.p)
		return eha_err_set(err, "'%.*s' does not start with a number", EHA_TEXT_SHOW, text);
	if (!isfinite(v))
		return eha_err_set(err, "'%.*s': must be a finite number", EHA_TEXT_SHOW, text);
	ps.p = end;
	skip_ws(&ps);
	if (*ps.p == '\0') {
		r.value = v;
		r.bare = 1;
	} else if (whole_degc(ps.p)) {
		r.value = v + 273.15;
		r.dim = EHA_DIM_TEMPERATURE;
	} else {
		if (parse_expression(&ps))
			return -1;
		r.value = v * ps.f;
		/* a scale below the doubles ("1 um^72" = 1e-432 m^72) is no zero */
		if (v != 0.0 && (ps.f == 0.0 || r.value == 0.0))
			return eha_err_set(err, "'%.*s' is out of range in SI units (its scale underflows)",
					   EHA_TEXT_SHOW, text);
		r.dim.m = (signed char)ps.e[0];
		r.dim.kg = (signed char)ps.e[1];
		r.dim.s = (signed char)ps.e[2];
		r.dim.A = (signed char)ps.e[3];
		r.dim.K = (signed char)ps.e[4];
		r.has_hz = (ps.hz & 1) != 0;
		r.has_angle = (ps.hz & 2) != 0;
	}
	if (!isfinite(r.value))
		return eha_err_set(err, "'%.*s' is out of range in SI units", EHA_TEXT_SHOW, text);
	/* below DBL_MIN a double has lost its precision: an underflow or a typo */
	if (fpclassify(r.value) == FP_SUBNORMAL)
		return eha_err_set(err, "'%.*s' is subnormal in SI units (below 2.2e-308): no physical value",
				   EHA_TEXT_SHOW, text);
	if (q != NULL)
		*q = r;
	return 0;
}

/* "a length (m)", "an energy or torque (J)", "of dimension m^4", "dimensionless" */
static void describe(eha_dim d, int given, char *buf, size_t n)
{
	const char *name = eha_dim_name(d);
	char unit[64];
	if (given && eha_dim_eq(d, EHA_DIM_NONE)) {
		snprintf(buf, n, "dimensionless");
		return;
	}
	if (eha_dim_eq(d, EHA_DIM_NONE)) {
		snprintf(buf, n, "a dimensionless number");
		return;
	}
	eha_dim_format(d, unit, sizeof unit);
	if (name == NULL)
		snprintf(buf, n, "%sdimension %s", given ? "of " : "", unit);
	else
		snprintf(buf, n, "%s %s (%s)", strchr("aeiou", name[0]) ? "an" : "a", name, unit);
}

int eha_units_convert(const char *text, eha_dim expected, double *si, eha_err *err)
{
	eha_quantity q;
	char given[128], want[128];

	if (eha_units_parse(text, &q, err))
		return -1;
	if (!q.bare && !eha_dim_eq(q.dim, expected)) {
		describe(q.dim, 1, given, sizeof given);
		describe(expected, 0, want, sizeof want);
		return eha_err_set(err, "'%.*s' is %s, expected %s", EHA_TEXT_SHOW, text, given, want);
	}
	if (si != NULL)
		*si = q.value;
	return 0;
}
