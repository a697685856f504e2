/*
** test_ode.c -- the CVODE wrapper against closed-form solutions, and the
** step metrics on MATLAB's reference system simulated through it.
**
** References for sys = tf([8 18 32],[1 6 14 24]):
**  - MATLAB's documentation example for stepinfo(sys): RiseTime 0.2087,
**    SettlingTime 3.4972, Overshoot 26.5302, Peak 1.6871, PeakTime 0.5987.
**    MATLAB evaluates a sampled step response, so its peak values carry the
**    error of its sample grid (its PeakTime is 9 ms early).
**  - the exact continuous peak, from an independent RK4 integration of the
**    same canonical form at dt = 1e-5 s (python3, 2026-12-12): peak
**    1.6872462 at 0.60794 s, overshoot 26.54347 %.
** ehalab's values are checked tightly against the exact ones and loosely,
** within MATLAB's sampling error, against MATLAB's.
*/
#include <math.h>
#include <stdlib.h>

#include "core/metrics.h"
#include "core/ode.h"
#include "tap.h"

/* ---------------------------------------------------- a recording sample hook */
typedef struct rec {
	int n, cap;
	double *t, *y;
	int col;            /* which state to record, -1: the TF output */
	double qlast;
	double fail_after;  /* the rhs fails after this time */
	volatile sig_atomic_t *abort_at_half;
	double stop_at;     /* the sample hook asks to stop from this time on */
} rec;

static int sample(double t, const double *y, const double *q, void *u)
{
	rec *r = u;
	if (r->n >= r->cap)
		return -1;
	r->t[r->n] = t;
	r->y[r->n] = r->col >= 0 ? y[r->col] : 32 * y[0] + 18 * y[1] + 8 * y[2];
	r->n++;
	r->qlast = q ? q[0] : 0.0;
	if (r->abort_at_half && t >= 0.5)
		*r->abort_at_half = 1;
	return t >= r->stop_at ? 1 : 0;
}

/* y' = -y; quadrature q = y */
static int decay(double t, const double *y, double *yd, void *u)
{
	rec *r = u;
	if (t > r->fail_after)
		return -1;
	yd[0] = -y[0];
	return 0;
}
static int decay_q(double t, const double *y, double *q, void *u) { (void)t; (void)u; q[0] = y[0]; return 0; }

/* y' = step(t - 0.5): a discontinuity crossed with a stop time */
static int stepped(double t, const double *y, double *yd, void *u) { (void)y; (void)u; yd[0] = t >= 0.5 ? 1.0 : 0.0; return 0; }

/* y' = 1 with a root at y = 0.3 that resets y to 0 (a mode switch with a state change) */
static int ramp(double t, const double *y, double *yd, void *u) { (void)t; (void)y; (void)u; yd[0] = 1.0; return 0; }
static int ramp_root(double t, const double *y, double *g, void *u) { (void)t; (void)u; g[0] = y[0] - 0.3; return 0; }
static int nevents;
static double event_t;
static int ramp_event(double t, double *y, const int *dir, void *u)
{
	(void)u;
	if (dir && dir[0] > 0) {
		nevents++;
		event_t = t;
		y[0] = 0.0;
	}
	return 0;
}

/* the reference transfer function in controllable canonical form */
static int tf(double t, const double *x, double *xd, void *u)
{
	(void)t;
	(void)u;
	xd[0] = x[1];
	xd[1] = x[2];
	xd[2] = -24 * x[0] - 14 * x[1] - 6 * x[2] + 1.0;   /* unit step at t = 0 */
	return 0;
}

static double *grid(int n, double dt)
{
	double *t = malloc(sizeof(double) * (size_t)n);
	for (int k = 0; k < n; k++)
		t[k] = k * dt;
	return t;
}

int main(void)
{
	eha_ode_stats st;
	eha_err err;
	double tr, q[1];
	int n = 1001;
	double *tout = grid(n, 1e-3);
	rec r = { 0, n, malloc(sizeof(double) * (size_t)n), malloc(sizeof(double) * (size_t)n), 0, 0, INFINITY, NULL, INFINITY };
	double atol[3] = { 1e-12, 1e-12, 1e-12 };

	/* 1. exponential decay and its integral */
	eha_ode_problem p = { .n = 1, .nquad = 1, .rhs = decay, .quad = decay_q, .sample = sample, .user = &r,
	                      .rtol = 1e-10, .atol = atol };
	double y[3] = { 1.0 };
	eha_ode_status s = eha_ode_solve(&p, 0.0, y, tout, n, NULL, 0, q, &st, &tr, &err);
	tap_ok(s == EHA_ODE_OK, "decay: solved");
	tap_ok(r.n == n, "decay: one sample per output time (%d)", r.n);
	tap_near(r.y[500], exp(-0.5), 1e-8, "decay: y(0.5) = exp(-0.5)");
	tap_near(y[0], exp(-1.0), 1e-8, "decay: y(1) = exp(-1)");
	tap_near(q[0], 1.0 - exp(-1.0), 1e-8, "decay: quadrature of y over [0, 1] = 1 - exp(-1)");
	tap_ok(st.steps > 10 && st.rhs_calls > st.steps, "decay: statistics counted (%ld steps, %ld rhs)", st.steps, st.rhs_calls);

	/* 2. a discontinuity at a stop time */
	r.n = 0;
	double stops[1] = { 0.5 };
	eha_ode_problem p2 = { .n = 1, .rhs = stepped, .sample = sample, .user = &r, .rtol = 1e-8, .atol = atol };
	y[0] = 0.0;
	s = eha_ode_solve(&p2, 0.0, y, tout, n, stops, 1, NULL, &st, &tr, &err);
	tap_ok(s == EHA_ODE_OK && st.restarts == 1, "stop time: solved with one restart (%ld)", st.restarts);
	tap_near(y[0], 0.5, 1e-9, "stop time: y(1) = 0.5");
	tap_near(r.y[500], 0.0, 1e-12, "stop time: y(0.5) = 0 (left value)");

	/* 3. a root with a state reset */
	r.n = 0;
	nevents = 0;
	eha_ode_problem p3 = { .n = 1, .nroots = 1, .rhs = ramp, .roots = ramp_root, .event = ramp_event,
	                       .sample = sample, .user = &r, .rtol = 1e-8, .atol = atol };
	y[0] = 0.0;
	s = eha_ode_solve(&p3, 0.0, y, tout, n, NULL, 0, NULL, &st, &tr, &err);
	tap_ok(s == EHA_ODE_OK && nevents == 3, "root: three resets in 1 s (%d)", nevents);
	tap_near(event_t, 0.9, 1e-9, "root: last reset at t = 0.9 s");
	tap_near(y[0], 0.1, 1e-8, "root: y(1) = 0.1");

	/* 4. a failing model keeps the samples computed so far */
	r.n = 0;
	r.fail_after = 0.5;
	y[0] = 1.0;
	s = eha_ode_solve(&p, 0.0, y, tout, n, NULL, 0, q, &st, &tr, &err);
	tap_ok(s == EHA_ODE_FAILED, "failure: reported as a failure");
	tap_ok(r.n > 400 && r.n < 510, "failure: partial samples kept (%d)", r.n);
	/* the last step that succeeded ends before 0.5 s; the failing attempt started there */
	tap_ok(tr > 0.4 && tr <= 0.5, "failure: time reached %.4f s, last good step before 0.5 s", tr);
	tap_contains(err.msg, "stopped at t = 0.4", "failure: the message says when");
	tap_contains(err.msg, "right-hand side", "failure: the message says why");
	r.fail_after = INFINITY;

	/* 5. an abort request stops the run, partial result kept */
	volatile sig_atomic_t flag = 0;
	r.n = 0;
	r.abort_at_half = &flag;
	p.abort_flag = &flag;
	y[0] = 1.0;
	s = eha_ode_solve(&p, 0.0, y, tout, n, NULL, 0, q, &st, &tr, &err);
	tap_ok(s == EHA_ODE_INTERRUPTED, "abort: interrupted");
	tap_ok(r.n > 400 && r.n < n, "abort: partial samples kept (%d)", r.n);
	tap_contains(err.msg, "interrupted at t =", "abort: message");
	r.abort_at_half = NULL;
	p.abort_flag = NULL;

	/* 5b. the sample hook asks to stop (a workbench key): clean stop, samples kept */
	r.n = 0;
	r.stop_at = 0.3;
	y[0] = 1.0;
	s = eha_ode_solve(&p, 0.0, y, tout, n, NULL, 0, q, &st, &tr, &err);
	tap_ok(s == EHA_ODE_STOPPED, "stop request: EHA_ODE_STOPPED (%d)", s);
	tap_ok(r.n > 0 && fabs(r.t[r.n - 1] - 0.3) < 1e-9, "stop request: the last sample is the one that asked (%.4f s)",
	       r.n ? r.t[r.n - 1] : -1.0);
	tap_near(y[0], exp(-tr), 1e-5, "stop request: the state is the one at the time reached");
	tap_contains(err.msg, "stopped at t = 0.3", "stop request: message");
	r.stop_at = INFINITY;

	/* 6. bad problems are refused */
	double bad_atol[1] = { 0.0 };
	eha_ode_problem p6 = p;
	p6.atol = bad_atol;
	s = eha_ode_solve(&p6, 0.0, y, tout, n, NULL, 0, q, &st, &tr, &err);
	tap_ok(s == EHA_ODE_BADINPUT, "bad input: zero absolute tolerance refused");
	tap_contains(err.msg, "tolerance", "bad input: message names the tolerance");
	double back[2] = { 0.5, 0.2 };
	s = eha_ode_solve(&p, 0.0, y, back, 2, NULL, 0, q, &st, &tr, &err);
	tap_ok(s == EHA_ODE_BADINPUT, "bad input: decreasing output times refused");

	/* 7. stepinfo on the reference system, simulated over 10 s at 0.1 ms */
	int m = 100001;
	double *t7 = grid(m, 1e-4);
	rec r7 = { 0, m, malloc(sizeof(double) * (size_t)m), malloc(sizeof(double) * (size_t)m), -1, 0, INFINITY, NULL, INFINITY };
	eha_ode_problem p7 = { .n = 3, .rhs = tf, .sample = sample, .user = &r7, .rtol = 1e-10, .atol = atol };
	double x[3] = { 0, 0, 0 };
	s = eha_ode_solve(&p7, 0.0, x, t7, m, NULL, 0, NULL, &st, &tr, &err);
	tap_ok(s == EHA_ODE_OK, "tf: simulated");
	eha_stepinfo_opts o;
	eha_stepinfo info;
	eha_stepinfo_defaults(&o);
	/* MATLAB uses the system's DC gain 32/24 as the final value */
	int rc = eha_stepinfo_compute(r7.t, r7.y, r7.n, 0.0, 0.0, 32.0 / 24.0, 32.0 / 24.0, &o, &info, &err);
	tap_ok(rc == 0, "tf: stepinfo computed");
	tap_near(info.rise_time, 0.2087, 5e-4, "tf: RiseTime (MATLAB 0.2087 s)");
	tap_near(info.overshoot, 26.54347, 2e-4, "tf: Overshoot (exact 26.54347 %)");
	tap_near(info.overshoot, 26.5302, 0.02, "tf: Overshoot (MATLAB 26.5302 %, sampled)");
	tap_near(info.peak, 1.6872462, 2e-6, "tf: Peak (exact 1.6872462)");
	tap_near(info.peak, 1.6871, 5e-4, "tf: Peak (MATLAB 1.6871)");
	tap_near(info.peak_time, 0.60794, 2e-4, "tf: PeakTime (exact 0.60794 s)");
	tap_near(info.peak_time, 0.5987, 0.01, "tf: PeakTime (MATLAB 0.5987 s, sampled)");
	/* the 3.4972 s of the documentation is the current rule: 2 % of the step size */
	tap_near(info.settling_time, 3.4972, 5e-4, "tf: SettlingTime, 2 % of the step (MATLAB 3.4972 s)");
	printf("# step rule: settling %.5f s\n", info.settling_time);
	o.rule = EHA_SETTLE_PEAK_ERROR;
	rc = eha_stepinfo_compute(r7.t, r7.y, r7.n, 0.0, 0.0, 32.0 / 24.0, 32.0 / 24.0, &o, &info, &err);
	printf("# peak-error rule: settling %.5f s\n", info.settling_time);
	/* here the largest error is the initial one (no overshoot beyond 100 %), so the
	   older 2 %-of-peak-error band equals the 2 %-of-step band: both give 3.4972 s */
	tap_near(info.settling_time, 3.4972, 5e-4, "tf: SettlingTime, 2 % of the peak error (same band here)");

	free(t7);
	free(r7.t);
	free(r7.y);
	free(tout);
	free(r.t);
	free(r.y);
	return tap_done();
}
