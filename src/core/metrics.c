/*
** metrics.c -- step metrics, integrals and the single-bin DFT.  See
** metrics.h for the definitions; the code follows them literally.
*/
#include "core/metrics.h"

#include <math.h>
#include <stddef.h>

#define EHA_PI 3.14159265358979323846

void eha_stepinfo_defaults(eha_stepinfo_opts *o)
{
	o->settle_frac = 0.02;
	o->rise_lo = 0.1;
	o->rise_hi = 0.9;
	o->rule = EHA_SETTLE_STEP;
}

/*
** The response from the step on, without copying: point 0 is (t_step,
** y(t_step)) interpolated, point k >= 1 is sample k0 + k - 1 (the samples
** strictly after t_step).
*/
typedef struct eha_view {
	const double *t, *y;
	int k0, m;
	double ts, ys;
} eha_view;

static double vt(const eha_view *v, int k)
{
	return k == 0 ? v->ts : v->t[v->k0 + k - 1];
}

static double vy(const eha_view *v, int k)
{
	return k == 0 ? v->ys : v->y[v->k0 + k - 1];
}

/* time where u = (y - yi)/step first reaches level, interpolated; -1 if never */
static int first_reach(const eha_view *v, double yi, double step, double level, double *tc)
{
	for (int k = 0; k < v->m; k++) {
		double u = (vy(v, k) - yi) / step;
		if (u >= level) {
			if (k == 0) {
				*tc = vt(v, 0);
			} else {
				double up = (vy(v, k - 1) - yi) / step;
				*tc = vt(v, k - 1) + (level - up) / (u - up) * (vt(v, k) - vt(v, k - 1));
			}
			return k;
		}
	}
	return -1;
}

/*
** Vertex of the parabola through three points around a sampled maximum,
** on non-uniform t; falls back to the middle sample when degenerate and is
** kept within the outer two samples.
*/
static double parabola_vertex(double t0, double d0, double t1, double d1, double t2, double d2)
{
	double a = t1 - t0, b = t1 - t2;
	double den = a * (d1 - d2) - b * (d1 - d0);
	double tv;
	if (den == 0.0)
		return t1;
	tv = t1 - 0.5 * (a * a * (d1 - d2) - b * b * (d1 - d0)) / den;
	if (!(tv >= t0 && tv <= t2))
		return t1;
	return tv;
}

int eha_stepinfo_compute(const double *t, const double *y, int n, double t_step, double y_init,
			 double y_final, double reference, const eha_stepinfo_opts *o,
			 eha_stepinfo *out, eha_err *err)
{
	eha_stepinfo_opts def;
	eha_view v;
	eha_stepinfo r;
	double step, band, umax, umin, dmax, tlo = 0.0, thi = 0.0;
	int k, khi, kpk;

	if (o == NULL) {
		eha_stepinfo_defaults(&def);
		o = &def;
	}
	if (t == NULL || y == NULL || out == NULL)
		return eha_err_set(err, "stepinfo: missing samples");
	if (n < 2)
		return eha_err_set(err, "stepinfo: needs at least 2 samples, got %d", n);
	if (!(o->settle_frac > 0 && o->settle_frac < 1))
		return eha_err_set(err, "stepinfo: settling fraction %g must be in (0, 1)", o->settle_frac);
	if (!(o->rise_lo >= 0 && o->rise_lo < o->rise_hi && o->rise_hi <= 1))
		return eha_err_set(err, "stepinfo: rise levels %g, %g must satisfy 0 <= lo < hi <= 1",
				   o->rise_lo, o->rise_hi);
	for (int i = 0; i < n; i++) {
		if (!isfinite(t[i]) || !isfinite(y[i]))
			return eha_err_set(err, "stepinfo: sample %d (t = %g, y = %g) is not finite", i, t[i], y[i]);
		if (i > 0 && !(t[i] > t[i - 1]))
			return eha_err_set(err, "stepinfo: times must be strictly increasing, "
					   "but t[%d] = %.10g follows t[%d] = %.10g", i, t[i], i - 1, t[i - 1]);
	}
	if (!(t_step >= t[0] && t_step < t[n - 1]))
		return eha_err_set(err, "stepinfo: step time %g is outside the samples [%g, %g)",
				   t_step, t[0], t[n - 1]);

	/* k0 = first sample strictly after t_step (exists: t_step < t[n-1]) */
	for (k = 0; t[k] <= t_step; k++)
		;
	v.t = t, v.y = y, v.k0 = k, v.m = 1 + n - k, v.ts = t_step;
	v.ys = y[k - 1] + (t_step - t[k - 1]) / (t[k] - t[k - 1]) * (y[k] - y[k - 1]);

	r.initial_value = isnan(y_init) ? v.ys : y_init;
	r.final_value = isnan(y_final) ? y[n - 1] : y_final;
	step = r.final_value - r.initial_value;
	if (!isfinite(step))
		return eha_err_set(err, "stepinfo: initial value %g or final value %g is not finite",
				   r.initial_value, r.final_value);
	if (step == 0.0)
		return eha_err_set(err, "stepinfo: step size is zero (initial and final value %g)",
				   r.initial_value);
	r.steady_state_error = reference - r.final_value;

	/* rise */
	khi = first_reach(&v, r.initial_value, step, o->rise_hi, &thi);
	r.rose = khi >= 0;
	r.rise_time = NAN;
	if (r.rose) {	/* reaching hi implies having reached lo, no later */
		first_reach(&v, r.initial_value, step, o->rise_lo, &tlo);
		r.rise_time = thi - tlo;
	}

	/* extremes: normalised excursions and the peak */
	umax = -INFINITY, umin = INFINITY, dmax = -1.0, kpk = 0;
	for (k = 0; k < v.m; k++) {
		double u = (vy(&v, k) - r.initial_value) / step;
		double d = fabs(vy(&v, k) - r.initial_value);
		if (u > umax)
			umax = u;
		if (u < umin)
			umin = u;
		if (d > dmax)
			dmax = d, kpk = k;
	}
	r.overshoot = umax > 1 ? 100.0 * (umax - 1) : 0.0;
	r.undershoot = umin < 0 ? -100.0 * umin : 0.0;
	r.peak = vy(&v, kpk);
	r.peak_time = vt(&v, kpk);
	if (kpk > 0 && kpk < v.m - 1)
		r.peak_time = parabola_vertex(vt(&v, kpk - 1), fabs(vy(&v, kpk - 1) - r.initial_value),
					      vt(&v, kpk), dmax,
					      vt(&v, kpk + 1), fabs(vy(&v, kpk + 1) - r.initial_value));
	r.peak_time -= t_step;

	/* settling min / max after the rise */
	r.settling_min = r.settling_max = NAN;
	if (r.rose) {
		r.settling_min = INFINITY, r.settling_max = -INFINITY;
		for (k = khi; k < v.m; k++) {
			double yk = vy(&v, k);
			if (yk < r.settling_min)
				r.settling_min = yk;
			if (yk > r.settling_max)
				r.settling_max = yk;
		}
	}

	/* settling: the last sample outside the band, then its exit crossing */
	if (o->rule == EHA_SETTLE_PEAK_ERROR) {
		double emax = 0.0;
		for (k = 0; k < v.m; k++)
			if (fabs(vy(&v, k) - r.final_value) > emax)
				emax = fabs(vy(&v, k) - r.final_value);
		band = o->settle_frac * emax;
	} else {
		band = o->settle_frac * fabs(step);
	}
	for (k = v.m - 1; k >= 0 && fabs(vy(&v, k) - r.final_value) <= band; k--)
		;
	if (k < 0) {
		r.settled = 1;
		r.settling_time = 0.0;
	} else if (k == v.m - 1) {
		r.settled = 0;
		r.settling_time = NAN;
	} else {
		double y0 = vy(&v, k), y1 = vy(&v, k + 1);
		double edge = r.final_value + (y0 > r.final_value ? band : -band);
		r.settled = 1;
		r.settling_time = vt(&v, k) + (edge - y0) / (y1 - y0) * (vt(&v, k + 1) - vt(&v, k)) - t_step;
	}

	*out = r;
	return 0;
}

double eha_trapz(const double *t, const double *y, int n)
{
	double s = 0.0;
	for (int i = 1; i < n; i++)
		s += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
	return s;
}

double eha_mean(const double *t, const double *y, int n)
{
	if (n < 1)
		return NAN;
	if (n == 1)
		return y[0];
	return eha_trapz(t, y, n) / (t[n - 1] - t[0]);
}

/*
** Each sample segment is clipped to the window [ta, tb] with y linearly
** interpolated at the cut, so the window need not fall on samples and the
** same code serves uniform and non-uniform time bases.
*/
int eha_dft_bin(const double *t, const double *y, int n, double freq, double t_from,
		double *amp, double *phase)
{
	double ta, tb, periods, w, sc = 0.0, ss = 0.0, a, b;

	if (t == NULL || y == NULL || n < 2 || !(freq > 0) || !isfinite(freq) || isnan(t_from))
		return -1;
	ta = t_from > t[0] ? t_from : t[0];
	if (!(ta < t[n - 1]))
		return -1;
	periods = floor((t[n - 1] - ta) * freq + 1e-9);
	if (periods < 1)
		return -1;
	tb = ta + periods / freq;
	if (tb > t[n - 1])
		tb = t[n - 1];
	w = 2.0 * EHA_PI * freq;
	for (int i = 1; i < n; i++) {
		double t0 = t[i - 1], t1 = t[i], y0 = y[i - 1], y1 = y[i];
		double ca, cb, ya, yb;
		if (t1 <= ta || t0 >= tb)
			continue;
		ca = t0 > ta ? t0 : ta;
		cb = t1 < tb ? t1 : tb;
		ya = y0 + (ca - t0) / (t1 - t0) * (y1 - y0);
		yb = y0 + (cb - t0) / (t1 - t0) * (y1 - y0);
		sc += 0.5 * (ya * cos(w * ca) + yb * cos(w * cb)) * (cb - ca);
		ss += 0.5 * (ya * sin(w * ca) + yb * sin(w * cb)) * (cb - ca);
	}
	/* y = A sin(wt + p) = A cos p sin wt + A sin p cos wt */
	a = 2.0 * sc / (tb - ta);	/* A sin p */
	b = 2.0 * ss / (tb - ta);	/* A cos p */
	if (amp != NULL)
		*amp = hypot(a, b);
	if (phase != NULL)
		*phase = atan2(a, b);
	return 0;
}
