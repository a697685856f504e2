/*
** run.c -- one simulation run (see run.h).
*/
#include "study/run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct run_ctx {
	eha_system *sys;
	eha_result *r;
	const eha_run_opts *o;
	double ydot[EHA_MAX_STATES];
	double out[EHA_MAX_OUTPUTS];
	double pw[EHA_MAX_POWER];
	double last_progress;          /* monotonic s of the last progress call (0: none yet) */
} run_ctx;

int eha_run_samples(const eha_run_opts *o)
{
	return (int)floor(o->duration / o->dt_out + 1e-9) + 1;
}

int eha_result_channels(const eha_system_class *cls)
{
	return 1 + cls->noutputs + 2 * cls->npower;
}

const char *eha_result_channel(const eha_system_class *cls, int c, char *buf, size_t n, const char **unit)
{
	const char *u = "";
	if (c == 0) {
		snprintf(buf, n, "t");
		u = "s";
	} else if (c <= cls->noutputs) {
		snprintf(buf, n, "%s", cls->outputs[c - 1].name);
		u = cls->outputs[c - 1].unit;
	} else if (c <= cls->noutputs + cls->npower) {
		snprintf(buf, n, "P_%s", cls->power[c - 1 - cls->noutputs].name);
		u = "W";
	} else {
		snprintf(buf, n, "E_%s", cls->power[c - 1 - cls->noutputs - cls->npower].name);
		u = "J";
	}
	if (unit)
		*unit = u;
	return buf;
}

int eha_result_find(const eha_system_class *cls, const char *name)
{
	char buf[64];
	int nch = eha_result_channels(cls);
	for (int c = 0; c < nch; c++)
		if (strcmp(eha_result_channel(cls, c, buf, sizeof buf, NULL), name) == 0)
			return c;
	return -1;
}

int eha_result_cavitation(const eha_result *r, eha_cavitation *out, int max)
{
	int n = 0;
	for (int c = 0; c < r->nch && n < max; c++) {
		char name[64], pname[80];
		eha_result_channel(r->cls, c, name, sizeof name, NULL);
		if (strncmp(name, "gas_", 4) != 0 || strlen(name + 4) >= sizeof out->node)
			continue;
		snprintf(pname, sizeof pname, "p_%s", name + 4);
		int pc = eha_result_find(r->cls, pname);
		const double *g = eha_result_series(r, c), *t = eha_result_series(r, 0);
		const double *p = pc >= 0 ? eha_result_series(r, pc) : NULL;
		eha_cavitation cv = { .t_first = NAN, .t_last = NAN, .gas_max = 0.0, .p_min = NAN };
		memcpy(cv.node, name + 4, strlen(name + 4) + 1);   /* fits: checked above */
		for (int k = 0; k < r->n; k++) {
			if (!(g[k] > EHA_CAVITATION_MIN))
				continue;
			if (isnan(cv.t_first))
				cv.t_first = t[k];
			cv.t_last = t[k];
			cv.gas_max = fmax(cv.gas_max, g[k]);
			if (p && !(p[k] >= cv.p_min))
				cv.p_min = p[k];
		}
		if (!isnan(cv.t_first))
			out[n++] = cv;
	}
	return n;
}

int eha_run_check_opts(const eha_run_opts *o, eha_err *err)
{
	if (!(o->duration > 0.0) || !isfinite(o->duration))
		return eha_err_set(err, "run: 'duration' = %g s must be > 0 s and finite", o->duration);
	if (!(o->dt_out > 0.0) || !(o->dt_out <= o->duration))
		return eha_err_set(err, "run: output interval 'dt' = %g s must be > 0 s and <= the duration %g s",
		                   o->dt_out, o->duration);
	if (o->duration / o->dt_out > 2e7)
		return eha_err_set(err, "run: %g samples are too many (duration / dt must be <= 2e7)", o->duration / o->dt_out);
	if (!(o->rtol >= 1e-12 && o->rtol <= 1e-2))
		return eha_err_set(err, "run: 'rtol' = %g is out of range (accepted: 1e-12 .. 1e-2)", o->rtol);
	return 0;
}

static int cb_rhs(double t, const double *y, double *ydot, void *user)
{
	run_ctx *c = user;
	return c->sys->cls->eval(c->sys, t, y, ydot, NULL, NULL);
}

static int cb_roots(double t, const double *y, double *g, void *user)
{
	run_ctx *c = user;
	return c->sys->cls->roots(c->sys, t, y, g);
}

static int cb_event(double t, double *y, const int *dir, void *user)
{
	run_ctx *c = user;
	return c->sys->cls->event ? c->sys->cls->event(c->sys, t, y, dir) : 0;
}

static int cb_quad(double t, const double *y, double *q, void *user)
{
	run_ctx *c = user;
	return c->sys->cls->eval(c->sys, t, y, c->ydot, NULL, q) < 0 ? -1 : 0;
}

static int cb_sample(double t, const double *y, const double *qint, void *user)
{
	run_ctx *c = user;
	eha_result *r = c->r;
	const eha_system_class *cls = c->sys->cls;
	if (r->n >= r->cap)
		return -1;
	if (cls->eval(c->sys, t, y, c->ydot, c->out, c->pw) < 0)
		return -1;
	int k = r->n++;
	size_t cap = (size_t)r->cap;
	r->data[k] = t;
	for (int i = 0; i < cls->noutputs; i++)
		r->data[(size_t)(1 + i) * cap + (size_t)k] = c->out[i];
	for (int i = 0; i < cls->npower; i++) {
		r->data[(size_t)(1 + cls->noutputs + i) * cap + (size_t)k] = c->pw[i];
		r->data[(size_t)(1 + cls->noutputs + cls->npower + i) * cap + (size_t)k] = qint[i];
	}
	if (c->o->progress) {
		struct timespec now;
		clock_gettime(CLOCK_MONOTONIC, &now);
		double w = (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
		if (w - c->last_progress >= c->o->progress_every) {
			c->last_progress = w;
			if (c->o->progress(c->o->progress_user, r))
				return 1;      /* stop: the samples so far are the result */
		}
	}
	return 0;
}

static int cb_should_stop(void *user)
{
	run_ctx *c = user;
	return c->o->should_stop ? c->o->should_stop(c->o->stop_user) : 0;
}

/* close the ledger: sum the integrals by kind; stored terms use their closed form */
static void close_ledger(const eha_system *s, const double *e0, const double *y1, eha_result *r)
{
	const eha_system_class *cls = s->cls;
	double e1[EHA_MAX_POWER];
	eha_balance *b = &r->balance;
	memset(b, 0, sizeof *b);
	cls->stored_energy(s, y1, e1);
	for (int i = 0; i < cls->npower; i++) {
		double e = r->energy[i];
		switch (cls->power[i].kind) {
		case EHA_PW_INPUT: b->input += e; break;
		case EHA_PW_OUTPUT: b->output += e; break;
		case EHA_PW_LOSS: b->loss += e; break;
		case EHA_PW_STORED:
			r->stored_delta[i] = isnan(e1[i]) ? e : e1[i] - e0[i];
			b->stored += r->stored_delta[i];
			break;
		}
	}
	b->residual = b->input - b->output - b->loss - b->stored;
	b->relative = fabs(b->input) > 0.0 ? b->residual / fabs(b->input) : 0.0;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/*
** The solver stops (and restarts) at every break of the command and of the
** load signal, however many there are (a piecewise-linear table may have
** thousands of points), and at every sample of a discrete controller.
** Returns the count, sorted and without duplicates, in *out (malloc'd).
*/
#define MAX_CONTROL_SAMPLES 2e7      /* as many as output samples (eha_run_check_opts) */

static int stop_times(const eha_system *s, double duration, double **out, eha_err *err)
{
	int nc = s->command_fn ? 0 : eha_signal_breaks(&s->command, 0.0, duration, NULL, 0);
	int nl = s->has_load && !s->load_fn ? eha_signal_breaks(&s->load, 0.0, duration, NULL, 0) : 0;
	/* the count in double first: 1e9 Hz over 10 s is 1e10 samples, an 80 GB
	   list outside --memory-limit, and past any int */
	double nsd = s->sample_fn && s->sample_period > 0.0 ? floor(duration / s->sample_period + 1e-9) : 0.0;
	if (!(nsd <= MAX_CONTROL_SAMPLES))
		return eha_err_set(err, "control.lua: sample_rate = %g Hz over a %g s run is %.4g controller samples; at "
		                   "most %g per run (accepted: sample_rate <= %g Hz for this duration)", 1.0 / s->sample_period,
		                   duration, nsd, MAX_CONTROL_SAMPLES, MAX_CONTROL_SAMPLES / duration), -2;
	long ns = (long)nsd;
	size_t n = (size_t)nc + (size_t)nl + (size_t)ns;
	double *t = malloc(sizeof(double) * (n > 0 ? n : 1));
	if (t == NULL)
		return -1;
	long k = 0;
	if (nc)
		k += eha_signal_breaks(&s->command, 0.0, duration, t, nc);
	if (nl)
		k += eha_signal_breaks(&s->load, 0.0, duration, t + k, nl);
	for (long j = 1; j <= ns; j++)
		t[k++] = (double)j * s->sample_period;
	qsort(t, (size_t)k, sizeof(double), cmp_double);
	int m = 0;      /* at most 2e7 + the signals' breaks: an int */
	for (long j = 0; j < k; j++)
		if (m == 0 || t[j] > t[m - 1] * (1 + 1e-12))
			t[m++] = t[j];
	*out = t;
	return m;
}

int eha_run(eha_system *s, const eha_run_opts *o, eha_result *r, eha_err *err)
{
	const eha_system_class *cls = s->cls;
	run_ctx c = { .sys = s, .r = r, .o = o };
	double y0[EHA_MAX_STATES], y[EHA_MAX_STATES], atol[EHA_MAX_STATES];
	eha_err e = { "" };

	r->cls = cls;
	r->nch = eha_result_channels(cls);
	r->n = 0;
	r->status = EHA_ODE_BADINPUT;
	r->message[0] = '\0';
	r->t_reached = 0.0;
	memset(r->energy, 0, sizeof r->energy);
	memset(r->stored_delta, 0, sizeof r->stored_delta);
	memset(&r->balance, 0, sizeof r->balance);
	memset(&r->stats, 0, sizeof r->stats);
	if (eha_run_check_opts(o, err) < 0)
		return -1;
	int nout = eha_run_samples(o);
	if (cls->nstates > EHA_MAX_STATES || cls->noutputs > EHA_MAX_OUTPUTS || cls->npower > EHA_MAX_POWER)
		return eha_err_set(err, "%s: too many states or channels for this build", cls->architecture);
	if (r->data == NULL || r->cap < nout)
		return eha_err_set(err, "run: result buffer too small (%d samples, %d needed)", r->cap, nout);
	s->stop_reason[0] = '\0';
	s->refused[0] = '\0';
	if (cls->initial(s, y0, err) < 0)
		return -1;
	memcpy(y, y0, sizeof(double) * (size_t)cls->nstates);
	/* absolute tolerances scale with rtol: each state's nominal size times
	   rtol, so that a tighter rtol tightens every state, not only the large ones */
	cls->tolerances(s, atol);
	for (int i = 0; i < cls->nstates; i++)
		atol[i] *= o->rtol;
	/* stored energy at the start, in the initial modes */
	double e0[EHA_MAX_POWER];
	cls->stored_energy(s, y0, e0);

	double *tout = malloc(sizeof(double) * (size_t)nout);
	if (tout == NULL)
		return eha_err_set(err, "run: out of memory for %d output times", nout);
	for (int k = 0; k < nout; k++)
		tout[k] = k * o->dt_out;
	tout[nout - 1] = fmin(tout[nout - 1], o->duration);
	double *tstops = NULL;
	int nstops = stop_times(s, o->duration, &tstops, err);
	if (nstops < 0) {
		free(tout);
		if (nstops == -2)
			return -1;           /* r->status is EHA_ODE_BADINPUT: raised as a usage error */
		return eha_err_set(err, "run: out of memory for the stop times");
	}

	/* the solver must see an oscillating input: in a quiescent state (a rod
	   stuck by its break-away force) the error estimate is zero, and a step
	   across whole periods of a sine load misses the roots that would release
	   it.  Without a max_step of the caller's, a sixteenth of the shortest
	   period of the command and the load signals. */
	double hmax = o->hmax;
	if (!(hmax > 0.0)) {
		double period = s->command_fn ? INFINITY : eha_signal_shortest_period(&s->command);
		if (s->has_load && !s->load_fn)
			period = fmin(period, eha_signal_shortest_period(&s->load));
		if (isfinite(period))
			hmax = period / 16.0;
	}
	eha_ode_problem p = {
		.n = cls->nstates, .nroots = cls->nroots, .nquad = cls->npower,
		.rhs = cb_rhs, .roots = cls->nroots ? cb_roots : NULL, .event = cb_event,
		.quad = cb_quad, .sample = cb_sample, .should_stop = cb_should_stop, .user = &c,
		.rtol = o->rtol, .atol = atol, .hmax = hmax, .abort_flag = o->abort_flag,
		.stab_lim_det = cls->stab_lim_det,
	};
	struct timespec t0, t1;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	r->status = eha_ode_solve(&p, 0.0, y, tout, nout, tstops, nstops, r->energy, &r->stats, &r->t_reached, &e);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	r->wall_time = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
	free(tout);
	free(tstops);
	close_ledger(s, e0, y, r);
	if (r->status != EHA_ODE_OK) {
		if (s->stop_reason[0])     /* the model said why it stopped */
			snprintf(r->message, sizeof r->message, "%.16s: %.360s: %.127s", cls->architecture, e.msg, s->stop_reason);
		else if (s->refused[0])    /* the last trial state the model refused, and why */
			snprintf(r->message, sizeof r->message, "%.16s: %.360s: the model refused the state: %.127s", cls->architecture,
			         e.msg, s->refused);
		else
			snprintf(r->message, sizeof r->message, "%s: %s", cls->architecture, e.msg);
		eha_err_set(err, "%s", r->message);
		return -1;
	}
	return 0;
}
