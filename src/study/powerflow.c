/*
** powerflow.c -- the ledger of a run grouped into the stages of the chain
** (see powerflow.h); each term carries its stage (system.h).
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "study/powerflow.h"

const char *eha_pf_stage_name(int stage)
{
	return eha_pw_stage_name((eha_pw_stage)stage);
}

int eha_pf_sample(const eha_result *r, double t)
{
	if (r == NULL || r->n <= 0)
		return -1;
	const double *ts = eha_result_series(r, 0);
	int n = r->n;
	if (isnan(t) || t >= ts[n - 1])
		return n - 1;
	if (t <= ts[0])
		return 0;
	/* the first sample at or after t, then the nearer of it and the one before */
	int lo = 0, hi = n - 1;
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (ts[mid] < t)
			lo = mid;
		else
			hi = mid;
	}
	return t - ts[lo] <= ts[hi] - t ? lo : hi;
}

static int channel(const eha_system_class *cls, const char *prefix, const char *name)
{
	char buf[96];
	snprintf(buf, sizeof buf, "%s%s", prefix, name);
	return eha_result_find(cls, buf);
}

static double pct(double w, double input)
{
	return input > 0.0 && isfinite(input) ? 100.0 * w / input : NAN;
}

int eha_powerflow_compute(eha_powerflow *pf, const eha_result *r, double t)
{
	memset(pf, 0, sizeof *pf);
	pf->k = eha_pf_sample(r, t);
	pf->t = pf->t_end = NAN;
	for (int s = 0; s < EHA_PF_NSTAGES; s++)
		pf->stage[s].name = eha_pf_stage_name(s);
	if (r == NULL || r->cls == NULL)
		return -1;
	const eha_system_class *cls = r->cls;
	pf->balance = r->balance;
	int k = pf->k;
	double tk = NAN;
	if (k >= 0) {
		tk = eha_result_series(r, 0)[k];
		pf->t = tk;
		pf->t_end = eha_result_series(r, 0)[r->n - 1];
	}

	pf->nterm = cls->npower < EHA_MAX_POWER ? cls->npower : EHA_MAX_POWER;
	for (int i = 0; i < pf->nterm; i++) {
		eha_pf_term *e = &pf->term[i];
		e->name = cls->power[i].name;
		e->kind = cls->power[i].kind;
		e->stage = cls->power[i].stage;
		e->ch_p = channel(cls, "P_", e->name);
		e->ch_e = channel(cls, "E_", e->name);
		e->w[EHA_PF_INST] = e->w[EHA_PF_AVG] = NAN;
		if (k >= 0) {
			if (e->ch_p >= 0)
				e->w[EHA_PF_INST] = eha_result_series(r, e->ch_p)[k];
			/* the mean power over [0, t]: the running integral over the time */
			if (e->ch_e >= 0 && tk > 0.0)
				e->w[EHA_PF_AVG] = eha_result_series(r, e->ch_e)[k] / tk;
		}
		eha_pf_stage *st = &pf->stage[e->stage];
		st->term[st->nterm++] = i;
	}
	if (k < 0) {
		for (int m = 0; m < 2; m++) {
			pf->input[m] = pf->output[m] = pf->loss[m] = pf->stored[m] = NAN;
			pf->residual[m] = pf->residual_pct[m] = NAN;
		}
		return -1;
	}

	for (int m = 0; m < 2; m++) {
		double flow = 0.0;
		for (int s = 0; s < EHA_PF_NSTAGES; s++) {
			eha_pf_stage *st = &pf->stage[s];
			double out_terms = 0.0;
			for (int j = 0; j < st->nterm; j++) {
				const eha_pf_term *e = &pf->term[st->term[j]];
				double w = e->w[m];
				switch (e->kind) {
				case EHA_PW_INPUT: st->entering[m] += w; pf->input[m] += w; break;
				case EHA_PW_OUTPUT: out_terms += w; pf->output[m] += w; break;
				case EHA_PW_LOSS: st->loss[m] += w; pf->loss[m] += w; break;
				case EHA_PW_STORED: st->stored[m] += w; pf->stored[m] += w; break;
				}
			}
			st->in[m] = flow + st->entering[m];
			if (s == EHA_PF_OUTPUT) {
				/* what leaves the chain; an output term elsewhere leaves at its stage */
				st->out[m] = out_terms;
			} else {
				st->out[m] = st->in[m] - st->loss[m] - st->stored[m] - out_terms;
			}
			flow = st->out[m];
		}
		pf->residual[m] = pf->input[m] - pf->output[m] - pf->loss[m] - pf->stored[m];
		pf->residual_pct[m] = pct(pf->residual[m], pf->input[m]);
		for (int i = 0; i < pf->nterm; i++)
			pf->term[i].pct[m] = pct(pf->term[i].w[m], pf->input[m]);
	}
	return 0;
}
