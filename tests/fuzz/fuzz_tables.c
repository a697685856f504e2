/*
** fuzz_tables.c -- lookup tables and the pump-map readers.
**
** The first byte picks the part:
**  even: the C tables (core/table.c).  Axes and values drawn from the input
**    (NaN, infinities, subnormals, repeats); a table that its _check accepts
**    must evaluate, anywhere, to a value within the range of its values (the
**    interpolation is linear/bilinear and clamped), and the inverse of a
**    strictly monotone 1-D table must map back to the asked y.  A table the
**    check refuses gets a message.
**  odd: the C side of eha.pump.map's normalisation and of the actuator
**    build (map_axis, read_map, map_size, load_map): a Lua script built from
**    the input gives flow, torque and speed maps of any shape (raw rows,
**    already normalised x/y/z, units tables, strings with units, junk
**    values, sizes that disagree), builds the 20 kN EHA of tests/lua/act.lua
**    with them, and rebuilds it from act:spec().  A Lua error is the right
**    answer to bad maps; a crash, a sanitizer report or a hang is a finding.
*/
#include <float.h>
#include <math.h>

#include "fuzz.h"
#include "core/table.h"

#define NMAX 16

static double vmin(const double *v, int n) { double m = v[0]; for (int i = 1; i < n; i++) m = fmin(m, v[i]); return m; }
static double vmax(const double *v, int n) { double m = v[0]; for (int i = 1; i < n; i++) m = fmax(m, v[i]); return m; }

static int within(double v, double lo, double hi)
{
	double tol = 1e-12 * fmax(fabs(lo), fabs(hi));
	return v >= lo - tol && v <= hi + tol;
}

static void c_tables(fuzz_rd *r)
{
	double x[NMAX], y[NMAX], z[NMAX * NMAX];
	eha_err err;
	int n = 1 + (int)(fuzz_u8(r) % NMAX);
	for (int i = 0; i < n; i++)
		x[i] = fuzz_num(r);
	for (int i = 0; i < n; i++)
		y[i] = fuzz_num(r);
	eha_table1 t1 = { n, x, y };
	err.msg[0] = '\0';
	if (eha_table1_check("t1", &t1, &err) == 0) {
		for (int k = 0; k < 4; k++) {
			double q = fuzz_num(r), v = eha_table1_eval(&t1, q);
			if (!isnan(q) && !within(v, vmin(y, n), vmax(y, n)))
				FUZZ_FAIL("table1 (n=%d) at %g gives %g outside [%g, %g]", n, q, v, vmin(y, n), vmax(y, n));
		}
		int up = 1, down = 1;
		for (int i = 1; i < n; i++) {
			up &= y[i] > y[i - 1];
			down &= y[i] < y[i - 1];
		}
		double want = fuzz_num(r);
		int ok = -1;
		double xi = eha_table1_inverse(&t1, want, &ok);
		/* a NaN target has no x: ok = 0 is the answer whatever the table */
		if (!isnan(want) && ok != (up || down))
			FUZZ_FAIL("table1_inverse: ok = %d for a table %s monotone", ok, up || down ? "strictly" : "not");
		double lo = vmin(y, n), hi = vmax(y, n);
		if (ok && want >= lo && want <= hi && isfinite(hi - lo)) {
			double back = eha_table1_eval(&t1, xi);
			if (!(fabs(back - want) <= 1e-9 * (hi - lo) + 1e-300))
				FUZZ_FAIL("table1_inverse(%g) = %g, which evaluates to %g", want, xi, back);
		}
	} else if (err.msg[0] == '\0')
		FUZZ_FAIL("table1_check refused without a message");

	int nx = 1 + (int)(fuzz_u8(r) % NMAX), ny = 1 + (int)(fuzz_u8(r) % NMAX);
	for (int i = 0; i < nx; i++)
		x[i] = fuzz_num(r);
	for (int j = 0; j < ny; j++)
		y[j] = fuzz_num(r);
	for (int k = 0; k < nx * ny; k++)
		z[k] = fuzz_num(r);
	eha_table2 t2 = { nx, ny, x, y, z };
	err.msg[0] = '\0';
	if (eha_table2_check("t2", &t2, &err) == 0) {
		for (int k = 0; k < 4; k++) {
			double qx = fuzz_num(r), qy = fuzz_num(r), v = eha_table2_eval(&t2, qx, qy);
			if (!isnan(qx) && !isnan(qy) && isfinite(vmax(z, nx * ny) - vmin(z, nx * ny)) &&
			    !within(v, vmin(z, nx * ny), vmax(z, nx * ny)))
				FUZZ_FAIL("table2 (%dx%d) at (%g, %g) gives %g outside [%g, %g]", nx, ny, qx, qy, v,
				          vmin(z, nx * ny), vmax(z, nx * ny));
		}
	} else if (err.msg[0] == '\0')
		FUZZ_FAIL("table2_check refused without a message");
}

/* ---------------------------------------------------------------- Lua side */

typedef struct buf {
	char *s;
	size_t len, cap;
} buf;

static void put(buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(buf *b, const char *fmt, ...)
{
	va_list ap;
	for (;;) {
		va_start(ap, fmt);
		int k = vsnprintf(b->s + b->len, b->cap - b->len, fmt, ap);
		va_end(ap);
		if (k < 0)
			abort();
		if ((size_t)k < b->cap - b->len) {
			b->len += (size_t)k;
			return;
		}
		b->cap = 2 * b->cap + (size_t)k + 64;
		b->s = realloc(b->s, b->cap);
		if (b->s == NULL)
			abort();
	}
}

/* a value of a map: a number, a string with units, or junk */
static void value(buf *b, fuzz_rd *r, const char *unit)
{
	unsigned t = fuzz_u8(r);
	double v = fuzz_num(r);
	switch (t % 12) {
	case 9: put(b, "\"%.17g %s\"", v, unit); return;
	case 10: put(b, "\"%.6g furlong\"", v); return;
	case 11: {
		static const char *junk[] = { "true", "{}", "'x'", "'5\\0 Pa'", "nil", "0/0", "-1/0", "math.maxinteger",
		                              "setmetatable({}, {__index = function() error('idx') end})", "'12'" };
		put(b, "%s", junk[(t / 12) % 10]);
		return;
	}
	}
	if (isnan(v))
		put(b, "(0/0)");
	else if (isinf(v))
		put(b, v > 0 ? "(1/0)" : "(-1/0)");
	else
		put(b, "%.17g", v);
}

/* a list of about n values, the axis mostly increasing so that the deeper checks are reached */
static void axis(buf *b, fuzz_rd *r, int n, double step, const char *unit)
{
	unsigned t = fuzz_u8(r);
	put(b, "{");
	for (int i = 0; i < n; i++) {
		if (t % 4 != 0)
			put(b, "%.17g,", step * i + (t % 4 == 3 ? fuzz_num(r) * 1e-3 : 0.0));
		else {
			value(b, r, unit);
			put(b, ",");
		}
	}
	put(b, "}");
}

static void one_map(buf *b, fuzz_rd *r, const char *name, const char *xn, const char *yn, const char *zn,
	const char *xu, const char *yu, const char *zu, double xs, double ys)
{
	unsigned form = fuzz_u8(r);
	int nx = (int)(fuzz_u8(r) % 11), ny = (int)(fuzz_u8(r) % 11);
	int rows = form & 32 ? (int)(fuzz_u8(r) % 12) : nx, cols = form & 64 ? (int)(fuzz_u8(r) % 12) : ny;
	put(b, "%s = ", name);
	switch (form % 5) {
	case 0:
		put(b, "nil,\n");
		return;
	case 1:   /* already normalised */
		put(b, "{ x = ");
		axis(b, r, nx, xs, xu);
		put(b, ", y = ");
		axis(b, r, ny, ys, yu);
		put(b, ", z = {");
		for (int k = 0; k < rows * cols; k++) {
			value(b, r, zu);
			put(b, ",");
		}
		put(b, "} },\n");
		return;
	default:  /* rows, maybe with units, maybe with an extra field */
		put(b, "{ %s = ", xn);
		axis(b, r, nx, xs, xu);
		put(b, ", %s = ", yn);
		axis(b, r, ny, ys, yu);
		put(b, ", %s = {", zn);
		for (int i = 0; i < rows; i++) {
			put(b, "{");
			for (int j = 0; j < cols; j++) {
				value(b, r, zu);
				put(b, ",");
			}
			put(b, "},");
		}
		put(b, "}");
		if (form % 5 == 3)
			put(b, ", units = { %s = \"%s\", %s = \"%s\" }", xn, form & 128 ? "rpm" : "kg", yn, form & 16 ? "bar" : "bar^99");
		if (form % 5 == 4)
			put(b, ", x = {1, 2}");
		put(b, " },\n");
	}
}

static void lua_maps(fuzz_rd *r)
{
	buf b = { malloc(4096), 0, 4096 };
	if (b.s == NULL)
		abort();
	put(&b, "local eha = require 'ehalab'\nlocal pump = {\n");
	one_map(&b, r, "flow_map", "speed", "pressure", "flow", "rad/s", "Pa", "m3/s", 25, 5e6);
	one_map(&b, r, "torque_map", "speed", "pressure", "torque", "rad/s", "Pa", "N*m", 25, 5e6);
	if (fuzz_u8(r) & 1)
		one_map(&b, r, "speed_map", "flow", "pressure", "speed", "m3/s", "Pa", "rad/s", 1e-4, 5e6);
	put(&b, "}\nlocal act = require 'act' { pump = pump }\n"
	        "local again = eha.actuator(act:spec())\n"
	        "return again\n");
	lua_State *L = fuzz_state(256, 2000, 5.0, NULL);
	char err[2048];
	fuzz_run(L, b.s, b.len, "=maps", err, sizeof err);
	if (getenv("FUZZ_SHOW")) {
		fwrite(b.s, 1, b.len, stderr);
		fprintf(stderr, "-> %s\n", err);
	}
	eha_lua_close(L);
	free(b.s);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_rd r = { data, size };
	if (fuzz_u8(&r) & 1)
		lua_maps(&r);
	else
		c_tables(&r);
	return 0;
}
