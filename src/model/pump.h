/*
** pump.h -- hydraulic pumps.
**
** map: a fixed-displacement pump described by the maps of its datasheet, as
** in the EHA study (section 3, eqs 1-4): delivered flow Q(w, dp) and shaft
** torque T(w, dp), given over the first quadrant (w >= 0, dp >= 0), and the
** inverse speed map w(Q, dp) that the controller uses to ask for a flow
** (derived from the flow map when it is not given).  The internal leakage
** coefficient is recovered from the flow map at every evaluation, eq. (3):
**     k_in(w, dp) = (D w - Q(w, dp)) / dp,   q_leak = k_in * dp,
** so laminar leakage flows from the high- to the low-pressure port whatever
** the direction of rotation.  The torque map is split into the ideal part
** D*dp and a friction part that always opposes rotation, which extends the
** maps to all four quadrants.  A separate drain (eq. 4) leaks from each port
** to the case, which is at reservoir pressure.
*/
#ifndef EHA_PUMP_H
#define EHA_PUMP_H

#include <math.h>

#include "core/table.h"
#include "model/param.h"

typedef struct eha_pump_map {
	double displacement;  /* D, m^3/rad (9.94 cm^3/rev = 1.582e-6 m^3/rad) */
	double drain;         /* case drain coefficient, m^3/(s Pa), each port to the case */
	eha_table2 flow;      /* delivered flow, m^3/s, over (speed rad/s, dp Pa) */
	eha_table2 torque;    /* shaft torque, N m, over (speed rad/s, dp Pa) */
	eha_table2 speed;     /* speed rad/s needed for a flow, over (flow m^3/s, dp Pa) */
	double dp_floor;      /* first positive dp breakpoint: k_in is not evaluated below it */
} eha_pump_map;

extern const eha_component_desc eha_pump_map_desc;

/* axes, quadrant, monotone flow, no flow above D*w, no torque below D*dp */
int eha_pump_map_check_tables(eha_pump_map *p, eha_err *err);
/* size of the derived speed map: flow axis length (the dp axis is the flow map's) */
int eha_pump_map_speed_rows(const eha_pump_map *p);
/* fill a derived speed map: q_axis[rows], z[rows * ny]; sets p->speed */
void eha_pump_map_derive_speed(eha_pump_map *p, double *q_axis, double *z);

/* internal leakage coefficient k_in at |w|, |dp| (eq. 3), m^3/(s Pa) */
double eha_pump_map_leak_coeff(const eha_pump_map *p, double aw, double adp);
/* ideal flow D*w minus internal leakage; *q_leak = k_in * dp (from A to B) */
double eha_pump_map_flow(const eha_pump_map *p, double w, double dp, double *q_leak);
/* shaft torque; *t_loss = friction part (>= 0, opposing rotation) */
double eha_pump_map_torque(const eha_pump_map *p, double w, double dp, double *t_loss);
/* speed for a wanted net flow q at dp = pA - pB, extended to four quadrants */
double eha_pump_map_speed_for(const eha_pump_map *p, double q, double dp);


/*
** linear: a fixed-displacement pump with the linearised leakage of
** Frischemeier eqs (9)-(11):
**     Q      = D w - q_leak                                   (9)
**     q_leak = K_Lin |D w| s(dp) + K_Lp dp                     (10)
**     T      = D dp + d_P w + M_P,fric sign(w)                 (11, plus the
**              friction that Frischemeier awards to the motor shaft)
** K_Lin is the speed-related leakage as a fraction of the displaced flow and
** K_Lp the pressure-related (laminar) leakage.  Eq. (10) is written for a
** pump delivering against pressure; s(dp) = dp / sqrt(dp^2 + dp_smooth^2)
** turns the speed-related part so that it always flows from the high- to the
** low-pressure port (q_leak dp >= 0: leakage never generates power when the
** load drives the pump), and is 1 for |dp| >> dp_smooth, as in eq. (10).
**
** servo: the same pump with a variable displacement (the EHA-SP servopump,
** Frischemeier 5.2): D = eps D_max with eps in [-1, 1] following a PT2 from
** its command, with its rate limited to 1/stroke_time (full displacement from
** zero in stroke_time) and its value to +-1.
*/
typedef struct eha_pump_linear {
	double displacement;   /* D, or D_max of a servopump, m^3/rad */
	double leak_speed;     /* K_Lin, 1 (fraction of D w) */
	double leak_pressure;  /* K_Lp, m^3/(s Pa) */
	double drain;          /* case drain each port to the case, m^3/(s Pa) */
	double inertia;        /* J_P, kg m^2, added to the motor's */
	double viscous;        /* d_P, N m s/rad */
	double friction;       /* M_P,fric, N m, Coulomb, opposing rotation */
	double dp_smooth;      /* Pa, see s(dp) above */
	double wn, zeta;       /* servo: displacement PT2, rad/s and 1 */
	double stroke_time;    /* servo: rate limit, s from 0 to D_max */
} eha_pump_linear;

extern const eha_component_desc eha_pump_linear_desc, eha_pump_servo_desc;

/* delivered flow B to A of displacement D at speed w and dp = pA - pB; *q_leak from A to B */
static inline double eha_pump_linear_flow(const eha_pump_linear *p, double D, double w, double dp, double *q_leak)
{
	double s = dp / sqrt(dp * dp + p->dp_smooth * p->dp_smooth);
	double ql = p->leak_speed * fabs(D * w) * s + p->leak_pressure * dp;
	*q_leak = ql;
	return D * w - ql;
}

/* ideal torque D dp; *t_fric = d_P w + M_P,fric dir (dir: sign of w, or of the
   tendency to move when w = 0) */
static inline double eha_pump_linear_torque(const eha_pump_linear *p, double D, double w, double dp,
                                            double dir, double *t_fric)
{
	*t_fric = p->viscous * w + p->friction * dir;
	return D * dp;
}

/* speed needed for a net flow q at dp with displacement D (inverse of eq. 9) */
static inline double eha_pump_linear_speed_for(const eha_pump_linear *p, double D, double q, double dp)
{
	double s = dp / sqrt(dp * dp + p->dp_smooth * p->dp_smooth);
	double need = q + p->leak_pressure * dp;
	/* D w (1 - K_Lin s sign(w)) = need, with sign(w) = sign(need) */
	double k = 1.0 - p->leak_speed * s * (need >= 0.0 ? 1.0 : -1.0);
	return need / (D * k);
}

#endif
