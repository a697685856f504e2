/*
** fit.c -- the calibration driver (see fit.h): NLopt over the unit box,
** then a finite-difference Jacobian and its SVD (LAPACKE dgesvd).
**
** Every parameter is a coordinate u in [0, 1] between its bounds, on a
** linear or a log scale (to_si, to_u).
**
** NLopt calls `objective` for every point; the caller's callback is called
** from there and only returns codes, so nothing unwinds through NLopt's
** frames.  The driver keeps the best point itself (a failed point returns a
** penalty to NLopt, never a best) and hands the start point's cost to
** NLopt's first call without evaluating it twice.
*/
#include "study/fit.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>
#include <nlopt.h>

/* singular values below this fraction of the largest are zero */
#define FIT_RANK_RTOL 1e-10
/* a component of a parameter along an unseen direction above this makes its sigma infinite */
#define FIT_NULL_TOL 1e-8

typedef struct fit_run {
	const eha_fit_problem *p;
	const eha_fit_opts *o;
	eha_fit_result *res;
	nlopt_opt opt;
	double penalty;
	double *x;            /* n: SI of the point being evaluated */
	double *r;            /* m: its residuals */
	double *u0, *best_u;  /* n */
	int start_given;      /* NLopt's call at u0 got the start's cost */
	int aborted, stopped, capped;
	char msg[EHA_ERR_MSG];
} fit_run;

void eha_fit_defaults(eha_fit_opts *o)
{
	memset(o, 0, sizeof *o);
	o->method = EHA_FIT_BOBYQA;
	o->max_evaluations = 200;
	o->xtol = 1e-4;
}

static const char *const method_names[] = { "bobyqa", "neldermead", "cobyla" };

int eha_fit_method_find(const char *name)
{
	for (int i = 0; i < 3; i++)
		if (name && strcmp(name, method_names[i]) == 0)
			return i;
	return -1;
}

const char *eha_fit_method_name(eha_fit_method m)
{
	return (unsigned)m < 3 ? method_names[m] : "?";
}

static int min_mn(int m, int n)
{
	return m < n ? m : n;
}

size_t eha_fit_result_size(int n, int m)
{
	if (n < 1 || m < 1)
		return 0;
	size_t mn = (size_t)m * (size_t)n;
	if ((size_t)m > SIZE_MAX / 64 || mn > (SIZE_MAX / sizeof(double)) / 4)
		return 0;
	size_t doubles = 5 * (size_t)n + 2 * (size_t)m + mn + (size_t)min_mn(m, n);
	return doubles * sizeof(double) + (size_t)n * sizeof(int);
}

void eha_fit_result_init(eha_fit_result *res, int n, int m, void *block)
{
	double *d = block;
	memset(res, 0, sizeof *res);
	res->n = n;
	res->m = m;
	res->x = d;                d += n;
	res->residuals = d;        d += m;
	res->residuals_start = d;  d += m;
	res->jacobian = d;         d += (size_t)m * (size_t)n;
	res->column_norm = d;      d += n;
	res->sigma = d;            d += n;
	res->sigma_fraction = d;   d += n;
	res->singular = d;         d += min_mn(m, n);
	d += n;                    /* spare: keeps the ints below aligned for any n */
	res->determined = (int *)d;
	for (int j = 0; j < n; j++) {
		res->column_norm[j] = res->sigma[j] = res->sigma_fraction[j] = NAN;
		res->determined[j] = 0;
	}
	for (int k = 0; k < min_mn(m, n); k++)
		res->singular[k] = NAN;
	res->cost = res->cost_start = res->condition = NAN;
	res->status_name = "";
}

int eha_fit_is_log(const eha_fit_problem *p, int j)
{
	return p->log_scale != NULL && p->log_scale[j] != 0;
}

int eha_fit_check(const eha_fit_problem *p, const eha_fit_opts *o, eha_err *err)
{
	if (p->n < 1)
		return eha_err_set(err, "fit: no parameters to fit");
	if (p->m < 1)
		return eha_err_set(err, "fit: no residuals (no targets)");
	if (p->residual == NULL)
		return eha_err_set(err, "fit: no residual function");
	for (int j = 0; j < p->n; j++) {
		double lo = p->lower[j], hi = p->upper[j], s = p->start[j];
		if (!isfinite(lo) || !isfinite(hi))
			return eha_err_set(err, "fit: parameter %d: the bounds [%g, %g] must be finite", j + 1, lo, hi);
		if (!(lo < hi))
			return eha_err_set(err, "fit: parameter %d: lower = %g must be < upper = %g", j + 1, lo, hi);
		if (eha_fit_is_log(p, j) && !(lo > 0.0))
			return eha_err_set(err, "fit: parameter %d: scale = \"log\" needs lower > 0 (got %g)", j + 1, lo);
		if (!(s >= lo && s <= hi))
			return eha_err_set(err, "fit: parameter %d: start = %g is outside the bounds [%g, %g]", j + 1, s, lo, hi);
	}
	if ((unsigned)o->method > EHA_FIT_COBYLA)
		return eha_err_set(err, "fit: unknown method %d", (int)o->method);
	if (o->max_evaluations < 1)
		return eha_err_set(err, "fit: max_evaluations = %d must be >= 1", o->max_evaluations);
	if (!(o->xtol >= 0.0 && isfinite(o->xtol)) || !(o->ftol >= 0.0 && isfinite(o->ftol)))
		return eha_err_set(err, "fit: xtol = %g and ftol = %g must be finite and >= 0", o->xtol, o->ftol);
	return 0;
}

/* u in [0, 1] to x in SI: lower + u (upper - lower), or lower (upper/lower)^u on a log scale */
static void to_si(const fit_run *f, const double *u, double *x)
{
	for (int j = 0; j < f->p->n; j++) {
		double lo = f->p->lower[j], hi = f->p->upper[j], v;
		if (eha_fit_is_log(f->p, j))
			v = u[j] <= 0.0 ? lo : u[j] >= 1.0 ? hi : lo * exp(u[j] * log(hi / lo));
		else
			v = lo + u[j] * (hi - lo);
		x[j] = v < lo ? lo : v > hi ? hi : v;     /* rounding must not leave the box */
	}
}

/* x in SI (inside the bounds) to u: the inverse of to_si */
static double to_u(const eha_fit_problem *p, int j, double x)
{
	double lo = p->lower[j], hi = p->upper[j];
	if (!eha_fit_is_log(p, j))
		return (x - lo) / (hi - lo);
	double u = log(x / lo) / log(hi / lo);
	return u < 0.0 ? 0.0 : u > 1.0 ? 1.0 : u;
}

static int stop_requested(const fit_run *f)
{
	return (f->o->stop_flag && *f->o->stop_flag) || (f->o->should_stop && f->o->should_stop(f->o->stop_user));
}

/*
** One evaluation at u: residuals into r, their sum of squares into *cost.
** Returns EHA_FIT_OK, EHA_FIT_POINT_FAILED (counted and reported; a
** non-finite residual is a failure too) or EHA_FIT_ABORT.
*/
static int evaluate(fit_run *f, eha_fit_stage stage, const double *u, double *r, double *cost)
{
	const eha_fit_problem *p = f->p;
	to_si(f, u, f->x);
	f->msg[0] = '\0';
	int rc = p->residual(p->user, stage, f->x, r, f->msg, sizeof f->msg);
	if (rc == EHA_FIT_ABORT) {
		f->aborted = 1;
		return rc;
	}
	if (rc == EHA_FIT_OK) {
		double c = 0.0;
		for (int i = 0; i < p->m; i++) {
			if (!isfinite(r[i])) {
				snprintf(f->msg, sizeof f->msg, "residual %d is not finite (%g)", i + 1, r[i]);
				rc = EHA_FIT_POINT_FAILED;
				break;
			}
			c += r[i] * r[i];
		}
		if (rc == EHA_FIT_OK && !isfinite(c)) {
			snprintf(f->msg, sizeof f->msg, "the cost overflows");
			rc = EHA_FIT_POINT_FAILED;
		}
		*cost = c;
	}
	if (rc != EHA_FIT_OK) {
		if (!f->msg[0])
			snprintf(f->msg, sizeof f->msg, "the evaluation failed");
		f->res->failures++;
		if (p->failed)
			p->failed(p->user, stage, f->x, f->msg);
		return EHA_FIT_POINT_FAILED;
	}
	return EHA_FIT_OK;
}

/* NLopt's objective over the unit box */
static double objective(unsigned n, const double *u, double *grad, void *data)
{
	fit_run *f = data;
	eha_fit_result *res = f->res;
	(void)grad;
	if (f->aborted || f->stopped || f->capped)
		return f->penalty;
	if (!f->start_given && memcmp(u, f->u0, sizeof(double) * n) == 0) {
		f->start_given = 1;
		return res->cost_start;
	}
	if (stop_requested(f)) {
		f->stopped = 1;
		nlopt_force_stop(f->opt);
		return f->penalty;
	}
	if (res->evaluations >= f->o->max_evaluations) {
		f->capped = 1;                 /* NLopt moved the start: its count is one behind ours */
		nlopt_force_stop(f->opt);
		return f->penalty;
	}
	double cost = 0.0;
	int rc = evaluate(f, EHA_FIT_EVAL_SEARCH, u, f->r, &cost);
	res->evaluations++;
	if (rc == EHA_FIT_ABORT) {
		nlopt_force_stop(f->opt);
		return f->penalty;
	}
	if (rc != EHA_FIT_OK)
		return f->penalty;
	if (cost < res->cost) {
		res->cost = cost;
		memcpy(f->best_u, u, sizeof(double) * n);
		memcpy(res->residuals, f->r, sizeof(double) * (size_t)f->p->m);
		res->improvements++;
	}
	return cost;
}

static nlopt_algorithm algorithm(eha_fit_method m)
{
	switch (m) {
	case EHA_FIT_NELDERMEAD: return NLOPT_LN_NELDERMEAD;
	case EHA_FIT_COBYLA: return NLOPT_LN_COBYLA;
	default: return NLOPT_LN_BOBYQA;
	}
}

/* the search; returns NLopt's code */
static int search(fit_run *f, eha_err *err)
{
	const eha_fit_problem *p = f->p;
	const eha_fit_opts *o = f->o;
	f->opt = nlopt_create(algorithm(o->method), (unsigned)p->n);
	if (f->opt == NULL)
		return eha_err_set(err, "fit: NLopt cannot create the minimiser (out of memory)"), NLOPT_OUT_OF_MEMORY;
	nlopt_set_lower_bounds1(f->opt, 0.0);
	nlopt_set_upper_bounds1(f->opt, 1.0);
	nlopt_set_min_objective(f->opt, objective, f);
	nlopt_set_maxeval(f->opt, o->max_evaluations);
	if (o->xtol > 0.0) {
		nlopt_set_xtol_rel(f->opt, o->xtol);
		nlopt_set_xtol_abs1(f->opt, o->xtol);
	}
	if (o->ftol > 0.0)
		nlopt_set_ftol_rel(f->opt, o->ftol);
	nlopt_set_initial_step1(f->opt, o->initial_step > 0.0 ? o->initial_step : 0.1);
	double *u = malloc(sizeof(double) * (size_t)p->n), fu = 0.0;
	if (u == NULL) {
		nlopt_destroy(f->opt);
		return eha_err_set(err, "fit: out of memory"), NLOPT_OUT_OF_MEMORY;
	}
	memcpy(u, f->u0, sizeof(double) * (size_t)p->n);
	int code = nlopt_optimize(f->opt, u, &fu);
	free(u);
	nlopt_destroy(f->opt);
	f->opt = NULL;
	return code;
}

/*
** The Jacobian at best_u (r0: the residuals there), column by column: a
** central difference, or one-sided where the step meets a bound or a
** neighbour failed; a column with both neighbours failed is NAN.
** Returns EHA_FIT_ABORT when the callback aborted, else EHA_FIT_OK.
*/
static int jacobian(fit_run *f, const double *r0, double *u, double *rp, double *rm)
{
	const eha_fit_problem *p = f->p;
	eha_fit_result *res = f->res;
	double h = f->o->fd_step > 0.0 ? f->o->fd_step : 1e-3;
	if (h > 0.5)
		h = 0.5;
	for (int j = 0; j < p->n; j++) {
		double *col = res->jacobian + (size_t)j * (size_t)p->m, cost;
		double uj = f->best_u[j], up = fmin(uj + h, 1.0), dn = fmax(uj - h, 0.0);
		int okp = 1, okm = 1;
		memcpy(u, f->best_u, sizeof(double) * (size_t)p->n);
		if (stop_requested(f)) {
			f->stopped = 1;
			return EHA_FIT_OK;
		}
		if (up > uj) {
			u[j] = up;
			int rc = evaluate(f, EHA_FIT_EVAL_JACOBIAN, u, rp, &cost);
			res->jacobian_evaluations++;
			if (rc == EHA_FIT_ABORT)
				return rc;
			okp = rc == EHA_FIT_OK;
		} else
			memcpy(rp, r0, sizeof(double) * (size_t)p->m);
		if (dn < uj) {
			u[j] = dn;
			int rc = evaluate(f, EHA_FIT_EVAL_JACOBIAN, u, rm, &cost);
			res->jacobian_evaluations++;
			if (rc == EHA_FIT_ABORT)
				return rc;
			okm = rc == EHA_FIT_OK;
		} else
			memcpy(rm, r0, sizeof(double) * (size_t)p->m);
		const double *a = rp, *b = rm;
		double step = up - dn;
		if (!okp && okm && dn < uj) {
			a = r0;
			step = uj - dn;
		} else if (okp && !okm && up > uj) {
			b = r0;
			step = up - uj;
		} else if (!okp || !okm)
			step = 0.0;
		double norm = 0.0;
		for (int i = 0; i < p->m; i++) {
			col[i] = step > 0.0 ? (a[i] - b[i]) / step : NAN;
			norm += col[i] * col[i];
		}
		res->column_norm[j] = sqrt(norm);
	}
	return EHA_FIT_OK;
}

/*
** sigma from the SVD of the columns of J that could be computed:
** (J^T J)^-1 = V S^-2 V^T over the singular values that are not zero; a
** parameter with a component along a zero singular value is unseen.
*/
static int analyse(fit_run *f, eha_err *err)
{
	const eha_fit_problem *p = f->p;
	eha_fit_result *res = f->res;
	int m = p->m, n = p->n, nv = 0;
	int *cols = malloc(sizeof(int) * (size_t)n);
	double *a = malloc(sizeof(double) * (size_t)m * (size_t)n);
	double *s = malloc(sizeof(double) * (size_t)(min_mn(m, n) + 1));
	double *vt = malloc(sizeof(double) * (size_t)n * (size_t)n);
	double *superb = malloc(sizeof(double) * (size_t)(min_mn(m, n) + 1));
	int rc = 0;
	if (!cols || !a || !s || !vt || !superb) {
		rc = eha_err_set(err, "fit: out of memory for the Jacobian's SVD");
		goto done;
	}
	for (int j = 0; j < n; j++)
		if (isfinite(res->column_norm[j])) {
			memcpy(a + (size_t)nv * (size_t)m, res->jacobian + (size_t)j * (size_t)m, sizeof(double) * (size_t)m);
			cols[nv++] = j;
		}
	res->has_jacobian = 1;
	if (nv == 0)
		goto done;
	int k = min_mn(m, nv);
	lapack_int info = LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'N', 'A', m, nv, a, m, s, NULL, 1, vt, nv, superb);
	if (info != 0) {
		rc = eha_err_set(err, "fit: the SVD of the Jacobian failed (LAPACK dgesvd info %d)", (int)info);
		res->has_jacobian = 0;
		goto done;
	}
	int rank = 0;
	for (int i = 0; i < k; i++) {
		res->singular[i] = s[i];
		if (s[0] > 0.0 && s[i] > FIT_RANK_RTOL * s[0])
			rank++;
	}
	res->rank = rank;
	res->condition = rank < nv ? INFINITY : s[0] / s[nv - 1];
	double poor = f->o->poor_fraction > 0.0 ? f->o->poor_fraction : 0.5;
	for (int c = 0; c < nv; c++) {
		int j = cols[c], unseen = 0;
		double var = 0.0;
		for (int i = 0; i < nv; i++) {
			double v = vt[i + (size_t)c * (size_t)nv];   /* row i of V^T: the i-th right singular vector */
			if (i < rank)
				var += v * v / (s[i] * s[i]);
			else if (fabs(v) > FIT_NULL_TOL)
				unseen = 1;
		}
		double su = unseen ? INFINITY : sqrt(var);
		res->sigma_fraction[j] = su;
		/* in SI, linearised at the best point: dx/du su */
		if (eha_fit_is_log(p, j))
			res->sigma[j] = su * res->x[j] * log(p->upper[j] / p->lower[j]);
		else
			res->sigma[j] = su * (p->upper[j] - p->lower[j]);
		res->determined[j] = isfinite(su) && su <= poor && res->column_norm[j] > 0.0;
	}
done:
	free(cols);
	free(a);
	free(s);
	free(vt);
	free(superb);
	return rc;
}

int eha_fit(const eha_fit_problem *p, const eha_fit_opts *o, eha_fit_result *res, eha_err *err)
{
	eha_err dropped;
	if (err == NULL)
		err = &dropped;
	if (eha_fit_check(p, o, err) < 0)
		return -1;
	int n = p->n, m = p->m, rc = -1;
	fit_run f = { .p = p, .o = o, .res = res };
	f.x = malloc(sizeof(double) * (size_t)n);
	f.u0 = malloc(sizeof(double) * (size_t)n);
	f.best_u = malloc(sizeof(double) * (size_t)n);
	f.r = malloc(sizeof(double) * (size_t)m);
	double *u = malloc(sizeof(double) * (size_t)n);
	double *rp = malloc(sizeof(double) * (size_t)m), *rm = malloc(sizeof(double) * (size_t)m);
	double *r0 = malloc(sizeof(double) * (size_t)m);
	if (!f.x || !f.u0 || !f.best_u || !f.r || !u || !rp || !rm || !r0) {
		eha_err_set(err, "fit: out of memory");
		goto done;
	}
	for (int j = 0; j < n; j++)
		f.u0[j] = to_u(p, j, p->start[j]);
	memcpy(f.best_u, f.u0, sizeof(double) * (size_t)n);

	/* the start point: it must work, or there is nothing to fit */
	double cost = 0.0;
	int erc = evaluate(&f, EHA_FIT_EVAL_START, f.u0, res->residuals_start, &cost);
	res->evaluations = 1;
	if (erc != EHA_FIT_OK) {
		if (erc == EHA_FIT_ABORT)
			res->aborted = 1;
		else
			res->start_failed = 1;
		eha_err_set(err, "%s", f.msg);
		goto done;
	}
	res->cost_start = res->cost = cost;
	memcpy(res->residuals, res->residuals_start, sizeof(double) * (size_t)m);
	f.penalty = o->penalty > 0.0 ? o->penalty : 1e3 * (1.0 + cost);

	int code = NLOPT_MAXEVAL_REACHED;
	if (o->max_evaluations > 1 && cost > 0.0) {
		err->msg[0] = '\0';
		code = search(&f, err);
		if (code == NLOPT_OUT_OF_MEMORY || code == NLOPT_INVALID_ARGS) {
			if (!err->msg[0])
				eha_err_set(err, "fit: NLopt stopped with %s", nlopt_result_to_string((nlopt_result)code));
			goto done;
		}
	} else if (cost == 0.0)
		code = NLOPT_STOPVAL_REACHED;     /* nothing to improve */
	if (f.aborted) {
		res->aborted = 1;
		eha_err_set(err, "%s", f.msg);
		goto done;
	}
	if (f.capped && code == NLOPT_FORCED_STOP)
		code = NLOPT_MAXEVAL_REACHED;
	res->status = code;
	res->status_name = f.stopped ? "FORCED_STOP" : nlopt_result_to_string((nlopt_result)code);
	if (res->status_name == NULL)
		res->status_name = "UNKNOWN";
	to_si(&f, f.best_u, res->x);
	if (f.stopped) {
		rc = 0;
		goto done;
	}

	/* the best point again: the centre of the differences, and its outputs for the caller */
	erc = evaluate(&f, EHA_FIT_EVAL_FINAL, f.best_u, r0, &cost);
	res->jacobian_evaluations++;
	if (erc == EHA_FIT_ABORT) {
		res->aborted = 1;
		eha_err_set(err, "%s", f.msg);
		goto done;
	}
	if (erc == EHA_FIT_OK) {
		memcpy(res->residuals, r0, sizeof(double) * (size_t)m);
		res->cost = cost;
	} else
		memcpy(r0, res->residuals, sizeof(double) * (size_t)m);
	if (jacobian(&f, r0, u, rp, rm) == EHA_FIT_ABORT) {
		res->aborted = 1;
		eha_err_set(err, "%s", f.msg);
		goto done;
	}
	if (f.stopped) {
		res->status = NLOPT_FORCED_STOP;
		res->status_name = "FORCED_STOP";
		rc = 0;
		goto done;
	}
	rc = analyse(&f, err) < 0 ? -1 : 0;
done:
	free(f.x);
	free(f.u0);
	free(f.best_u);
	free(f.r);
	free(u);
	free(rp);
	free(rm);
	free(r0);
	return rc;
}
