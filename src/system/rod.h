/*
** rod.h -- the mechanical side every actuator shares: cylinder piston and
** rod with the moved mass, friction (LuGre, or dry friction with stiction),
** the parallel damping cylinder, the load and the end stops.
**
**   m dv/dt = A_A p_A - A_B p_B - F_friction - F_load - F_stop - F_damper
**
** Modes switched by the architecture's root functions: end stop contact
** (as in the foundation) and, for dry friction with a break-away force,
** stick and slip.  While stuck the velocity is held at exactly zero and two
** roots watch the driving force against +-F_s; while sliding one root
** watches the velocity, and at its zero the driving force decides whether
** the rod sticks or reverses (Frischemeier 5.1: "movement is only possible
** if the effective force exceeds the friction").
*/
#ifndef EHA_ROD_H
#define EHA_ROD_H

#include "model/cylinder.h"
#include "model/friction.h"
#include "model/friction_ops.h"
#include "model/load.h"
#include "model/rig.h"

typedef struct eha_rod {
	eha_cylinder cyl;
	const eha_component_desc *friction_kind;   /* the law's record (model/registry.h), NULL: no friction */
	union {                        /* the law's parameters: one struct at a time */
		eha_lugre lugre;
		eha_dry_friction dry;
	};
	/* the law's operations (friction_ops.h), from its kind by eha_rod_setup;
	   they take the union's struct (no pointer into the rod is kept, so a
	   copied actuator stays valid) */
	const eha_friction_ops *friction_ops;
	eha_damper damper;
	int has_damper;
	eha_load load;
	eha_rig rig;       /* a loading rig applies the load (rig.h) */
	int has_rig;
	int stop;          /* end stop: -1 at x_min, +1 at x_max, 0 free */
	int mode;          /* dry friction: 0 stuck, +1/-1 sliding direction */
	int hybrid;        /* stick/slip modes exist (dry friction with F_s > 0) */
} eha_rod;

/* the forces and rates of one evaluation */
typedef struct eha_rod_forces {
	double f_load;     /* spring, damper, constant and external force */
	double f_stop, f_damp, f_fric;
	double f_drive;    /* pressure force minus load, stop and damper: what friction resists */
	double zd;         /* LuGre dz/dt */
	double xdot, acc;  /* dx/dt, dv/dt */
} eha_rod_forces;

/* the ledger terms of the rod (W; stored ones as rates) */
typedef struct eha_rod_power {
	double load, friction, damper, end_stop;          /* output, losses */
	double kinetic, bristle, end_stop_spring;         /* stored */
} eha_rod_power;

/*
** What every architecture reports of its rod, described once: the output
** channels and ledger rows below, which each system puts in its tables, and
** the two functions that fill them (the block of force channels in this
** order, the rod's ledger rows at the system's indexes).
*/
#define EHA_ROD_CH_XREF { "x_ref", "m", "position command (closed loop)" }
#define EHA_ROD_CH_X { "x", "m", "rod position (0 at mid-stroke)" }
#define EHA_ROD_CH_V { "v", "m/s", "rod velocity" }
#define EHA_ROD_CH_DP { "dp", "Pa", "load pressure p_A - p_B" }
#define EHA_ROD_CH_Z { "z", "m", "LuGre bristle deflection" }
#define EHA_ROD_CH_XI { "error_integral", "m s", "integral of the position error" }
/* a loading rig's states (rig.h order) and channels, consecutive in every
   system's lists; the rig's force itself is F_external */
#define EHA_ROD_RIG_STATES \
	{ "p_rig1", "Pa", "loading rig: chamber 1 pressure (pushes against extension)" }, \
	{ "p_rig2", "Pa", "loading rig: chamber 2 pressure" }, \
	{ "x_rig_valve", "1", "loading rig: valve spool, fraction of its full opening" }, \
	{ "rig_error_integral", "N s", "loading rig: integral of the force error" }
#define EHA_ROD_RIG_CHANNELS \
	{ "F_rig_ref", "N", "loading rig: force command (the test's load)" }, \
	{ "F_rig_error", "N", "loading rig: force command less the force it applies" }, \
	{ "u_rig", "V", "loading rig: valve command before its limit" }
enum { EHA_ROD_RIG_NCHANNELS = 3 };
/* the rig's channels (EHA_ROD_RIG_CHANNELS order) into out[0..2] */
void eha_rod_rig_outputs(const eha_rig_out *o, double *out);
/* the force channels, consecutive in every system's outputs */
#define EHA_ROD_CH_FORCES \
	{ "F_friction", "N", "cylinder friction force" }, \
	{ "F_load", "N", "load force (spring, damper, constant, external)" }, \
	{ "F_external", "N", "external load force (signal or function)" }, \
	{ "F_damper", "N", "force of the parallel damping cylinder" }, \
	{ "F_stop", "N", "end stop force" }
enum { EHA_ROD_NFORCES = 5 };

#define EHA_ROD_TERM_LOAD(doc) { "load", EHA_PW_OUTPUT, EHA_STAGE_OUTPUT, doc }
#define EHA_ROD_TERM_FRICTION { "friction", EHA_PW_LOSS, EHA_STAGE_CYLINDER, "cylinder friction dissipation" }
#define EHA_ROD_TERM_DAMPER { "damper", EHA_PW_LOSS, EHA_STAGE_CYLINDER, "parallel damping cylinder k_by |v|^3" }
#define EHA_ROD_TERM_END_STOP { "end_stop", EHA_PW_LOSS, EHA_STAGE_CYLINDER, "end stop damping" }
#define EHA_ROD_TERM_KINETIC { "kinetic", EHA_PW_STORED, EHA_STAGE_CYLINDER, "kinetic energy of the moved mass" }
#define EHA_ROD_TERM_BRISTLE { "bristle", EHA_PW_STORED, EHA_STAGE_CYLINDER, "LuGre bristle spring energy" }
#define EHA_ROD_TERM_END_STOP_SPRING \
	{ "end_stop_spring", EHA_PW_STORED, EHA_STAGE_CYLINDER, "end stop contact spring energy" }

/* the system's indexes of the rod's ledger rows */
typedef struct eha_rod_rows { int load, friction, damper, end_stop, kinetic, bristle, end_stop_spring; } eha_rod_rows;

/* the force channels (EHA_ROD_CH_FORCES order) into out[0..EHA_ROD_NFORCES-1] */
void eha_rod_force_outputs(const eha_rod_forces *f, double f_ext, double *out);
/* the rod's ledger rows of p into the system's full power vector */
void eha_rod_power_rows(const eha_rod_power *p, const eha_rod_rows *rows, double *full);

/* after the parameters are set: the friction law's operations, and which modes exist */
void eha_rod_setup(eha_rod *r);
/* the friction law's struct, which its operations take (every member of the union sits at its address) */
static inline const void *eha_rod_friction_law(const eha_rod *r)
{
	return &r->lugre;
}
/* number of root functions: 2 end stops, 2 more with stick/slip */
int eha_rod_nroots(const eha_rod *r);
/* modes at rest at t = 0 */
void eha_rod_reset(eha_rod *r);

/* forces at (x, v, z) with side pressures pa, pb and the external force */
void eha_rod_eval(const eha_rod *r, double x, double v, double z, double pa, double pb, double f_ext,
                  eha_rod_forces *f);
void eha_rod_power_terms(const eha_rod *r, double v, double z, const eha_rod_forces *f, eha_rod_power *p);

/*
** The loading rig (rig.h), when the rod has one: the test's load at
** (t, x, v) is its force command, and the force on the rod is the rig's at
** its states rs.  eha_rod_external gives the external force either way (rs
** unused without a rig); eha_rod_rig_rates the rig's state rates.
*/
struct eha_system;
double eha_rod_external(const eha_rod *r, struct eha_system *s, double t, double x, double v, const double *rs);
void eha_rod_rig_rates(const eha_rod *r, struct eha_system *s, double beta, double t, double x, double v,
                       const double *rs, double *drs, eha_rig_out *out);

/* the driving force with the rod at rest (velocity-dependent forces zero) */
double eha_rod_drive_at_rest(const eha_rod *r, double x, double pa, double pb, double f_ext);
/* g[0..nroots-1]; f_rest from eha_rod_drive_at_rest */
void eha_rod_roots(const eha_rod *r, double x, double v, double f_rest, double *g);
/* switch modes for the roots found (dir[0..nroots-1], NULL at a stop time);
   may zero *v.  At every event a stuck rod whose driving force has reached
   the break-away force is released, whichever root stopped the solver. */
void eha_rod_event(eha_rod *r, const int *dir, double f_rest, double *v);

/*
** Stick/slip of one body (the rod, a motor shaft) against a break-away
** force (or torque) fb, shared so that both keep the same rules:
**   stuck:   g[0] = drive - fb, g[1] = drive + fb (both strictly nonzero
**            at a restart, so CVODE watches them: a root that starts at
**            exactly zero would be switched off and the body never let go);
**   sliding: g[0] = mode v (zero at the release, positive while moving in
**            the mode's direction), g[1] = 1.
** eha_stick_next: the mode after an event with the body at rest and the
** driving force drive.  A stuck body releases once |drive| reaches
** (1 - EHA_STICK_EPS) fb (the root sits at fb within the solver's
** tolerance); a body that comes to rest sticks only when |drive| is at
** least EHA_STICK_EPS fb below that, so that its roots start away from
** zero, and otherwise goes on (or reverses) in the direction of drive.
*/
#define EHA_STICK_EPS 1e-6
void eha_stick_roots(int mode, double drive, double v, double fb, double *g);
int eha_stick_next(int mode, double drive, double fb);

/* stored energies with a closed form */
void eha_rod_stored(const eha_rod *r, double x, double v, double z, double *kinetic, double *bristle, double *stop_spring);

/* side pressures that carry the load at rest at x0 (mean p_mean on a symmetric cylinder) */
void eha_rod_rest_pressures(const eha_rod *r, double x0, double f_ext, double p_mean, double *pa, double *pb);

#endif
