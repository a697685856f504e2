/*
** signal.c -- command and load signals.  Evaluation runs in the ODE
** right-hand side: no allocation, no error reporting; eha_signal_check does
** all the validation once.
*/
#include "core/signal.h"

#include <math.h>
#include <stddef.h>

#include "core/table.h"

#define EHA_PI 3.14159265358979323846

/* the first of the k named fields that is not finite, named in the message */
static int check_finite(eha_err *err, const char *what, int k, const char **names, const double *v)
{
	for (int i = 0; i < k; i++)
		if (!isfinite(v[i]))
			return eha_err_set(err, "%s signal: %s = %g, must be a finite number", what, names[i], v[i]);
	return 0;
}

int eha_signal_check(const eha_signal *s, eha_err *err)
{
	if (s == NULL)
		return eha_err_set(err, "signal: missing");
	switch (s->kind) {
	case EHA_SIG_CONST: {
		const char *nm[] = { "y0" };
		double v[] = { s->y0 };
		return check_finite(err, "const", 1, nm, v);
	}
	case EHA_SIG_STEP: {
		const char *nm[] = { "t0", "y0", "y1" };
		double v[] = { s->t0, s->y0, s->y1 };
		return check_finite(err, "step", 3, nm, v);
	}
	case EHA_SIG_RAMP: {
		const char *nm[] = { "t0", "t1", "y0", "y1" };
		double v[] = { s->t0, s->t1, s->y0, s->y1 };
		if (check_finite(err, "ramp", 4, nm, v))
			return -1;
		if (!(s->t1 > s->t0))
			return eha_err_set(err, "ramp signal: end time t1 = %g must be after start time t0 = %g",
					   s->t1, s->t0);
		return 0;
	}
	case EHA_SIG_SINE:
	case EHA_SIG_CHIRP: {
		const char *what = s->kind == EHA_SIG_SINE ? "sine" : "chirp";
		const char *nm[] = { "t0", "amplitude", "freq", "phase", "offset", "t1", "freq1" };
		double v[] = { s->t0, s->amplitude, s->freq, s->phase, s->offset, s->t1, s->freq1 };
		if (check_finite(err, what, s->kind == EHA_SIG_SINE ? 5 : 7, nm, v))
			return -1;
		if (!(s->freq > 0))
			return eha_err_set(err, "%s signal: freq = %g Hz, must be > 0", what, s->freq);
		if (s->kind == EHA_SIG_CHIRP) {
			if (!(s->freq1 > 0))
				return eha_err_set(err, "chirp signal: freq1 = %g Hz, must be > 0", s->freq1);
			if (!(s->t1 > s->t0))
				return eha_err_set(err, "chirp signal: end time t1 = %g must be after start time t0 = %g",
						   s->t1, s->t0);
		}
		return 0;
	}
	case EHA_SIG_PWL: {
		eha_table1 tb = { s->n, s->pt, s->py };
		return eha_table1_check("PWL signal time", &tb, err);
	}
	}
	return eha_err_set(err, "signal: unknown kind %d", (int)s->kind);
}

double eha_signal_eval(const eha_signal *s, double t)
{
	switch (s->kind) {
	case EHA_SIG_CONST:
		return s->y0;
	case EHA_SIG_STEP:
		return t < s->t0 ? s->y0 : s->y1;
	case EHA_SIG_RAMP:
		if (t <= s->t0)
			return s->y0;
		if (t >= s->t1)
			return s->y1;
		return s->y0 + (t - s->t0) / (s->t1 - s->t0) * (s->y1 - s->y0);
	case EHA_SIG_SINE:
		if (t < s->t0)
			return s->offset;
		return s->offset + s->amplitude * sin(2.0 * EHA_PI * s->freq * (t - s->t0) + s->phase);
	case EHA_SIG_CHIRP: {
		double tau = t - s->t0, th;
		if (t < s->t0 || t > s->t1)
			return s->offset;
		th = 2.0 * EHA_PI * (s->freq * tau + 0.5 * (s->freq1 - s->freq) * tau * tau / (s->t1 - s->t0));
		return s->offset + s->amplitude * sin(th + s->phase);
	}
	case EHA_SIG_PWL: {
		eha_table1 tb = { s->n, s->pt, s->py };
		return eha_table1_eval(&tb, t);
	}
	}
	return NAN;
}

/* the time derivative; at a break the right-hand one (the value after it) */
double eha_signal_rate(const eha_signal *s, double t)
{
	switch (s->kind) {
	case EHA_SIG_CONST:
	case EHA_SIG_STEP:
		return 0.0;
	case EHA_SIG_RAMP:
		return t >= s->t0 && t < s->t1 ? (s->y1 - s->y0) / (s->t1 - s->t0) : 0.0;
	case EHA_SIG_SINE:
		if (t < s->t0)
			return 0.0;
		return 2.0 * EHA_PI * s->freq * s->amplitude * cos(2.0 * EHA_PI * s->freq * (t - s->t0) + s->phase);
	case EHA_SIG_CHIRP: {
		double tau = t - s->t0;
		if (t < s->t0 || t >= s->t1)
			return 0.0;
		double f = s->freq + (s->freq1 - s->freq) * tau / (s->t1 - s->t0);
		double th = 2.0 * EHA_PI * (s->freq * tau + 0.5 * (s->freq1 - s->freq) * tau * tau / (s->t1 - s->t0));
		return s->amplitude * 2.0 * EHA_PI * f * cos(th + s->phase);
	}
	case EHA_SIG_PWL:
		if (t < s->pt[0] || t >= s->pt[s->n - 1])
			return 0.0;
		for (int i = 1; i < s->n; i++)
			if (t < s->pt[i])
				return (s->py[i] - s->py[i - 1]) / (s->pt[i] - s->pt[i - 1]);
		return 0.0;
	}
	return NAN;
}

/* record one break time if it is in (ta, tb] */
static void add_break(double tk, double ta, double tb, double *out, int max, int *count)
{
	if (!(tk > ta && tk <= tb))
		return;
	if (*count < max && out != NULL)
		out[*count] = tk;
	(*count)++;
}

int eha_signal_breaks(const eha_signal *s, double ta, double tb, double *out, int max)
{
	int count = 0;
	switch (s->kind) {
	case EHA_SIG_CONST:
		break;
	case EHA_SIG_STEP:
	case EHA_SIG_SINE:
		add_break(s->t0, ta, tb, out, max, &count);
		break;
	case EHA_SIG_RAMP:
	case EHA_SIG_CHIRP:
		add_break(s->t0, ta, tb, out, max, &count);
		add_break(s->t1, ta, tb, out, max, &count);
		break;
	case EHA_SIG_PWL:
		for (int i = 0; i < s->n; i++)
			add_break(s->pt[i], ta, tb, out, max, &count);
		break;
	}
	return count;
}

double eha_signal_shortest_period(const eha_signal *s)
{
	switch (s->kind) {
	case EHA_SIG_SINE:
		return 1.0 / s->freq;
	case EHA_SIG_CHIRP:
		return 1.0 / fmax(s->freq, s->freq1);
	default:
		return INFINITY;
	}
}
