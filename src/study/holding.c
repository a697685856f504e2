/*
** holding.c -- load holding (holding.h).
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/metrics.h"
#include "study/holding.h"
#include "study/spectrum.h"

void eha_holding_defaults(eha_holding_opts *o)
{
	memset(o, 0, sizeof *o);
	o->ramp = 0.5;
	o->hold = 1.5;
	o->window = 0.5;
	o->dt = 1e-3;
	o->rtol = 1e-6;
}

int eha_holding_check(const eha_holding_opts *o, eha_err *err)
{
	if (!isfinite(o->position))
		return eha_err_set(err, "holding: 'at' must be a finite position");
	if (!(o->ramp > 0.0) || !isfinite(o->ramp))
		return eha_err_set(err, "holding: 'ramp' = %g s must be > 0 and finite (the load is applied, not there "
		                   "from the start)", o->ramp);
	if (!(o->hold > 0.0) || !isfinite(o->hold))
		return eha_err_set(err, "holding: 'hold' = %g s must be > 0 and finite", o->hold);
	if (!(o->window > 0.0) || o->window > o->hold)
		return eha_err_set(err, "holding: 'window' = %g s is out of range (accepted: (0, %g] s, the hold)", o->window,
		                   o->hold);
	if (!(o->dt > 0.0) || o->dt > 0.1 * o->window)
		return eha_err_set(err, "holding: 'dt' = %g s is out of range (accepted: (0, %g] s, a tenth of the window)",
		                   o->dt, 0.1 * o->window);
	return 0;
}

void eha_holding_plan(const eha_holding_opts *o, double force, eha_signal *command, eha_signal *load,
                      eha_run_opts *run)
{
	*command = (eha_signal){ .kind = EHA_SIG_CONST, .y0 = o->position };
	*load = (eha_signal){ .kind = EHA_SIG_RAMP, .t0 = 0.0, .t1 = o->ramp, .y0 = 0.0, .y1 = force };
	memset(run, 0, sizeof *run);
	run->duration = o->ramp + o->hold;
	run->dt_out = o->dt;
	run->rtol = o->rtol;
	run->hmax = o->hmax;
}

int eha_holding_yang_term(const char *architecture, const char *name)
{
	static const char *const cva[] = { "supply_pump", "valve_leakage", NULL };
	static const char *const eha[] = { "pump_leakage", "motor_copper", "driver_switching", "driver_conduction",
	                                   "power_stage", NULL };
	const char *const *set = strcmp(architecture, "cva") == 0 ? cva : eha;
	for (int k = 0; set[k]; k++)
		if (strcmp(set[k], name) == 0)
			return 1;
	return 0;
}

int eha_holding_analyse(const eha_holding_opts *o, const eha_result *r, eha_holding_result *out, eha_err *err)
{
	const eha_system_class *cls = r->cls;
	const double t_end = o->ramp + o->hold;
	int k0, k1;
	if (r->n < 2 || eha_result_series(r, 0)[r->n - 1] < t_end - 0.5 * o->dt ||
	    eha_result_window(r, t_end - o->window, t_end, &k0, &k1) < 0)
		return eha_err_set(err, "holding: the run ended at %g s, before %g s", r->n ? eha_result_series(r, 0)[r->n - 1] : 0.0,
		                   t_end);
	const double *t = eha_result_series(r, 0) + k0;
	const int n = k1 - k0 + 1;
	out->nterms = cls->npower;
	out->input = out->output = out->loss = out->stored = 0.0;
	for (int k = 0; k < cls->npower; k++) {
		double m = eha_mean(t, eha_result_series(r, 1 + cls->noutputs + k) + k0, n);
		out->mean[k] = m;
		switch (cls->power[k].kind) {
		case EHA_PW_INPUT: out->input += m; break;
		case EHA_PW_OUTPUT: out->output += m; break;
		case EHA_PW_LOSS: out->loss += m; break;
		case EHA_PW_STORED: out->stored += m; break;
		}
	}
	out->offset = eha_mean(t, eha_result_series(r, 1 + cls->out_position) + k0, n) - o->position;
	out->balance_relative = r->balance.relative;
	return 0;
}

void eha_holding_equilibrium(eha_system *s, const eha_holding_opts *o, double force, eha_holding_result *out)
{
	const eha_system_class *cls = s->cls;
	double y[EHA_MAX_STATES], ydot[EHA_MAX_STATES], outs[EHA_MAX_OUTPUTS], pw[EHA_MAX_POWER];
	eha_err err = { "" };
	out->has_equilibrium = 0;
	out->eq_input = out->eq_loss = out->yang = NAN;
	out->yang_terms = 0;
	for (int k = 0; k < EHA_MAX_POWER; k++)
		out->eq_mean[k] = NAN;
	s->open_loop = 0;
	s->command_fn = NULL;
	s->load_fn = NULL;
	s->command = (eha_signal){ .kind = EHA_SIG_CONST, .y0 = o->position };
	s->load = (eha_signal){ .kind = EHA_SIG_CONST, .y0 = force };
	s->has_load = 1;
	if (cls->initial(s, y, &err) < 0) {
		snprintf(out->why, sizeof out->why, "%s", err.msg);
		return;
	}
	if (cls->eval(s, 0.0, y, ydot, outs, pw) != 0) {
		snprintf(out->why, sizeof out->why, "%s: the rest state under %g N cannot be evaluated", cls->architecture,
		         force);
		return;
	}
	out->has_equilibrium = 1;
	out->why[0] = '\0';
	out->eq_input = out->eq_loss = out->yang = 0.0;
	for (int k = 0; k < cls->npower; k++) {
		out->eq_mean[k] = pw[k];
		if (cls->power[k].kind == EHA_PW_INPUT)
			out->eq_input += pw[k];
		if (cls->power[k].kind == EHA_PW_LOSS) {
			out->eq_loss += pw[k];
			if (eha_holding_yang_term(cls->architecture, cls->power[k].name)) {
				out->yang += pw[k];
				out->yang_terms |= 1u << k;
			}
		}
	}
}
