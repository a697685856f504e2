/*
** step.c -- the metrics of a step test (see step.h).
*/
#include "study/step.h"

#include <math.h>

int eha_step_metrics(const eha_result *r, double at, double from, double to, const eha_stepinfo_opts *o,
                     eha_stepinfo *command, eha_stepinfo *stepinfo, eha_err *err)
{
	int cx = 1 + r->cls->out_position;
	if (!(r->n >= 2 && eha_result_series(r, 0)[r->n - 1] > at))
		return eha_err_set(err, "no samples after the step");
	const double *t = eha_result_series(r, 0), *x = eha_result_series(r, cx);
	if (eha_stepinfo_compute(t, x, r->n, at, from, to, to, o, command, err) < 0)
		return -1;
	eha_err e2;
	eha_stepinfo *m = stepinfo;
	if (eha_stepinfo_compute(t, x, r->n, at, from, NAN, to, o, m, &e2) < 0) {
		/* no motion at all (zero step): nothing to read but the final value */
		double *f[] = { &m->rise_time, &m->settling_time, &m->settling_min, &m->settling_max, &m->overshoot,
		                &m->undershoot, &m->peak, &m->peak_time, &m->initial_value };
		for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
			*f[i] = NAN;
		m->final_value = x[r->n - 1];
		m->steady_state_error = to - m->final_value;
		m->rose = m->settled = 0;
	}
	/* the final value is what the rod reached, not the command */
	command->final_value = m->final_value;
	command->steady_state_error = m->steady_state_error;
	return 0;
}
