/*
** envelope.h -- the motor's envelope in the torque-speed plane of a built
** actuator, and the operating points mapped onto it: what the Operating
** points screen draws (study layer: no curses, no Lua).
**
** The envelope is the motor's own: its kind's operations (motor_ops.h:
** torque_range, peak_torque, speed_max, describe) on the parameters the
** actuator holds, found through the architecture's `component` operation
** (system.h).  So the curves are the limits the simulation applies (a
** trajectory that touches one is the model saturating, not a guess), and
** nothing here asks which kind the motor is.  What the operations say of a
** kind tells how it reads (eha_envelope_shape):
**   a speed source           any torque the pump demands, within +-speed_max
**   a motor on its own curve (input EHA_MOTOR_FIXED: it runs where its
**                            stationary curve meets the load) one torque at
**                            each speed, lo = hi, and its peak (M_k)
**   any other motor          a torque range lo..hi at each speed: the peak
**                            limit curves
** None of the models has a thermal (continuous) rating: Frischemeier's
** Fig. 6 continuous curve needs data the models do not carry, so
** `continuous` is 0 and the screen says "continuous: not rated" instead of
** inventing one.
**
** The operating points OP0..OP2 (force F, velocity v at the rod) map to the
** motor shaft through the ideal pump and cylinder: T = D F / A, w = A v / D,
** with the pump's displacement D (a servopump's largest) and the cylinder's
** extending area A.
**
** Lifetime: the envelope points into the actuator it was built from (the
** motor's parameters, and through them what they point at, e.g. an
** induction motor's user curve in the actuator's arrays); it is valid while
** that actuator is.  Copying the parameters would not free it of the
** actuator: a copy of a kind's struct, made without knowing the kind,
** copies the curve's pointers, not its points.  So the caller keeps the
** actuator alive while it uses the envelope, and builds the envelope again
** after the actuator may have been replaced (it costs a few lookups).
*/
#ifndef EHA_STUDY_ENVELOPE_H
#define EHA_STUDY_ENVELOPE_H

#include <stddef.h>

#include "core/err.h"

struct eha_system;
struct eha_motor_ops;

typedef enum eha_envelope_shape {
	EHA_ENV_NONE = 0,      /* no motor (a cva), or a kind without an envelope */
	EHA_ENV_LIMITS,        /* a torque range at each speed: the peak limit curves */
	EHA_ENV_CURVE,         /* one torque at each speed: the motor's stationary curve */
	EHA_ENV_SPEED          /* a speed source: only its speed limit */
} eha_envelope_shape;

typedef struct eha_envelope {
	eha_envelope_shape shape;
	const char *kind;                  /* the motor's kind, "motor.dc" ("" when none): the registry's string */
	const struct eha_motor_ops *ops;   /* its operations, NULL when there is no envelope */
	const void *motor;                 /* its parameters, in the actuator (see Lifetime above) */
	int continuous;                    /* 1 when a continuous rating exists (never, yet) */
	/* the pump and the cylinder, for the OP mapping; NAN when unknown */
	double displacement;               /* m^3/rad (a servopump's maximum) */
	double area;                       /* m^2, the extending side */
} eha_envelope;

/*
** The envelope of the actuator sys: its motor, pump and cylinder by
** sys->cls->component.  0; -1 with err when it has no motor ("no motor in
** this architecture": no component operation, or no motor slot) or the
** motor's kind has no envelope operations -- shape EHA_ENV_NONE, and the
** displacement and the area still read when the actuator has them.
*/
int eha_envelope_from_system(eha_envelope *e, const struct eha_system *sys, eha_err *err);

/*
** The torque range the motor can deliver at shaft speed w (rad/s), N m:
**   LIMITS  *lo, *hi of the peak envelope; 0, or 1 beyond the no-load speed
**           (lo = hi = the nearest reachable torque)
**   CURVE   lo = hi = the stationary curve M(w); 0
**   SPEED   -inf, +inf inside +-speed_max, 0; NAN and 1 outside
**   NONE    NAN, -1
*/
int eha_envelope_torque_range(const eha_envelope *e, double w, double *lo, double *hi);
/* the peak torque at standstill (k_m i_max, 1.5 p psi_f i_lim, M_k), NAN when unlimited or none */
double eha_envelope_peak_torque(const eha_envelope *e);
/* the largest speed (no-load speed at full voltage, w_syn, speed_max), rad/s; NAN when none */
double eha_envelope_speed_max(const eha_envelope *e);
/* one line describing the curves ("motor.dc: peak 13.2 N m (k_m i_max), ..."), "no motor" when none; returns buf */
const char *eha_envelope_describe(const eha_envelope *e, char *buf, size_t n);

/* an operating point (F N, v m/s) at the motor shaft: T = D F / A, w = A v / D;
   0, or -1 (NAN) when the displacement or the area is unknown */
int eha_envelope_op_motor(const eha_envelope *e, double force, double velocity, double *torque, double *speed);

#endif
