/*
** fit.h -- calibration: a bounded, derivative-free least-squares fit of a
** few parameters to measured values, and how well the data determine them.
**
** The caller supplies the residuals: a callback that, for parameters x in
** SI, writes m residuals already normalised (each one divided by its
** tolerance and multiplied by the square root of its weight).  The cost is
** their sum of squares.  Inside, every parameter is scaled to u in [0, 1]
** between its bounds, so that one step size and one tolerance suit
** parameters of any magnitude, and NLopt minimises the cost over the unit
** box (LN_BOBYQA by default, LN_NELDERMEAD or LN_COBYLA).  The scale is
** linear, u = (x - lower)/(upper - lower), or, for a parameter that spans
** decades (log_scale[j] != 0; lower > 0), logarithmic:
**   u = ln(x/lower) / ln(upper/lower),   x = lower (upper/lower)^u.
**
** After the minimum, a central-difference Jacobian J = dr/du (step
** fd_step of the range, one-sided at a bound) gives per parameter
**   column_norm  |J(:, j)|: the change of the residual vector over the
**                whole range, linearised;
**   sigma_fraction  sigma_u = sqrt([(J^T J)^-1]_jj): the 1-sigma
**                uncertainty in u, a fraction of the normalised range, when
**                each residual's tolerance is its 1-sigma error (the
**                pseudo-inverse from an SVD; infinite along a direction
**                the residuals do not see);
**   sigma        the same in SI, linearised at the best x: dx/du sigma_u,
**                (upper - lower) sigma_u on a linear scale,
**                x ln(upper/lower) sigma_u on a log scale;
**   determined   sigma_u <= poor_fraction (0.5) of the normalised range.
**
** A point the callback cannot evaluate costs a penalty and is reported to
** `failed`; it does not stop the fit.  Only the start point must succeed.
** Nothing here calls back into a scripting language's error machinery:
** the callback returns codes (STYLE.md, "Do this" 5).
*/
#ifndef EHA_FIT_H
#define EHA_FIT_H

#include <signal.h>
#include <stddef.h>

#include "core/err.h"

typedef enum eha_fit_method { EHA_FIT_BOBYQA, EHA_FIT_NELDERMEAD, EHA_FIT_COBYLA } eha_fit_method;

/* what an evaluation is for (the caller may keep the outputs of START and FINAL) */
typedef enum eha_fit_stage {
	EHA_FIT_EVAL_START,      /* the start point: its failure ends the fit */
	EHA_FIT_EVAL_SEARCH,     /* a point the minimiser tries */
	EHA_FIT_EVAL_FINAL,      /* the best point again, centre of the Jacobian */
	EHA_FIT_EVAL_JACOBIAN    /* a finite-difference neighbour of the best point */
} eha_fit_stage;

/* what the residual callback returns */
enum {
	EHA_FIT_OK = 0,
	EHA_FIT_POINT_FAILED = 1,   /* this point cannot be evaluated: penalised, the fit goes on */
	EHA_FIT_ABORT = -1          /* stop the fit now (an interrupt, a time limit) */
};

/* residuals at x (SI, n values) into r (m values); a message in msg unless EHA_FIT_OK */
typedef int (*eha_fit_residual_fn)(void *user, eha_fit_stage stage, const double *x, double *r,
                                   char *msg, size_t msgn);

typedef struct eha_fit_problem {
	int n, m;                          /* parameters (>= 1), residuals (>= 1) */
	const double *lower, *upper;       /* SI bounds, lower < upper */
	const double *start;               /* SI, inside the bounds */
	eha_fit_residual_fn residual;
	void *user;
	/* told about every point that failed (to record it); may be NULL */
	void (*failed)(void *user, eha_fit_stage stage, const double *x, const char *msg);
	/* n flags: nonzero puts parameter j on a log scale (needs lower > 0); NULL: all linear */
	const int *log_scale;
} eha_fit_problem;

typedef struct eha_fit_opts {
	eha_fit_method method;
	int max_evaluations;      /* evaluations of the search, the start included; >= 1 */
	double xtol;              /* stop when a step moves every u by less than xtol (relative and absolute); 0: off */
	double ftol;              /* stop when the cost changes by less than ftol relative; 0: off */
	double penalty;           /* cost of a failed point; <= 0: 1e3 (1 + cost at the start) */
	double initial_step;      /* first step of the minimiser, in u; <= 0: 0.1 */
	double fd_step;           /* Jacobian step, in u; <= 0: 1e-3 */
	double poor_fraction;     /* sigma above this fraction of the range: poorly determined; <= 0: 0.5 */
	/* the search stops (status FORCED_STOP) when *stop_flag or should_stop(stop_user) */
	volatile sig_atomic_t *stop_flag;
	int (*should_stop)(void *user);
	void *stop_user;
} eha_fit_opts;

typedef struct eha_fit_result {
	int n, m;
	/* arrays in the caller's block (eha_fit_result_init) */
	double *x;                /* n: the best parameters, SI */
	double *residuals;        /* m: at x */
	double *residuals_start;  /* m: at the start */
	double *jacobian;         /* m x n, column-major: dr_i/du_j */
	double *column_norm;      /* n */
	double *sigma;            /* n, SI (linearised at x); INFINITY along an unseen direction, NAN when not computed */
	double *sigma_fraction;   /* n: sigma_u, in u (linear scale: sigma / (upper - lower)) */
	int *determined;          /* n: 1 determined, 0 poorly determined */
	double *singular;         /* min(m, n), descending */
	double cost, cost_start;
	double condition;         /* s_max / s_min of J (INFINITY when rank-deficient) */
	int rank;
	int evaluations;          /* of the search, the start included */
	int jacobian_evaluations; /* the best point again and its neighbours */
	int improvements;         /* times the search found a better point */
	int failures;             /* failed points, all stages */
	int has_jacobian;         /* column_norm, sigma, determined are valid */
	int status;               /* NLopt's code (nlopt_result) */
	const char *status_name;  /* "XTOL_REACHED", "MAXEVAL_REACHED", "FORCED_STOP", ... */
	int start_failed;         /* eha_fit returned -1: the start point could not be evaluated */
	int aborted;              /* eha_fit returned -1: the callback asked to stop */
} eha_fit_result;

/* bytes of the caller's block for n parameters and m residuals (0 when too large) */
size_t eha_fit_result_size(int n, int m);
/* point res's arrays into block (eha_fit_result_size bytes, suitably aligned) */
void eha_fit_result_init(eha_fit_result *res, int n, int m, void *block);

/* defaults: BOBYQA, 200 evaluations, xtol 1e-4, ftol off */
void eha_fit_defaults(eha_fit_opts *o);
/* method by name: "bobyqa", "neldermead", "cobyla"; -1 when unknown */
int eha_fit_method_find(const char *name);
const char *eha_fit_method_name(eha_fit_method m);

/* parameter j of p is on a log scale */
int eha_fit_is_log(const eha_fit_problem *p, int j);

/* check bounds, start, scales and options; -1 with the parameter's index and the reason */
int eha_fit_check(const eha_fit_problem *p, const eha_fit_opts *o, eha_err *err);

/*
** Fit.  Returns 0 with the best point and its analysis in res (also when
** the search ended by a stop request: status FORCED_STOP, no Jacobian), or
** -1 with err: bad input, out of memory, the start point failed
** (res->start_failed, err holds the callback's message) or the callback
** aborted (res->aborted).
*/
int eha_fit(const eha_fit_problem *p, const eha_fit_opts *o, eha_fit_result *res, eha_err *err);

#endif
