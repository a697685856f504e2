/*
** accumulator.h -- a gas-charged (bladder or piston) hydraulic accumulator.
**
** The boost source of a closed EHA circuit in place of the constant-pressure
** reservoir (Yang 2024's EHA has one): the check valves draw from it, the
** case drain and the shuttle valve return to it, and its pressure follows
** the liquid it holds.  No paper ehalab draws on gives an accumulator's
** data; the model is the polytropic law of an ideal gas, the defaults are
** argued in accumulator.c.
**
** Notation (SI throughout; gauge pressures at the ports, the system's
** convention; the gas law needs absolute ones):
**     p      gauge pressure of the liquid (= of the gas: a massless bladder)
**     p_a    absolute ambient pressure (the fluid's `ambient`, an argument
**            of every function below: the fluid owns it)
**     P      = p + p_a, absolute
**     p0, P0 precharge, gauge and absolute (P0 = p0 + p_a): the nitrogen
**            pressure with no liquid in the accumulator
**     V0     gas volume at precharge = the accumulator's nominal size
**     n      polytropic index (1 isothermal, 1.4 adiabatic nitrogen)
**     V_g    gas volume;  V_l = V0 - V_g the liquid volume stored
**
** Gas law (polytropic, ideal gas), while liquid is stored (V_l >= 0, P >= P0):
**     P V_g^n = P0 V0^n                                                   (1)
**
** Liquid volume at a gauge pressure, from (1) with V_g = V0 (P0/P)^(1/n):
**     V_l(p) = V0 (1 - (P0/P)^(1/n))     p >= p0                          (2)
**            = 0                          p <  p0  (the bladder is fully
**                                                   expanded: empty)
**
** Gauge pressure at a stored liquid volume, (1) solved for P:
**     p(V_l) = P0 (V0 / (V0 - V_l))^n - p_a      0 < V_l                  (3)
**            = p0                                 V_l <= 0  (empty)
** A liquid volume at or beyond V0 would need an infinite pressure; a solver
** trial state can still ask for one.  The gas volume then has a floor of
** EHA_ACCUMULATOR_GAS_FLOOR V0: above V_max = V0 (1 - floor) the pressure
** stays at p(V_max) = P0 floor^-n - p_a (about 2.5e8 P0 for n = 1.4), finite
** so that a Newton step is turned back, and the state says FULL.  The
** floor is far outside any real operating point, which never gets there.
**
** Compliance (for a linearised stiffness n P / V_g and for tolerances),
** the derivative of (2):
**     C(p) = dV_l/dp = V0 P0^(1/n) P^(-1/n - 1) / n = V_g / (n P)         (4)
**                      p >= p0 (the right derivative at p0: V0 / (n P0))
**          = 0         p <  p0 (empty: no liquid moves with the pressure)
** Isothermal (n = 1): C = P0 V0 / P^2.
**
** Stored energy on a gauge basis, relative to the start state
** V_s = V_l(pressure) (the `pressure` parameter):
**     E(V_l) = integral from V_s to V_l of (P(v) - p_a) dv = G(V_l) - G(V_s)   (5)
** with G(v) the same integral from the empty state 0.  With P from (3),
** P = P0 V0^n (V0 - u)^-n, and the gas volume V_g = V0 - v:
**   n != 1:  integral_0^v P du = P0 V0^n [(V0 - u)^(1-n) / (n - 1)]_0^v
**                              = (P V_g - P0 V0) / (n - 1)
**   n == 1:  integral_0^v P du = P0 V0 ln(V0 / V_g)
** so
**     G(v) = (P V_g - P0 V0) / (n - 1) - p_a v       n != 1               (6)
**     G(v) = P0 V0 ln(V0 / V_g) - p_a v              n == 1               (7)
**     G(v) = p0 v                                    v < 0 (empty: the
**            precharge (3) held; the system says it ran dry)
**     G(v) = G(V_max) + p(V_max) (v - V_max)         v > V_max (the floor)
** Both are evaluated as one expression, with x = ln(V0/V_g) = -log1p(-v/V0):
**     G(v) = P0 V0 expm1((n - 1) x) / (n - 1) - p_a v   (-> (7) as n -> 1)
** since (P V_g)/(P0 V0) = (V0/V_g)^(n-1) = exp((n - 1) x); it is exact at
** n == 1 and has no cancellation near it.  (P V_g - P0 V0)/(n - 1) is the
** internal energy the gas gained (adiabatic) or the work done on it, p_a v
** the work of the ambient the gauge basis leaves out.
** By construction dE/dV_l = P - p_a = p(V_l) everywhere, so with V_l the
** integral of the flow q into the accumulator the ledger's stored-energy
** rate dE/dt = p q exactly, the p q the circuit's flows carry.
*/
#ifndef EHA_ACCUMULATOR_H
#define EHA_ACCUMULATOR_H

#include "model/param.h"

typedef struct eha_accumulator {
	double precharge_pressure;  /* p0: nitrogen precharge with no liquid, Pa (gauge) */
	double gas_volume;          /* V0: gas volume at precharge (nominal size), m^3 */
	double polytropic_index;    /* n: 1 isothermal .. 1.67; default 1.4 (adiabatic nitrogen) */
	double pressure;            /* filling pressure at the start of a run, Pa (gauge), >= p0 */
} eha_accumulator;

extern const eha_component_desc eha_accumulator_desc;   /* "accumulator", family "accumulator"; ops NULL */

/* the smallest gas volume, as a fraction of V0, that a trial state can reach (see (3)) */
#define EHA_ACCUMULATOR_GAS_FLOOR 1e-6

typedef enum eha_accumulator_state {
	EHA_ACCUMULATOR_CHARGED = 0,  /* 0 < V_l <= V_max: liquid stored, gas law (1) */
	EHA_ACCUMULATOR_EMPTY = 1,    /* V_l <= 0: bladder fully expanded, p = precharge */
	EHA_ACCUMULATOR_FULL = 2      /* V_l > V_max: the gas floor (a trial state only) */
} eha_accumulator_state;

/* (2): liquid volume stored at gauge pressure p, m^3 (0 at and below the precharge) */
double eha_accumulator_volume(const eha_accumulator *a, double p_amb, double p);

/* (3): gauge pressure at stored liquid volume v_liquid, Pa; *state (may be
   NULL) says EMPTY for v_liquid <= 0 (the pressure is then the precharge)
   and FULL past the gas floor */
double eha_accumulator_pressure(const eha_accumulator *a, double p_amb, double v_liquid,
                                eha_accumulator_state *state);

/* (4): compliance dV_l/dp at gauge pressure p, m^3/Pa (0 below the precharge) */
double eha_accumulator_compliance(const eha_accumulator *a, double p_amb, double p);

/* (5)-(7): stored energy at v_liquid relative to the start state, gauge basis, J */
double eha_accumulator_energy(const eha_accumulator *a, double p_amb, double v_liquid);

/* the liquid volume at the `pressure` parameter: the start state V_s, m^3 */
double eha_accumulator_start_volume(const eha_accumulator *a, double p_amb);

#endif
