/*
** table.c -- lookup tables.  Evaluation assumes a table that passed its
** _check function; it still never reads outside the arrays for n >= 1.
*/
#include "core/table.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>

int eha_table_check_axis(const char *axis_name, const double *x, int n, eha_err *err)
{
	const char *a = axis_name != NULL ? axis_name : "x";
	if (x == NULL || n < 2)
		return eha_err_set(err, "axis '%s': needs at least 2 breakpoints, got %d",
				   a, x == NULL ? 0 : n);
	/* indices in messages are 1-based: the tables come from Lua lists */
	for (int i = 0; i < n; i++) {
		if (!isfinite(x[i]))
			return eha_err_set(err, "axis '%s': breakpoint %d is %g, must be a finite number",
					   a, i + 1, x[i]);
		if (i > 0 && !(x[i] > x[i - 1]))
			return eha_err_set(err, "axis '%s': breakpoints must be strictly increasing, "
					   "but [%d] = %.10g follows [%d] = %.10g", a, i + 1, x[i], i, x[i - 1]);
	}
	return 0;
}

int eha_table1_check(const char *name, const eha_table1 *t, eha_err *err)
{
	const char *nm = name != NULL ? name : "table";
	if (t == NULL)
		return eha_err_set(err, "table '%s': missing", nm);
	if (eha_table_check_axis(nm, t->x, t->n, err))
		return -1;
	if (t->y == NULL)
		return eha_err_set(err, "table '%s': no values", nm);
	for (int i = 0; i < t->n; i++)
		if (!isfinite(t->y[i]))
			return eha_err_set(err, "table '%s': value %d is %g, must be a finite number",
					   nm, i + 1, t->y[i]);
	return 0;
}

int eha_table2_check(const char *name, const eha_table2 *t, eha_err *err)
{
	const char *nm = name != NULL ? name : "table";
	char axis[128];
	if (t == NULL)
		return eha_err_set(err, "table '%s': missing", nm);
	snprintf(axis, sizeof axis, "%s x", nm);
	if (eha_table_check_axis(axis, t->x, t->nx, err))
		return -1;
	snprintf(axis, sizeof axis, "%s y", nm);
	if (eha_table_check_axis(axis, t->y, t->ny, err))
		return -1;
	if (t->z == NULL)
		return eha_err_set(err, "table '%s': no values", nm);
	for (int i = 0; i < t->nx; i++)
		for (int j = 0; j < t->ny; j++)
			if (!isfinite(t->z[i * t->ny + j]))
				return eha_err_set(err, "table '%s': value [%d][%d] is %g, must be a finite number",
						   nm, i + 1, j + 1, t->z[i * t->ny + j]);
	return 0;
}

/*
** Index i of the interval [x[i], x[i+1]] holding v, with v already clamped
** to [x[0], x[n-1]] and n >= 2: the last i with x[i] <= v, capped at n-2.
*/
static int interval(const double *x, int n, double v)
{
	int lo = 0, hi = n - 1;
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (x[mid] <= v)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

/* clamp v into [x[0], x[n-1]]; a NaN stays NaN and propagates */
static double clamp_axis(const double *x, int n, double v)
{
	if (v < x[0])
		return x[0];
	if (v > x[n - 1])
		return x[n - 1];
	return v;
}

double eha_table1_eval(const eha_table1 *t, double x)
{
	int i;
	double w;
	if (t->n < 1)
		return NAN;
	if (t->n == 1)
		return t->y[0];
	x = clamp_axis(t->x, t->n, x);
	if (isnan(x))
		return NAN;
	i = interval(t->x, t->n, x);
	w = (x - t->x[i]) / (t->x[i + 1] - t->x[i]);
	return t->y[i] + w * (t->y[i + 1] - t->y[i]);
}

double eha_table2_eval(const eha_table2 *t, double x, double y)
{
	int i, j, ny = t->ny;
	double u, v, z00, z01, z10, z11;
	if (t->nx < 2 || t->ny < 2)
		return t->nx >= 1 && t->ny >= 1 ? t->z[0] : NAN;
	x = clamp_axis(t->x, t->nx, x);
	y = clamp_axis(t->y, t->ny, y);
	if (isnan(x) || isnan(y))
		return NAN;
	i = interval(t->x, t->nx, x);
	j = interval(t->y, t->ny, y);
	u = (x - t->x[i]) / (t->x[i + 1] - t->x[i]);
	v = (y - t->y[j]) / (t->y[j + 1] - t->y[j]);
	z00 = t->z[i * ny + j];
	z01 = t->z[i * ny + j + 1];
	z10 = t->z[(i + 1) * ny + j];
	z11 = t->z[(i + 1) * ny + j + 1];
	return (1 - u) * ((1 - v) * z00 + v * z01) + u * ((1 - v) * z10 + v * z11);
}

/*
** Inverse by binary search on y; a decreasing y is searched as -y so that
** one search serves both directions.
*/
double eha_table1_inverse(const eha_table1 *t, double y, int *ok)
{
	int n = t->n, lo = 0, hi, dir;
	double ya, yb;

	if (ok != NULL)
		*ok = 0;
	if (n < 2 || isnan(y))
		return NAN;
	dir = t->y[1] > t->y[0] ? 1 : -1;
	for (int i = 1; i < n; i++)
		if (!(dir * (t->y[i] - t->y[i - 1]) > 0))
			return NAN;
	if (ok != NULL)
		*ok = 1;
	if (dir * y <= dir * t->y[0])
		return t->x[0];
	if (dir * y >= dir * t->y[n - 1])
		return t->x[n - 1];
	hi = n - 1;
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (dir * t->y[mid] <= dir * y)
			lo = mid;
		else
			hi = mid;
	}
	ya = t->y[lo];
	yb = t->y[lo + 1];
	return t->x[lo] + (y - ya) / (yb - ya) * (t->x[lo + 1] - t->x[lo]);
}
