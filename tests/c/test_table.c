/*
** test_table.c -- 1-D and 2-D lookup tables.  Expected values are worked by
** hand from the breakpoints (linear and bilinear interpolation are exact for
** the linear functions used here).
*/
#include "tap.h"

#include "core/table.h"

int main(void)
{
	eha_err e = { "" };
	int ok;

	/* 1-D, non-uniform breakpoints */
	static const double x1[] = { 0.0, 1.0, 3.0, 7.0 };
	static const double y1[] = { 10.0, 20.0, 0.0, 40.0 };
	eha_table1 t1 = { 4, x1, y1 };
	tap_ok(eha_table1_check("flow", &t1, &e) == 0, "valid 1-D table accepted");
	tap_near(eha_table1_eval(&t1, 0.0), 10.0, 1e-15, "1-D at first breakpoint");
	tap_near(eha_table1_eval(&t1, 0.25), 12.5, 1e-15, "1-D inside first interval");
	tap_near(eha_table1_eval(&t1, 1.0), 20.0, 1e-15, "1-D at inner breakpoint");
	tap_near(eha_table1_eval(&t1, 2.5), 5.0, 1e-15, "1-D inside second interval");
	tap_rel(eha_table1_eval(&t1, 6.0), 30.0, 1e-15, "1-D inside last interval");
	tap_near(eha_table1_eval(&t1, 7.0), 40.0, 1e-15, "1-D at last breakpoint");
	tap_near(eha_table1_eval(&t1, -5.0), 10.0, 1e-15, "1-D clamped below");
	tap_near(eha_table1_eval(&t1, 1e9), 40.0, 1e-15, "1-D clamped above");

	/* 2-D: z = 2 x + 3 y + 1 on a non-uniform grid, so bilinear is exact */
	static const double gx[] = { 0.0, 1.0, 4.0 };
	static const double gy[] = { -1.0, 0.0, 2.0, 5.0 };
	double gz[3 * 4];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 4; j++)
			gz[i * 4 + j] = 2 * gx[i] + 3 * gy[j] + 1;
	eha_table2 t2 = { 3, 4, gx, gy, gz };
	tap_ok(eha_table2_check("pump map", &t2, &e) == 0, "valid 2-D table accepted");
	tap_near(eha_table2_eval(&t2, 1.0, 2.0), 9.0, 1e-14, "2-D at a grid point");
	tap_near(eha_table2_eval(&t2, 2.5, 3.5), 2 * 2.5 + 3 * 3.5 + 1, 1e-14, "2-D inside a cell");
	tap_near(eha_table2_eval(&t2, 0.3, -0.2), 2 * 0.3 + 3 * -0.2 + 1, 1e-14, "2-D inside the first cell");
	tap_near(eha_table2_eval(&t2, -3.0, 1.0), 2 * 0.0 + 3 * 1.0 + 1, 1e-14, "2-D x clamped below");
	tap_near(eha_table2_eval(&t2, 9.0, 9.0), 2 * 4.0 + 3 * 5.0 + 1, 1e-14, "2-D both clamped above");
	/* a genuinely bilinear cell: z = x*y on the unit square */
	static const double ux[] = { 0.0, 1.0 };
	static const double uz[] = { 0.0, 0.0, 0.0, 1.0 };
	eha_table2 t3 = { 2, 2, ux, ux, uz };
	tap_near(eha_table2_eval(&t3, 0.5, 0.5), 0.25, 1e-15, "bilinear x*y at the centre");
	tap_near(eha_table2_eval(&t3, 0.2, 0.7), 0.14, 1e-15, "bilinear x*y off centre");

	/* refused axes and values */
	static const double unsorted[] = { 0.0, 1.0, 0.5, 2.0 };
	tap_ok(eha_table_check_axis("speed", unsorted, 4, &e) == -1, "unsorted axis refused");
	tap_contains(e.msg, "axis 'speed'", "message names the axis");
	tap_contains(e.msg, "[3] = 0.5 follows [2] = 1", "message names the 1-based index and values");
	static const double dup[] = { 0.0, 1.0, 1.0 };
	tap_ok(eha_table_check_axis("speed", dup, 3, &e) == -1, "repeated breakpoint refused");
	tap_contains(e.msg, "[3] = 1 follows [2] = 1", "repeated breakpoint message (1-based)");
	tap_ok(eha_table_check_axis("speed", x1, 1, &e) == -1, "one breakpoint refused");
	tap_contains(e.msg, "at least 2 breakpoints, got 1", "too-few message");
	static const double withnan[] = { 0.0, NAN, 2.0 };
	tap_ok(eha_table_check_axis("speed", withnan, 3, &e) == -1, "NaN breakpoint refused");
	tap_contains(e.msg, "breakpoint 2 is nan", "NaN message names the 1-based index");
	static const double ybad[] = { 1.0, INFINITY, 2.0, 3.0 };
	eha_table1 t4 = { 4, x1, ybad };
	tap_ok(eha_table1_check("flow", &t4, &e) == -1, "infinite 1-D value refused");
	tap_contains(e.msg, "value 2 is inf", "1-D value message (1-based)");
	gz[1 * 4 + 2] = NAN;
	tap_ok(eha_table2_check("pump map", &t2, &e) == -1, "NaN 2-D value refused");
	tap_contains(e.msg, "value [2][3] is nan", "2-D value message (1-based, as in Lua)");
	static const double gybad[] = { 0.0, 2.0, 1.0, 3.0 };
	eha_table2 t5 = { 3, 4, gx, gybad, uz };
	tap_ok(eha_table2_check("pump map", &t5, &e) == -1, "unsorted 2-D y axis refused");
	tap_contains(e.msg, "axis 'pump map y'", "2-D axis message names the axis");

	/* inverse */
	static const double ix[] = { 0.0, 1.0, 2.0, 4.0 };
	static const double iy[] = { 0.0, 10.0, 15.0, 35.0 };
	eha_table1 ti = { 4, ix, iy };
	tap_near(eha_table1_inverse(&ti, 12.5, &ok), 1.5, 1e-15, "inverse increasing");
	tap_ok(ok == 1, "inverse ok for increasing y");
	tap_near(eha_table1_inverse(&ti, 25.0, &ok), 3.0, 1e-15, "inverse last interval");
	tap_near(eha_table1_inverse(&ti, -1.0, &ok), 0.0, 1e-15, "inverse clamped below");
	tap_near(eha_table1_inverse(&ti, 99.0, &ok), 4.0, 1e-15, "inverse clamped above");
	tap_near(eha_table1_eval(&ti, eha_table1_inverse(&ti, 7.25, NULL)), 7.25, 1e-14, "eval(inverse(y)) = y");
	static const double dy[] = { 8.0, 4.0, 2.0, 0.0 };
	eha_table1 td = { 4, ix, dy };
	tap_near(eha_table1_inverse(&td, 3.0, &ok), 1.5, 1e-15, "inverse decreasing");
	tap_ok(ok == 1, "inverse ok for decreasing y");
	tap_near(eha_table1_inverse(&td, 10.0, &ok), 0.0, 1e-15, "inverse decreasing clamped");
	eha_table1 tn = { 4, x1, y1 };
	tap_ok(isnan(eha_table1_inverse(&tn, 5.0, &ok)) && ok == 0, "inverse refuses non-monotone y");

	return tap_done();
}
