/*
** limits.h -- the motor's limit curves in the torque-speed plane, for the
** Operating points screen (no curses).
**
** What each motor model can deliver, from its own parameters (the curves
** are the models' limits, so a trajectory that touches one is the model
** saturating, not a guess):
**   motor.dc         peak torque +-k_m i_max (when i_max is given), and the
**                    voltage limit lines T = k_m (+-u_max - k_m w) / R (the
**                    stationary winding equation at full voltage)
**   motor.pmsm       1.5 p psi_f times the q-current range of the drive at
**                    speed w: +-i_max (10 N m / K_t when not given) within the
**                    steady-state voltage limit |v| <= u_dc/sqrt(3)
**                    (eha_pmsm_iq_range of the model, with the voltage limit
**                    on even when the drive's `voltage_limit` is 0: the
**                    machine cannot pass it either way)
**   motor.induction  no envelope: the motor runs on its stationary curve,
**                    Kloss's M(s) = 2 M_k / (s/s_k + s_k/s) (or the
**                    script's normalised curve), with the break-down torque M_k
**   motor.lag2       a speed source: only the speed limit +-speed_max
** None of these models has a thermal (continuous) rating: Frischemeier's
** Fig. 6 continuous curve needs data the models do not carry, so
** `continuous` is 0 and the screen says "continuous: not rated" instead of
** inventing one.
**
** The operating points OP0..OP2 (force F, velocity v at the rod) map to the
** motor shaft through the ideal pump and cylinder: T = D F / A, w = A v / D.
*/
#ifndef EHA_TUI_LIMITS_H
#define EHA_TUI_LIMITS_H

#include "core/err.h"
#include "lua/lx.h"
#include "model/motor.h"
#include "model/motor_dc.h"
#include "model/motor_induction.h"
#include "model/motor_pmsm.h"

typedef enum eha_lim_kind {
	EHA_LIM_NONE = 0,      /* no motor (cva) or an unknown kind */
	EHA_LIM_DC,
	EHA_LIM_PMSM,
	EHA_LIM_INDUCTION,
	EHA_LIM_LAG2
} eha_lim_kind;

#define EHA_LIM_CURVE_MAX 256

typedef struct eha_motor_limits {
	eha_lim_kind kind;
	char motor_kind[32];   /* "motor.dc", ... ("" when none) */
	int continuous;        /* 1 when a continuous rating exists (never, yet) */
	eha_motor_dc dc;
	eha_motor_pmsm pmsm;
	eha_motor_induction im;
	eha_motor_lag2 lag2;
	double curve_x[EHA_LIM_CURVE_MAX], curve_y[EHA_LIM_CURVE_MAX]; /* the induction curve's storage */
	/* the pump and the cylinder, for the OP mapping; NAN when unknown */
	double displacement;   /* m^3/rad (a servopump's maximum) */
	double area;           /* m^2, the extending side */
} eha_motor_limits;

/* set up from a model struct (copied; checked with the model's desc so the
   derived fields are set); 0 or -1 with err.  displacement and area start NAN. */
int eha_limits_dc(eha_motor_limits *m, const eha_motor_dc *dc, eha_err *err);
int eha_limits_pmsm(eha_motor_limits *m, const eha_motor_pmsm *pm, eha_err *err);
int eha_limits_induction(eha_motor_limits *m, const eha_motor_induction *im, eha_err *err);
int eha_limits_lag2(eha_motor_limits *m, const eha_motor_lag2 *lag, eha_err *err);

/*
** From an actuator's normalised spec (act:spec()) at idx: spec.motor's kind
** and parameters, spec.pump.displacement, spec.cylinder.area.  Does not raise
** and leaves the stack as it was.  0; -1 with err when the spec has no motor
** (m->kind = EHA_LIM_NONE, the pump and area still read) or its parameters
** fail the model's check.
*/
int eha_limits_from_spec(lua_State *L, int idx, eha_motor_limits *m, eha_err *err);

/* Kloss: M = 2 M_k s s_k / (s^2 + s_k^2), the form finite at s = 0 */
double eha_limits_kloss(double m_k, double s_k, double s);
/* the DC voltage limit line at speed w: k_m (u - k_m w) / R for terminal voltage u */
double eha_limits_dc_voltage_torque(const eha_motor_dc *dc, double u, double w);

/*
** The torque range the motor can deliver at shaft speed w (rad/s), N m:
**   dc, pmsm   *lo, *hi of the peak envelope; returns 0, or 1 when w is
**              beyond the no-load speed (lo = hi = the nearest reachable torque)
**   induction  lo = hi = the stationary curve M(w); returns 0
**   lag2       -inf, +inf inside +-speed_max, returns 0; 1 outside
**   none       NAN, returns -1
*/
int eha_limits_torque_range(const eha_motor_limits *m, double w, double *lo, double *hi);
/* the peak torque at standstill (k_m i_max, 1.5 p psi_f i_lim, M_k), NAN when unlimited */
double eha_limits_peak_torque(const eha_motor_limits *m);
/* the largest speed (no-load speed at full voltage, w_syn, speed_max), rad/s; NAN when unknown */
double eha_limits_speed_max(const eha_motor_limits *m);
/* one line describing the curves ("motor.dc: peak 13.2 N m (k_m i_max), 270 V"); returns buf */
const char *eha_limits_describe(const eha_motor_limits *m, char *buf, size_t n);

/* an operating point (F N, v m/s) at the motor shaft: T = D F / A, w = A v / D;
   0, or -1 (NAN) when the displacement or the area is unknown */
int eha_limits_op_motor(const eha_motor_limits *m, double force, double velocity, double *torque, double *speed);

#endif
