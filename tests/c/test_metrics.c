/*
** test_metrics.c -- step metrics, integrals and the DFT on densely sampled
** closed-form responses.  Reference values are closed-form:
**   first order 1 - exp(-t/tau):  rise 10-90 % = tau ln 9, 2 % settling = tau ln 50
**   second order (zeta, wn):      overshoot = 100 exp(-pi zeta/sqrt(1-zeta^2)),
**                                 peak time = pi/(wn sqrt(1-zeta^2))
**   (1-s)/(s+1)^2:                y = 1 - (1 + 2t) e^-t, minimum -(2 e^-0.5 - 1) at t = 0.5
** and, where no closed form exists (second-order rise time), bisection on
** the analytic response.
*/
#include "tap.h"

#include <stdlib.h>

#include "core/metrics.h"

#define PI 3.14159265358979323846
#define NMAX 200001

static double T[NMAX], Y[NMAX];

static double second_order(double t, double zeta, double wn)
{
	double wd = wn * sqrt(1 - zeta * zeta);
	return 1 - exp(-zeta * wn * t) / sqrt(1 - zeta * zeta) * sin(wd * t + acos(zeta));
}

/* first time in [a, b] where the (increasing there) 2nd-order response reaches level */
static double bisect_level(double level, double a, double b, double zeta, double wn)
{
	for (int i = 0; i < 200; i++) {
		double m = 0.5 * (a + b);
		if (second_order(m, zeta, wn) < level)
			a = m;
		else
			b = m;
	}
	return 0.5 * (a + b);
}

int main(void)
{
	eha_err e = { "" };
	eha_stepinfo si;
	eha_stepinfo_opts o;
	int n, rc;
	const double tau = 0.5, zeta = 0.3, wn = 10.0;

	eha_stepinfo_defaults(&o);
	tap_ok(o.settle_frac == 0.02 && o.rise_lo == 0.1 && o.rise_hi == 0.9 && o.rule == EHA_SETTLE_STEP,
	       "defaults 2 %%, 10-90 %%, step rule");

	/* first order, step at 0 */
	n = 100001;
	for (int i = 0; i < n; i++) {
		T[i] = 10.0 * i / (n - 1);
		Y[i] = 1 - exp(-T[i] / tau);
	}
	rc = eha_stepinfo_compute(T, Y, n, 0.0, NAN, 1.0, 1.0, NULL, &si, &e);
	tap_ok(rc == 0, "first order computed %s", e.msg);
	tap_near(si.rise_time, tau * log(9.0), 1e-6, "first order rise time = tau ln 9");
	tap_near(si.settling_time, tau * log(50.0), 1e-6, "first order settling = tau ln 50");
	tap_ok(si.rose && si.settled, "first order rose and settled");
	tap_near(si.overshoot, 0.0, 1e-12, "first order overshoot 0");
	tap_near(si.undershoot, 0.0, 1e-12, "first order undershoot 0");
	tap_near(si.settling_min, 0.9, 1e-4, "first order settling min at the 90 % level");
	tap_near(si.settling_max, 1 - exp(-20.0), 1e-12, "first order settling max");
	tap_near(si.initial_value, 0.0, 1e-15, "initial value taken at t_step");
	tap_near(si.steady_state_error, 0.0, 1e-15, "steady-state error");
	o.rule = EHA_SETTLE_PEAK_ERROR;
	eha_stepinfo_compute(T, Y, n, 0.0, NAN, 1.0, 1.0, &o, &si, &e);
	tap_near(si.settling_time, tau * log(50.0), 1e-6, "peak-error rule equals step rule without overshoot");
	eha_stepinfo_defaults(&o);

	/* same response with y_final from the last sample and a reference of 1.05 */
	eha_stepinfo_compute(T, Y, n, 0.0, NAN, NAN, 1.05, NULL, &si, &e);
	tap_near(si.final_value, 1 - exp(-20.0), 1e-15, "final value from the last sample");
	tap_near(si.steady_state_error, 0.05 + exp(-20.0), 1e-12, "steady-state error = reference - final");

	/* underdamped second order */
	n = 25001;
	for (int i = 0; i < n; i++) {
		T[i] = 5.0 * i / (n - 1);
		Y[i] = second_order(T[i], zeta, wn);
	}
	rc = eha_stepinfo_compute(T, Y, n, 0.0, NAN, 1.0, 1.0, NULL, &si, &e);
	tap_ok(rc == 0, "second order computed %s", e.msg);
	{
		double os = 100 * exp(-PI * zeta / sqrt(1 - zeta * zeta));
		double tp = PI / (wn * sqrt(1 - zeta * zeta));
		double t10 = bisect_level(0.1, 0.0, tp, zeta, wn), t90 = bisect_level(0.9, 0.0, tp, zeta, wn);
		double ts = si.settling_time;
		int inside = 1;
		tap_near(si.overshoot, os, 1e-3, "second order overshoot = 100 exp(-pi zeta/sqrt(1-zeta^2))");
		tap_near(si.peak_time, tp, 1e-6, "second order peak time = pi/wd (parabola refined)");
		tap_near(si.peak, 1 + os / 100, 1e-5, "second order peak value");
		tap_near(si.rise_time, t90 - t10, 1e-6, "second order rise time (bisection reference)");
		tap_near(fabs(second_order(ts, zeta, wn) - 1), 0.02, 1e-6, "settling time lies on the band edge");
		for (int i = 0; i < n; i++)
			if (T[i] > ts + 1e-9 && fabs(Y[i] - 1) > 0.02)
				inside = 0;
		tap_ok(si.settled && inside, "response stays in the band after the settling time %g", ts);
		tap_ok(ts > 1.0 && ts < 4 / (zeta * wn), "settling time %g below the envelope bound", ts);
		tap_near(si.settling_max, si.peak, 1e-15, "settling max is the peak");
	}

	/* negative step at t_step = 1 s: 5 -> 2 with a first-order lag */
	n = 80001;
	for (int i = 0; i < n; i++) {
		T[i] = 8.0 * i / (n - 1);
		Y[i] = T[i] < 1.0 ? 5.0 : 5.0 - 3.0 * (1 - exp(-(T[i] - 1.0) / tau));
	}
	rc = eha_stepinfo_compute(T, Y, n, 1.0, NAN, 2.0, 2.0, NULL, &si, &e);
	tap_ok(rc == 0, "negative step computed %s", e.msg);
	tap_near(si.rise_time, tau * log(9.0), 1e-6, "negative step rise time");
	tap_near(si.settling_time, tau * log(50.0), 1e-6, "negative step settling relative to t_step");
	tap_near(si.initial_value, 5.0, 1e-15, "negative step initial value");
	tap_near(si.overshoot, 0.0, 1e-12, "negative step overshoot 0");
	tap_near(si.peak, Y[n - 1], 1e-15, "negative step peak is the largest |y - y_init|");
	tap_near(si.settling_min, 2.0, 1e-4, "negative step settling min");
	tap_near(si.settling_max, 2.3, 1e-4, "negative step settling max at the 90 % level");

	/* negative underdamped step at t_step = 0.2 s between samples */
	n = 30001;
	for (int i = 0; i < n; i++) {
		T[i] = 6.0 * i / (n - 1) + 0.5 * 6.0 / (n - 1);
		Y[i] = T[i] < 0.2 ? 0.0 : -second_order(T[i] - 0.2, zeta, wn);
	}
	eha_stepinfo_compute(T, Y, n, 0.2, 0.0, -1.0, -1.0, NULL, &si, &e);
	tap_near(si.overshoot, 100 * exp(-PI * zeta / sqrt(1 - zeta * zeta)), 1e-3, "negative underdamped overshoot");
	tap_near(si.peak_time, PI / (wn * sqrt(1 - zeta * zeta)), 1e-6, "negative underdamped peak time");
	tap_ok(si.peak < -1.3, "negative peak keeps its sign: %g", si.peak);

	/* non-minimum phase (1-s)/(s+1)^2: undershoot */
	n = 40001;
	for (int i = 0; i < n; i++) {
		T[i] = 20.0 * i / (n - 1);
		Y[i] = 1 - (1 + 2 * T[i]) * exp(-T[i]);
	}
	eha_stepinfo_compute(T, Y, n, 0.0, NAN, 1.0, 1.0, NULL, &si, &e);
	tap_near(si.undershoot, 100 * (2 * exp(-0.5) - 1), 1e-4, "undershoot of (1-s)/(s+1)^2");

	/* never rises, never settles */
	n = 1001;
	for (int i = 0; i < n; i++) {
		T[i] = 1.0 * i / (n - 1);
		Y[i] = 1 - exp(-T[i] / tau);
	}
	eha_stepinfo_compute(T, Y, n, 0.0, NAN, 1.0, 1.0, NULL, &si, &e);
	tap_ok(!si.rose && isnan(si.rise_time) && isnan(si.settling_min), "90 %% never reached: rose = 0, NAN");
	tap_ok(!si.settled && isnan(si.settling_time), "never in the band: settled = 0, NAN");

	/* refused */
	for (int i = 0; i < n; i++)
		Y[i] = 3.0;
	tap_ok(eha_stepinfo_compute(T, Y, n, 0.0, NAN, NAN, 3.0, NULL, &si, &e) == -1, "zero step refused");
	tap_contains(e.msg, "step size is zero", "zero step message");
	T[5] = T[4];
	tap_ok(eha_stepinfo_compute(T, Y, n, 0.0, 0.0, 1.0, 1.0, NULL, &si, &e) == -1, "repeated time refused");
	tap_contains(e.msg, "t[5]", "message names the sample");
	tap_ok(eha_stepinfo_compute(T, Y, 1, 0.0, 0.0, 1.0, 1.0, NULL, &si, &e) == -1, "one sample refused");
	T[5] = 0.005;
	tap_ok(eha_stepinfo_compute(T, Y, n, 2.0, 0.0, 1.0, 1.0, NULL, &si, &e) == -1, "step after the samples refused");

	/* integrals: trapezoid is exact for linear y on any grid */
	n = 7;
	{
		static const double tl[] = { 0.0, 0.1, 0.35, 0.4, 1.0, 1.7, 2.0 };
		double yl[7];
		for (int i = 0; i < n; i++)
			yl[i] = 3 * tl[i] + 1;
		tap_near(eha_trapz(tl, yl, n), 8.0, 1e-14, "trapz of 3t+1 on [0,2]");
		tap_near(eha_mean(tl, yl, n), 4.0, 1e-14, "mean of 3t+1 on [0,2]");
	}
	n = 100001;
	for (int i = 0; i < n; i++) {
		T[i] = 2.0 * i / (n - 1);
		Y[i] = sin(2 * PI * T[i]) * sin(2 * PI * T[i]);
	}
	tap_near(eha_mean(T, Y, n), 0.5, 1e-9, "mean of sin^2 over whole periods");
	for (int i = 0; i < n; i++)
		Y[i] = exp(T[i]);
	tap_rel(eha_trapz(T, Y, n), exp(2.0) - 1, 1e-9, "trapz of exp on [0,2]");

	/* DFT on a non-uniform grid, window not starting on a sample */
	n = 40001;
	for (int i = 0; i < n; i++) {
		double s = (double)i / (n - 1);
		T[i] = 2.1 * (s + 0.05 * sin(PI * s) * s);
		Y[i] = 0.4 + 2.5 * sin(2 * PI * 3.0 * T[i] + 0.7);
	}
	{
		double amp = NAN, ph = NAN;
		rc = eha_dft_bin(T, Y, n, 3.0, 0.35, &amp, &ph);
		tap_ok(rc == 0, "DFT computed");
		tap_near(amp, 2.5, 1e-5, "DFT amplitude of 2.5 sin(...) with an offset");
		tap_near(ph, 0.7, 1e-5, "DFT phase 0.7 rad");
		for (int i = 0; i < n; i++)
			Y[i] = -1.5 * cos(2 * PI * 3.0 * T[i]);
		eha_dft_bin(T, Y, n, 3.0, 0.0, &amp, &ph);
		tap_near(amp, 1.5, 1e-5, "DFT amplitude of -1.5 cos");
		tap_near(ph, -PI / 2, 1e-5, "DFT phase of -cos = -pi/2");
		tap_ok(eha_dft_bin(T, Y, n, 0.1, 0.0, &amp, &ph) == -1, "DFT refuses less than one period");
		tap_ok(eha_dft_bin(T, Y, n, 0.0, 0.0, &amp, &ph) == -1, "DFT refuses freq 0");
	}

	return tap_done();
}
