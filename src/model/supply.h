/*
** supply.h -- pressure sources.
**
** reservoir: the pressurised reservoir of an EHA (EHA study Fig. 3a), an
** ideal pressure source: it feeds the circuit through the check valves and
** takes the case drain.
**
** The hydraulic supplies of a valve-controlled actuator (Yang 2024 Fig. 1:
** "centralized oil source").  Pressures below are the pressure rise over the
** pump, dp = p_outlet - p_reservoir (Pa); flows in m^3/s; powers in W.
**
** supply.constant: a constant pressure with unlimited flow (Yang section
** 2.1: "a constant-pressure oil source ... stable pressure of 28 MPa").
** Input power = p q.
**
** supply.compensated: a pressure-compensated variable-displacement pump
** (the engine-driven pump, EDP).  Static characteristic:
**     q(p) = q_max                            p <= p_set - dp_droop (full flow)
**          = q_max (p_set - p) / dp_droop     in the droop band
**          = 0                                p >= p_set (dead head)
** Losses: internal leakage q_l(p) = q_max (1/eta_v - 1) p / p_ff, laminar,
** through the pump at every pressure (p_ff = p_set - dp_droop, where eta_v
** is quoted), and mechanical losses eta_hm = eta / eta_v on the whole
** displaced flow:  P_in = p (q + q_l(p)) / eta_hm + standby_power.
** At full flow P_in = p q / eta (the stated overall efficiency, Yang
** section 4.3: 85 %, from 90 % mechanical and 95 % volumetric); at dead
** head the leakage alone costs p q_l / eta_hm (Yang's load-holding loss
** DN_VEDP = p_p q (1 - eta_V), here with the leakage the pump really
** displaces).  With `volume` the supply pressure is a state,
**     dp/dt = beta / V (q(p) - q_out)      (eha_supply_volume_dpdt),
** without it the pressure is the static p(q) of the characteristic.
**
** supply.relief: a fixed pump delivering pump_flow into a supply volume V
** guarded by a relief valve to the reservoir (eha_relief of valve.h):
**     dp/dt = beta / V (q_pump - q_relief(p) - q_out)
** Input power p q_pump / eta; the relief dissipates p q_relief.
**
** supply.pump: a fixed-displacement pump D at the speed w, leaking
** q_leak = C_l dp back to the reservoir, into a supply volume V guarded by a
** direct-operated relief valve with an orifice characteristic and a spool
** lag (examples/position_servo.lua, the benchmark of issue 14):
**     q_pump = D w - C_l dp                         delivered flow
**     dp/dt  = beta / V (q_pump - q_relief - q_out)
**     q_relief = K sqrt(dp)                         the orifice, K its opening
**     K_s(dp) = (dp - p_open) / (C_s + C_f dp),  0 below p_open
**     tau dK/dt = K_s(dp) - K                       (K = K_s without a lag)
** K_s is the spool's force balance: the pressure above the spring's
** preload, A_s (dp - p_open), against the spring k_s x and the flow force,
** which grows with the opening and the drop (Merritt 1967, 5.5: F = 2 C_d
** w x dp cos 69 deg), so x (k_s + c dp) = A_s (dp - p_open); with the
** orifice's C_d w sqrt(2/rho) folded in, two constants remain.  They are
** stated as pressure-flow gradients of the open valve at the rating drop
** p_r (default 7 MPa): k_cs the gradient dq/dp with the spring alone,
** k_cf with the flow force alone, C_s = sqrt(p_r)/k_cs and
** C_f = 1/(k_cf sqrt(p_r)); the valve's own gradient at p_r is their
** series combination k_cs k_cf/(k_cs + k_cf).  The steady pressure at a
** relief flow q is the root of (dp - p_open) sqrt(dp) = q (C_s + C_f dp)
** (eha_supply_pump_steady): with the defaults, a 20 MPa valve passing
** 7.94 L/s (25e-5 m^3/rev at 200 rad/s, less the leakage) stands at
** 21.85 MPa above the reservoir.
** Shaft power w D dp / eta_hm (ledger "supply"); the leakage dissipates
** dp q_leak ("supply_pump_leakage"), the mechanical loss is the rest of the
** shaft power over dp D w ("supply_pump"), the relief dp q_relief.
*/
#ifndef EHA_SUPPLY_H
#define EHA_SUPPLY_H

#include "model/param.h"
#include "model/valve.h"

typedef struct eha_reservoir {
	double pressure;    /* Pa (gauge) */
} eha_reservoir;

extern const eha_component_desc eha_reservoir_desc;

typedef struct eha_supply_constant {
	double pressure;    /* supply pressure above the reservoir, Pa */
} eha_supply_constant;

typedef struct eha_supply_compensated {
	double p_set;           /* dead-head (zero-flow) pressure, Pa */
	double q_max;           /* full-flow delivery, m^3/s */
	double dp_droop;        /* pressure fall from zero to full flow, Pa (default 5 % of p_set) */
	double efficiency;      /* overall efficiency at full flow (Yang 4.3: 0.85) */
	double volumetric_efficiency;  /* at full flow (Yang 4.3: 0.95) */
	double standby_power;   /* constant drag (churning, drive), W */
	double volume;          /* supply volume, m^3 (NAN: none, static characteristic) */
} eha_supply_compensated;

typedef struct eha_supply_relief {
	double pump_flow;       /* delivered flow of the fixed pump, m^3/s */
	double volume;          /* supply volume, m^3 */
	eha_relief relief;      /* p_open, q_nom (default pump_flow), p_override (default 10 % of p_open) */
	double efficiency;      /* overall pump efficiency (Yang 4.3: 0.85) */
	double p_initial;       /* initial supply pressure, Pa (NAN: the relief's steady pressure at no demand) */
} eha_supply_relief;

typedef struct eha_supply_pump {
	double displacement;    /* D, m^3/rad */
	double speed;           /* w, rad/s */
	double leakage;         /* C_l, m^3/(s Pa): q_leak = C_l dp */
	double efficiency;      /* hydromechanical: shaft torque D dp / eta */
	double volume;          /* supply volume, m^3 */
	double p_open;          /* relief cracking pressure above the reservoir, Pa */
	double time_constant;   /* relief spool lag tau, s (NAN: none, the static opening) */
	double k_cs;            /* gradient of the open relief at p_rating, spring alone, m^3/(s Pa) */
	double k_cf;            /* the same with the flow force alone, m^3/(s Pa) (NAN: no flow force) */
	double p_rating;        /* drop at which k_cs and k_cf are stated, Pa */
	double p_initial;       /* initial supply pressure above the reservoir, Pa (NAN: steady, no demand) */
} eha_supply_pump;

extern const eha_component_desc eha_supply_constant_desc;      /* "supply.constant" */
extern const eha_component_desc eha_supply_compensated_desc;   /* "supply.compensated" */
extern const eha_component_desc eha_supply_relief_desc;        /* "supply.relief" */
extern const eha_component_desc eha_supply_pump_desc;          /* "supply.pump" */

/* dp/dt of a supply volume: beta/V (q_in - q_relief - q_out), Pa/s */
static inline double eha_supply_volume_dpdt(double beta, double volume, double q_in, double q_relief, double q_out)
{
	return beta / volume * (q_in - q_relief - q_out);
}

/* constant: p q */
double eha_supply_constant_power(const eha_supply_constant *s, double q);

/* compensated: delivered flow at pressure p (the characteristic above) */
double eha_supply_compensated_flow(const eha_supply_compensated *s, double p);
/* compensated: the static pressure at demand q: p_set at q <= 0, NAN above q_max */
double eha_supply_compensated_pressure(const eha_supply_compensated *s, double q);
/* compensated: internal leakage at p (>= 0) */
double eha_supply_compensated_leak(const eha_supply_compensated *s, double p);
/* compensated: shaft power for delivery q (>= 0) at p; *loss (may be NULL) = P_in - p q */
double eha_supply_compensated_input_power(const eha_supply_compensated *s, double p, double q, double *loss);

/* relief: relief-valve flow at supply pressure p */
static inline double eha_supply_relief_flow(const eha_supply_relief *s, double p)
{
	return eha_relief_flow(&s->relief, p);
}
/* relief: dp/dt with consumer flow q_out */
double eha_supply_relief_dpdt(const eha_supply_relief *s, double beta, double p, double q_out);
/* relief: the steady pressure at consumer flow q_out: p_open + p_override (q_pump - q_out)/q_nom;
   NAN when q_out > pump_flow (no steady state: the consumers set the pressure) */
double eha_supply_relief_steady(const eha_supply_relief *s, double q_out);
/* relief: initial pressure, p_initial or the steady pressure at q_out = 0 */
double eha_supply_relief_p0(const eha_supply_relief *s);
/* relief: shaft power p q_pump / eta; *relief_loss (may be NULL) = p q_relief(p) */
double eha_supply_relief_input_power(const eha_supply_relief *s, double p, double *relief_loss);

/* pump: displaced flow D w, m^3/s */
static inline double eha_supply_pump_displaced(const eha_supply_pump *s)
{
	return s->displacement * s->speed;
}
/* pump: the relief opening the rise dp asks for, K_s(dp), m^3/(s sqrt(Pa)) */
double eha_supply_pump_opening(const eha_supply_pump *s, double dp);
/* pump: relief flow through the opening K at the rise dp, m^3/s */
double eha_supply_pump_relief_flow(double K, double dp);
/* pump: the steady rise at consumer flow q_out: the relief takes D w - C_l dp - q_out
   (bisection on the monotone balance); p_open when nothing is left for it */
double eha_supply_pump_steady(const eha_supply_pump *s, double q_out);

#endif
