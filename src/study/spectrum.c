/*
** spectrum.c -- the load-spectrum test (spectrum.h).
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/metrics.h"
#include "study/spectrum.h"

#define PI 3.14159265358979323846

void eha_spectrum_defaults(eha_spectrum_opts *o)
{
	memset(o, 0, sizeof *o);
	o->load_phase = 0.5 * PI;
	o->settle = 1;
	o->periods = 2;
	o->samples = 2000;
	o->rtol = 1e-6;
	o->source_efficiency = 1.0;
}

int eha_spectrum_check(const eha_spectrum_opts *o, eha_err *err)
{
	if (!(o->amplitude > 0.0) || !isfinite(o->amplitude))
		return eha_err_set(err, "load spectrum: 'amplitude' = %g m must be > 0 and finite", o->amplitude);
	if (!(o->frequency > 0.0) || !isfinite(o->frequency))
		return eha_err_set(err, "load spectrum: 'frequency' = %g Hz must be > 0 and finite", o->frequency);
	if (!isfinite(o->around) || !isfinite(o->load_amplitude) || !isfinite(o->load_phase) || !isfinite(o->load_offset))
		return eha_err_set(err, "load spectrum: 'around', the load's amplitude, phase and offset must be finite");
	if (o->settle < 0 || o->settle > 1000)
		return eha_err_set(err, "load spectrum: 'settle' = %d periods is out of range (accepted: 0 .. 1000)", o->settle);
	if (o->periods < 1 || o->periods > 1000)
		return eha_err_set(err, "load spectrum: 'periods' = %d is out of range (accepted: 1 .. 1000)", o->periods);
	if (o->samples < 16 || o->samples > 100000)
		return eha_err_set(err, "load spectrum: 'samples' = %d a period is out of range (accepted: 16 .. 100000)",
		                   o->samples);
	if (!(o->source_efficiency > 0.0 && o->source_efficiency <= 1.0))
		return eha_err_set(err, "load spectrum: the source efficiency %g is out of range (accepted: (0, 1])",
		                   o->source_efficiency);
	return 0;
}

void eha_spectrum_plan(const eha_spectrum_opts *o, eha_signal *command, eha_signal *load, eha_run_opts *run)
{
	*command = (eha_signal){ .kind = EHA_SIG_SINE, .amplitude = o->amplitude, .freq = o->frequency,
	                         .offset = o->around };
	*load = (eha_signal){ .kind = EHA_SIG_SINE, .amplitude = o->load_amplitude, .freq = o->frequency,
	                      .phase = o->load_phase, .offset = o->load_offset };
	memset(run, 0, sizeof *run);
	const double T = 1.0 / o->frequency;
	run->duration = (o->settle + o->periods) * T;
	run->dt_out = T / o->samples;
	run->rtol = o->rtol;
	run->hmax = o->hmax;
}

int eha_result_window(const eha_result *r, double ta, double tb, int *k0, int *k1)
{
	const double *t = eha_result_series(r, 0);
	const double tol = r->n > 1 ? 1e-6 * (t[1] - t[0]) : 0.0;
	int a = 0, b = r->n - 1;
	while (a < r->n && t[a] < ta - tol)
		a++;
	while (b >= 0 && t[b] > tb + tol)
		b--;
	*k0 = a;
	*k1 = b;
	return b - a >= 1 ? 0 : -1;
}

static double wrap_pi(double p)
{
	p = fmod(p + PI, 2.0 * PI);
	if (p <= 0.0)
		p += 2.0 * PI;
	return p - PI;
}

int eha_spectrum_analyse(const eha_spectrum_opts *o, const eha_result *r, eha_spectrum_result *out, eha_err *err)
{
	const eha_system_class *cls = r->cls;
	const double T = 1.0 / o->frequency;
	memset(out, 0, sizeof *out);
	out->t_from = o->settle * T;
	out->t_to = (o->settle + o->periods) * T;
	int k0, k1;
	if (eha_result_window(r, out->t_from, out->t_to, &k0, &k1) < 0 || r->n == 0 ||
	    eha_result_series(r, 0)[r->n - 1] < out->t_to - 1e-6 * T / o->samples)
		return eha_err_set(err, "load spectrum: the run ended at %g s, before the averaging window [%g, %g] s",
		                   r->n ? eha_result_series(r, 0)[r->n - 1] : 0.0, out->t_from, out->t_to);
	const double *t = eha_result_series(r, 0) + k0;
	const int n = k1 - k0 + 1;
	const int first_power = 1 + cls->noutputs;
	out->nterms = cls->npower;
	for (int k = 0; k < cls->npower; k++) {
		double m = eha_mean(t, eha_result_series(r, first_power + k) + k0, n);
		out->mean[k] = m;
		switch (cls->power[k].kind) {
		case EHA_PW_INPUT: out->input += m; break;
		case EHA_PW_OUTPUT: out->output += m; break;
		case EHA_PW_LOSS:
			out->loss += m;
			out->stage_loss[cls->power[k].stage] += m;
			break;
		case EHA_PW_STORED: out->stored += m; break;
		}
	}
	out->efficiency = out->output / out->input;
	out->input_with_source = out->input / o->source_efficiency;
	out->source_loss = out->input_with_source - out->input;
	out->efficiency_with_source = out->output / out->input_with_source;

	/* tracking: the fundamentals over the window's whole periods */
	const double *tt = eha_result_series(r, 0);
	const double *x = eha_result_series(r, 1 + cls->out_position), *xr = eha_result_series(r, 1 + cls->out_command);
	if (eha_dft_bin(tt, x, r->n, o->frequency, out->t_from, &out->x_amplitude, &out->x_phase) < 0 ||
	    eha_dft_bin(tt, xr, r->n, o->frequency, out->t_from, &out->ref_amplitude, &out->ref_phase) < 0)
		return eha_err_set(err, "load spectrum: no whole period of %g Hz in the window from %g s", o->frequency,
		                   out->t_from);
	out->amplitude_error = out->x_amplitude - out->ref_amplitude;
	out->phase_error = wrap_pi(out->x_phase - out->ref_phase);
	for (int k = k0; k <= k1; k++)
		out->max_error = fmax(out->max_error, fabs(x[k] - xr[k]));
	int cv = eha_result_find(cls, "v");
	out->v_amplitude = out->v_phase = out->output_fundamental = NAN;
	if (cv >= 0 && eha_dft_bin(tt, eha_result_series(r, cv), r->n, o->frequency, out->t_from, &out->v_amplitude,
	                           &out->v_phase) == 0)
		out->output_fundamental = 0.5 * o->load_amplitude * out->v_amplitude * cos(out->v_phase - o->load_phase);
	out->balance_relative = r->balance.relative;
	return 0;
}
