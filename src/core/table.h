/*
** table.h -- 1-D and 2-D lookup tables (pump maps, motor curves, friction
** characteristics).  The caller owns the arrays; a table only points at them.
**
** Checking and evaluating are split on purpose: the _check functions run
** once when an actuator is built and report what is wrong; the _eval
** functions run in the ODE right-hand side and neither allocate nor report
** errors (binary search, linear / bilinear interpolation, clamped at the
** ends of each axis).
*/
#ifndef EHA_TABLE_H
#define EHA_TABLE_H

#include "core/err.h"

typedef struct eha_table1 {
	int n;
	const double *x, *y;
} eha_table1;

/* z[i*ny + j] = f(x[i], y[j]) */
typedef struct eha_table2 {
	int nx, ny;
	const double *x, *y, *z;
} eha_table2;

/* n >= 2, finite, strictly increasing; the message names the axis, the index and the values */
int eha_table_check_axis(const char *axis_name, const double *x, int n, eha_err *err);
/* axis check of t->x plus finite y values; name is used in the messages */
int eha_table1_check(const char *name, const eha_table1 *t, eha_err *err);
/* both axes plus finite z values */
int eha_table2_check(const char *name, const eha_table2 *t, eha_err *err);

/* linear; clamped to the end values outside the range */
double eha_table1_eval(const eha_table1 *t, double x);
/* bilinear; each coordinate clamped to its axis range */
double eha_table2_eval(const eha_table2 *t, double x, double y);
/* For a strictly monotone y (increasing or decreasing): the x with f(x) = y,
   clamped to the x range.  *ok = 0 (and NAN returned) when y is not strictly
   monotone; ok may be NULL.  O(n) for the monotonicity check: not for the RHS. */
double eha_table1_inverse(const eha_table1 *t, double y, int *ok);

#endif
