/*
** system.h -- an actuator of one architecture as one ODE, seen from the
** study layer.
**
** An architecture (FPVS, VPFS, CVA, ...) is a class: the number of states and
** root functions, the output channels it writes at each sample, and the terms
** of its power ledger.  One function, eval(), computes the derivatives and,
** on request, the outputs and the power terms from the same intermediate
** values, so that what is plotted, what is integrated and what is accounted
** can never disagree.
**
** Power ledger: every term is a power in W with a kind.  For every run
**     E_input = E_output + E_loss + dE_stored
** where each E is the time integral of its terms and dE_stored uses the
** closed form of the stored energy where one exists (kinetic, springs,
** bristles) and the integral of its rate otherwise (fluid compression with a
** position-dependent volume has no exact energy function in the linear
** capacitance model).
*/
#ifndef EHA_SYSTEM_H
#define EHA_SYSTEM_H

#include <stddef.h>

#include "core/err.h"
#include "core/signal.h"
#include "model/controller.h"

#define EHA_MAX_STATES 32
#define EHA_MAX_OUTPUTS 48
#define EHA_MAX_POWER 32

typedef enum eha_pw_kind { EHA_PW_INPUT, EHA_PW_OUTPUT, EHA_PW_LOSS, EHA_PW_STORED } eha_pw_kind;

/*
** Where a term sits in the chain the power travels, input to output: an
** INPUT term enters there (electrical at the drive, a speed source's shaft
** power at the pump, a CVA's supply at the lines), a LOSS or STORED term
** leaves it there.  EHA_STAGE_OTHER is for a term of none of them.
*/
typedef enum eha_pw_stage {
	EHA_STAGE_DRIVE = 0, EHA_STAGE_MOTOR, EHA_STAGE_PUMP, EHA_STAGE_LINES, EHA_STAGE_CYLINDER,
	EHA_STAGE_OTHER, EHA_STAGE_OUTPUT, EHA_NSTAGES
} eha_pw_stage;

typedef struct eha_power_term {
	const char *name;
	eha_pw_kind kind;
	eha_pw_stage stage;
	const char *doc;
} eha_power_term;

typedef struct eha_channel {
	const char *name;
	const char *unit;
	const char *doc;
} eha_channel;

typedef struct eha_system eha_system;

/*
** What the modes operation does to the parts that switch modes, for a
** linear model about a state (0: it only describes them); flags:
**   EHA_HOLD           fix each part in the mode it is in (stick/slip of the
**                      rod and of a motor shaft, end stops; a part with a
**                      sign-function friction and no stuck mode keeps the
**                      sign it has, so its Coulomb part is a constant)
**   EHA_HOLD_SLIDING   and take a stuck rod or shaft as sliding instead (its
**                      Coulomb part a constant, which drops out of a linear
**                      model; its viscous part kept)
**   EHA_HOLD_DEADBAND  and take a position error within the controller's
**                      deadband as outside it (the error's full gain)
*/
enum { EHA_HOLD = 1, EHA_HOLD_SLIDING = 2, EHA_HOLD_DEADBAND = 4 };

typedef struct eha_system_class {
	const char *architecture;
	int nstates, nroots, noutputs, npower;
	const eha_channel *states;     /* each state's name, unit and meaning (a linearisation names its modes by them) */
	const eha_channel *outputs;
	const eha_power_term *power;
	int out_position;      /* index of the controlled position among the outputs */
	int stab_lim_det;      /* ask the solver for BDF stability limit detection (ode.h) */
	int out_command;       /* index of the command */
	/* each state's nominal size: its absolute tolerance is rtol times it
	   (at the default rtol = 1e-6: 10 Pa on a 10 MPa nominal pressure) */
	void (*tolerances)(const eha_system *s, double *nominal);
	/* initial state (and modes) at rest at the command's initial value */
	int (*initial)(eha_system *s, double *y, eha_err *err);
	/* ydot always; out[noutputs] and pw[npower] when not NULL.
	   0 ok, > 0 recoverable (unphysical trial state), < 0 fatal */
	int (*eval)(eha_system *s, double t, const double *y, double *ydot, double *out, double *pw);
	int (*roots)(eha_system *s, double t, const double *y, double *g);
	int (*event)(eha_system *s, double t, double *y, const int *dir);
	/* stored energies E[npower] for the STORED terms with a closed form, NAN otherwise */
	void (*stored_energy)(const eha_system *s, const double *y, double *E);
	/* the component in a slot ("motor", "pump", "cylinder", ...): its
	   parameters, which its kind's operations take, and *kind; NULL when the
	   architecture has no such slot (may itself be NULL: none is exposed) */
	const void *(*component)(const eha_system *s, const char *slot, const eha_component_desc **kind);
	/* bytes of the architecture's struct (a study that changes modes or
	   parameters works on a copy; no pointer into the struct is kept) */
	size_t size;
	/* the modes at y in words into buf[n] ("rod: stuck (...); end stops:
	   free; ..."), as snprintf returns; with hold (EHA_HOLD flags above),
	   first fix them for a linear model: that changes s, so call it on a copy */
	int (*modes)(eha_system *s, const double *y, int hold, char *buf, size_t n);
	/* the ideal open-loop command for a rod velocity v (m/s) against the
	   force f (N): what a loss-free drive needs -- the pump's displacement
	   times its speed equal to A v, no leakage made up; a servo valve's
	   opening at the load pressure f/A by its orifice law.  A velocity-step
	   test commands it, and the leakage the real drive has makes the rod
	   slower: that is what the test measures.  -1 with err when the drive
	   has no such command. */
	int (*velocity_command)(const eha_system *s, double v, double f, double *cmd, eha_err *err);
} eha_system_class;

/* a function of time supplied by the caller (a Lua function); sets *fail on error */
typedef double (*eha_time_fn)(void *user, double t, int *fail);
/* an external load force of time, position and velocity; sets *fail on error */
typedef double (*eha_force_fn)(void *user, double t, double x, double v, int *fail);
/* a discrete controller: from the outputs at a sample time, the controller
   output u (m, before the output gain); < 0 on error */
typedef int (*eha_sample_fn)(void *user, double t, const double *out, double *u);

/*
** Every architecture struct starts with this.  The study sets the command
** (a signal, or a function when command_fn is set), whether it is a position
** (closed loop) or the drive's own input (open loop), the external load and
** a discrete controller's hook; the architecture reads them in eval().
*/
struct eha_system {
	const eha_system_class *cls;
	eha_signal command;     /* the command signal */
	eha_time_fn command_fn; /* or a function of time (NULL: use the signal) */
	int open_loop;          /* 1: the command drives the motor or valve directly */
	eha_signal load;        /* external load force signal (N, opposing extension) */
	int has_load;
	eha_force_fn load_fn;   /* or a function of t, x, v */
	void *fn_user;          /* passed to command_fn, load_fn and sample_fn */
	eha_sample_fn sample_fn;/* a discrete controller, NULL for the built-in laws */
	double sample_period;   /* s */
	double u_hold;          /* the discrete controller's output, held between samples */
	int fn_failed;          /* a callback failed: the run stops (its message is the caller's) */
	char stop_reason[128];  /* why the model stopped the run at an event ("" otherwise; eha_run clears it) */
	char refused[128];      /* why the right-hand side last refused a trial state ("": it did not) */
	/* a start other than the rest at the command (act:run{ start = ... }); 0: none */
	int has_start_x;        /* the rod at rest at start_x (m) instead of at the command */
	int has_start_p;        /* no equilibrium: every pressure node at start_p (Pa), the drive's
	                           moving parts at rest and centred, the controller's integral at zero
	                           (architectures that support it: cva) */
	double start_x, start_p;
};

/* the command and the external load at t (0 N without a load); a failed
   callback sets s->fn_failed */
double eha_system_command(eha_system *s, double t);
double eha_system_load(eha_system *s, double t, double x, double v);

/*
** Layout of an architecture whose states, outputs and ledger terms depend on
** its components: the architecture computes a full, fixed list and the
** layout keeps the ones this instance has (a DC motor has a current, a
** speed-source motor has none), so that the solver, the result channels and
** the ledger see only what exists.
*/
typedef struct eha_layout {
	int nstates, noutputs, npower;                 /* kept */
	int state[EHA_MAX_STATES];                     /* kept index -> full index */
	eha_channel states[EHA_MAX_STATES];
	int out[EHA_MAX_OUTPUTS], pw[EHA_MAX_POWER];
	eha_channel outputs[EHA_MAX_OUTPUTS];
	eha_power_term power[EHA_MAX_POWER];
} eha_layout;

/* the full vector (nfull entries, absent ones 0) from the kept states, and back */
void eha_layout_expand(const eha_layout *l, int nfull, const double *y, double *full);
void eha_layout_compress(const eha_layout *l, const double *full, double *y);

/*
** The position controller's output u (m), before the output gain: the
** discrete controller's held value, or the P/PI/PID law of c on the error e
** (after its deadband) with its integral, the command's rate and the rod
** velocity v; then output_max (*limited set when it clips).  Shared by
** every architecture.
*/
double eha_system_control(eha_system *s, const eha_pid *c, double t, double e, double integral, double v,
                          double *u_raw, int *limited);

/*
** A discrete controller at a stop time t: when t is one of its samples, call
** it with the outputs at y (u_hold changes).  At t = 0 call it once at the
** start.  0, or -1 when it failed (fn_failed set).
*/
int eha_system_sample(eha_system *s, double t, const double *y, int at_start);

/*
** The rest state at the start of a run on the stroke [x_min, x_max]: the
** position (start_x when given; else the command before it starts, a
** command function asked at t = 0; open loop: mid-stroke unless 0 is on the
** stroke) and the external load there.  0, or -1 with a message naming the architecture.
*/
int eha_system_rest(eha_system *s, double x_min, double x_max, double *x0, double *f_ext, eha_err *err);

/* the kept output called name, -1 if absent */
int eha_layout_output(const eha_layout *l, const char *name);

/* keep the full entries whose flag is set; fill cls's counts and arrays */
void eha_layout_build(eha_layout *l, eha_system_class *cls,
                      int nfs, const eha_channel *states, const int *keep_state,
                      int nfo, const eha_channel *outs, const int *keep_out,
                      int nfp, const eha_power_term *pws, const int *keep_pw);

const char *eha_pw_kind_name(eha_pw_kind k);
/* "drive", "motor", "pump", "lines and valves", "cylinder", "other", "output" */
const char *eha_pw_stage_name(eha_pw_stage s);

#endif
