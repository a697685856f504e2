/*
** bode_bound.c -- an upper bound on a Bode's gain and its verdict (see bode_bound.h).
*/
#include "study/bode_bound.h"

#include <math.h>
#include <stdio.h>

double eha_bode_upper_bound(double f, double corner_hz, double slope_db_per_decade, double level_db)
{
	if (!(f > 0.0) || !(corner_hz > 0.0))
		return NAN;
	return f <= corner_hz ? level_db : level_db + slope_db_per_decade * log10(f / corner_hz);
}

int eha_bode_upper_verdict(const double *f, const double *gain_db, const unsigned char *skip, int n,
                           const eha_bode_bound *b, eha_bode_verdict *v)
{
	v->checked = 0;
	v->pass = 0;
	v->worst = -1;
	v->freq = v->value = v->limit = NAN;
	v->margin = NAN;
	for (int i = 0; i < n; i++) {
		if (skip && skip[i])
			continue;
		double lim = eha_bode_upper_bound(f[i], b->corner_hz, b->slope_db, b->level_db);
		if (isnan(lim))
			continue;
		/* a gain that is not a number has no margin (test.lua: -math.huge) */
		double m = isfinite(gain_db[i]) ? lim - gain_db[i] : -INFINITY;
		if (v->checked == 0 || m < v->margin) {
			v->worst = i;
			v->freq = f[i];
			v->value = gain_db[i];
			v->limit = lim;
			v->margin = m;
		}
		v->checked++;
	}
	if (v->checked == 0)
		return -1;
	v->pass = v->margin >= 0.0;
	return 0;
}

int eha_bode_verdict_text(const eha_bode_verdict *v, const eha_bode_bound *b, char *buf, size_t n)
{
	if (v->checked == 0)
		return snprintf(buf, n, "no frequency to check");
	return snprintf(buf, n, "%s: worst at %.4g Hz: %.4g dB, <= %.4g dB at %.4g Hz (%g dB, %g dB/decade from %.4g Hz)",
	                v->pass ? "PASS" : "FAIL", v->freq, v->value, v->limit, v->freq, b->level_db, b->slope_db,
	                b->corner_hz);
}
