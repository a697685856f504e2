/*
** test_fit.c -- the calibration driver on residuals with known answers:
**   Rosenbrock  r = (10 (y - x^2), 1 - x): minimum at (1, 1), cost 0;
**   linear      r_j = (x_j - a_j)/tol_j: minimum at a, and since
**               dr/du = range/tol exactly, sigma = tol_j in SI and
**               column_norm = range_j/tol_j (closed form);
**   a parameter the residuals do not depend on: unseen, sigma = inf;
**   an optimum outside the bounds: the fit stops at the bound;
**   decades     r = (log10 x - log10 3e-9)/tol on [1e-12, 1e-6] with a log
**               scale: log10 x = -12 + 6 u, so r is linear in u, dr/du =
**               6/tol, sigma_u = tol/6 and sigma = x ln(1e6) sigma_u =
**               3e-9 ln(10) tol in SI (closed form); the verdict follows
**               sigma_u, not sigma/(upper - lower).
** Plus the bookkeeping: failed points, a failed start, abort, stop flag,
** the evaluation budget and the input checks.
*/
#include "tap.h"

#include <stdlib.h>

#include "study/fit.h"

typedef struct probe {
	int calls, fail_a, fail_b, fail_start, abort_at, stop_at;
	int outside;                 /* a point left the bounds */
	int reported;                /* failed() calls */
	const double *lo, *hi;
	int n;
	volatile sig_atomic_t *flag;
	double a[4], tol[4];
} probe;

static void check_bounds(probe *pr, const double *x)
{
	for (int j = 0; j < pr->n; j++)
		if (x[j] < pr->lo[j] || x[j] > pr->hi[j])
			pr->outside = 1;
}

static int rosenbrock(void *user, eha_fit_stage stage, const double *x, double *r, char *msg, size_t n)
{
	probe *pr = user;
	pr->calls++;
	check_bounds(pr, x);
	r[0] = 10.0 * (x[1] - x[0] * x[0]);
	r[1] = 1.0 - x[0];
	return EHA_FIT_OK;
}

/* r_j = (x_j - a_j)/tol_j for the first m = n parameters, with the probe's failure modes */
static int linear(void *user, eha_fit_stage stage, const double *x, double *r, char *msg, size_t n)
{
	probe *pr = user;
	pr->calls++;
	check_bounds(pr, x);
	if (pr->fail_start && stage == EHA_FIT_EVAL_START) {
		snprintf(msg, n, "the start cannot be simulated");
		return EHA_FIT_POINT_FAILED;
	}
	if (pr->abort_at && pr->calls == pr->abort_at) {
		snprintf(msg, n, "interrupted");
		return EHA_FIT_ABORT;
	}
	if (pr->stop_at && pr->calls == pr->stop_at)
		*pr->flag = 1;
	if (stage == EHA_FIT_EVAL_SEARCH && (pr->calls == pr->fail_a || pr->calls == pr->fail_b)) {
		snprintf(msg, n, "solver failure at call %d", pr->calls);
		return EHA_FIT_POINT_FAILED;
	}
	for (int j = 0; j < pr->n; j++)
		r[j] = (x[j] - pr->a[j]) / pr->tol[j];
	return EHA_FIT_OK;
}

/* one residual that sees x only; the second parameter does nothing */
static int one_sided(void *user, eha_fit_stage stage, const double *x, double *r, char *msg, size_t n)
{
	probe *pr = user;
	pr->calls++;
	check_bounds(pr, x);
	r[0] = (x[0] - 1.0) / 0.1;
	return EHA_FIT_OK;
}

/* only the sum of the two parameters is seen */
static int sum_only(void *user, eha_fit_stage stage, const double *x, double *r, char *msg, size_t n)
{
	probe *pr = user;
	pr->calls++;
	r[0] = (x[0] + x[1] - 1.0) / 0.01;
	r[1] = 2.0 * (x[0] + x[1] - 1.0) / 0.01;
	return EHA_FIT_OK;
}

/* r0 = (log10 x0 - log10 3e-9)/tol[0]; with n = 2 also r1 = (x1 - a[1])/tol[1] */
static int decades(void *user, eha_fit_stage stage, const double *x, double *r, char *msg, size_t n)
{
	probe *pr = user;
	pr->calls++;
	check_bounds(pr, x);
	r[0] = (log10(x[0]) - log10(3e-9)) / pr->tol[0];
	if (pr->n > 1)
		r[1] = (x[1] - pr->a[1]) / pr->tol[1];
	return EHA_FIT_OK;
}

static int nan_at_3(void *user, eha_fit_stage stage, const double *x, double *r, char *msg, size_t n)
{
	probe *pr = user;
	pr->calls++;
	r[0] = pr->calls == 3 ? NAN : (x[0] - 0.25) / 0.01;
	return EHA_FIT_OK;
}

static void failed(void *user, eha_fit_stage stage, const double *x, const char *msg)
{
	((probe *)user)->reported++;
}

/* run a fit; res's block is malloc'd into *block (caller frees) */
static int fit(eha_fit_problem *p, eha_fit_opts *o, eha_fit_result *res, void **block, eha_err *err)
{
	*block = malloc(eha_fit_result_size(p->n, p->m));
	eha_fit_result_init(res, p->n, p->m, *block);
	return eha_fit(p, o, res, err);
}

static void test_rosenbrock(void)
{
	double lo[2] = { -2, -2 }, hi[2] = { 2, 2 }, start[2] = { -1.2, 1.0 };
	probe pr = { .lo = lo, .hi = hi, .n = 2 };
	eha_fit_problem p = { 2, 2, lo, hi, start, rosenbrock, &pr, NULL, NULL };
	eha_fit_opts o;
	eha_fit_defaults(&o);
	o.max_evaluations = 3000;
	o.xtol = 1e-12;
	eha_fit_result res;
	void *block;
	eha_err err = { "" };
	int rc = fit(&p, &o, &res, &block, &err);
	tap_ok(rc == 0, "Rosenbrock, BOBYQA: fit returns 0 (%s; %s)", err.msg, res.status_name);
	tap_near(res.x[0], 1.0, 1e-6, "Rosenbrock x");
	tap_near(res.x[1], 1.0, 1e-6, "Rosenbrock y");
	tap_ok(res.cost < 1e-12 && res.cost < res.cost_start, "Rosenbrock: cost %.3g < 1e-12 (start %.4g)", res.cost, res.cost_start);
	tap_near(res.cost_start, 100 * 0.44 * 0.44 + 2.2 * 2.2, 1e-9, "Rosenbrock: cost at the start (-1.2, 1) = 24.2");
	tap_ok(!pr.outside, "Rosenbrock: every point inside the bounds");
	tap_ok(res.evaluations <= o.max_evaluations && res.evaluations + res.jacobian_evaluations == pr.calls,
	       "evaluations (%d) + Jacobian evaluations (%d) = callback calls (%d)", res.evaluations,
	       res.jacobian_evaluations, pr.calls);
	tap_ok(res.jacobian_evaluations == 1 + 2 * 2, "Jacobian: the best point and 2 neighbours per parameter (%d)",
	       res.jacobian_evaluations);
	tap_ok(res.improvements >= 1 && res.improvements < res.evaluations, "improvements counted (%d)", res.improvements);
	/* at (1, 1) J = [-20 10; -1 0] in SI: (J^T J)^-1 = J^-1 J^-T, J^-1 = [0 -1; 0.1 -2]:
	   sigma_x = 1, sigma_y = sqrt(0.01 + 4) = 2.0025; central differences are exact on x^2 */
	tap_rel(res.sigma[0], 1.0, 1e-5, "Rosenbrock: sigma x = 1 (closed form)");
	tap_rel(res.sigma[1], sqrt(4.01), 1e-5, "Rosenbrock: sigma y = sqrt(4.01) (closed form)");
	tap_ok(res.determined[0] && !res.determined[1],
	       "Rosenbrock: x determined (sigma 25 %% of the range), y not (%.2f %% > 50 %%)", 100 * res.sigma_fraction[1]);
	free(block);
}

static void test_linear(eha_fit_method method)
{
	double lo[2] = { 0, -5 }, hi[2] = { 1, 5 }, start[2] = { 0.9, 4.0 };
	probe pr = { .lo = lo, .hi = hi, .n = 2, .a = { 0.3, -1.7 }, .tol = { 0.01, 0.1 } };
	eha_fit_problem p = { 2, 2, lo, hi, start, linear, &pr, NULL, NULL };
	eha_fit_opts o;
	eha_fit_defaults(&o);
	o.method = method;
	o.max_evaluations = 2000;
	o.xtol = 1e-12;
	eha_fit_result res;
	void *block;
	eha_err err = { "" };
	const char *name = eha_fit_method_name(method);
	int rc = fit(&p, &o, &res, &block, &err);
	tap_ok(rc == 0, "linear, %s: fit returns 0 (%s)", name, res.status_name);
	char what[96];
	snprintf(what, sizeof what, "linear, %s: x", name);
	tap_near(res.x[0], 0.3, 1e-6, what);
	snprintf(what, sizeof what, "linear, %s: y", name);
	tap_near(res.x[1], -1.7, 1e-6, what);
	/* exact for linear residuals: sigma = tol, column norm = range/tol */
	snprintf(what, sizeof what, "linear, %s: sigma x = tol 0.01", name);
	tap_rel(res.sigma[0], 0.01, 1e-6, what);
	snprintf(what, sizeof what, "linear, %s: sigma y = tol 0.1", name);
	tap_rel(res.sigma[1], 0.1, 1e-6, what);
	snprintf(what, sizeof what, "linear, %s: column norm of y = 10/0.1", name);
	tap_rel(res.column_norm[1], 100.0, 1e-6, what);
	tap_ok(res.determined[0] && res.determined[1] && res.rank == 2, "linear, %s: both determined, rank 2", name);
	tap_ok(!pr.outside, "linear, %s: every point inside the bounds", name);
	free(block);
}

/* the same linear fit with log_scale NULL and with an array of zeros: the same run, bit for bit */
static void test_linear_unchanged(void)
{
	double lo[2] = { 0, -5 }, hi[2] = { 1, 5 }, start[2] = { 0.9, 4.0 };
	int zeros[2] = { 0, 0 };
	eha_fit_result res[2];
	void *block[2];
	int calls[2];
	for (int k = 0; k < 2; k++) {
		probe pr = { .lo = lo, .hi = hi, .n = 2, .a = { 0.3, -1.7 }, .tol = { 0.01, 0.1 } };
		eha_fit_problem p = { 2, 2, lo, hi, start, linear, &pr, NULL, k ? zeros : NULL };
		eha_fit_opts o;
		eha_fit_defaults(&o);
		o.xtol = 1e-12;
		o.max_evaluations = 2000;
		fit(&p, &o, &res[k], &block[k], NULL);
		calls[k] = pr.calls;
	}
	int same = calls[0] == calls[1] && res[0].evaluations == res[1].evaluations;
	for (int j = 0; j < 2; j++)
		same = same && res[0].x[j] == res[1].x[j] && res[0].sigma[j] == res[1].sigma[j] &&
		       res[0].sigma_fraction[j] == res[1].sigma_fraction[j] && res[0].column_norm[j] == res[1].column_norm[j];
	tap_ok(same, "log_scale all 0 = log_scale NULL: the same linear fit, bit for bit (%d calls)", calls[0]);
	tap_rel(res[1].sigma_fraction[1], 0.1 / 10.0, 1e-6, "... sigma_fraction = sigma / (upper - lower) on a linear scale");
	free(block[0]);
	free(block[1]);
}

static void test_log(eha_fit_method method)
{
	/* x0 on a log scale over six decades, x1 linear beside it */
	double lo[2] = { 1e-12, 0 }, hi[2] = { 1e-6, 1 }, start[2] = { 1e-7, 0.9 };
	int logs[2] = { 1, 0 };
	const double tol = 0.01;               /* decades */
	probe pr = { .lo = lo, .hi = hi, .n = 2, .a = { 0, 0.3 }, .tol = { tol, 0.01 } };
	eha_fit_problem p = { 2, 2, lo, hi, start, decades, &pr, NULL, logs };
	eha_fit_opts o;
	eha_fit_defaults(&o);
	o.method = method;
	o.max_evaluations = 2000;
	o.xtol = 1e-12;
	eha_fit_result res;
	void *block;
	eha_err err = { "" };
	const char *name = eha_fit_method_name(method);
	char what[128];
	int rc = fit(&p, &o, &res, &block, &err);
	tap_ok(rc == 0, "log scale, %s: fit returns 0 (%s; %s)", name, err.msg, res.status_name);
	snprintf(what, sizeof what, "log scale, %s: x0 = 3e-9 within 1e-6 relative", name);
	tap_rel(res.x[0], 3e-9, 1e-6, what);
	snprintf(what, sizeof what, "log scale, %s: the linear x1 beside it = 0.3", name);
	tap_near(res.x[1], 0.3, 1e-6, what);
	snprintf(what, sizeof what, "log scale, %s: column norm of x0 = 6 decades / tol", name);
	tap_rel(res.column_norm[0], 6.0 / tol, 1e-6, what);
	snprintf(what, sizeof what, "log scale, %s: sigma_u of x0 = tol/6 (closed form)", name);
	tap_rel(res.sigma_fraction[0], tol / 6.0, 1e-6, what);
	snprintf(what, sizeof what, "log scale, %s: sigma of x0 = 3e-9 ln(10) tol in SI (closed form)", name);
	tap_rel(res.sigma[0], 3e-9 * log(10.0) * tol, 1e-6, what);
	snprintf(what, sizeof what, "log scale, %s: sigma = x ln(upper/lower) sigma_u", name);
	tap_rel(res.sigma[0], res.x[0] * log(1e6) * res.sigma_fraction[0], 1e-12, what);
	snprintf(what, sizeof what, "log scale, %s: sigma of the linear x1 = tol 0.01", name);
	tap_rel(res.sigma[1], 0.01, 1e-6, what);
	tap_ok(res.determined[0] && res.determined[1] && res.rank == 2, "log scale, %s: both determined, rank 2", name);
	tap_ok(!pr.outside, "log scale, %s: every point inside the bounds", name);
	free(block);
}

static void test_log_verdict(void)
{
	/* a tolerance of 4 decades: sigma_u = 4/6 > 0.5, poorly determined, although
	   sigma in SI (3e-9 ln(10) 4 = 2.8e-8) is only 2.8 % of upper - lower */
	double lo[1] = { 1e-12 }, hi[1] = { 1e-6 }, start[1] = { 1e-7 };
	int logs[1] = { 1 };
	probe pr = { .lo = lo, .hi = hi, .n = 1, .tol = { 4.0 } };
	eha_fit_problem p = { 1, 1, lo, hi, start, decades, &pr, NULL, logs };
	eha_fit_opts o;
	eha_fit_defaults(&o);
	o.xtol = 1e-12;
	o.max_evaluations = 500;
	eha_fit_result res;
	void *block;
	int rc = fit(&p, &o, &res, &block, NULL);
	tap_ok(rc == 0, "log scale, wide tolerance: fit returns 0");
	tap_rel(res.x[0], 3e-9, 1e-6, "... x0 = 3e-9");
	tap_rel(res.sigma_fraction[0], 4.0 / 6.0, 1e-6, "... sigma_u = 4/6");
	tap_ok(!res.determined[0] && res.sigma[0] / (hi[0] - lo[0]) < 0.05,
	       "... poorly determined by sigma_u (%.3f > 0.5), not by sigma/(upper - lower) (%.3f)", res.sigma_fraction[0],
	       res.sigma[0] / (hi[0] - lo[0]));
	free(block);

	/* the start at a bound of a log parameter */
	start[0] = 1e-6;
	pr.tol[0] = 0.01;
	rc = fit(&p, &o, &res, &block, NULL);
	tap_ok(rc == 0 && fabs(res.x[0] / 3e-9 - 1) < 1e-6 && !pr.outside, "log scale, start at the upper bound: x0 = %.9g",
	       res.x[0]);
	free(block);
}

static void test_unused(void)
{
	double lo[2] = { 0, 0 }, hi[2] = { 2, 10 }, start[2] = { 0.2, 3.0 };
	probe pr = { .lo = lo, .hi = hi, .n = 2 };
	eha_fit_problem p = { 2, 1, lo, hi, start, one_sided, &pr, NULL, NULL };
	eha_fit_opts o;
	eha_fit_defaults(&o);
	o.xtol = 1e-10;
	eha_fit_result res;
	void *block;
	int rc = fit(&p, &o, &res, &block, NULL);
	tap_ok(rc == 0, "unused parameter: fit returns 0");
	tap_near(res.x[0], 1.0, 1e-6, "unused parameter: the used one fits");
	tap_ok(res.determined[0], "the parameter the residual sees is determined (sigma %g)", res.sigma[0]);
	tap_rel(res.sigma[0], 0.1, 1e-6, "its sigma is the tolerance 0.1");
	tap_ok(!res.determined[1], "the parameter the residual does not see is poorly determined");
	tap_ok(isinf(res.sigma[1]) && res.column_norm[1] == 0.0, "... with sigma = inf (%g) and column norm 0 (%g)",
	       res.sigma[1], res.column_norm[1]);
	tap_ok(res.rank == 1 && isinf(res.condition), "rank 1, condition inf");
	free(block);

	/* two parameters seen only through their sum: neither is determined */
	double lo2[2] = { 0, 0 }, hi2[2] = { 1, 1 }, st2[2] = { 0.1, 0.2 };
	eha_fit_problem p2 = { 2, 2, lo2, hi2, st2, sum_only, &pr, NULL, NULL };
	rc = fit(&p2, &o, &res, &block, NULL);
	tap_ok(rc == 0 && fabs(res.x[0] + res.x[1] - 1.0) < 1e-6, "sum only: x + y = 1 (%g + %g)", res.x[0], res.x[1]);
	tap_ok(!res.determined[0] && !res.determined[1] && res.rank == 1,
	       "sum only: both poorly determined, rank 1 (sigma %g, %g)", res.sigma[0], res.sigma[1]);
	free(block);
}

static void test_bounds(void)
{
	/* optimum x = 5 (and 0.5 for y), bounds [0, 2] on x */
	double lo[2] = { 0, 0 }, hi[2] = { 2, 1 }, start[2] = { 0.5, 0.9 };
	probe pr = { .lo = lo, .hi = hi, .n = 2, .a = { 5.0, 0.5 }, .tol = { 1.0, 0.1 } };
	eha_fit_problem p = { 2, 2, lo, hi, start, linear, &pr, NULL, NULL };
	for (int meth = 0; meth < 3; meth++) {
		eha_fit_opts o;
		eha_fit_defaults(&o);
		o.method = (eha_fit_method)meth;
		o.max_evaluations = 1000;
		o.xtol = 1e-12;
		eha_fit_result res;
		void *block;
		pr.outside = 0;
		int rc = fit(&p, &o, &res, &block, NULL);
		tap_ok(rc == 0 && res.x[0] <= 2.0 && fabs(res.x[0] - 2.0) < 1e-6,
		       "optimum outside the bounds, %s: x stops at the upper bound 2 (%.12g)", eha_fit_method_name(o.method), res.x[0]);
		tap_near(res.x[1], 0.5, 1e-6, "... and y still fits");
		tap_ok(!pr.outside, "... no point left the bounds, also in the Jacobian (one-sided at the bound)");
		tap_near(res.cost, 9.0, 1e-5, "... cost (2 - 5)^2 = 9");
		free(block);
	}
}

static void test_failures(void)
{
	double lo[1] = { 0 }, hi[1] = { 1 }, start[1] = { 0.9 };
	probe pr = { .lo = lo, .hi = hi, .n = 1, .a = { 0.25 }, .tol = { 0.01 }, .fail_a = 2, .fail_b = 5 };
	eha_fit_problem p = { 1, 1, lo, hi, start, linear, &pr, failed, NULL };
	eha_fit_opts o;
	eha_fit_defaults(&o);
	o.xtol = 1e-10;
	o.max_evaluations = 300;
	eha_fit_result res;
	void *block;
	eha_err err = { "" };
	int rc = fit(&p, &o, &res, &block, &err);
	tap_ok(rc == 0, "two points of the search fail: the fit goes on (%s)", res.status_name);
	tap_near(res.x[0], 0.25, 1e-6, "... and finds the minimum");
	tap_ok(res.failures == 2 && pr.reported == 2, "... failures counted (%d) and each reported (%d)",
	       res.failures, pr.reported);
	free(block);

	/* a non-finite residual is a failed point */
	probe pn = { .lo = lo, .hi = hi, .n = 1 };
	eha_fit_problem pnan = { 1, 1, lo, hi, start, nan_at_3, &pn, failed, NULL };
	rc = fit(&pnan, &o, &res, &block, &err);
	tap_ok(rc == 0 && res.failures == 1 && pn.reported == 1, "a NaN residual is one failed point (%d)", res.failures);
	tap_near(res.x[0], 0.25, 1e-6, "... and the fit still finds the minimum");
	free(block);

	/* the start must work */
	probe ps = { .lo = lo, .hi = hi, .n = 1, .a = { 0.25 }, .tol = { 0.01 }, .fail_start = 1 };
	p.user = &ps;
	rc = fit(&p, &o, &res, &block, &err);
	tap_ok(rc == -1 && res.start_failed && ps.calls == 1, "a failed start ends the fit after one call");
	tap_contains(err.msg, "the start cannot be simulated", "... with the callback's message");
	free(block);

	/* abort */
	probe pa = { .lo = lo, .hi = hi, .n = 1, .a = { 0.25 }, .tol = { 0.01 }, .abort_at = 5 };
	p.user = &pa;
	rc = fit(&p, &o, &res, &block, &err);
	tap_ok(rc == -1 && res.aborted && pa.calls == 5, "abort: the fit ends at that call (%d calls)", pa.calls);
	tap_contains(err.msg, "interrupted", "... with the callback's message");
	free(block);

	/* stop flag: the best so far, no Jacobian */
	volatile sig_atomic_t flag = 0;
	probe pf = { .lo = lo, .hi = hi, .n = 1, .a = { 0.25 }, .tol = { 0.01 }, .stop_at = 6, .flag = &flag };
	p.user = &pf;
	o.stop_flag = &flag;
	rc = fit(&p, &o, &res, &block, &err);
	tap_ok(rc == 0 && res.status == -5 && strcmp(res.status_name, "FORCED_STOP") == 0 && pf.calls == 6 &&
	       !res.has_jacobian, "stop flag: FORCED_STOP after the call that set it (%d calls, %s)", pf.calls, res.status_name);
	tap_ok(res.cost <= res.cost_start && res.x[0] >= 0.0 && res.x[0] <= 1.0, "... with the best point so far");
	free(block);
	o.stop_flag = NULL;

	/* the evaluation budget */
	probe pb = { .lo = lo, .hi = hi, .n = 1, .a = { 0.25 }, .tol = { 0.01 } };
	p.user = &pb;
	o.max_evaluations = 7;
	rc = fit(&p, &o, &res, &block, &err);
	tap_ok(rc == 0 && res.evaluations <= 7 && strcmp(res.status_name, "MAXEVAL_REACHED") == 0,
	       "max_evaluations 7: %d evaluations, %s", res.evaluations, res.status_name);
	free(block);
}

static void test_check(void)
{
	double lo[1] = { 1 }, hi[1] = { 1 }, start[1] = { 1 };
	probe pr = { .n = 1 };
	eha_fit_problem p = { 1, 1, lo, hi, start, linear, &pr, NULL, NULL };
	eha_fit_opts o;
	eha_fit_defaults(&o);
	eha_err err;
	tap_ok(eha_fit_check(&p, &o, &err) < 0, "lower = upper is refused");
	tap_contains(err.msg, "lower = 1 must be < upper = 1", "... naming both");
	hi[0] = 2;
	start[0] = 3;
	tap_ok(eha_fit_check(&p, &o, &err) < 0, "start outside the bounds is refused");
	tap_contains(err.msg, "start = 3 is outside the bounds [1, 2]", "... naming start and bounds");
	start[0] = 1.5;
	lo[0] = NAN;
	tap_ok(eha_fit_check(&p, &o, &err) < 0, "a NaN bound is refused");
	lo[0] = 1;
	o.max_evaluations = 0;
	tap_ok(eha_fit_check(&p, &o, &err) < 0, "max_evaluations 0 is refused");
	tap_ok(eha_fit_method_find("neldermead") == EHA_FIT_NELDERMEAD && eha_fit_method_find("cobyla") == EHA_FIT_COBYLA &&
	       eha_fit_method_find("bobyqa") == EHA_FIT_BOBYQA && eha_fit_method_find("newton") == -1, "method names");
	tap_ok(eha_fit_result_size(0, 1) == 0 && eha_fit_result_size(2, 3) > 0, "result block sizes");
	o.max_evaluations = 10;
	int logs[1] = { 1 };
	p.log_scale = logs;
	lo[0] = 0;
	tap_ok(eha_fit_check(&p, &o, &err) < 0, "a log scale with lower = 0 is refused");
	tap_contains(err.msg, "parameter 1: scale = \"log\" needs lower > 0 (got 0)", "... naming the value");
	lo[0] = -1;
	tap_ok(eha_fit_check(&p, &o, &err) < 0, "a log scale with lower < 0 is refused");
	lo[0] = 1;
	tap_ok(eha_fit_check(&p, &o, &err) == 0, "a log scale with lower > 0 is accepted");
	logs[0] = 0;
	lo[0] = -1;
	tap_ok(eha_fit_check(&p, &o, &err) == 0, "a linear scale accepts lower < 0");
}

int main(void)
{
	test_rosenbrock();
	test_linear(EHA_FIT_BOBYQA);
	test_linear(EHA_FIT_NELDERMEAD);
	test_linear(EHA_FIT_COBYLA);
	test_linear_unchanged();
	test_log(EHA_FIT_BOBYQA);
	test_log(EHA_FIT_NELDERMEAD);
	test_log(EHA_FIT_COBYLA);
	test_log_verdict();
	test_unused();
	test_bounds();
	test_failures();
	test_check();
	return tap_done();
}
