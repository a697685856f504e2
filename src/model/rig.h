/*
** rig.h -- a force-controlled loading rig: a double-rod loading cylinder on
** the actuator's rod, fed by its own servo valve from its own supply, its
** force closed by a PID with velocity feedforward (Yang 2024 section 3,
** Fig 8, the "loading platform" of Tables 5 and 12).
**
** With a rig the test's load is the rig's force command F_ref(t); the force
** on the rod is what the rig makes of it:
**
**   F_rig  = A (p_1 - p_2)                     opposes extension, like a load
**   e      = F_ref - F_rig
**   u      = kp e + ki integral(e) + kd de/dt - kf v     (V, the valve's command;
**            the feedforward lets the chambers follow the rod: extending,
**            chamber 1 shrinks and must give its oil, x_v < 0)
**   dx_v   = (clamp(u / u_max, -1, 1) - x_v) / tau       (spool, fraction of full opening)
**   q_1    = K x_v sqrt(p_s - p_1),  q_2 = -K x_v sqrt(p_2 - p_t)    x_v >= 0
**   q_1    = K x_v sqrt(p_1 - p_t),  q_2 = -K x_v sqrt(p_s - p_2)    x_v <  0
**            (square roots keep the sign of their argument: a reversed
**            drop reverses the flow)
**   dp_1   = beta / V_1 (q_1 + A v),   V_1 = V_0 - A x
**   dp_2   = beta / V_2 (q_2 - A v),   V_2 = V_0 + A x
**
** K = q_rated / sqrt(dp_rated) per metering edge at full opening (a servo
** valve rated at q_rated for dp_rated across the valve passes it through two
** edges in series: dp_rated / 2 each, so K = q_rated / sqrt(dp_rated / 2)).
** de/dt = dF_ref/dt - A (dp_1 - dp_2): the derivative acts on the measured
** force's rate, which the state gives, not on a difference quotient.
** The rig is a test fixture: its states are integrated with the actuator's,
** its force is the load the actuator's ledger sees (the load term F v), and
** its own power (its supply, its valve) is outside the actuator's ledger.
**
** Yang's Table 5 gains have no units.  Read with the valve's command in V
** (10 V full opening), the force in kN and the velocity in mm/s they are
** consistent with Table 12's rig: kf = 0.063 V per mm/s opens the 45 L/min
** valve for 0.063 x 23.6 / 10 x 45 = 6.7 L/min at test (a)'s 23.6 mm/s peak,
** exactly the A v = 4.74e-3 m^2 x 23.6 mm/s = 6.7 L/min the loading
** cylinder's chambers need to follow the rod.  The parameters are SI:
** "10 V/kN" is 0.01 V/N.
*/
#ifndef EHA_RIG_H
#define EHA_RIG_H

#include "model/param.h"

typedef struct eha_rig {
	double area;            /* A, each side, m^2 */
	double volume;          /* V_0, each chamber at x = 0 with its line, m^3 */
	double p_supply;        /* p_s, Pa gauge */
	double p_tank;          /* p_t, Pa gauge */
	double rated_flow;      /* q_rated, m^3/s */
	double rated_dp;        /* dp_rated across the valve, Pa */
	double time_constant;   /* tau, s */
	double command_max;     /* u_max, V */
	double kp, ki, kd, kf;  /* V/N, V/(N s), V s/N, V s/m */
} eha_rig;

extern const eha_component_desc eha_rig_desc;

/* the rig's states, in this order */
enum { EHA_RIG_P1, EHA_RIG_P2, EHA_RIG_XV, EHA_RIG_INT, EHA_RIG_NSTATES };

typedef struct eha_rig_out {
	double force;           /* F_rig, N */
	double error;           /* e, N */
	double command;         /* u before the clamp, V */
	double q1, q2;          /* m^3/s into the chambers from the valve */
} eha_rig_out;

/* rates of the rig's states rs[] at rod position x and velocity v under the force command f_ref and its rate */
void eha_rig_eval(const eha_rig *g, double beta, const double *rs, double x, double v, double f_ref, double f_ref_rate,
                  double *drs, eha_rig_out *out);
/* the rig at rest holding f_ref: the chambers about the middle of supply and tank, the spool closed */
void eha_rig_rest(const eha_rig *g, double f_ref, double *rs);
/* each state's nominal size (tolerances) */
void eha_rig_nominal(const eha_rig *g, double *nominal);
/* the rig's force at rs */
double eha_rig_force(const eha_rig *g, const double *rs);

#endif
