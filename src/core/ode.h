/*
** ode.h -- the one place ehalab talks to SUNDIALS CVODE.
**
** A problem is a right-hand side plus, optionally: root functions for the
** discontinuities a model knows about (end stops, valves), an event hook that
** switches the model's mode at a root or a stop time, quadrature integrands
** (energy integrals of the power ledger) and a sample hook called at every
** requested output time.  The wrapper runs CVODE (BDF, Newton, dense direct
** solver) in one-step mode so that it can integrate the quadratures over each
** internal step with Gauss-Legendre nodes on CVODE's own interpolant, emit
** samples at exact output times, and stop cleanly on an abort request.
**
** Nothing here allocates after eha_ode_solve() starts stepping except CVODE's
** own workspace, created once per call.
*/
#ifndef EHA_ODE_H
#define EHA_ODE_H

#include <signal.h>

#include "core/err.h"

/* ydot = f(t, y). Return 0 on success, > 0 for a recoverable failure
   (CVODE retries with a smaller step), < 0 to stop the run. */
typedef int (*eha_ode_rhs_fn)(double t, const double *y, double *ydot, void *user);
/* g[nroots] = root functions; a sign change of g[i] is an event */
typedef int (*eha_ode_root_fn)(double t, const double *y, double *g, void *user);
/* Called at a root (dir[i] = +1/-1 for the roots found, 0 otherwise) or, with
   dir == NULL, at a stop time.  May change the model's mode and the state y;
   CVODE is re-initialised afterwards in both cases.  Return < 0 to stop. */
typedef int (*eha_ode_event_fn)(double t, double *y, const int *dir, void *user);
/* q[nquad] = integrands at (t, y) */
typedef int (*eha_ode_quad_fn)(double t, const double *y, double *q, void *user);
/* one output sample: the state at an output time and the quadratures so far;
   < 0 fails the run, > 0 stops it cleanly (EHA_ODE_STOPPED) */
typedef int (*eha_ode_sample_fn)(double t, const double *y, const double *qint, void *user);
/* polled every few steps; non-zero stops the run (deadline, UI key) */
typedef int (*eha_ode_stop_fn)(void *user);

typedef struct eha_ode_problem {
	int n;                    /* states */
	int nroots;               /* root functions (0: none) */
	int nquad;                /* quadratures (0: none) */
	eha_ode_rhs_fn rhs;
	eha_ode_root_fn roots;
	eha_ode_event_fn event;
	eha_ode_quad_fn quad;
	eha_ode_sample_fn sample;
	eha_ode_stop_fn should_stop;
	void *user;
	double rtol;              /* relative tolerance */
	const double *atol;       /* absolute tolerance per state (n values) */
	double hmax;              /* 0: no limit */
	long max_steps;           /* 0: 500000 */
	/* BDF of order 3-5 is not stable near the imaginary axis: a lightly
	   damped mode far above the dynamics of interest (the hydraulic mode of
	   a valve-controlled cylinder, ~5000 rad/s) rings at solver level unless
	   CVODE's stability limit detection lowers the order.  It costs ~20 %
	   on problems without such a mode, so it is the model's choice. */
	int stab_lim_det;
	volatile sig_atomic_t *abort_flag;   /* set by SIGINT; may be NULL */
} eha_ode_problem;

typedef struct eha_ode_stats {
	long steps, rhs_calls, jac_evals, lin_rhs_calls;
	long err_test_fails, nonlin_iters, nonlin_conv_fails;
	long root_evals, events, restarts;
	double last_step;
	int last_order;
} eha_ode_stats;

typedef enum eha_ode_status {
	EHA_ODE_OK = 0,
	EHA_ODE_FAILED = -1,       /* CVODE or the model gave up: err says when and why */
	EHA_ODE_INTERRUPTED = -2,  /* abort flag or should_stop */
	EHA_ODE_BADINPUT = -3,     /* the problem itself was malformed */
	EHA_ODE_STOPPED = -4       /* the sample hook asked to stop (a UI key): the samples so far stand */
} eha_ode_status;

/*
** Integrate from t0 with initial state y (overwritten with the state at the
** time reached) through the output times tout[nout] (strictly increasing,
** tout[0] >= t0; a sample is emitted for each, including t0 if listed).
** tstops[nstops] (increasing) are known discontinuities (steps in the command):
** the solver stops there, calls the event hook with dir == NULL and restarts.
** qint[nquad] receives the quadratures (started at 0).  *t_reached says how
** far the integration got, also on failure: samples up to there were emitted.
*/
eha_ode_status eha_ode_solve(const eha_ode_problem *p, double t0, double *y,
                             const double *tout, int nout,
                             const double *tstops, int nstops,
                             double *qint, eha_ode_stats *stats,
                             double *t_reached, eha_err *err);

#endif
