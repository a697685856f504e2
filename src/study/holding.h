/*
** holding.h -- load holding (Yang 2024 section 5.2, Fig 25): the power an
** actuator loses holding a force at rest, by simulation and at its
** equilibrium, with the terms of Yang's closed-form holding loss.
**
** Simulation.  Closed loop, the command holds the rod at `position`; the
** load rises linearly from 0 to F over `ramp`, then stays for `hold`.  Over
** the last `window` of the run (trapezoidal means): every power term, the
** input, output, loss and stored sums, and the rod's mean offset from the
** command.  At rest nothing is output: the input goes to the losses (and to
** what the stores still take while the transient dies out).
**
** Equilibrium.  The architecture's rest state under the constant load F at
** `position` (its class's initial: the chambers carry F, the pump turns
** just fast enough to feed the leakage, or the spool sits off centre by
** the valve's share of it; the motor carries the pump) and every power term
** evaluated there: an algebraic answer, with no integration, that the
** simulation must approach once the transient has died out.
**
** Yang's closed form (his eqs 36-37) adds, at that state, the terms his
** equations contain: for a CVA the supply pump's loss (his EDP volumetric
** loss) and the servo valve's leakage; for an EHA the pump's leakage (his
** gear pump's volumetric loss, eqs 21-22), the motor's copper loss (eq 29)
** and the driver's (eq 32; a PWM stage's for a DC motor).  What his
** equations leave out -- the cylinder's leakage, the motor's iron loss and
** friction at the creeping speed -- is the difference to the equilibrium's
** whole loss.
*/
#ifndef EHA_HOLDING_H
#define EHA_HOLDING_H

#include "core/err.h"
#include "study/run.h"

typedef struct eha_holding_opts {
	double position;        /* m */
	double ramp;            /* s, > 0 (0.5) */
	double hold;            /* s, > 0 (1.5) */
	double window;          /* s, (0, hold] (0.5) */
	double dt;              /* s (1 ms) */
	double rtol, hmax;
} eha_holding_opts;

typedef struct eha_holding_result {
	double force;                        /* N */
	int nterms;
	double mean[EHA_MAX_POWER];          /* W, simulated, each term */
	double input, output, loss, stored;  /* W, simulated */
	double offset;                       /* m, mean x - position */
	double balance_relative;
	int has_equilibrium;                 /* 0: no rest state under F (why says) */
	char why[EHA_ERR_MSG];
	double eq_mean[EHA_MAX_POWER];       /* W at the equilibrium */
	double eq_input, eq_loss;
	double yang;                         /* W, the terms of Yang's eqs 36-37 at the equilibrium */
	unsigned yang_terms;                 /* bit k: term k is one of them */
} eha_holding_result;

void eha_holding_defaults(eha_holding_opts *o);
int eha_holding_check(const eha_holding_opts *o, eha_err *err);
void eha_holding_plan(const eha_holding_opts *o, double force, eha_signal *command, eha_signal *load,
                      eha_run_opts *run);
/* the means of a complete run made as planned */
int eha_holding_analyse(const eha_holding_opts *o, const eha_result *r, eha_holding_result *out, eha_err *err);
/*
** The equilibrium under force at o->position into out (has_equilibrium,
** eq_*, yang); s is changed (its command, load and modes): pass a copy.
*/
void eha_holding_equilibrium(eha_system *s, const eha_holding_opts *o, double force, eha_holding_result *out);
/* whether the ledger term called name is one of Yang's eqs 36-37 for the architecture */
int eha_holding_yang_term(const char *architecture, const char *name);

#endif
