/*
** freq.h -- the frequency response of the nonlinear actuator by sine dwell.
**
** For each frequency f of a list, one run of the actuator from equilibrium
** at the operating point (the class's initial), driven by one sine:
**
**   position   command x_ref = x0 + a sin(2 pi f t) under the constant
**              load F0; the response is the rod position x over the
**              command (m/m)
**   stiffness  command held at x0, load F = F0 + a sin(2 pi f t); the
**              response is the dynamic compliance: the displacement in the
**              direction of the force, -x (a positive load opposes
**              extension), over the force (m/N); its inverse is the dynamic
**              stiffness (N/m)
**
** The run discards a settling time t_s, then measures whole periods.  Of
** the output over the measured periods, single-bin DFTs (eha_dft_bin) give
** the fundamental Y1 and the harmonics Y2..YK:
**
**   gain       |Y1| / a
**   phase      arg Y1 - arg U1 in degrees (U1 = a at phase 0: the sine
**              starts at t = 0), unwrapped along the list from the lowest
**              frequency (steps of at most 180 degrees)
**   thd        sqrt(sum_{k=2..K} |Yk|^2) / |Y1|, K = EHA_FREQ_HARMONICS
**   explained  (|Y1|^2 / 2) / var(y) over the measured periods: the share
**              of the output's variance the fundamental accounts for (1
**              for a linear system; what the harmonics miss, such as
**              stick-slip chatter or sub-harmonics, lowers it too)
**
** Derived from the curve (eha_freq_derive), with the lowest frequency that
** did not fail as the reference gain g0:
**   bandwidth  the first frequency where gain_db - g0_db falls to -3 dB,
**              linear in log f between the two points around it; NAN when
**              the curve does not cross
**   f_phase90  the first frequency where the phase, from above, reaches -90
**              degrees, linear in log f; NAN when not reached
**   peak       the largest gain_db - g0_db > 0 and its frequency, refined by
**              the parabola in log f through the largest point and its two
**              neighbours (when it has both); 0 dB and NAN when no point
**              rises above g0
**
** Settling.  The start transient decays with the actuator's own time
** constants, not with the period, so the settling lasts settle_time
** seconds, or settle periods when these are longer, rounded up to a whole
** output interval (the measured window starts at a sample): by default
** 0.5 s, a fraction of a period at 0.1 Hz and 15 periods at 30 Hz.  Then
** measure whole periods, but no more of them than cover measure_time
** seconds (at least one) when measure_time > 0: at 0.1 Hz four periods are
** 40 s of simulation, and one holds a thousand stick-slip cycles already.
** Whether the output is periodic by then is checked: the residual
**   |(y, y'/w) at the window's end - (y, y'/w) at its start| / |Y1|
** (y' the backward difference of the samples) is 0 in the periodic steady
** state.  Above settle_tol the settling is doubled and the run made again,
** up to settle_max, until it is below -- or until a doubling no longer
** halves it: what is left then is not a transient but the actuator's own
** irregularity (stick-slip).
**
** Workers.  Frequencies are independent: they run on up to `workers`
** POSIX threads (0: one per online core), capped by the number of
** frequencies, each frequency on a fresh copy of the prototype made by the
** caller's copy function (the calling thread is one of the workers).  The
** runs are the same whichever thread makes them, so the result does not
** depend on the number of workers (bit for bit).  Without a copy function
** (an actuator that calls Lua during a run) every frequency runs on the
** prototype itself, one after the other, in the calling thread.
*/
#ifndef EHA_FREQ_H
#define EHA_FREQ_H

#include <signal.h>
#include <stddef.h>

#include "core/err.h"
#include "core/ode.h"
#include "system/system.h"

/* K = 5: a symmetric nonlinearity (friction, saturation, a dead band) makes
   odd harmonics, an asymmetric one (a single-rod cylinder, a one-sided
   load) even ones, most of their power in the 2nd to the 5th; whatever lies
   beyond, and what is no harmonic at all, lowers `explained` */
#define EHA_FREQ_HARMONICS 5        /* K: the harmonics counted in the THD */
#define EHA_FREQ_SAMPLES 64         /* output samples per period (dt = 1/(64 f)) */
#define EHA_FREQ_MIN_SAMPLES 8      /* a fixed dt must give at least 8 samples a period: f <= 1/(8 dt) */
#define EHA_FREQ_MAX 4096           /* frequencies in a list */
#define EHA_FREQ_NO_MOTION 1e-12    /* m: a fundamental at most this is no response (the point fails) */

typedef enum eha_freq_kind { EHA_FREQ_POSITION = 0, EHA_FREQ_STIFFNESS } eha_freq_kind;

typedef struct eha_freq_opts {
	eha_freq_kind kind;
	int n;                  /* frequencies, 1 .. EHA_FREQ_MAX */
	const double *freq;     /* Hz, > 0, finite, strictly increasing */
	double amplitude;       /* a: m (position) or N (stiffness), > 0 */
	double around;          /* x0, the commanded operating point, m */
	double load;            /* F0, the constant (or mean) load, N; positive opposes extension */
	int settle;             /* periods discarded at least, >= 0 */
	double settle_time;     /* s discarded at least, >= 0 */
	double settle_tol;      /* >= 0: a residual above it doubles the settling (0: no check) */
	double settle_max;      /* s: ... up to this */
	int measure;            /* periods measured, >= 1 */
	double measure_time;    /* s, >= 0: no more measured periods than cover this, at least one (0: measure always) */
	double dt;              /* fixed output interval, s (0: a period / EHA_FREQ_SAMPLES) */
	double rtol, hmax;      /* as for eha_run */
	int workers;            /* 0: one per online core */
	/* a copy of proto written into storage (copy_size bytes, suitably
	   aligned), ready to run: the system inside it, or NULL with err set.
	   NULL copy: every frequency runs on proto in the calling thread. */
	eha_system *(*copy)(void *user, const eha_system *proto, void *storage, eha_err *err);
	size_t copy_size;
	void *copy_user;
	volatile sig_atomic_t *abort_flag;
	eha_ode_stop_fn should_stop;   /* must be safe to call from any thread */
	void *stop_user;
} eha_freq_opts;

typedef struct eha_freq_point {
	double freq;            /* Hz */
	double gain, gain_db;   /* |Y1|/a (m/m or m/N), 20 log10 gain */
	double phase;           /* degrees, unwrapped */
	double thd, explained;
	double harmonic[EHA_FREQ_HARMONICS];   /* |Y1| .. |YK| (m) */
	double mean;            /* mean output over the measured periods (m) */
	double residual;        /* |(y, y'/w) at the window's end - at its start| / |Y1| (NAN: no sample before the window) */
	double t_settle;        /* s discarded */
	int periods;            /* periods measured */
	int tries;              /* runs made (the settling doubled tries - 1 times) */
	double duration;        /* s simulated */
	eha_ode_stats stats;
	double wall_time;       /* s */
	int failed;             /* the run or the DFT failed: message says why, the numbers are NAN */
	eha_ode_status status;  /* of the run (EHA_ODE_BADINPUT: it could not start, e.g. no equilibrium) */
	char message[EHA_ERR_MSG + 64];
} eha_freq_point;

typedef struct eha_freq_result {
	eha_freq_kind kind;
	double amplitude, around, load;   /* as run, SI */
	int n, nfailed;
	int workers;            /* threads that ran */
	eha_freq_point *pt;     /* caller's array of n points */
	double ref_db;          /* g0_db: the gain of the lowest frequency that did not fail (NAN: none) */
	double bandwidth, f_phase90;      /* Hz, NAN when not crossed / reached */
	double peak_db, peak_freq;        /* dB above g0, Hz; 0 and NAN when none */
	double wall_time;       /* s for the whole sweep */
} eha_freq_result;

/* a point that has no numbers (NAN), failed with the reason why ("not run yet", a bad option) */
void eha_freq_point_empty(eha_freq_point *p, double f, const char *why);

/* defaults: position; settle 0 periods, settle_time 0.5 s, settle_tol 1e-2, settle_max 8 s;
   measure 4 periods, measure_time 1 s; rtol 3e-6; all cores */
void eha_freq_defaults(eha_freq_opts *o);

/* the options (not the actuator: the caller checks the stroke); 0 or -1 with a message */
int eha_freq_check(const eha_freq_opts *o, eha_err *err);

/* settling time, measured periods, output interval and samples of the run at f */
void eha_freq_plan(const eha_freq_opts *o, double f, double *t_settle, int *periods, double *dt, int *samples);

/* the threads a sweep will use: min(workers or online cores, n), 1 without a copy function */
int eha_freq_workers(const eha_freq_opts *o);

/* doubles of sample storage one worker needs (its largest run) */
size_t eha_freq_buffer_len(const eha_system_class *cls, const eha_freq_opts *o);

/*
** The sweep.  buffers[w] (w < eha_freq_workers(o)) each hold
** eha_freq_buffer_len doubles; storage[w] copy_size bytes each (unused
** without a copy function; may then be NULL).  r->pt must hold o->n points.
** Returns 0 when the sweep ran (points that failed are marked and counted
** in r->nfailed); -1 on bad options or when it was interrupted (abort flag,
** should_stop: err says at which frequency), the points so far kept.
*/
int eha_freq_response(eha_system *proto, const eha_freq_opts *o, double *const *buffers, void *const *storage,
                      eha_freq_result *r, eha_err *err);

/* from the points' raw gain and phase (phase in (-180, 180]): gain_db, the
   unwrapped phase and the derived figures; called by eha_freq_response */
void eha_freq_derive(eha_freq_result *r);

const char *eha_freq_kind_name(eha_freq_kind k);

#endif
