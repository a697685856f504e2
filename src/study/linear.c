/*
** linear.c -- the linear model of an actuator at an operating point (see linear.h).
*/
#include "study/linear.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lapacke.h>

#include "core/suggest.h"
#include "model/cylinder.h"

#define PI 3.14159265358979323846

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int eha_lin_output(const eha_system_class *cls, const char *name)
{
	for (int k = 0; k < cls->noutputs; k++)
		if (strcmp(cls->outputs[k].name, name) == 0)
			return k;
	return -1;
}

/* an unknown output: the nearest name, and the list of all */
static int unknown_output(const eha_system_class *cls, const char *name, eha_err *err)
{
	eha_suggest sg;
	eha_suggest_init(&sg, name);
	char list[EHA_ERR_MSG / 2];
	size_t k = 0;
	for (int i = 0; i < cls->noutputs; i++) {
		eha_suggest_add(&sg, cls->outputs[i].name);
		if (k < sizeof list)
			k += (size_t)snprintf(list + k, sizeof list - k, "%s%s", i ? ", " : "", cls->outputs[i].name);
	}
	const char *best = eha_suggest_best(&sg);
	char hint[96] = "";
	if (best)
		snprintf(hint, sizeof hint, " (did you mean '%s'?)", best);
	return eha_err_set(err, "linearize: unknown output '%s'%s; the %s outputs are %s", name, hint,
	                   cls->architecture, list);
}

/* f and the chosen outputs at y (the inputs as set in c); 0, or -1 with err */
typedef struct lin_ctx {
	eha_system *c;
	const int *out;            /* output indexes */
	int no;
	double ydot[EHA_MAX_STATES], z[EHA_LIN_MAX_OUT];
	double all[EHA_MAX_OUTPUTS];
	int evals;
} lin_ctx;

static int evaluate(lin_ctx *x, const double *y, eha_err *err)
{
	x->evals++;
	int rc = x->c->cls->eval(x->c, 0.0, y, x->ydot, x->all, NULL);
	if (rc != 0)
		return eha_err_set(err, "linearize: the %s model refused a state near the operating point (eval returned %d)",
		                   x->c->cls->architecture, rc);
	for (int k = 0; k < x->no; k++)
		x->z[k] = x->all[x->out[k]];
	return 0;
}

static void set_const(eha_signal *sig, double v)
{
	memset(sig, 0, sizeof *sig);
	sig->kind = EHA_SIG_CONST;
	sig->y0 = v;
}

/* sort the modes by natural frequency, a pair's positive imaginary part first */
static int mode_before(const eha_lin_mode *a, const eha_lin_mode *b)
{
	if (a->wn != b->wn)
		return a->wn < b->wn;
	return a->im > b->im;
}

/*
** Eigenvalues and right eigenvectors of L->A (dgeev), each mode's figures,
** sorted; the eigenvectors scaled to their dominant state.
*/
static int eigen(eha_linear *L, eha_err *err)
{
	const int n = L->n;
	double a[EHA_MAX_STATES * EHA_MAX_STATES], vr[EHA_MAX_STATES * EHA_MAX_STATES], vl[EHA_MAX_STATES * EHA_MAX_STATES];
	double wr[EHA_MAX_STATES], wi[EHA_MAX_STATES];
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++)
			a[j * n + i] = L->A[i][j];             /* column-major */
	lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'V', 'V', n, a, n, wr, wi, vl, n, vr, n);
	if (info != 0)
		return eha_err_set(err, "linearize: the eigenvalues of A failed (LAPACK dgeev info %d)", (int)info);
	eha_lin_mode m[EHA_MAX_STATES];
	double vre[EHA_MAX_STATES][EHA_MAX_STATES], vim[EHA_MAX_STATES][EHA_MAX_STATES], part[EHA_MAX_STATES][EHA_MAX_STATES];
	for (int k = 0; k < n; k++) {
		/* dgeev: a real eigenvalue's vectors are column k; a complex pair
		   sits at (k, k+1), wi > 0 first, its vectors column k +- j column k+1
		   (the left ones u with u^H A = lambda u^H) */
		int base = k;
		double sign = 0.0;
		if (wi[k] > 0.0 && k + 1 < n)
			sign = 1.0;
		else if (wi[k] < 0.0 && k > 0) {
			base = k - 1;
			sign = -1.0;
		}
		double psum = 0.0;
		for (int i = 0; i < n; i++) {
			vre[k][i] = vr[base * n + i];
			vim[k][i] = sign != 0.0 ? sign * vr[(base + 1) * n + i] : 0.0;
			double complex u = vl[base * n + i] + I * (sign != 0.0 ? sign * vl[(base + 1) * n + i] : 0.0);
			part[k][i] = cabs(conj(u) * (vre[k][i] + I * vim[k][i]));
			psum += part[k][i];
		}
		eha_lin_mode *e = &m[k];
		e->re = wr[k];
		e->im = wi[k];
		e->wn = hypot(wr[k], wi[k]);
		e->f = e->wn / (2.0 * PI);
		e->zeta = e->wn > 0.0 ? -wr[k] / e->wn : NAN;
		e->tau = wi[k] != 0.0 ? NAN : wr[k] == 0.0 ? INFINITY : -1.0 / wr[k];
		/* the dominant state: the largest component in units of its nominal size */
		double big = -1.0;
		e->state = 0;
		for (int i = 0; i < n; i++) {
			double s = hypot(vre[k][i], vim[k][i]) / L->nominal[i];
			if (s > big) {
				big = s;
				e->state = i;
			}
		}
		e->participant = 0;
		for (int i = 0; i < n; i++) {
			part[k][i] = psum > 0.0 ? part[k][i] / psum : 0.0;
			if (part[k][i] > part[k][e->participant])
				e->participant = i;
		}
		/* scale: the dominant component real, 1 nominal size */
		double complex d = vre[k][e->state] + I * vim[k][e->state];
		double complex sc = cabs(d) > 0.0 ? L->nominal[e->state] / d : 1.0;
		for (int i = 0; i < n; i++) {
			double complex v = (vre[k][i] + I * vim[k][i]) * sc;
			vre[k][i] = creal(v);
			vim[k][i] = cimag(v);
		}
	}
	/* insertion sort of an index (n <= 32) */
	int idx[EHA_MAX_STATES];
	for (int k = 0; k < n; k++) {
		int j = k;
		while (j > 0 && mode_before(&m[k], &m[idx[j - 1]])) {
			idx[j] = idx[j - 1];
			j--;
		}
		idx[j] = k;
	}
	for (int k = 0; k < n; k++) {
		L->eig[k] = m[idx[k]];
		memcpy(L->vec_re[k], vre[idx[k]], sizeof(double) * (size_t)n);
		memcpy(L->vec_im[k], vim[idx[k]], sizeof(double) * (size_t)n);
		memcpy(L->participation[k], part[idx[k]], sizeof(double) * (size_t)n);
	}
	return 0;
}

int eha_linearize(const eha_system *s, const eha_lin_opts *o, eha_linear *L, eha_err *err)
{
	const double t0 = now();
	const eha_system_class *cls = s->cls;
	const int n = cls->nstates;
	memset(L, 0, sizeof *L);
	if (cls->size == 0 || cls->modes == NULL)
		return eha_err_set(err, "linearize: the %s architecture cannot be linearised (no modes operation)", cls->architecture);
	if (n < 1 || n > EHA_MAX_STATES || cls->noutputs > EHA_MAX_OUTPUTS)
		return eha_err_set(err, "linearize: %d states are more than this build's %d", n, EHA_MAX_STATES);
	if (s->sample_fn && !o->open_loop)
		return eha_err_set(err, "linearize: a discrete (control.lua) controller has no linear model; linearise "
		                   "with a P, PI or PID controller, or open loop");
	const double rel = o->rel_step > 0.0 ? o->rel_step : EHA_LIN_STEP;
	if (!(rel < 1e-2))
		return eha_err_set(err, "linearize: relative step %g must be > 0 and < 1e-2", rel);
	if (!isfinite(o->command) || !isfinite(o->load))
		return eha_err_set(err, "linearize: the operating point (command %g, load %g N) must be finite", o->command, o->load);
	const eha_component_desc *kind;
	const eha_cylinder *cyl = cls->component ? cls->component(s, "cylinder", &kind) : NULL;
	if (!o->open_loop && cyl && !(o->command >= cyl->x_min && o->command <= cyl->x_max))
		return eha_err_set(err, "linearize: the operating point x_ref = %g m is outside the stroke [%g, %g] m",
		                   o->command, cyl->x_min, cyl->x_max);

	/* the outputs */
	int out[EHA_LIN_MAX_OUT];
	const char *dflt = "x";
	int no = o->noutputs > 0 ? o->noutputs : 1;
	if (no > EHA_LIN_MAX_OUT)
		return eha_err_set(err, "linearize: %d outputs are more than %d", no, EHA_LIN_MAX_OUT);
	for (int k = 0; k < no; k++) {
		const char *name = o->noutputs > 0 ? o->outputs[k] : dflt;
		if (name == NULL || (out[k] = eha_lin_output(cls, name)) < 0)
			return unknown_output(cls, name ? name : "(null)", err);
		L->outputs[k] = cls->outputs[out[k]];
	}

	/* a private copy, at the constant command and load */
	eha_system *c = malloc(cls->size);
	if (c == NULL)
		return eha_err_set(err, "linearize: out of memory");
	memcpy(c, s, cls->size);
	set_const(&c->command, o->command);
	set_const(&c->load, o->load);
	c->has_load = 1;
	c->command_fn = NULL;
	c->load_fn = NULL;
	c->sample_fn = NULL;
	c->fn_user = NULL;
	c->fn_failed = 0;
	c->open_loop = o->open_loop;
	c->stop_reason[0] = '\0';

	int rc = -1;
	lin_ctx x = { .c = c, .out = out, .no = no };
	double y[EHA_MAX_STATES], fp[EHA_MAX_STATES], zp[EHA_LIN_MAX_OUT];
	eha_err e;
	if (cls->initial(c, L->y0, &e) < 0) {
		eha_err_set(err, "linearize: %s", e.msg);
		goto done;
	}
	cls->tolerances(c, L->nominal);
	int hold = EHA_HOLD | (o->friction == EHA_LIN_SLIDING ? EHA_HOLD_SLIDING : 0) | (o->deadband_as_is ? 0 : EHA_HOLD_DEADBAND);
	cls->modes(c, L->y0, hold, L->modes, sizeof L->modes);

	L->architecture = cls->architecture;
	L->n = n;
	L->no = no;
	L->open_loop = o->open_loop;
	L->friction = o->friction;
	L->deadband_as_is = o->deadband_as_is;
	memcpy(L->states, cls->states, sizeof(eha_channel) * (size_t)n);
	if (evaluate(&x, L->y0, err) < 0)
		goto done;
	memcpy(L->ydot0, x.ydot, sizeof(double) * (size_t)n);
	memcpy(L->z0, x.z, sizeof(double) * (size_t)no);

	/* A and C: one state at a time */
	memcpy(y, L->y0, sizeof(double) * (size_t)n);
	for (int j = 0; j < n; j++) {
		double h = rel * fmax(fabs(L->y0[j]), L->nominal[j]);
		double yp = L->y0[j] + h, ym = L->y0[j] - h;
		L->h[j] = h;
		y[j] = yp;
		if (evaluate(&x, y, err) < 0)
			goto done;
		memcpy(fp, x.ydot, sizeof(double) * (size_t)n);
		memcpy(zp, x.z, sizeof(double) * (size_t)no);
		y[j] = ym;
		if (evaluate(&x, y, err) < 0)
			goto done;
		y[j] = L->y0[j];
		for (int i = 0; i < n; i++)
			L->A[i][j] = (fp[i] - x.ydot[i]) / (yp - ym);
		for (int k = 0; k < no; k++)
			L->C[k][j] = (zp[k] - x.z[k]) / (yp - ym);
	}

	/* B and D: the command, then the load */
	double cscale = o->command_scale > 0.0 ? o->command_scale : 0.0;
	if (cscale == 0.0) {
		int ix = -1;
		for (int i = 0; i < n; i++)
			if (strcmp(cls->states[i].name, "x") == 0)
				ix = i;
		cscale = !o->open_loop && ix >= 0 ? L->nominal[ix] : 1.0;
	}
	/* the load: the force the nominal pressure puts on the piston */
	double fscale = cyl ? cyl->area * 1e7 : 1e4;
	L->u0[EHA_LIN_COMMAND] = o->command;
	L->u0[EHA_LIN_LOAD] = o->load;
	L->hu[EHA_LIN_COMMAND] = rel * fmax(fabs(o->command), cscale);
	L->hu[EHA_LIN_LOAD] = rel * fmax(fabs(o->load), fscale);
	for (int u = 0; u < EHA_LIN_NIN; u++) {
		eha_signal *sig = u == EHA_LIN_COMMAND ? &c->command : &c->load;
		double up = L->u0[u] + L->hu[u], um = L->u0[u] - L->hu[u];
		sig->y0 = up;
		if (evaluate(&x, L->y0, err) < 0)
			goto done;
		memcpy(fp, x.ydot, sizeof(double) * (size_t)n);
		memcpy(zp, x.z, sizeof(double) * (size_t)no);
		sig->y0 = um;
		if (evaluate(&x, L->y0, err) < 0)
			goto done;
		sig->y0 = L->u0[u];
		for (int i = 0; i < n; i++)
			L->B[i][u] = (fp[i] - x.ydot[i]) / (up - um);
		for (int k = 0; k < no; k++)
			L->D[k][u] = (zp[k] - x.z[k]) / (up - um);
	}

	/* every entry finite: an output that is NaN here (x_ref open loop) is named */
	for (int k = 0; k < no; k++) {
		int bad = !isfinite(L->z0[k]) || !isfinite(L->D[k][0]) || !isfinite(L->D[k][1]);
		for (int j = 0; j < n; j++)
			bad |= !isfinite(L->C[k][j]);
		if (bad) {
			eha_err_set(err, "linearize: output '%s' is not defined at this operating point (%g)%s", L->outputs[k].name,
			            L->z0[k], o->open_loop ? " (open loop)" : "");
			goto done;
		}
	}
	for (int i = 0; i < n; i++) {
		int bad = !isfinite(L->B[i][0]) || !isfinite(L->B[i][1]);
		for (int j = 0; j < n; j++)
			bad |= !isfinite(L->A[i][j]);
		if (bad) {
			eha_err_set(err, "linearize: the derivative of state '%s' is not finite near the operating point",
			            L->states[i].name);
			goto done;
		}
	}
	if (eigen(L, err) < 0)
		goto done;
	rc = 0;
done:
	free(c);
	L->evals = x.evals;
	L->wall_time = now() - t0;
	return rc;
}

int eha_linear_response(const eha_linear *L, double f_hz, double *re, double *im, eha_err *err)
{
	const int n = L->n;
	double complex M[EHA_MAX_STATES * EHA_MAX_STATES], X[EHA_MAX_STATES * EHA_LIN_NIN];
	lapack_int ipiv[EHA_MAX_STATES];
	if (!(f_hz > 0.0) || !isfinite(f_hz))
		return eha_err_set(err, "linear response: frequency %g Hz must be > 0 and finite", f_hz);
	const double w = 2.0 * PI * f_hz;
	/* (jw I - A) X = B, column-major */
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++)
			M[j * n + i] = (i == j ? I * w : 0.0) - L->A[i][j];
	for (int u = 0; u < EHA_LIN_NIN; u++)
		for (int i = 0; i < n; i++)
			X[u * n + i] = L->B[i][u];
	lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, n, EHA_LIN_NIN, M, n, ipiv, X, n);
	if (info != 0)
		return eha_err_set(err, "linear response: jw I - A is singular at %g Hz (LAPACK zgesv info %d): an "
		                   "undamped mode sits at that frequency", f_hz, (int)info);
	for (int k = 0; k < L->no; k++)
		for (int u = 0; u < EHA_LIN_NIN; u++) {
			double complex g = L->D[k][u];
			for (int i = 0; i < n; i++)
				g += L->C[k][i] * X[u * n + i];
			re[k * EHA_LIN_NIN + u] = creal(g);
			im[k * EHA_LIN_NIN + u] = cimag(g);
		}
	return 0;
}

int eha_linear_bode(const eha_linear *L, int input, int output, const double *f_hz, int nf,
                    double *gain, double *gain_db, double *phase_deg, eha_err *err)
{
	if (input < 0 || input >= EHA_LIN_NIN || output < 0 || output >= L->no)
		return eha_err_set(err, "bode: no input %d or output %d (%d inputs, %d outputs)", input, output, EHA_LIN_NIN, L->no);
	if (nf < 1)
		return eha_err_set(err, "bode: the frequency list is empty");
	for (int k = 0; k < nf; k++)
		if (!(f_hz[k] > 0.0) || !isfinite(f_hz[k]))
			return eha_err_set(err, "bode: frequency %d = %g Hz must be > 0 and finite", k + 1, f_hz[k]);
	double re[EHA_LIN_MAX_OUT * EHA_LIN_NIN], im[EHA_LIN_MAX_OUT * EHA_LIN_NIN], prev = 0.0;
	for (int k = 0; k < nf; k++) {
		if (eha_linear_response(L, f_hz[k], re, im, err) < 0)
			return -1;
		double gr = re[output * EHA_LIN_NIN + input], gi = im[output * EHA_LIN_NIN + input];
		double g = hypot(gr, gi), ph = atan2(gi, gr) * 180.0 / PI;
		if (k > 0) {
			ph += 360.0 * nearbyint((prev - ph) / 360.0);   /* within 180 degrees of the one before */
		} else if (ph <= -180.0)
			ph += 360.0;
		prev = ph;
		if (gain)
			gain[k] = g;
		if (gain_db)
			gain_db[k] = 20.0 * log10(g);
		if (phase_deg)
			phase_deg[k] = ph;
	}
	return 0;
}
