/*
** fluid.h -- the hydraulic fluid: bulk modulus and density ("fluid"), and
** its viscosity as a function of temperature ("fluid.viscosity").
**
** The viscosity model is a struct of its own rather than more fields of
** eha_fluid.  The two structs travel together: the loss models take the
** kinematic viscosity and the density as plain numbers.
**
** Temperature is stored in kelvin (the units parser turns "40 degC" into
** 313.15 K).  The viscosity comes, in order of precedence, from
**   - a constant: `viscosity` (dynamic, Pa s) or `kinematic_viscosity` (m^2/s);
**   - a user table of (T in K, dynamic viscosity in Pa s), n >= 2 points;
**   - otherwise Yang 2024 Table 22 (ten points, -55 .. 135 degC), both of its
**     columns: kinematic (mm^2/s) and dynamic (N s/m^2) viscosity.
** Between table points log(viscosity) is interpolated linearly in T (see
** fluid.c for why).  A temperature outside the table is an error, never a
** clamp: eha_viscosity_check_temperature says so with the range, and the
** evaluation returns NAN there.
*/
#ifndef EHA_FLUID_H
#define EHA_FLUID_H

#include "core/table.h"
#include "model/param.h"

typedef struct eha_fluid {
	double bulk_modulus;   /* effective bulk modulus of the liquid, Pa */
	double density;        /* kg/m^3 */
	/* cavitation (see eha_fluid_gas_compliance); pressures absolute */
	double ambient;        /* Pa: the pressure ehalab's gauge pressures are measured from */
	double vapour;         /* Pa: vapour pressure, the floor no volume can pass */
	double gas_release;    /* Pa: below it dissolved air comes out of solution */
	double gas_fraction;   /* free gas per liquid volume released towards the vapour pressure */
} eha_fluid;

extern const eha_component_desc eha_fluid_desc;   /* "fluid" */

/*
** Cavitation as a physical floor, not a clamp.  Below the gas-release
** pressure p_rel the liquid gives up dissolved air, and near the vapour
** pressure p_vap it vaporises: a volume V of liquid then holds a free gas
** and vapour volume phi V with
**     phi(p) = a u^2 / (K w),   u = p_rel - p_abs, w = p_abs - p_vap, K = p_rel - p_vap
** (zero with zero slope at p_rel, so the right-hand side stays smooth; it
** grows without bound as p_abs falls to p_vap, so no volume can reach it).
** The volume equation of every pressure node becomes
**     V (1/beta + C(p)) dp/dt = net inflow,   C = -dphi/dp_abs = a u (2w + u) / (K w^2),
** the part V C dp/dt of the inflow fills or empties the free gas ("the flow
** it implies"), and the ledger carries its p q as the stored term "gas".
** Above p_rel both are exactly zero: a run that never cavitates is unchanged.
*/
static inline double eha_fluid_gas_compliance(const eha_fluid *f, double p, double *phi)
{
	double pa = p + f->ambient;
	if (!(pa < f->gas_release)) {
		if (phi)
			*phi = 0.0;
		return 0.0;
	}
	double K = f->gas_release - f->vapour, u = f->gas_release - pa, w = pa - f->vapour;
	/* a trial state at or below the vapour pressure: the compliance of the
	   floor (w of 1e-9 K), so that the solver's Newton step is turned back */
	if (w < 1e-9 * K)
		w = 1e-9 * K;
	if (phi)
		*phi = f->gas_fraction * u * u / (K * w);
	return f->gas_fraction * u * (2.0 * w + u) / (K * w * w);
}

/*
** A state at or below the vapour pressure is not a state of the liquid: no
** inflow deficit takes a node there (the compliance above grows without
** bound).  A solver's trial state that gets there is refused by the
** right-hand side (a recoverable failure: CVODE retries with a smaller
** step), so that a run never goes on from such a state; were it accepted,
** the floor's finite compliance would freeze the node there unseen.
*/
static inline int eha_fluid_below_vapour(const eha_fluid *f, double p)
{
	return !(p + f->ambient > f->vapour);
}

/* the node stiffness beta_eff = 1 / (1/beta + C(p)), Pa */
static inline double eha_fluid_stiffness(const eha_fluid *f, double p)
{
	double c = eha_fluid_gas_compliance(f, p, NULL);
	return c > 0.0 ? 1.0 / (1.0 / f->bulk_modulus + c) : f->bulk_modulus;
}

typedef struct eha_viscosity {
	double temperature;    /* oil temperature of the run, K (default 313.15 K = 40 degC) */
	double viscosity;      /* constant dynamic viscosity, Pa s (NAN: not given) */
	double kinematic;      /* constant kinematic viscosity, m^2/s (NAN: not given) */
	eha_table1 table;      /* user table: x = T (K), y = dynamic viscosity (Pa s); n = 0: Yang Table 22 */
} eha_viscosity;

extern const eha_component_desc eha_viscosity_desc;   /* "fluid.viscosity" */

/* Yang 2024 Table 22 as stored: temperature in K, kinematic in m^2/s, dynamic in Pa s */
enum { EHA_YANG_T22_N = 10 };
extern const double eha_yang_t22_temp[EHA_YANG_T22_N];
extern const double eha_yang_t22_kin[EHA_YANG_T22_N];
extern const double eha_yang_t22_dyn[EHA_YANG_T22_N];

/* defaults of every parameter and an empty user table (= Yang Table 22) */
void eha_viscosity_init(eha_viscosity *v);

/* the temperature range the viscosity is defined over, K (-inf .. inf for a constant) */
void eha_viscosity_range(const eha_viscosity *v, double *t_lo, double *t_hi);

/* 0 when T lies in the range; else -1 and, e.g.,
   "fluid.viscosity: parameter 'temperature' = 150 degC (423.15 K) is outside the
    viscosity table (accepted: -55 .. 135 degC = 218.15 .. 408.15 K) ..." */
int eha_viscosity_check_temperature(const eha_viscosity *v, double T, eha_err *err);

/*
** Dynamic viscosity (Pa s) at temperature T (K); *nu (may be NULL) gets the
** kinematic viscosity (m^2/s).  With Yang's table both come from their own
** columns; with a user table or a constant the other one is derived with
** `density` (kg/m^3).  NAN outside the range (check first).  No allocation,
** no error report: for the right-hand side.
*/
double eha_viscosity_eval(const eha_viscosity *v, double T, double density, double *nu);

/* the same with the density of the fluid (the name the loss models use) */
static inline double eha_fluid_viscosity(const eha_fluid *f, const eha_viscosity *v, double T, double *nu)
{
	return eha_viscosity_eval(v, T, f->density, nu);
}

#endif
