/*
** system.c -- what all architectures share.
*/
#include "system/system.h"

#include <math.h>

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
                      int nfs, const int *keep_state,
                      int nfo, const eha_channel *outs, const int *keep_out,
                      int nfp, const eha_power_term *pws, const int *keep_pw)
{
	l->nstates = l->noutputs = l->npower = 0;
	for (int i = 0; i < nfs && l->nstates < EHA_MAX_STATES; i++)
		if (keep_state[i])
			l->state[l->nstates++] = i;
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
	cls->outputs = l->outputs;
	cls->power = l->power;
}
