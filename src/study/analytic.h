/*
** analytic.h -- Yang 2024's linear transfer functions of the power element,
** evaluated from the parameters the actuator's models use, to stand beside
** the eigenvalues of the linearised model (linear.h).
**
** The power element is the cylinder with its load and what meters the
** flow into it, at mid-stroke (where the oil column is softest: Yang
** section 2).  With V_t the oil volume of both chambers and their lines
** (as the model counts it), A_p the piston area, m_t the moved mass and
** beta_e the fluid's bulk modulus:
**
**   CVA (Yang eqs 16-20): the servo valve q_L = K_q x_v - K_c p_L,
**       x_v = K_v u_v, the cylinder q_L = A_p x' + C_t1 p_L + V_t/(4 beta_e) p_L'
**       omega_h = sqrt(4 beta_e A_p^2 / (m_t V_t))
**       zeta_h  = (K_ct / A_p) sqrt(beta_e m_t / V_t),  K_ct = K_c + C_t1
**       velocity gain K_q K_v / A_p (m/s per V)
**   EHA (Yang eqs 40-44): the pump q_L = D_p w_p - C_p p_L, the cylinder
**       q_L = A_p x' + C_c p_L + V_t/(2 beta_e) p_L'
**       omega_h = sqrt(2 beta_e A_p^2 / (m_t V_t))
**       zeta_h  = (C_t / A_p) sqrt(beta_e m_t / (2 V_t)),  C_t = C_c + C_p
**       velocity gain D_p / A_p (m/s per rad/s of the pump)
**
** The damping ratios follow from the denominators Yang writes (eq. 20:
** m_t V_t/(4 beta_e A_p^2) s^3 + m_t K_ct/A_p^2 s^2 + s); his printed zeta_h
** of the CVA has K_c where the denominator has K_ct, a difference of the
** piston leakage only.  The leakage coefficients are the models' own at
** the operating point: K_c the valve's -dq_L/dp_L at null, C_p the pump's
** -dq/dp at rest (its gap leakage) plus its case drain, C_c = C_ip + C_ep and C_t1 = C_ip +
** C_ep/2 the cylinder's.  Neither formula knows the motor, the lines'
** inertia or friction: they are Yang's "qualitative" models (his section
** 2's closing remark), and the eigenvalues say how far that carries.
*/
#ifndef EHA_STUDY_ANALYTIC_H
#define EHA_STUDY_ANALYTIC_H

#include "core/err.h"

struct eha_system;

typedef struct eha_hydraulic_model {
	const char *formula;         /* "Yang 2024 eqs 16-20 (CVA)" or "... 40-44 (EHA)" */
	double area;                 /* A_p, m^2 */
	double mass;                 /* m_t, kg */
	double volume;               /* V_t, m^3 */
	double beta;                 /* beta_e, Pa */
	double leakage;              /* K_ct (CVA) or C_t (EHA), m^3/(s Pa) */
	double omega_h, f_h;         /* hydraulic natural frequency, rad/s and Hz */
	double zeta_h;               /* hydraulic damping ratio */
	double velocity_gain;        /* K_q K_v / A_p (m/s per V) or D_p / A_p (m/s per rad/s) */
	const char *velocity_gain_unit;
	double kq, kc, kv;           /* CVA: the valve's flow gain (m^2/s), flow-pressure coefficient, spool gain (m/V); NAN for an EHA */
	double displacement;         /* EHA: D_p, m^3/rad; NAN for a CVA */
} eha_hydraulic_model;

/* the power element of sys (an EHA with a pump, or a CVA with a servo valve); 0, or -1 with err */
int eha_hydraulic_model_of(const struct eha_system *sys, eha_hydraulic_model *m, eha_err *err);

#endif
