/*
** sensitivity.c -- Yang's sample-based sensitivity index (sensitivity.h).
*/
#include "study/sensitivity.h"

#include <math.h>

double eha_sens_sample(int k, int n)
{
	return (double)k / (double)(n - 1);
}

double eha_sens_value(double lo, double hi, int k, int n)
{
	if (k >= n - 1)
		return hi;
	return lo + (hi - lo) * eha_sens_sample(k, n);
}

int eha_sens_index(const double *y, int n, double *s, eha_err *err)
{
	*s = NAN;
	if (n < 2)
		return eha_err_set(err, "sensitivity: n = %d samples, need at least 2", n);
	double sum = 0.0, dq = 0.0;
	for (int k = 0; k < n; k++) {
		if (!isfinite(y[k]))
			return eha_err_set(err, "sensitivity: the output of sample %d of %d is %g, not a finite number", k + 1, n,
			                   y[k]);
		sum += y[k];
	}
	/* the difference quotients as the paper writes them (they telescope to
	   (y_n - y_1)/(xbar_n - xbar_1) on equidistant samples) */
	for (int k = 0; k + 1 < n; k++)
		dq += (y[k + 1] - y[k]) / (eha_sens_sample(k + 1, n) - eha_sens_sample(k, n));
	dq /= (double)(n - 1);
	double mean = sum / (double)n;
	if (!(fabs(mean) > 0.0))
		return eha_err_set(err, "sensitivity: the output's mean over the %d samples is 0, so the index "
		                   "(divided by it) is undefined", n);
	*s = dq / fabs(mean);
	return 0;
}

void eha_sens_stats(const double *s, int m, double *mean, double *std)
{
	double sum = 0.0;
	for (int j = 0; j < m; j++)
		sum += s[j];
	*mean = sum / (double)m;
	if (m < 2) {
		*std = 0.0;
		return;
	}
	double ss = 0.0;
	for (int j = 0; j < m; j++)
		ss += (s[j] - *mean) * (s[j] - *mean);
	*std = sqrt(ss / (double)(m - 1));
}
