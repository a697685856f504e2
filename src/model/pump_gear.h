/*
** pump_gear.h -- the external gear pump with the physical leakage and
** viscous friction of Yang 2024 eqs 21-28 (the EHA prototype's pump, Table 2
** and Table 11).  The viscosity is an input of every function: the fluid owns
** it (fluid.h, Yang Table 22); only the density sits in the pump's parameters
** (the system copies the fluid's into it).
**
** Signs: w > 0 delivers into port A, dp = p_A - p_B, leakage is counted from
** A to B; delivered flow q = D w - q_leak (B to A through the pump).
**
** Yang's equations in SI (w in rad/s; where Yang writes n it is rpm,
** n = 30 w / pi; R = m Z / 2 is the pitch radius -- the text after eq. 24
** calls it R_f by a slip):
**   end-face gap (21)
**     q_v1 = (4 th_b + th_h) dp d1^3 / (12 mu ln(R_f/R_z))
**          + rho (2 th_b + th_h) (R_f^2 - R_z^2) w^2 d1^3 / (80 mu ln(R_f/R_z))
**     The extracted text prints "w 3" in the second term; only w^2 gives a
**     flow (rho R^2 w^k d^3 / mu is m^3 s^(1-k)), so w^2.
**   radial gap (22)
**     q_v2 = B (dp d2^3 / (6 mu S_e Z_0) - w R_a d2)
**     Plane Poiseuille flow over the Z_0 sealing tips, length S_e Z_0, is
**     d^3 dp / (12 mu L) per gap: the 6 counts both gears' gaps, and the
**     Couette (drag) flow of the tips, U d / 2 per gap with U = w R_a, is
**     then w R_a d2 for both -- as printed, without a further /2.
**   volumetric efficiency (23)   eta_v = (D w - q_v1 - q_v2) / (D w)
**   end faces (24)  N_m1 = pi^3 n^2 mu / (25 d1) [(R_f^4 - R_z^4)/18 + R (R_a^3 - R_f^3)/27]
**                       = pi mu w^2 / d1 [2 (R_f^4 - R_z^4) + 4/3 R (R_a^3 - R_f^3)]
**     which is Couette shear on four faces (two gears, two sides) of the
**     annulus R_z..R_f plus half the tooth ring R_f..R_a at radius ~R.
**   tip surfaces (25)  N_m2 = (pi n R_a/15) Z_0 B S_e [dp d2/(2 S_e Z_0) + 2 pi n R_a mu/(60 d2)]
**                         = 2 U Z_0 B S_e [|dp| d2/(2 S_e Z_0) + mu U/d2],  U = |w| R_a
**     (shear on the tips from the pressure-driven and the drag flow; the
**     prefactor pi n R_a/15 is 2 U, i.e. both gears' Z_0 tips, as in eq. 22).
**   mechanical efficiency (26)   eta_m = dp D w / (dp D w + N_m1 + N_m2)
**   overall (27)   eta = eta_m eta_v;   total loss (28) (q_v1 + q_v2) dp + N_m1 + N_m2
**
** Four quadrants.  Yang writes the laws for a pump delivering against
** pressure.  Here every leakage runs from the high- to the low-pressure port
** (q_leak dp >= 0: leakage never generates power), continuously in dp and w:
**   - the w^2 term of q_v1 takes the direction of dp, faded in linearly over
**     |dp| < dp_reg;
**   - the drag flow of q_v2 may cancel the pressure leakage but never turns
**     the gap into a second pump: while pumping (tips moving towards the high
**     pressure side) q_v2 = sign(dp) max(0, |P| - |C|) with P, C the two
**     terms of eq. (22); when the load drives the pump (w dp < 0) the drag
**     adds to the leakage, faded in over |dp| < dp_reg.
**   Both reduce to Yang's law for |dp| >= dp_reg while pumping with P >= C.
**   - friction torques oppose rotation; the pressure part of eq. (25) acts
**     like Coulomb friction (torque R_a B d2 |dp| at any speed) and
**     turns with sign(w) over |w| < w_reg, so N_m2 = T_2 w is below eq. (25)
**     there.  The power balance is exact:
**       T w = (D w - q_leak) dp + q_leak dp + N_m1 + N_m2.
*/
#ifndef EHA_PUMP_GEAR_H
#define EHA_PUMP_GEAR_H

#include "model/param.h"

typedef struct eha_pump_gear {
	double displacement;   /* D_p, m^3/rad (2.1 mL/rev) */
	double width;          /* B, tooth (gear) width, m */
	double module;         /* m, m */
	double teeth;          /* Z */
	double r_addendum;     /* R_a, m */
	double r_dedendum;     /* R_f, m */
	double r_shaft;        /* R_z, m */
	double tip_thickness;  /* S_e, addendum (tooth tip) thickness, m */
	double teeth_sealing;  /* Z_0, teeth in the transition (sealing) zone */
	double theta_h;        /* wrap angle of the high-pressure zone, rad */
	double theta_b;        /* wrap angle of the transition zone, rad */
	double gap_axial;      /* delta_1, end-face gap, m */
	double gap_radial;     /* delta_2, tip gap, m */
	double density;        /* rho, kg/m^3 (the fluid's) */
	double inertia;        /* rotor inertia added to the motor's, kg m^2 */
	double dp_reg;         /* Pa, see "Four quadrants" */
	double w_reg;          /* rad/s, see "Four quadrants" */
} eha_pump_gear;

extern const eha_component_desc eha_pump_gear_desc;   /* "pump.gear" */

/* pitch radius R = m Z / 2 */
static inline double eha_gear_pitch_radius(const eha_pump_gear *p)
{
	return 0.5 * p->module * p->teeth;
}

/* displacement of the tooth geometry, 2 pi B (R_a^2 - R^2) per rev, in m^3/rad
   (the component check compares it with `displacement`) */
static inline double eha_gear_geometric_displacement(const eha_pump_gear *p)
{
	double R = eha_gear_pitch_radius(p);
	return p->width * (p->r_addendum * p->r_addendum - R * R);
}

/* end-face leakage q_v1 (eq. 21), A to B, m^3/s, at speed w, dp = pA - pB, viscosity mu (Pa s) */
double eha_gear_leak_end(const eha_pump_gear *p, double w, double dp, double mu);
/* radial-gap leakage q_v2 (eq. 22), A to B, m^3/s */
double eha_gear_leak_radial(const eha_pump_gear *p, double w, double dp, double mu);

/* delivered flow B to A, D w - q_v1 - q_v2; *q_leak (may be NULL) = q_v1 + q_v2, A to B */
double eha_gear_flow(const eha_pump_gear *p, double w, double dp, double mu, double *q_leak);

/* friction torques, signed with w (T w >= 0): end faces (eq. 24) and tips (eq. 25) */
double eha_gear_friction_end(const eha_pump_gear *p, double w, double mu);
double eha_gear_friction_radial(const eha_pump_gear *p, double w, double dp, double mu);

/* shaft torque D dp + friction; *t_loss (may be NULL) = the friction part, signed with w */
double eha_gear_torque(const eha_pump_gear *p, double w, double dp, double mu, double *t_loss);

/* speed needed for a delivered flow q at dp (inverse of eha_gear_flow, fixed-point) */
double eha_gear_speed_for(const eha_pump_gear *p, double q, double dp, double mu);

/* everything Yang reports about the pump at one operating point */
typedef struct eha_gear_losses {
	double q_v1, q_v2;     /* leakage flows A to B, m^3/s (eqs 21, 22) */
	double n_leak;         /* (q_v1 + q_v2) dp, W, >= 0 */
	double n_m1, n_m2;     /* friction powers, W, >= 0 (eqs 24, 25) */
	double total;          /* n_leak + n_m1 + n_m2 (eq. 28) */
	double shaft, hydraulic;   /* T w and (D w - q_leak) dp, W: shaft = hydraulic + total */
	double eta_v, eta_m, eta;  /* eqs 23, 26, 27 while pumping (w dp > 0); NAN otherwise */
} eha_gear_losses;

void eha_gear_loss_breakdown(const eha_pump_gear *p, double w, double dp, double mu, eha_gear_losses *out);

#endif
