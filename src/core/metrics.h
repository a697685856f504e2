/*
** metrics.h -- what engineers read off a response: step metrics with the
** conventions of MATLAB stepinfo, time averages and energy integrals, and a
** single-bin DFT for gain and phase at one frequency.
**
** Step metric definitions (these go in ehalab-lua(7)).  Times are relative
** to the step time t_step; only samples from t_step on are used, starting
** with y interpolated at t_step.  step = y_final - y_init (may be negative).
**
**   rise_time      time from the first crossing of y_init + rise_lo*step to
**                  the first crossing of y_init + rise_hi*step (defaults 10 %
**                  and 90 %), linear interpolation between samples.  rose = 0
**                  and NAN when the rise_hi level is never reached.
**   settling_time  time after t_step from which |y - y_final| stays within
**                  the band for good; the last exit from the band is
**                  interpolated; 0 if y is always inside.  Band:
**                    EHA_SETTLE_STEP        settle_frac*|step| (current MATLAB)
**                    EHA_SETTLE_PEAK_ERROR  settle_frac*max|y - y_final| (older MATLAB)
**                  settled = 0 and NAN when the last sample is outside.
**   settling_min,  min and max of y from the first sample at or beyond the
**   settling_max   rise_hi level on (MATLAB); NAN when the response never rose.
**   overshoot      100*(largest excursion of y beyond y_final in the step
**                  direction)/|step|, >= 0.
**   undershoot     100*(largest excursion of y beyond y_init against the step
**                  direction)/|step|, >= 0.
**   peak           the sample of y with the largest |y - y_init| (for
**                  y_init = 0 MATLAB's peak absolute value); peak_time its
**                  time, refined by a parabola through the three samples
**                  around the maximum.
**   initial_value, final_value   y_init, y_final as used.
**   steady_state_error           reference - final_value.
**
** A zero step (y_final == y_init) is an error ("step size is zero").
*/
#ifndef EHA_METRICS_H
#define EHA_METRICS_H

#include "core/err.h"

typedef enum {
	EHA_SETTLE_STEP = 0,	/* band = frac*|y_final - y_init| (current MATLAB) */
	EHA_SETTLE_PEAK_ERROR	/* band = frac*max|y - y_final| (older MATLAB) */
} eha_settle_rule;

typedef struct eha_stepinfo_opts {
	double settle_frac;		/* 0.02 */
	double rise_lo, rise_hi;	/* 0.1, 0.9 */
	eha_settle_rule rule;		/* EHA_SETTLE_STEP */
} eha_stepinfo_opts;

void eha_stepinfo_defaults(eha_stepinfo_opts *o);

typedef struct eha_stepinfo {
	double rise_time, settling_time, settling_min, settling_max, overshoot, undershoot, peak, peak_time;
	double initial_value, final_value, steady_state_error;	/* steady_state_error = reference - final_value */
	int rose, settled;	/* 0 when the rise_hi level was never reached / y never stays in the band (time is NAN) */
} eha_stepinfo;

/*
** t[], y[]: n >= 2 samples, t strictly increasing, all finite.  The step
** happens at t_step (t[0] <= t_step < t[n-1]).  y_init, y_final: initial and
** steady-state values, NAN to take y at t_step and the last sample.
** reference: the commanded final value (NAN gives a NAN steady-state error).
** o may be NULL for the defaults.  0 on success, -1 with a message.
*/
int eha_stepinfo_compute(const double *t, const double *y, int n, double t_step, double y_init,
			 double y_final, double reference, const eha_stepinfo_opts *o,
			 eha_stepinfo *out, eha_err *err);

/* trapezoidal integral of y dt (energy from power); 0 for n < 2 */
double eha_trapz(const double *t, const double *y, int n);
/* time average: trapz / (t[n-1] - t[0]); y[0] for n == 1, NAN for n < 1 */
double eha_mean(const double *t, const double *y, int n);

/*
** Single-bin DFT at freq over the largest whole number of periods that fits
** in [t_from, t[n-1]] (t_from before t[0] means t[0]); trapezoidal on
** non-uniform t, y linearly interpolated at the window ends.  With
** y ~ amp*sin(2*pi*freq*t + phase) (absolute time t), returns amp and phase
** in rad (-pi, pi].  Gain and phase of a response are the ratio and
** difference of output and input bins.  0 on success, -1 when freq <= 0,
** n < 2 or no whole period fits.
*/
int eha_dft_bin(const double *t, const double *y, int n, double freq, double t_from,
		double *amp, double *phase);

#endif
