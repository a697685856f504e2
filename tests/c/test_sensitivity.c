/*
** test_sensitivity.c -- Yang's sample-based sensitivity index
** (study/sensitivity.h) on outputs with known difference quotients:
**   linear     y = a + b x on [lo, hi]: every difference quotient over the
**              normalised parameter is b (hi - lo), so s = b (hi - lo) /
**              |a + b (lo + hi)/2|, exact up to rounding (1e-12);
**   quadratic  y = a + b u + c u^2 in the normalised u: the averaged
**              quotient is b + c (the quotients telescope), the sample mean
**              a + b/2 + c (2n - 1)/(6 (n - 1)) (sum of k^2), so
**              s = (b + c) / |that|, closed form (1e-12);
**   no effect  y = const: s = 0 exactly;
**   a negative output: the sign of s is the sign of the trend;
** and the mean and sample standard deviation over conditions, the checks
** (n < 2, a non-finite output, a zero mean).
*/
#include "tap.h"

#include "study/sensitivity.h"

#define NMAX 64

static double lin_index(double a, double b, double lo, double hi, int n)
{
	double y[NMAX], s;
	for (int k = 0; k < n; k++)
		y[k] = a + b * eha_sens_value(lo, hi, k, n);
	return eha_sens_index(y, n, &s, NULL) == 0 ? s : NAN;
}

static double quad_index(double a, double b, double c, int n)
{
	double y[NMAX], s;
	for (int k = 0; k < n; k++) {
		double u = eha_sens_sample(k, n);
		y[k] = a + b * u + c * u * u;
	}
	return eha_sens_index(y, n, &s, NULL) == 0 ? s : NAN;
}

static double quad_closed(double a, double b, double c, int n)
{
	return (b + c) / fabs(a + b / 2 + c * (2.0 * n - 1) / (6.0 * (n - 1)));
}

int main(void)
{
	char name[128];

	/* the samples */
	tap_near(eha_sens_sample(0, 5), 0.0, 0.0, "sample 1 of 5 is 0");
	tap_near(eha_sens_sample(4, 5), 1.0, 0.0, "sample 5 of 5 is 1");
	tap_near(eha_sens_value(2.0, 6.0, 2, 5), 4.0, 0.0, "sample 3 of 5 on [2, 6] is the middle, 4");
	tap_near(eha_sens_value(0.1, 0.7, 8, 9), 0.7, 0.0, "the last sample is hi exactly");

	/* linear: slope times the range over the mean */
	int ns[] = { 2, 3, 5, 9, 33 };
	for (int i = 0; i < 5; i++) {
		snprintf(name, sizeof name, "linear y = 1 + 3 x on [2, 6], n = %d: s = 12/13", ns[i]);
		tap_near(lin_index(1.0, 3.0, 2.0, 6.0, ns[i]), 12.0 / 13.0, 1e-12, name);
	}
	tap_near(lin_index(0.0, 2.5e-12, 1e-12, 3e-12, 5), 1.0, 1e-12,
	         "linear y = 2.5e-12 x on [1e-12, 3e-12]: s = range/middle = 1, whatever the magnitude");
	tap_near(lin_index(10.0, -4.0, 0.0, 1.0, 5), -4.0 / 8.0, 1e-12, "linear, falling: y = 10 - 4 x on [0, 1]: s = -0.5");

	/* quadratic: closed form */
	int nq[] = { 2, 3, 5, 9 };
	for (int i = 0; i < 4; i++) {
		snprintf(name, sizeof name, "quadratic y = 1 + u^2, n = %d: s = 1/(1 + (2n-1)/(6(n-1)))", nq[i]);
		tap_near(quad_index(1.0, 0.0, 1.0, nq[i]), quad_closed(1.0, 0.0, 1.0, nq[i]), 1e-12, name);
	}
	tap_near(quad_index(1.0, 0.0, 1.0, 5), 1.0 / 1.375, 1e-12, "quadratic y = 1 + u^2, n = 5: s = 1/1.375 = 0.72727...");
	tap_near(quad_index(2.0, -1.0, 3.0, 9), quad_closed(2.0, -1.0, 3.0, 9), 1e-12, "quadratic y = 2 - u + 3 u^2, n = 9");
	{
		/* y = x^2 on [1, 3], n = 3: samples 1, 4, 9; quotients 6 and 10 over u, mean 14/3: s = 8/(14/3) = 12/7 */
		double y[3], s;
		for (int k = 0; k < 3; k++) {
			double x = eha_sens_value(1.0, 3.0, k, 3);
			y[k] = x * x;
		}
		eha_sens_index(y, 3, &s, NULL);
		tap_near(s, 12.0 / 7.0, 1e-12, "y = x^2 on [1, 3], n = 3: s = 12/7");
	}

	/* no effect */
	{
		double y[5] = { 5, 5, 5, 5, 5 }, s = 1;
		int rc = eha_sens_index(y, 5, &s, NULL);
		tap_ok(rc == 0 && s == 0.0, "a parameter with no effect: s = 0 exactly (%g)", s);
	}
	/* negative output, rising: y = -(2 - u) = u - 2: quotient 1, |mean| 1.5 */
	tap_near(quad_index(-2.0, 1.0, 0.0, 5), 1.0 / 1.5, 1e-12,
	         "a negative output that rises: s = +2/3 (divided by |mean|)");

	/* conditions: mean and sample standard deviation */
	{
		double s3[3] = { 0.5, 1.0, 1.5 }, s4[4] = { 1, 2, 3, 4 }, s1[1] = { -0.7 }, mean, std;
		eha_sens_stats(s3, 3, &mean, &std);
		tap_near(mean, 1.0, 1e-15, "conditions {0.5, 1, 1.5}: mean 1");
		tap_near(std, 0.5, 1e-15, "conditions {0.5, 1, 1.5}: std 0.5 (m - 1)");
		eha_sens_stats(s4, 4, &mean, &std);
		tap_near(std, sqrt(5.0 / 3.0), 1e-15, "conditions {1, 2, 3, 4}: std sqrt(5/3)");
		eha_sens_stats(s1, 1, &mean, &std);
		tap_ok(mean == -0.7 && std == 0.0, "one condition: mean = its index, std = 0 (%g, %g)", mean, std);
	}

	/* the checks */
	{
		double y[5] = { -0.5, -0.25, 0, 0.25, 0.5 }, s;
		eha_err err = { "" };
		int rc = eha_sens_index(y, 5, &s, &err);
		tap_ok(rc < 0 && isnan(s), "a zero mean is refused (rc %d, s %g)", rc, s);
		tap_contains(err.msg, "mean over the 5 samples is 0", "... saying so");
		rc = eha_sens_index(y, 1, &s, &err);
		tap_ok(rc < 0, "one sample is refused");
		tap_contains(err.msg, "n = 1 samples, need at least 2", "... saying so");
		y[2] = NAN;
		rc = eha_sens_index(y, 5, &s, &err);
		tap_ok(rc < 0, "a NaN output is refused");
		tap_contains(err.msg, "sample 3 of 5 is nan", "... naming the sample");
	}
	return tap_done();
}
