/*
** vstep.c -- the open-loop velocity-step test (vstep.h).
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/metrics.h"
#include "study/spectrum.h"
#include "study/vstep.h"

void eha_vstep_defaults(eha_vstep_opts *o)
{
	memset(o, 0, sizeof *o);
	o->cmd0 = o->cmd1 = NAN;
	o->at = 0.1;
	o->duration = 1.5;
	o->dt = 1e-4;
	o->window = 0.1;
	o->rise_lo = 0.1;
	o->rise_hi = 0.9;
	o->rtol = 1e-6;
}

int eha_vstep_check(const eha_vstep_opts *o, eha_err *err)
{
	if (!isfinite(o->v0) || !isfinite(o->v1) || !isfinite(o->force))
		return eha_err_set(err, "velocity step: 'from', 'to' and 'load' must be finite");
	if (o->v0 == o->v1)
		return eha_err_set(err, "velocity step: 'from' and 'to' are both %g m/s: there is no step", o->v0);
	if (!(o->duration > 0.0) || !isfinite(o->duration))
		return eha_err_set(err, "velocity step: 'duration' = %g s must be > 0 and finite", o->duration);
	if (!(o->at > 0.0 && o->at < o->duration))
		return eha_err_set(err, "velocity step: 'at' = %g s must lie inside the run (0, %g) s", o->at, o->duration);
	if (!(o->dt > 0.0) || o->dt > 0.1 * o->at)
		return eha_err_set(err, "velocity step: 'dt' = %g s is out of range (accepted: (0, %g] s, a tenth of 'at')",
		                   o->dt, 0.1 * o->at);
	if (!(o->window > 0.0) || o->window > o->at || o->window > o->duration - o->at)
		return eha_err_set(err, "velocity step: 'window' = %g s is out of range (accepted: (0, %g] s: at most 'at' "
		                   "and the time after the step)", o->window, fmin(o->at, o->duration - o->at));
	if (!(o->rise_lo > 0.0 && o->rise_lo < o->rise_hi && o->rise_hi < 1.0))
		return eha_err_set(err, "velocity step: the response levels %g, %g must satisfy 0 < lo < hi < 1", o->rise_lo,
		                   o->rise_hi);
	return 0;
}

int eha_vstep_command(const eha_system *s, double v, double force, double *cmd, eha_err *err)
{
	if (s->cls->velocity_command == NULL)
		return eha_err_set(err, "velocity step: the %s actuator has no open-loop velocity command", s->cls->architecture);
	if (s->cls->velocity_command(s, v, force, cmd, err) < 0)
		return -1;
	if (!isfinite(*cmd))
		return eha_err_set(err, "velocity step: the command for %g mm/s against %g N is not finite", v * 1e3, force);
	return 0;
}

void eha_vstep_plan(const eha_vstep_opts *o, eha_signal *command, eha_signal *load, eha_run_opts *run)
{
	*command = (eha_signal){ .kind = EHA_SIG_STEP, .t0 = o->at, .y0 = o->cmd0, .y1 = o->cmd1 };
	*load = (eha_signal){ .kind = EHA_SIG_CONST, .y0 = o->force };
	memset(run, 0, sizeof *run);
	run->duration = o->duration;
	run->dt_out = o->dt;
	run->rtol = o->rtol;
	run->hmax = o->hmax;
}

static double window_mean(const eha_result *r, int c, double ta, double tb)
{
	int k0, k1;
	if (eha_result_window(r, ta, tb, &k0, &k1) < 0)
		return NAN;
	return eha_mean(eha_result_series(r, 0) + k0, eha_result_series(r, c) + k0, k1 - k0 + 1);
}

int eha_vstep_analyse(const eha_vstep_opts *o, const eha_result *r, eha_vstep_result *out, eha_err *err)
{
	const eha_system_class *cls = r->cls;
	memset(out, 0, sizeof *out);
	out->cmd0 = o->cmd0;
	out->cmd1 = o->cmd1;
	int cv = eha_result_find(cls, "v");
	if (cv < 0)
		return eha_err_set(err, "velocity step: the %s actuator has no velocity output", cls->architecture);
	const double *t = eha_result_series(r, 0), *v = eha_result_series(r, cv);
	if (r->n < 2 || t[r->n - 1] < o->duration - 0.5 * o->dt)
		return eha_err_set(err, "velocity step: the run ended at %g s, before %g s", r->n ? t[r->n - 1] : 0.0,
		                   o->duration);
	out->v_start = window_mean(r, cv, o->at - o->window, o->at);
	out->terminal = window_mean(r, cv, o->duration - o->window, o->duration);
	out->power_end = 0.0;
	for (int k = 0; k < cls->npower; k++)
		if (cls->power[k].kind == EHA_PW_INPUT)
			out->power_end += window_mean(r, 1 + cls->noutputs + k, o->duration - o->window, o->duration);
	out->response_time = out->t_lo = out->t_hi = NAN;
	const double dv = out->terminal - out->v_start;
	if (dv != 0.0) {
		/* the first crossings of each level after the step, linear between samples */
		double u_prev = NAN, t_prev = NAN;
		for (int k = 0; k < r->n && isnan(out->t_hi); k++) {
			if (t[k] < o->at)
				continue;
			double u = (v[k] - out->v_start) / dv;
			if (isnan(out->t_lo) && u >= o->rise_lo)
				out->t_lo = isnan(u_prev) ? t[k] : t_prev + (t[k] - t_prev) * (o->rise_lo - u_prev) / (u - u_prev);
			if (!isnan(out->t_lo) && u >= o->rise_hi)
				out->t_hi = isnan(u_prev) ? t[k] : t_prev + (t[k] - t_prev) * (o->rise_hi - u_prev) / (u - u_prev);
			u_prev = u;
			t_prev = t[k];
		}
		out->response_time = out->t_hi - out->t_lo;
	}
	out->balance_relative = r->balance.relative;
	return 0;
}
