/*
** signal.h -- command and load signals as functions of time: constant, step,
** ramp, sine, linear chirp and piecewise-linear profiles.  A signal also
** tells where it is not smooth, so that the ODE solver can stop exactly at
** those times and restart instead of stepping blindly across a jump.
*/
#ifndef EHA_SIGNAL_H
#define EHA_SIGNAL_H

#include "core/err.h"

typedef enum {
	EHA_SIG_CONST, EHA_SIG_STEP, EHA_SIG_RAMP, EHA_SIG_SINE, EHA_SIG_CHIRP, EHA_SIG_PWL
} eha_signal_kind;

/*
**   const  y0
**   step   y0 for t < t0, y1 from t0 on
**   ramp   y0 up to t0, linear to y1 at t1, y1 after
**   sine   offset before t0, offset + amplitude*sin(2*pi*freq*(t-t0) + phase) from t0 on
**   chirp  offset before t0 and after t1; on [t0, t1] offset + amplitude*sin(theta + phase)
**          with theta = 2*pi*(freq*tau + (freq1 - freq)*tau^2/(2*(t1 - t0))), tau = t - t0:
**          the instantaneous frequency sweeps linearly from freq to freq1
**   pwl    linear between the breakpoints (pt[i], py[i]), constant outside
*/
typedef struct eha_signal {
	eha_signal_kind kind;
	double t0;			/* start time (step/ramp/sine/chirp) */
	double y0, y1;			/* step/ramp: value before and after; const: y0 */
	double t1;			/* ramp: end time (y1 reached), chirp: end time */
	double amplitude, freq, freq1, phase, offset;	/* sine, chirp; freq in Hz, phase in rad */
	int n;
	const double *pt, *py;		/* PWL: breakpoints (caller owns), constant outside */
} eha_signal;

/* finite fields, t1 > t0 where needed, freq > 0, PWL axis strictly increasing, n >= 2 */
int eha_signal_check(const eha_signal *s, eha_err *err);

/* the value at t; no checks (call eha_signal_check once first) */
double eha_signal_eval(const eha_signal *s, double t);

/* the time derivative at t (right-hand at a break); no checks */
double eha_signal_rate(const eha_signal *s, double t);

/*
** The times in (ta, tb] where the signal or its slope jumps (step time,
** ramp start/end, PWL breakpoints, sine/chirp start, chirp end), ascending.
** Writes at most max of them to out and returns how many there are (more
** than max means out was too short, as with snprintf).
*/
int eha_signal_breaks(const eha_signal *s, double ta, double tb, double *out, int max);

/* the shortest period of an oscillating signal (a sine: 1/freq; a chirp:
   1/max(freq, freq1)), INFINITY for the others */
double eha_signal_shortest_period(const eha_signal *s);

#endif
