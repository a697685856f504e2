/*
** freq.c -- the frequency response by sine dwell (see freq.h).
*/
#include "study/freq.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "core/metrics.h"
#include "study/run.h"

#define PI 3.14159265358979323846

const char *eha_freq_kind_name(eha_freq_kind k)
{
	return k == EHA_FREQ_STIFFNESS ? "stiffness" : "position";
}

/*
** The settling is a time, not a number of periods: the start transient
** (the step in the command's rate at t = 0) decays with the actuator's own
** time constants.  0.5 s is 7 time constants of a loop of 15 1/s and 4 of a
** hydraulic mode of 68 Hz at 2 % damping (the EHA-SM example), where four
** periods left 0.28 dB and 1.1 degrees of transient at 30 Hz, and wasted
** 39.5 s at 0.1 Hz.  A slower actuator is caught by the residual: above 1 %
** of |Y1| the settling doubles, up to 8 s (Yang's EHA needs 1 to 2 s; 0.5 s
** left 4.9 degrees at its resonance).  The EHA-SM's stick-slip keeps its
** residual at 0.3 to 0.9 % however long it settles: 1 % stays above that.
** Four periods measured: a component that is not a harmonic of f
** (stick-slip chatter, the rest of a slow mode) is averaged over four
** periods and leaks less into the bin, whose width is f/4; but no more
** periods than cover 1 s, since a period of a second or more holds hundreds
** of stick-slip cycles already.  rtol 3e-6, not the 1e-6 of a run: the
** fundamental over whole periods moved by at most 0.006 dB and 0.032
** degrees on the five example actuators, with 6 to 46 % fewer steps.  The
** comparison with runs settled for 16 and 120 s is in ehalab-lua(7).
*/
void eha_freq_defaults(eha_freq_opts *o)
{
	memset(o, 0, sizeof *o);
	o->kind = EHA_FREQ_POSITION;
	o->settle = 0;
	o->measure = 4;
	o->settle_time = 0.5;
	o->settle_tol = 1e-2;
	o->settle_max = 8.0;
	o->measure_time = 1.0;
	o->rtol = 3e-6;
}

/* the longest settling a run at f may get: the first doubled while within settle_max */
static double settle_longest(const eha_freq_opts *o, double ts)
{
	if (o->settle_tol > 0.0 && ts > 0.0)
		while (2.0 * ts <= o->settle_max)
			ts *= 2.0;
	return ts;
}

/* the samples of the longest run at f */
static int samples_longest(const eha_freq_opts *o, double f, double *duration, double *dt)
{
	double ts;
	int np, ns;
	eha_freq_plan(o, f, &ts, &np, dt, &ns);
	*duration = settle_longest(o, ts) + np / f;
	eha_run_opts ro = { .duration = *duration, .dt_out = *dt };
	return eha_run_samples(&ro);
}

int eha_freq_check(const eha_freq_opts *o, eha_err *err)
{
	if (o->n < 1 || o->freq == NULL)
		return eha_err_set(err, "bode: the frequency list is empty (give at least one frequency > 0 Hz)");
	if (o->n > EHA_FREQ_MAX)
		return eha_err_set(err, "bode: %d frequencies are too many (at most %d)", o->n, EHA_FREQ_MAX);
	for (int i = 0; i < o->n; i++) {
		if (!(o->freq[i] > 0.0) || !isfinite(o->freq[i]))
			return eha_err_set(err, "bode: frequency %d = %g Hz must be > 0 Hz and finite", i + 1, o->freq[i]);
		if (i > 0 && !(o->freq[i] > o->freq[i - 1]))
			return eha_err_set(err, "bode: the frequencies must increase: frequency %d = %g Hz follows %g Hz",
			                   i + 1, o->freq[i], o->freq[i - 1]);
	}
	const char *unit = o->kind == EHA_FREQ_STIFFNESS ? "N" : "m";
	if (!(o->amplitude > 0.0) || !isfinite(o->amplitude))
		return eha_err_set(err, "bode: 'amplitude' = %g %s must be > 0 and finite", o->amplitude, unit);
	if (!isfinite(o->around) || !isfinite(o->load))
		return eha_err_set(err, "bode: 'around' and 'load' must be finite");
	if (o->settle < 0 || o->settle > 10000)
		return eha_err_set(err, "bode: 'settle' = %d periods is out of range (accepted: 0 .. 10000)", o->settle);
	if (o->measure < 1 || o->measure > 10000)
		return eha_err_set(err, "bode: 'measure' = %d periods is out of range (accepted: 1 .. 10000)", o->measure);
	if (!(o->settle_time >= 0.0) || !isfinite(o->settle_time))
		return eha_err_set(err, "bode: 'settle_time' = %g s must be >= 0 s and finite", o->settle_time);
	if (!(o->measure_time >= 0.0) || !isfinite(o->measure_time))
		return eha_err_set(err, "bode: 'measure_time' = %g s must be >= 0 s (0: always measure periods)",
		                   o->measure_time);
	if (!(o->dt >= 0.0) || !isfinite(o->dt))
		return eha_err_set(err, "bode: 'dt' = %g s must be > 0 s (or absent: 1/64 of each period)", o->dt);
	if (o->dt > 0.0) {
		double fmax = 1.0 / (EHA_FREQ_MIN_SAMPLES * o->dt);
		if (o->freq[o->n - 1] > fmax * (1 + 1e-12))
			return eha_err_set(err, "bode: frequency %g Hz is above what the output interval dt = %g s resolves: "
			                   "at most 1/(%d dt) = %g Hz (%d samples a period); leave 'dt' out for 1/%d of each "
			                   "period", o->freq[o->n - 1], o->dt, EHA_FREQ_MIN_SAMPLES, fmax, EHA_FREQ_MIN_SAMPLES,
			                   EHA_FREQ_SAMPLES);
	}
	if (o->workers < 0)
		return eha_err_set(err, "bode: 'workers' = %d must be >= 1 (or 0: one per core)", o->workers);
	if (o->copy && o->copy_size == 0)
		return eha_err_set(err, "bode: a copy function needs its copy_size");
	if (!(o->settle_tol >= 0.0) || !isfinite(o->settle_tol))
		return eha_err_set(err, "bode: 'settle_tol' = %g must be >= 0 (0: no check)", o->settle_tol);
	if (!(o->settle_max >= 0.0) || !isfinite(o->settle_max))
		return eha_err_set(err, "bode: 'settle_max' = %g s must be >= 0 s and finite", o->settle_max);
	for (int i = 0; i < o->n; i++) {
		double d, dt;
		samples_longest(o, o->freq[i], &d, &dt);
		eha_run_opts ro = { .duration = d, .dt_out = dt, .rtol = o->rtol, .hmax = o->hmax };
		eha_err e;
		if (eha_run_check_opts(&ro, &e) < 0)
			return eha_err_set(err, "bode: at %g Hz: %s", o->freq[i], e.msg + (strncmp(e.msg, "run: ", 5) == 0 ? 5 : 0));
	}
	if (!(o->hmax >= 0.0))
		return eha_err_set(err, "bode: 'max_step' = %g s must be >= 0 s", o->hmax);
	return 0;
}

void eha_freq_plan(const eha_freq_opts *o, double f, double *t_settle, int *periods, double *dt, int *samples)
{
	double T = 1.0 / f;
	double h = o->dt > 0.0 ? o->dt : T / EHA_FREQ_SAMPLES;
	double ts = o->settle * T;
	if (ts < o->settle_time)
		ts = o->settle_time;
	/* a whole number of output intervals: the measured window starts at a sample */
	ts = ceil(ts / h - 1e-9) * h;
	int np = o->measure;
	if (o->measure_time > 0.0) {
		double need = ceil(o->measure_time * f - 1e-9);
		if (need < np)
			np = need < 1 ? 1 : (int)need;
	}
	*t_settle = ts;
	*periods = np;
	*dt = h;
	eha_run_opts ro = { .duration = ts + np * T, .dt_out = h };
	*samples = eha_run_samples(&ro);
}

int eha_freq_workers(const eha_freq_opts *o)
{
	if (o->copy == NULL || o->n <= 1)
		return 1;
	long cores = sysconf(_SC_NPROCESSORS_ONLN);
	int w = o->workers > 0 ? o->workers : (cores > 0 ? (int)cores : 1);
	if (w > o->n)
		w = o->n;
	if (w > 256)
		w = 256;
	return w < 1 ? 1 : w;
}

size_t eha_freq_buffer_len(const eha_system_class *cls, const eha_freq_opts *o)
{
	int most = 0;
	for (int i = 0; i < o->n; i++) {
		double d, dt;
		int ns = samples_longest(o, o->freq[i], &d, &dt);
		if (ns > most)
			most = ns;
	}
	return (size_t)eha_result_channels(cls) * (size_t)most;
}

/* ------------------------------------------------------------ analysis */

/* mean and variance of y over [ta, tb]: trapezoidal, y linear between samples */
static void window_moments(const double *t, const double *y, int n, double ta, double tb, double *mean, double *var)
{
	double s1 = 0.0, s2 = 0.0;
	for (int pass = 0; pass < 2; pass++) {
		double m = pass ? s1 : 0.0, acc = 0.0;
		for (int i = 1; i < n; i++) {
			double t0 = t[i - 1], t1 = t[i];
			if (t1 <= ta || t0 >= tb)
				continue;
			double ca = t0 > ta ? t0 : ta, cb = t1 < tb ? t1 : tb;
			double ya = y[i - 1] + (ca - t0) / (t1 - t0) * (y[i] - y[i - 1]) - m;
			double yb = y[i - 1] + (cb - t0) / (t1 - t0) * (y[i] - y[i - 1]) - m;
			acc += 0.5 * (pass ? ya * ya + yb * yb : ya + yb) * (cb - ca);
		}
		if (pass)
			s2 = acc / (tb - ta);
		else
			s1 = acc / (tb - ta);
	}
	*mean = s1;
	*var = s2;
}

static double wrap_pi(double p)
{
	while (p > PI)
		p -= 2.0 * PI;
	while (p <= -PI)
		p += 2.0 * PI;
	return p;
}

/*
** The point from the output y over the measured periods: raw gain and
** phase (degrees in (-180, 180]), harmonics, THD, explained share.
*/
static int analyse(const eha_freq_opts *o, double f, const double *t, const double *y, int n, eha_freq_point *p,
                   eha_err *err)
{
	double amp[EHA_FREQ_HARMONICS], ph1 = 0.0;
	/* with a fixed dt few samples a period: harmonics at or above half
	   the sampling rate would alias, so they are left out */
	double per_period = 1.0 / (f * (t[1] - t[0]));
	for (int k = 1; k <= EHA_FREQ_HARMONICS; k++) {
		amp[k - 1] = NAN;
		if (k > 1 && !(2.0 * k < per_period))
			continue;
		double ph;
		if (eha_dft_bin(t, y, n, k * f, p->t_settle, &amp[k - 1], &ph) < 0)
			return eha_err_set(err, "no whole period of %g Hz in the measured window", k * f);
		if (k == 1)
			ph1 = ph;
	}
	for (int k = 0; k < EHA_FREQ_HARMONICS; k++)
		p->harmonic[k] = amp[k];
	double y1 = amp[0];
	/* stiffness: the displacement in the force's direction is -x */
	if (o->kind == EHA_FREQ_STIFFNESS)
		ph1 += PI;
	p->gain = y1 / o->amplitude;
	p->phase = wrap_pi(ph1) * 180.0 / PI;
	double h2 = 0.0;
	for (int k = 1; k < EHA_FREQ_HARMONICS; k++)
		if (!isnan(amp[k]))
			h2 += amp[k] * amp[k];
	p->thd = y1 > 0.0 ? sqrt(h2) / y1 : NAN;
	double var;
	window_moments(t, y, n, p->t_settle, p->t_settle + p->periods / f, &p->mean, &var);
	p->explained = var > 0.0 ? 0.5 * y1 * y1 / var : NAN;
	/* how far from periodic: the output and its slope where the window
	   starts against where it ends, which the periodic steady state repeats */
	double h = t[1] - t[0];
	int k0 = (int)floor(p->t_settle / h + 0.5), k1 = k0 + (int)floor(p->periods / (f * h) + 0.5);
	p->residual = NAN;
	if (k0 >= 1 && k1 < n && fabs((k1 - k0) * h * f - p->periods) < 1e-6) {
		double w = 2.0 * PI * f;
		double dy = y[k1] - y[k0], dv = ((y[k1] - y[k1 - 1]) - (y[k0] - y[k0 - 1])) / (h * w);
		p->residual = hypot(dy, dv) / y1;
	}
	/* a picometre is far below the solver's resolution of any rod position
	   (1e-7 of the stroke at rtol 1e-6): what is left is rounding */
	if (!(y1 > EHA_FREQ_NO_MOTION) || !isfinite(y1))
		return eha_err_set(err, "the rod does not move at this frequency (|Y1| = %.3g m): stuck by friction, "
		                   "or the amplitude is too small", y1);
	return 0;
}

/* ------------------------------------------------------------ the sweep */

typedef struct sweep {
	eha_system *proto;
	const eha_freq_opts *o;
	eha_freq_result *r;
	double *const *buffers;
	void *const *storage;
	int *order;             /* frequency indexes, longest run first */
	int next;               /* the next entry of order to run (under lock) */
	int stop;               /* interrupted: take no more (under lock) */
	int stop_index;         /* the frequency it was interrupted at, -1 */
	pthread_mutex_t lock;
} sweep;

static void point_fail(eha_freq_point *p, double f, const char *why)
{
	p->failed = 1;
	p->gain = p->gain_db = p->phase = p->thd = p->explained = p->mean = p->residual = NAN;
	for (int k = 0; k < EHA_FREQ_HARMONICS; k++)
		p->harmonic[k] = NAN;
	snprintf(p->message, sizeof p->message, "at %g Hz: %s", f, why);
}

/* the system to run at f: a fresh copy of the prototype (or the prototype), driven by the sine */
static eha_system *prepare(sweep *sw, int w, double f, eha_err *err)
{
	const eha_freq_opts *o = sw->o;
	eha_system *s = o->copy ? o->copy(o->copy_user, sw->proto, sw->storage[w], err) : sw->proto;
	if (s == NULL)
		return NULL;
	s->open_loop = 0;
	s->command_fn = NULL;
	s->load_fn = NULL;
	s->has_load = 1;
	const eha_signal sine = { .kind = EHA_SIG_SINE, .t0 = 0.0, .amplitude = o->amplitude, .freq = f, .phase = 0.0 };
	if (o->kind == EHA_FREQ_POSITION) {
		s->command = sine;
		s->command.offset = o->around;
		s->load = (eha_signal){ .kind = EHA_SIG_CONST, .y0 = o->load };
	} else {
		s->command = (eha_signal){ .kind = EHA_SIG_CONST, .y0 = o->around };
		s->load = sine;
		s->load.offset = o->load;
	}
	return s;
}

static void add_stats(eha_ode_stats *a, const eha_ode_stats *b)
{
	a->steps += b->steps;
	a->rhs_calls += b->rhs_calls;
	a->jac_evals += b->jac_evals;
	a->lin_rhs_calls += b->lin_rhs_calls;
	a->err_test_fails += b->err_test_fails;
	a->nonlin_iters += b->nonlin_iters;
	a->nonlin_conv_fails += b->nonlin_conv_fails;
	a->root_evals += b->root_evals;
	a->events += b->events;
	a->restarts += b->restarts;
	a->last_step = b->last_step;
	a->last_order = b->last_order;
}

/*
** One frequency on worker w; returns 1 when the run was interrupted.  When
** the output is not periodic yet over the measured window (residual above
** settle_tol), the settling is doubled and the run made again from the
** start, up to settle_max, until it is -- or until doubling no longer
** halves the residual: then what is left is the actuator's own irregularity
** (stick-slip), not a transient.
*/
static int run_point(sweep *sw, int w, int i)
{
	const eha_freq_opts *o = sw->o;
	eha_freq_point *p = &sw->r->pt[i];
	const double f = o->freq[i];
	eha_err err = { "" };
	memset(p, 0, sizeof *p);
	p->freq = f;
	p->status = EHA_ODE_OK;
	int samples;
	double dt, ts;
	eha_freq_plan(o, f, &ts, &p->periods, &dt, &samples);
	const eha_system saved = *sw->proto;   /* read only: nothing writes the prototype while copies run */
	/* at most one output interval a step: in a mode with nothing moving (a
	   stuck rod) the solver would stride over a whole half period, across
	   a root the sine drives there and back (the break-away), and miss it */
	double hmax = o->hmax > 0.0 && o->hmax < dt ? o->hmax : dt;
	double prev_residual = NAN;
	for (int attempt = 0;; attempt++) {
		eha_system *s = prepare(sw, w, f, &err);
		if (s == NULL) {
			p->status = EHA_ODE_BADINPUT;
			point_fail(p, f, err.msg);
			return 0;
		}
		p->t_settle = ts;
		p->duration = ts + p->periods / f;
		p->tries = attempt + 1;
		eha_run_opts ro = {
			.duration = p->duration, .dt_out = dt, .rtol = o->rtol, .hmax = hmax,
			.abort_flag = o->abort_flag, .should_stop = o->should_stop, .stop_user = o->stop_user,
		};
		eha_result res;
		memset(&res, 0, sizeof res);
		res.data = sw->buffers[w];
		res.cap = eha_run_samples(&ro);
		int rc = eha_run(s, &ro, &res, &err);
		const eha_system_class *cls = s->cls;
		if (!o->copy) {               /* the prototype as it was */
			s->command = saved.command;
			s->load = saved.load;
			s->has_load = saved.has_load;
			s->open_loop = saved.open_loop;
			s->command_fn = saved.command_fn;
			s->load_fn = saved.load_fn;
		}
		add_stats(&p->stats, &res.stats);
		p->wall_time += res.wall_time;
		p->status = res.status;
		if (rc < 0) {
			point_fail(p, f, err.msg);
			return res.status == EHA_ODE_INTERRUPTED || res.status == EHA_ODE_STOPPED ||
			       (o->abort_flag && *o->abort_flag);
		}
		const double *t = eha_result_series(&res, 0);
		const double *y = eha_result_series(&res, 1 + cls->out_position);
		if (analyse(o, f, t, y, res.n, p, &err) < 0) {
			point_fail(p, f, err.msg);
			return 0;
		}
		if (!(o->settle_tol > 0.0) || !(p->residual > o->settle_tol) || !(ts > 0.0) || 2.0 * ts > o->settle_max ||
		    (attempt > 0 && !(p->residual < 0.5 * prev_residual)))
			return 0;
		prev_residual = p->residual;
		ts = 2.0 * ts;               /* a whole number of output intervals still */
	}
}

static void *worker(void *arg)
{
	sweep *sw = ((void **)arg)[0];
	int w = (int)(intptr_t)((void **)arg)[1];
	for (;;) {
		pthread_mutex_lock(&sw->lock);
		int k = sw->stop || sw->next >= sw->o->n ? -1 : sw->next++;
		pthread_mutex_unlock(&sw->lock);
		if (k < 0)
			break;
		int i = sw->order[k];
		if (run_point(sw, w, i)) {
			pthread_mutex_lock(&sw->lock);
			if (!sw->stop) {
				sw->stop = 1;
				sw->stop_index = i;
			}
			pthread_mutex_unlock(&sw->lock);
		}
	}
	return NULL;
}

/* the longest run first, so that no worker starts the 10 s period last */
typedef struct job { double duration; int index; } job;
static int by_duration(const void *a, const void *b)
{
	const job *x = a, *y = b;
	if (x->duration != y->duration)
		return x->duration > y->duration ? -1 : 1;
	return (x->index > y->index) - (x->index < y->index);
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int eha_freq_response(eha_system *proto, const eha_freq_opts *o, double *const *buffers, void *const *storage,
                      eha_freq_result *r, eha_err *err)
{
	double t0 = now();
	r->kind = o->kind;
	r->amplitude = o->amplitude;
	r->around = o->around;
	r->load = o->load;
	r->n = o->n;
	r->nfailed = 0;
	r->workers = 0;
	r->ref_db = r->bandwidth = r->f_phase90 = r->peak_freq = NAN;
	r->peak_db = 0.0;
	r->wall_time = 0.0;
	if (eha_freq_check(o, err) < 0)
		return -1;
	if (proto == NULL || proto->cls == NULL || proto->cls->out_position < 0)
		return eha_err_set(err, "bode: the actuator has no position output");
	int nw = eha_freq_workers(o);
	for (int w = 0; w < nw; w++)
		if (buffers == NULL || buffers[w] == NULL || (o->copy && (storage == NULL || storage[w] == NULL)))
			return eha_err_set(err, "bode: worker %d has no sample buffer or storage", w);

	sweep sw = { .proto = proto, .o = o, .r = r, .buffers = buffers, .storage = storage, .stop_index = -1 };
	sw.order = malloc(sizeof(int) * (size_t)o->n);
	if (sw.order == NULL)
		return eha_err_set(err, "bode: out of memory");
	job *jobs = malloc(sizeof(job) * (size_t)o->n);
	if (jobs == NULL) {
		free(sw.order);
		return eha_err_set(err, "bode: out of memory");
	}
	for (int i = 0; i < o->n; i++) {
		double ts, dt;
		int np, ns;
		eha_freq_plan(o, o->freq[i], &ts, &np, &dt, &ns);
		jobs[i] = (job){ ts + np / o->freq[i], i };
		memset(&r->pt[i], 0, sizeof r->pt[i]);
		r->pt[i].freq = o->freq[i];
		r->pt[i].status = EHA_ODE_INTERRUPTED;
		point_fail(&r->pt[i], o->freq[i], "not run (the sweep was interrupted)");   /* until it runs */
	}
	qsort(jobs, (size_t)o->n, sizeof(job), by_duration);
	for (int i = 0; i < o->n; i++)
		sw.order[i] = jobs[i].index;
	free(jobs);
	pthread_mutex_init(&sw.lock, NULL);

	pthread_t tid[256];
	void *args[256][2];
	int started = 0;
	for (int w = 1; w < nw; w++) {
		args[w][0] = &sw;
		args[w][1] = (void *)(intptr_t)w;
		if (pthread_create(&tid[w], NULL, worker, args[w]) != 0)
			break;              /* fewer threads: the others take their share */
		started = w;
	}
	args[0][0] = &sw;
	args[0][1] = (void *)(intptr_t)0;
	worker(args[0]);
	for (int w = 1; w <= started; w++)
		pthread_join(tid[w], NULL);
	pthread_mutex_destroy(&sw.lock);
	free(sw.order);
	r->workers = started + 1;

	for (int i = 0; i < o->n; i++)
		r->nfailed += r->pt[i].failed;
	eha_freq_derive(r);
	r->wall_time = now() - t0;
	if (sw.stop)
		return eha_err_set(err, "bode: %s", r->pt[sw.stop_index].message);
	return 0;
}

/* ------------------------------------------------------------ the curve */

/* x where the segment (x0, y0)-(x1, y1) reaches level */
static double cross(double x0, double y0, double x1, double y1, double level)
{
	return y1 == y0 ? x1 : x0 + (level - y0) / (y1 - y0) * (x1 - x0);
}

void eha_freq_derive(eha_freq_result *r)
{
	int prev = -1;
	r->ref_db = r->bandwidth = r->f_phase90 = r->peak_freq = NAN;
	r->peak_db = 0.0;
	for (int i = 0; i < r->n; i++) {
		eha_freq_point *p = &r->pt[i];
		if (p->failed)
			continue;
		p->gain_db = 20.0 * log10(p->gain);
		if (prev >= 0) {
			/* the branch nearest the previous point: a continuous curve */
			double d = r->pt[prev].phase;
			p->phase -= 360.0 * round((p->phase - d) / 360.0);
			if (p->phase - d > 180.0)
				p->phase -= 360.0;
			else if (p->phase - d <= -180.0)
				p->phase += 360.0;
		}
		prev = i;
	}
	int best = -1, before_best = -1, after_best = -1;
	prev = -1;
	for (int i = 0; i < r->n; i++) {
		eha_freq_point *p = &r->pt[i];
		if (p->failed)
			continue;
		if (prev < 0)
			r->ref_db = p->gain_db;
		double d = p->gain_db - r->ref_db;
		if (prev >= 0) {
			const eha_freq_point *q = &r->pt[prev];
			double dq = q->gain_db - r->ref_db;
			if (isnan(r->bandwidth) && dq > -3.0 && d <= -3.0)
				r->bandwidth = exp(cross(log(q->freq), dq, log(p->freq), d, -3.0));
			if (isnan(r->f_phase90) && q->phase > -90.0 && p->phase <= -90.0)
				r->f_phase90 = exp(cross(log(q->freq), q->phase, log(p->freq), p->phase, -90.0));
			if (best == prev && after_best < 0)
				after_best = i;
		}
		if (d > 0.0 && (best < 0 || d > r->pt[best].gain_db - r->ref_db)) {
			best = i;
			before_best = prev;
			after_best = -1;
		}
		prev = i;
	}
	if (best < 0)
		return;
	r->peak_db = r->pt[best].gain_db - r->ref_db;
	r->peak_freq = r->pt[best].freq;
	if (before_best < 0 || after_best < 0)
		return;
	/* the parabola through the largest point and its neighbours, in log f */
	double x0 = log(r->pt[before_best].freq), x1 = log(r->pt[best].freq), x2 = log(r->pt[after_best].freq);
	double y0 = r->pt[before_best].gain_db, y1 = r->pt[best].gain_db, y2 = r->pt[after_best].gain_db;
	double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
	double c2 = (d12 - d01) / (x2 - x0);           /* curvature / 2 */
	if (!(c2 < 0.0))
		return;
	double xv = 0.5 * (x0 + x1) - d01 / (2.0 * c2);  /* where the slope is zero */
	if (!(xv > x0 && xv < x2))
		return;
	double yv = y1 + d01 * (xv - x1) + c2 * (xv - x0) * (xv - x1);
	r->peak_freq = exp(xv);
	r->peak_db = yv - r->ref_db;
}

void eha_freq_point_empty(eha_freq_point *p, double f, const char *why)
{
	memset(p, 0, sizeof *p);
	p->freq = f;
	p->failed = 1;
	p->status = EHA_ODE_INTERRUPTED;
	p->gain = p->gain_db = p->phase = p->thd = p->explained = p->mean = p->residual = NAN;
	for (int k = 0; k < EHA_FREQ_HARMONICS; k++)
		p->harmonic[k] = NAN;
	snprintf(p->message, sizeof p->message, "at %g Hz: %s", f, why);
}
