/*
** ode.c -- CVODE 6.x wrapper (see ode.h).
**
** The call sequence is the one of SUNDIALS' cvRoberts_dns.c: context, vector,
** CVodeCreate(CV_BDF), CVodeInit, tolerances, root functions, dense matrix and
** linear solver.  Every call is checked by CHECK() and there is one `fail`
** path that frees in reverse order.  Discontinuities are crossed as in
** cvDisc_dns.c / cvRocket_dns.c: stop (stop time or root), let the model
** switch its mode, CVodeReInit.
*/
#include "core/ode.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct ode_run {
	const eha_ode_problem *p;
	char cvode_msg[256];      /* CVODE's last error message, kept for ours */
	int user_failed;          /* the model returned < 0 */
} ode_run;

static int cv_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud)
{
	ode_run *r = ud;
	int rc = r->p->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), r->p->user);
	if (rc < 0)
		r->user_failed = 1;
	return rc;
}

static int cv_root(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
	ode_run *r = ud;
	return r->p->roots(t, N_VGetArrayPointer(y), g, r->p->user) < 0 ? -1 : 0;
}

/* CVODE's messages go into the run record, never to stderr. */
static void cv_errh(int code, const char *module, const char *function, char *msg, void *ud)
{
	ode_run *r = ud;
	(void)code;
	(void)module;
	snprintf(r->cvode_msg, sizeof r->cvode_msg, "%s: %s", function, msg);
}

/* CVodeReInit resets CVODE's counters, so they are added up before each restart. */
static void add_stats(void *mem, eha_ode_stats *s)
{
	long v;
	if (CVodeGetNumSteps(mem, &v) == CV_SUCCESS) s->steps += v;
	if (CVodeGetNumRhsEvals(mem, &v) == CV_SUCCESS) s->rhs_calls += v;
	if (CVodeGetNumJacEvals(mem, &v) == CV_SUCCESS) s->jac_evals += v;
	if (CVodeGetNumLinRhsEvals(mem, &v) == CV_SUCCESS) s->lin_rhs_calls += v;
	if (CVodeGetNumErrTestFails(mem, &v) == CV_SUCCESS) s->err_test_fails += v;
	if (CVodeGetNumGEvals(mem, &v) == CV_SUCCESS) s->root_evals += v;
	long ni, nf;
	if (CVodeGetNonlinSolvStats(mem, &ni, &nf) == CV_SUCCESS) {
		s->nonlin_iters += ni;
		s->nonlin_conv_fails += nf;
	}
	sunrealtype h;
	int q;
	if (CVodeGetLastStep(mem, &h) == CV_SUCCESS) s->last_step = h;
	if (CVodeGetLastOrder(mem, &q) == CV_SUCCESS) s->last_order = q;
}

/*
** Integrate the quadratures over one internal step [a, b] with 2-point
** Gauss-Legendre on CVODE's interpolating polynomial: exact to degree 3, an
** error of O(h^5) per step, far below the states' own error at the step
** sizes the error test allows.  (3 points, exact to degree 5, cost 10 %
** more run time for no change in the energy balance at 1e-7.)
*/
static int quad_step(void *mem, const eha_ode_problem *p, double a, double b,
                     N_Vector ytmp, double *qv, double *qint)
{
	static const double node[2] = { -0.5773502691896258, 0.5773502691896258 };
	static const double weight[2] = { 1.0, 1.0 };
	double half = 0.5 * (b - a), mid = 0.5 * (a + b);
	if (!(half > 0.0))
		return 0;
	for (int k = 0; k < 2; k++) {
		double tq = mid + half * node[k];
		if (CVodeGetDky(mem, tq, 0, ytmp) != CV_SUCCESS)
			return -1;
		if (p->quad(tq, N_VGetArrayPointer(ytmp), qv, p->user) < 0)
			return -1;
		for (int i = 0; i < p->nquad; i++)
			qint[i] += weight[k] * half * qv[i];
	}
	return 0;
}

#define CHECK(call, what)                                                       \
	do {                                                                    \
		if ((call) < 0) {                                               \
			eha_err_set(err, "CVODE setup failed in %s", what);     \
			status = EHA_ODE_FAILED;                                \
			goto fail;                                              \
		}                                                               \
	} while (0)
#define CHECKPTR(ptr, what)                                                     \
	do {                                                                    \
		if ((ptr) == NULL) {                                            \
			eha_err_set(err, "CVODE setup failed in %s (out of memory)", what); \
			status = EHA_ODE_FAILED;                                \
			goto fail;                                              \
		}                                                               \
	} while (0)

static int check_problem(const eha_ode_problem *p, double t0, const double *tout, int nout,
                         const double *tstops, int nstops, eha_err *err)
{
	if (p->n <= 0 || p->rhs == NULL)
		return eha_err_set(err, "ODE problem without states or right-hand side");
	if (p->nroots > 0 && p->roots == NULL)
		return eha_err_set(err, "ODE problem with %d roots but no root function", p->nroots);
	if (p->nquad > 0 && p->quad == NULL)
		return eha_err_set(err, "ODE problem with %d quadratures but no integrand", p->nquad);
	if (!(p->rtol > 0.0) || p->atol == NULL)
		return eha_err_set(err, "ODE tolerances must be positive (rtol = %g)", p->rtol);
	for (int i = 0; i < p->n; i++)
		if (!(p->atol[i] > 0.0))
			return eha_err_set(err, "ODE absolute tolerance of state %d must be positive (got %g)", i, p->atol[i]);
	if (nout < 1 || !(tout[0] >= t0))
		return eha_err_set(err, "ODE output times must start at or after t0 = %g", t0);
	for (int k = 1; k < nout; k++)
		if (!(tout[k] > tout[k - 1]))
			return eha_err_set(err, "ODE output times must increase (index %d: %g after %g)", k, tout[k], tout[k - 1]);
	for (int k = 1; k < nstops; k++)
		if (!(tstops[k] >= tstops[k - 1]))
			return eha_err_set(err, "ODE stop times must be sorted (index %d)", k);
	return 0;
}

eha_ode_status eha_ode_solve(const eha_ode_problem *p, double t0, double *y,
                             const double *tout, int nout,
                             const double *tstops, int nstops,
                             double *qint, eha_ode_stats *stats,
                             double *t_reached, eha_err *err)
{
	eha_ode_status status = EHA_ODE_OK;
	SUNContext ctx = NULL;
	N_Vector yv = NULL, atolv = NULL, ytmp = NULL;
	SUNMatrix A = NULL;
	SUNLinearSolver LS = NULL;
	void *mem = NULL;
	int *rootsfound = NULL;
	double *qv = NULL;
	ode_run run = { .p = p };
	double t = t0;

	memset(stats, 0, sizeof *stats);
	if (t_reached)
		*t_reached = t0;
	for (int i = 0; i < p->nquad; i++)
		qint[i] = 0.0;
	if (check_problem(p, t0, tout, nout, tstops, nstops, err) < 0)
		return EHA_ODE_BADINPUT;

	CHECK(SUNContext_Create(NULL, &ctx), "SUNContext_Create");
	CHECKPTR(yv = N_VNew_Serial(p->n, ctx), "N_VNew_Serial");
	CHECKPTR(atolv = N_VNew_Serial(p->n, ctx), "N_VNew_Serial");
	CHECKPTR(ytmp = N_VNew_Serial(p->n, ctx), "N_VNew_Serial");
	/* fused vector kernels: CVODE's predictor, corrector and interpolation
	   combine several vectors at once; for small systems the per-call
	   overhead of the unfused operations dominates */
	N_VEnableFusedOps_Serial(yv, SUNTRUE);
	N_VEnableFusedOps_Serial(ytmp, SUNTRUE);
	memcpy(N_VGetArrayPointer(yv), y, sizeof(double) * (size_t)p->n);
	memcpy(N_VGetArrayPointer(atolv), p->atol, sizeof(double) * (size_t)p->n);
	CHECKPTR(mem = CVodeCreate(CV_BDF, ctx), "CVodeCreate");
	CHECK(CVodeSetErrHandlerFn(mem, cv_errh, &run), "CVodeSetErrHandlerFn");
	CHECK(CVodeInit(mem, cv_rhs, t0, yv), "CVodeInit");
	CHECK(CVodeSVtolerances(mem, p->rtol, atolv), "CVodeSVtolerances");
	CHECK(CVodeSetUserData(mem, &run), "CVodeSetUserData");
	if (p->nroots > 0) {
		CHECK(CVodeRootInit(mem, p->nroots, cv_root), "CVodeRootInit");
		CHECK(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
		CHECKPTR(rootsfound = calloc((size_t)p->nroots, sizeof *rootsfound), "root buffer");
	}
	if (p->nquad > 0)
		CHECKPTR(qv = calloc((size_t)p->nquad, sizeof *qv), "quadrature buffer");
	CHECKPTR(A = SUNDenseMatrix(p->n, p->n, ctx), "SUNDenseMatrix");
	CHECKPTR(LS = SUNLinSol_Dense(yv, A, ctx), "SUNLinSol_Dense");
	CHECK(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");
	CHECK(CVodeSetMaxNumSteps(mem, p->max_steps > 0 ? p->max_steps : 500000), "CVodeSetMaxNumSteps");
	if (p->stab_lim_det)
		CHECK(CVodeSetStabLimDet(mem, SUNTRUE), "CVodeSetStabLimDet");
	if (p->hmax > 0.0)
		CHECK(CVodeSetMaxStep(mem, p->hmax), "CVodeSetMaxStep");

	double tend = tout[nout - 1];
	int kout = 0, kstop = 0;
	long polls = 0;     /* solver steps taken: the stop request is polled every 16 */
	while (kstop < nstops && !(tstops[kstop] > t0))
		kstop++;
	if (tout[0] == t0 && p->sample) {
		int src = p->sample(t0, y, qint, p->user);
		if (src < 0) {
			status = EHA_ODE_FAILED;
			eha_err_set(err, "output buffer refused the sample at t = %g s", t0);
			goto fail;
		}
		kout = 1;
		if (src > 0) {            /* stopped before the first step */
			eha_err_set(err, "stopped at t = %.9g s on request", t0);
			status = EHA_ODE_STOPPED;
			goto done;
		}
	}

	while (kout < nout) {
		double tstop = (kstop < nstops && tstops[kstop] < tend) ? tstops[kstop] : tend;
		if (CVodeSetStopTime(mem, tstop) < 0) {
			eha_err_set(err, "CVODE refused the stop time %.9g s", tstop);
			status = EHA_ODE_FAILED;
			break;
		}
		sunrealtype tcur;
		int flag = CVode(mem, tstop, yv, &tcur, CV_ONE_STEP);
		if (flag < 0) {
			char *name = CVodeGetReturnFlagName(flag);
			if (run.user_failed)
				eha_err_set(err, "solver stopped at t = %.9g s: the model failed in its right-hand side", (double)t);
			else
				eha_err_set(err, "solver failed at t = %.9g s: %s%s%s", (double)t,
				            name ? name : "CVODE error", run.cvode_msg[0] ? ": " : "", run.cvode_msg);
			free(name);
			status = EHA_ODE_FAILED;
			break;
		}
		if (p->nquad > 0 && quad_step(mem, p, t, tcur, ytmp, qv, qint) < 0) {
			eha_err_set(err, "energy integrand failed at t = %.9g s", (double)tcur);
			status = EHA_ODE_FAILED;
			break;
		}
		/* samples at the output times this step passed (CVODE's interpolant) */
		while (kout < nout && tout[kout] <= tcur) {
			double *ys = N_VGetArrayPointer(ytmp);
			if (tout[kout] == tcur)
				memcpy(ys, N_VGetArrayPointer(yv), sizeof(double) * (size_t)p->n);
			else if (CVodeGetDky(mem, tout[kout], 0, ytmp) != CV_SUCCESS) {
				eha_err_set(err, "interpolation failed at t = %.9g s", tout[kout]);
				status = EHA_ODE_FAILED;
				goto done;
			}
			int src = p->sample ? p->sample(tout[kout], ys, qint, p->user) : 0;
			if (src < 0) {
				eha_err_set(err, "output buffer refused the sample at t = %.9g s", tout[kout]);
				status = EHA_ODE_FAILED;
				goto done;
			}
			kout++;
			if (src > 0) {
				eha_err_set(err, "stopped at t = %.9g s on request", tout[kout - 1]);
				status = EHA_ODE_STOPPED;
				t = tcur;      /* state, quadratures and t_reached agree: the ledger closes */
				goto done;
			}
		}
		t = tcur;
		if (p->abort_flag && *p->abort_flag) {
			status = EHA_ODE_INTERRUPTED;
			eha_err_set(err, "interrupted at t = %.9g s", t);
			break;
		}
		if (p->should_stop && ++polls % 16 == 0 && p->should_stop(p->user)) {
			status = EHA_ODE_INTERRUPTED;
			eha_err_set(err, "stopped at t = %.9g s (time limit or stop request)", t);
			break;
		}
		if (flag == CV_ROOT_RETURN || (flag == CV_TSTOP_RETURN && tcur < tend)) {
			double *yy = N_VGetArrayPointer(yv);
			int rc = 0;
			if (flag == CV_ROOT_RETURN) {
				CVodeGetRootInfo(mem, rootsfound);
				if (p->event)
					rc = p->event(tcur, yy, rootsfound, p->user);
				/* a root exactly at a stop time: the stop is reached too (its
				   event must run, and it must not be asked for again) */
				if (rc >= 0 && kstop < nstops && !(tstops[kstop] > tcur)) {
					while (kstop < nstops && !(tstops[kstop] > tcur))
						kstop++;
					if (p->event)
						rc = p->event(tcur, yy, NULL, p->user);
				}
			} else {
				kstop++;
				while (kstop < nstops && !(tstops[kstop] > tcur))
					kstop++;
				if (p->event)
					rc = p->event(tcur, yy, NULL, p->user);
			}
			if (rc < 0) {
				eha_err_set(err, "the model refused to continue after the event at t = %.9g s", (double)tcur);
				status = EHA_ODE_FAILED;
				break;
			}
			stats->events++;
			add_stats(mem, stats);
			sunrealtype h_last = 0.0;
			CVodeGetLastStep(mem, &h_last);
			if (CVodeReInit(mem, tcur, yv) < 0) {
				eha_err_set(err, "CVODE could not restart after the event at t = %.9g s", (double)tcur);
				status = EHA_ODE_FAILED;
				break;
			}
			/* restart with a fraction of the step that led here rather than
			   CVODE's estimate from scratch: after a mode switch the
			   solution is smooth again at the scale it had (an event every
			   few milliseconds, stick/slip or samples, otherwise costs a
			   dozen tiny order-1 steps each); the error test still governs */
			if (h_last > 0.0)
				CVodeSetInitStep(mem, 0.1 * h_last);
			stats->restarts++;
		}
	}
done:
	memcpy(y, N_VGetArrayPointer(yv), sizeof(double) * (size_t)p->n);
	/* on failure the samples up to tout[kout-1] were emitted: the partial result */
	if (t_reached)
		*t_reached = t;
	add_stats(mem, stats);
fail:
	if (LS) SUNLinSolFree(LS);
	if (A) SUNMatDestroy(A);
	if (mem) CVodeFree(&mem);
	if (ytmp) N_VDestroy(ytmp);
	if (atolv) N_VDestroy(atolv);
	if (yv) N_VDestroy(yv);
	if (ctx) SUNContext_Free(&ctx);
	free(qv);
	free(rootsfound);
	return status;
}
