/*
** vstep.h -- the open-loop velocity-step test (Yang 2024 section 4.2,
** Table 4): the drive's command steps from the one for v0 to the one for
** v1 at t_step, against a constant load force, and the piston velocity
** follows.
**
** The commands.  Open loop the drive takes its own input (a motor speed or
** voltage, a servopump displacement, a servo valve command); the command
** for a velocity v under the force F is, unless the caller gives it, the
** ideal one (the class's velocity_command, system.h): what a loss-free
** drive needs -- D w = A v for a pump, a servo valve's opening at the load
** pressure by its orifice law.  The leakage the real drive has is not made
** up, so the rod ends a little slower than v1 (Yang's open loop): the
** terminal velocity says by how much.
**
** Measured on the velocity channel v:
**   v_start        the mean over [t_step - window, t_step]
**   terminal       the mean over the last `window` of the run
**   response_time  from the first crossing of v_start + lo (terminal -
**                  v_start) to the first crossing of v_start + hi (...)
**                  after t_step, linear between samples (eha_stepinfo's
**                  rise time; lo, hi = 10 %, 90 % by default); NAN when v
**                  never gets there
**   power_end      the mean of the INPUT terms over the last window (W)
*/
#ifndef EHA_VSTEP_H
#define EHA_VSTEP_H

#include "core/err.h"
#include "study/run.h"

typedef struct eha_vstep_opts {
	double v0, v1;          /* m/s */
	double force;           /* N, positive opposes extension */
	double cmd0, cmd1;      /* the drive's commands (eha_vstep_command: the ideal ones) */
	double at;              /* t_step, s (0.1) */
	double duration;        /* s (1.5) */
	double dt;              /* output interval, s (0.1 ms) */
	double window;          /* s, for the means (0.1 s, at most at and duration - at) */
	double rise_lo, rise_hi;    /* 0.1, 0.9 */
	double rtol, hmax;
} eha_vstep_opts;

typedef struct eha_vstep_result {
	double cmd0, cmd1;      /* as run */
	double v_start, terminal, response_time, t_lo, t_hi;   /* m/s, s (absolute times of the crossings) */
	double power_end;       /* W */
	double balance_relative;
} eha_vstep_result;

void eha_vstep_defaults(eha_vstep_opts *o);
int eha_vstep_check(const eha_vstep_opts *o, eha_err *err);

/* the ideal command for v against force (system.h velocity_command); -1 with err when there is none */
int eha_vstep_command(const eha_system *s, double v, double force, double *cmd, eha_err *err);

void eha_vstep_plan(const eha_vstep_opts *o, eha_signal *command, eha_signal *load, eha_run_opts *run);
int eha_vstep_analyse(const eha_vstep_opts *o, const eha_result *r, eha_vstep_result *out, eha_err *err);

#endif
