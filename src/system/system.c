/*
** system.c -- what all architectures share.
*/
#include "system/system.h"

#include <math.h>
#include <string.h>

const char *eha_pw_kind_name(eha_pw_kind k)
{
	switch (k) {
	case EHA_PW_INPUT: return "input";
	case EHA_PW_OUTPUT: return "output";
	case EHA_PW_LOSS: return "loss";
	case EHA_PW_STORED: return "stored";
	}
	return "?";
}

const char *eha_pw_stage_name(eha_pw_stage s)
{
	static const char *const names[EHA_NSTAGES] = {
		"drive", "motor", "pump", "lines and valves", "cylinder", "other", "output"
	};
	return s >= 0 && s < EHA_NSTAGES ? names[s] : "?";
}

double eha_system_command(eha_system *s, double t)
{
	if (s->command_fn) {
		int fail = 0;
		double v = s->command_fn(s->fn_user, t, &fail);
		if (fail || !isfinite(v))
			s->fn_failed = 1;
		return v;
	}
	return eha_signal_eval(&s->command, t);
}

double eha_system_load(eha_system *s, double t, double x, double v)
{
	if (s->load_fn) {
		int fail = 0;
		double f = s->load_fn(s->fn_user, t, x, v, &fail);
		if (fail || !isfinite(f))
			s->fn_failed = 1;
		return f;
	}
	return s->has_load ? eha_signal_eval(&s->load, t) : 0.0;
}

void eha_layout_build(eha_layout *l, eha_system_class *cls,
                      int nfs, const eha_channel *states, const int *keep_state,
                      int nfo, const eha_channel *outs, const int *keep_out,
                      int nfp, const eha_power_term *pws, const int *keep_pw)
{
	l->nstates = l->noutputs = l->npower = 0;
	for (int i = 0; i < nfs && l->nstates < EHA_MAX_STATES; i++)
		if (keep_state[i]) {
			l->states[l->nstates] = states[i];
			l->state[l->nstates++] = i;
		}
	for (int i = 0; i < nfo && l->noutputs < EHA_MAX_OUTPUTS; i++)
		if (keep_out[i]) {
			l->outputs[l->noutputs] = outs[i];
			l->out[l->noutputs++] = i;
		}
	for (int i = 0; i < nfp && l->npower < EHA_MAX_POWER; i++)
		if (keep_pw[i]) {
			l->power[l->npower] = pws[i];
			l->pw[l->npower++] = i;
		}
	cls->nstates = l->nstates;
	cls->noutputs = l->noutputs;
	cls->npower = l->npower;
	cls->states = l->states;
	cls->outputs = l->outputs;
	cls->power = l->power;
}

void eha_layout_expand(const eha_layout *l, int nfull, const double *y, double *full)
{
	for (int i = 0; i < nfull; i++)
		full[i] = 0.0;
	for (int k = 0; k < l->nstates; k++)
		full[l->state[k]] = y[k];
}

void eha_layout_compress(const eha_layout *l, const double *full, double *y)
{
	for (int k = 0; k < l->nstates; k++)
		y[k] = full[l->state[k]];
}

double eha_system_control(eha_system *s, const eha_pid *c, double t, double e, double integral, double v,
                          double *u_raw, int *limited)
{
	double u;
	e = eha_pid_error(c, e);
	if (s->sample_fn)
		u = s->u_hold;
	else {
		/* de/dt = dx_ref/dt - v: the measured velocity, no filter state */
		double rate = s->command_fn ? 0.0 : eha_signal_rate(&s->command, t);
		u = c->kp * e + c->ki * integral + c->kd * (rate - v) + c->feedforward * rate;
	}
	*u_raw = u;
	/* output_max: NAN or 0 (a kind without the parameter) is no limit */
	double m = c->output_max;
	double lim = m > 0.0 ? (u > m ? m : u < -m ? -m : u) : u;
	*limited = lim != u;
	return lim;
}

int eha_system_sample(eha_system *s, double t, const double *y, int at_start)
{
	if (!s->sample_fn || !(s->sample_period > 0.0))
		return 0;
	double k = t / s->sample_period;
	if (!at_start && fabs(k - nearbyint(k)) >= 1e-6)
		return 0;          /* a stop time of a signal, not a sample */
	double out[EHA_MAX_OUTPUTS], ydot[EHA_MAX_STATES];
	if (s->cls->eval(s, t, y, ydot, out, NULL) < 0 || s->sample_fn(s->fn_user, t, out, &s->u_hold) < 0) {
		s->fn_failed = 1;
		return -1;
	}
	return 0;
}

int eha_layout_output(const eha_layout *l, const char *name)
{
	for (int k = 0; k < l->noutputs; k++)
		if (strcmp(l->outputs[k].name, name) == 0)
			return k;
	return -1;
}

int eha_system_rest(eha_system *s, double x_min, double x_max, double *x0, double *f_ext, eha_err *err)
{
	const char *arch = s->cls->architecture;
	s->fn_failed = 0;
	double x = s->open_loop ? 0.0 : eha_system_command(s, s->command_fn ? 0.0 : -INFINITY);
	if (s->fn_failed)
		return eha_err_set(err, "%s: the command function failed at t = 0 s", arch);
	if (s->open_loop && !(x >= x_min && x <= x_max))
		x = 0.5 * (x_min + x_max);
	if (s->has_start_x)
		x = s->start_x;
	if (!(x >= x_min && x <= x_max))
		return eha_err_set(err, "%s: initial position %g m is outside the stroke [%g, %g] m", arch, x, x_min, x_max);
	*f_ext = eha_system_load(s, 0.0, x, 0.0);
	if (s->fn_failed)
		return eha_err_set(err, "%s: the load function failed at t = 0 s", arch);
	*x0 = x;
	return 0;
}
