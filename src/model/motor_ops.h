/*
** motor_ops.h -- what every motor kind does for the system that drives it:
** one operations table per kind, defined next to the kind's model (motor.c:
** lag2; motor_dc.c, motor_induction.c, motor_pmsm.c), so that a system calls
** the operations and never asks which kind it has.
**
** A motor owns up to four states, which the system keeps contiguous in this
** order (ms[] below): the speed lag's rate, the winding (or q-axis) current,
** the PWM output voltage and the speed controller's integral.  The shaft
** speed w is the system's (motor and pump share the shaft).  Sign
** conventions: the motor torque drives the shaft in the direction of w; the
** load torque is what the pump takes.
*/
#ifndef EHA_MOTOR_OPS_H
#define EHA_MOTOR_OPS_H

#include <stddef.h>

#include "core/err.h"

/* the motor's states, in the order the system keeps them */
enum { EHA_MS_RATE, EHA_MS_CURRENT, EHA_MS_VOLTAGE, EHA_MS_INTEGRAL, EHA_MS_COUNT };
#define EHA_MS_BIT(s) (1u << (s))

/* the motor's power terms; the system names them in its ledger */
enum {
	EHA_MT_ELECTRICAL,   /* input: electrical power drawn by the drive */
	EHA_MT_SHAFT,        /* input: shaft power of a speed source */
	EHA_MT_STAGE,        /* loss: PWM power stage */
	EHA_MT_SWITCH,       /* loss: driver switching */
	EHA_MT_COND,         /* loss: driver conduction */
	EHA_MT_COPPER,       /* loss: winding */
	EHA_MT_IRON,         /* loss: iron */
	EHA_MT_SLIP,         /* loss: induction rotor (slip) */
	EHA_MT_STATOR,       /* loss: induction stator, iron and stray */
	EHA_MT_FRICTION,     /* loss: motor viscous and Coulomb friction */
	EHA_MT_INDUCTANCE,   /* stored: magnetic energy of the winding */
	EHA_MT_COUNT
};
#define EHA_MT_BIT(t) (1u << (t))

/* what the drive commands */
typedef enum {
	EHA_MOTOR_SPEED,     /* a speed (rad/s): a speed-controlled motor */
	EHA_MOTOR_VOLTAGE,   /* a terminal voltage (V) */
	EHA_MOTOR_FIXED      /* nothing: it runs at its own speed on its torque curve */
} eha_motor_input;

/* the motor's inputs at one instant */
typedef struct eha_motor_in {
	double w;            /* shaft speed, rad/s */
	double cmd;          /* the drive command after command_limit (speed or voltage) */
	double t_load;       /* torque the pump takes from the shaft, N m */
	double j_load;       /* the pump's rotor inertia on the shaft, kg m^2 */
	double dir;          /* direction of the friction torques: sign of w, or the shaft's mode */
	int stuck;           /* the shaft is held by its break-away torque: w is exactly 0 */
} eha_motor_in;

typedef struct eha_motor_out {
	double t_motor;      /* electromagnetic torque, N m */
	double wdot;         /* shaft acceleration, rad/s^2 */
	int limited;         /* a limit inside the motor lowered the command (anti-windup) */
	double pw[EHA_MT_COUNT];   /* its power terms, W (those it has) */
} eha_motor_out;

/* the torque the shaft's load takes at speed w (for steady_speed) */
typedef double (*eha_shaft_load_fn)(void *ctx, double w);

typedef struct eha_motor_ops {
	eha_motor_input input;
	int speed_source;    /* the shaft turns as commanded whatever the torque: its power input is the shaft's */
	unsigned states;     /* EHA_MS_BIT of the states it has */
	unsigned terms;      /* EHA_MT_BIT of the power terms it has */
	double (*inertia)(const void *m);                 /* rotor inertia, kg m^2 (0 for a speed source) */
	double (*breakaway)(const void *m);               /* static friction torque, N m */
	double (*command_for_speed)(const void *m, double w);     /* the command that asks for speed w */
	double (*command_limit)(const void *m, double cmd);       /* the command after the drive's limit */
	double (*base_speed)(const void *m);              /* FIXED: the speed it runs at unloaded, rad/s */
	/* ms, dms: its states and their derivatives (the system's, EHA_MS_COUNT of them) */
	void (*eval)(const void *m, const double *ms, const eha_motor_in *in, double *dms, eha_motor_out *out);
	/*
	** The states that carry the load torque t_load at constant speed w,
	** into ms; *cmd the drive command that holds them and *w_req the
	** speed that command stands for.  -1 with err (the reason alone, e.g.
	** "the motor must carry 12 N m, above its 10 N m (k_m i_max)") when the
	** motor cannot.
	*/
	int (*hold)(const void *m, double w, double t_load, double *ms, double *cmd, double *w_req, eha_err *err);
	/* a stuck shaft (breakaway): the states that balance the torque t_hold; NULL when the kind has no such mode */
	void (*stuck_state)(const void *m, double t_hold, double *ms);
	/* the torque the motor applies to a shaft at rest */
	double (*rest_torque)(const void *m, const double *ms);
	/* stored energy of its states (magnetic), J; NULL when none */
	double (*stored)(const void *m, const double *ms);
	/* the steady speed under the command cmd with the shaft load T(w); *w a first guess in, the speed out */
	int (*steady_speed)(const void *m, double cmd, eha_shaft_load_fn load, void *ctx, double *w, eha_err *err);

	/* the envelope in the torque-speed plane (Operating points):
	   torque_range  the torque range at speed w: 0, or 1 beyond the reachable speed
	                 (a speed source: -inf..inf, NAN beyond its limit)
	   peak_torque   at standstill, NAN when unlimited
	   speed_max     the largest speed, rad/s
	   describe      one line: "motor.dc: peak 13.2 N m (k_m i_max), ..." */
	int (*torque_range)(const void *m, double w, double *lo, double *hi);
	double (*peak_torque)(const void *m);
	double (*speed_max)(const void *m);
	const char *(*describe)(const void *m, char *buf, size_t n);
} eha_motor_ops;

extern const eha_motor_ops eha_motor_lag2_ops, eha_motor_dc_ops, eha_motor_induction_ops, eha_motor_pmsm_ops;

#endif
