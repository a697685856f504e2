/*
** motor_pmsm.h -- the permanent magnet synchronous motor with its vector-
** controlled drive, after Yang 2024 (the EHA prototype; parameters of its
** Table 2, nominal data of its Table 11, losses of its eqs 29-35).
**
** Control, as an approximation for an ODE (the PWM, the inverter and the
** d-axis loop are not resolved; i_d = 0 control is assumed, which the paper's
** torque equation (46) does):
**     e        = w_ref - w
**     u        = kp e + ki z                       speed PI, z = integral of e
**     iq_ref   = clamp(u, iq_lo(w), iq_hi(w))      +-i_max, and the bus voltage
**     dz/dt    = e + (iq_ref - u) / kp             back-calculation anti-windup
**     diq/dt   = (iq_ref - iq) / tau_i             current loop as a first-order lag
**     T_m      = 1.5 p (psi_f iq + (L_d - L_q) i_d iq) = 1.5 p psi_f iq      (45, 46)
** The shaft equation J dw/dt = T_m - D_p p_L - T_f (47) is the system's;
** Table 2 gives T_f = 0, so the motor has no friction term of its own.
** The back-calculation (tracking time kp/ki, the PI's integral time) keeps the
** right-hand side continuous: when iq_ref is limited, z tracks iq_ref/ki
** instead of winding up.
**
** The voltage limit: with i_d = 0 the stator voltage (phase amplitude, dq
** components of the amplitude-invariant transform) is
**     v_q = R iq + L_q diq/dt + w_e psi_f,   v_d = -w_e L_q iq,   w_e = p w,
** and a space-vector modulated inverter delivers up to u_dc/sqrt(3) in its
** linear range.  With `voltage_limit` = 1 the current reference is also
** limited to the range of iq that keeps |v| (steady state) within that;
** eha_pmsm_check_point reports an operating point the drive cannot reach.
**
** Losses (Yang 2024, as written there, SI inside):
**     copper      N_Cu  = n_p I_p^2 R_m,  I_p = |iq| / iq_per_irms          (29)
**     iron        N_Fe  = G_F K_a p_1.0/50 B^2 (f/50)^1.3,  f = p |w| / 2 pi (30, 31)
**     switching   N_sw  = n_s E_onoff f_d                                    (33)
**     conduction  N_on  = n_s/2 V_norm I_norm,  V_norm = (V_ce + V_diode)/2,
**                 I_norm = 2 sqrt(2)/pi I_p                                 (34)
**     driver      N_Dr  = N_sw + N_on                                        (32)
**     input       P_el  = T_m w + N_Cu + N_Fe + N_Dr        (the paper's eta_motor, eq. 36)
** Conventions.  i_q is the amplitude-invariant q current: "when the amplitude
** constant constraint is adopted, the q-axis current equals the amplitude of
** the phase current" (Yang, after eq. 29), so the rms phase current is
** I_p = iq/sqrt(2) and N_Cu = 1.5 R iq^2.  The extracted text of eq. (29)
** reads "n_p i_m 3 R_m", i.e. I_p = i_m/sqrt(3) (N_Cu = R iq^2); that
** contradicts the sentence after it, so sqrt(2) is the default and
** `iq_per_irms` = 1.732 reproduces the other reading.  I_p feeds eq. (34)
** too: I_norm = (2/pi) |iq| by default, the mean of a rectified sine of
** amplitude |iq|, which is what each of the three legs carries.
** Eq. (33) does not scale with current or voltage; when
** `switch_energy_current` is given, E_onoff is taken as measured at that
** current and scaled with I_norm (linear, as datasheet E_on + E_off are over
** a moderate range).  `r_on` adds a resistive conduction drop n_s/2 R_on
** I_p^2 for MOSFET stages; Yang's drive is IGBT (V_ce, V_diode) and r_on = 0.
** The iron loss frequency is the electrical one: eq. (31) writes f = p n/60
** with n in rpm, i.e. (f/50)^1.3 = (n/750)^1.3 for p = 4.
**
** The constant set (Yang Table 2 slips, see doc/papers.md, "Yang 2024").
** Printed: K_m = 0.868 N m/A, C_fm = 31.1 "V/rad s", psi_f = 0.01235 Wb,
** p = 4, u_m = 323.3 V, R_m = 0.53 Ohm, L_d = L_q = 2.9 "H"; nominal 10 N m
** at 6000 rpm, 6 kW (Table 11).  In SI the three constants disagree:
**   - psi_f = 0.01235 Wb, p = 4: K_t = 1.5 p psi_f = 0.0741 N m/A, so 10 N m
**     takes 135 A and R iq^2 * 1.5 = 14.5 kW of copper loss in a 6 kW motor.
**     (It equals 31.1 V / (p * 2513 rad/s): 31.1 V read as the phase-peak
**     back-EMF at 6000 rpm, far below a 323 V bus.)  Rejected.
**   - K_m = 0.868 N m/A as 1.5 p psi_f gives p psi_f = 0.579 V s/rad: the
**     line-line back-EMF at 6000 rpm would be sqrt(3) * 0.579 * 628.3 = 630 V
**     peak, twice the bus; the motor could not pass about 3100 rpm.  Rejected.
**   - C_fm = 31.1 read as V/krpm, line-line rms (the usual datasheet "k_E"):
**     31.1 / 104.72 = 0.29698 V s/rad line-line rms, phase peak
**     0.29698 sqrt(2/3) = 0.24249 V s/rad = p psi_f, so psi_f = 0.060621 Wb,
**     K_t = 1.5 p psi_f = 0.36373 N m/A (amplitude; 0.5144 N m/A rms).
**     Back-EMF at 6000 rpm: 186.6 V line-line rms = 263.9 V peak, 82 % of
**     the 323.3 V bus; 10 N m takes 27.5 A (19.4 A rms), 601 W copper loss
**     at R_m = 0.53 Ohm.  KEPT: the only printed number that allows 6000 rpm
**     from 323 V with a plausible copper loss.
** p = 4 is kept: the text states four pole pairs and eq. (31) follows from
** it.  L = 2.9 mH (doc/papers.md).  With L_q = 2.9 mH the full 10 N m needs 260.8 V
** phase amplitude at 6000 rpm, more than u_dc/sqrt(3) = 186.7 V: 10 N m is
** available up to 4230 rpm and 4.85 N m at 6000 rpm (no-load speed 7350 rpm).
** Yang's operating points (at most about 3300 rpm at 9 N m) lie inside.  If
** the printed 2.9 mH were a line-line value (1.45 mH per phase) the 10 N m
** corner would sit at 5740 rpm, close to the rating; the paper does not say,
** so the per-phase reading stands and the voltage check reports it.
*/
#ifndef EHA_MOTOR_PMSM_H
#define EHA_MOTOR_PMSM_H

#include <math.h>

#include "model/param.h"

typedef struct eha_motor_pmsm {
	/* machine, Yang Table 2 */
	double pole_pairs;       /* p (rho in Yang) */
	double resistance;       /* R_m per phase, Ohm */
	double l_d, l_q;         /* d and q inductances, H */
	double psi_f;            /* permanent-magnet flux linkage, Wb */
	double inertia;          /* J of motor and pump shaft, kg m^2 */
	double u_dc;             /* bus voltage (u_m), V */
	double iq_per_irms;      /* i_q / I_p: sqrt(2) for the amplitude-invariant transform */
	/* drive control */
	double i_max;            /* q current limit, A (optional: 10 N m / K_t) */
	double speed_kp;         /* A/(rad/s) */
	double speed_ki;         /* A/rad */
	double speed_bandwidth;  /* rad/s (optional, NAN: kp, ki as given): sets kp and ki */
	double current_tau;      /* current loop time constant, s */
	double voltage_limit;    /* 1: limit iq_ref to what u_dc can drive; 0: no */
	/* iron loss, eqs 30-31 */
	double iron_mass;        /* G_F, kg */
	double iron_coeff;       /* K_a, 1 */
	double iron_p10;         /* p_1.0/50, W/kg at 1 T, 50 Hz */
	double flux_density;     /* B amplitude, T */
	/* driver, eqs 32-34 */
	double switches;         /* n_s */
	double f_switch;         /* f_d, Hz */
	double e_switch;         /* E_onoff per switch and PWM period, J */
	double e_switch_current; /* current at which e_switch holds, A (optional: constant, eq. 33) */
	double v_ce, v_diode;    /* forward drops, V */
	double r_on;             /* resistive conduction drop per switch, Ohm */
	/* derived by the check (not parameters) */
	double kt;               /* 1.5 p psi_f, N m/A */
	double i_lim;            /* the q current limit in use, A */
} eha_motor_pmsm;

extern const eha_component_desc eha_motor_pmsm_desc;   /* "motor.pmsm" */

/* torque constant 1.5 p psi_f (N m per A of amplitude-invariant i_q) */
static inline double eha_pmsm_kt(const eha_motor_pmsm *m)
{
	return 1.5 * m->pole_pairs * m->psi_f;
}

/* electromagnetic = shaft torque (T_f = 0), eq. (45); i_d = 0 control passes id = 0 */
static inline double eha_pmsm_torque(const eha_motor_pmsm *m, double id, double iq)
{
	return 1.5 * m->pole_pairs * (m->psi_f * iq + (m->l_d - m->l_q) * id * iq);
}

/* line-line rms back-EMF per 1000 rpm, V (the datasheet k_E; 31.1 for Yang's motor) */
static inline double eha_pmsm_ke_llrms_krpm(const eha_motor_pmsm *m)
{
	return m->pole_pairs * m->psi_f * sqrt(1.5) * (1000.0 * 2.0 * 3.14159265358979323846 / 60.0);
}

/* largest phase voltage amplitude of the inverter (SVPWM, linear range): u_dc/sqrt(3) */
static inline double eha_pmsm_voltage_max(const eha_motor_pmsm *m)
{
	return m->u_dc / sqrt(3.0);
}

/* phase voltage amplitude at speed w (rad/s), current iq (A) and its rate diq (A/s), i_d = 0 */
static inline double eha_pmsm_voltage(const eha_motor_pmsm *m, double w, double iq, double diq)
{
	double we = m->pole_pairs * w;
	double vq = m->resistance * iq + m->l_q * diq + we * m->psi_f;
	double vd = -we * m->l_q * iq;
	return sqrt(vq * vq + vd * vd);
}

/* no-load speed: back-EMF = u_dc/sqrt(3), rad/s */
static inline double eha_pmsm_no_load_speed(const eha_motor_pmsm *m)
{
	return eha_pmsm_voltage_max(m) / (m->pole_pairs * m->psi_f);
}

/*
** The q current range the drive can hold at speed w: [-i_lim, i_lim], and,
** when voltage_limit = 1, within the steady-state voltage limit |v| <=
** u_dc/sqrt(3).  Returns 0, or 1 when no current satisfies the voltage limit
** (above the no-load speed): then lo = hi = the current of least voltage.
*/
int eha_pmsm_iq_range(const eha_motor_pmsm *m, double w, double *lo, double *hi);

/* the limited q current reference of the speed PI for speed command w_ref, speed w, integral z */
double eha_pmsm_iq_ref(const eha_motor_pmsm *m, double w_ref, double w, double z);
/* dz/dt of the speed PI integral state (rad), with back-calculation anti-windup */
double eha_pmsm_pi_rate(const eha_motor_pmsm *m, double w_ref, double w, double z);
/* diq/dt of the current loop lag for reference iq_ref and present iq */
static inline double eha_pmsm_iq_rate(const eha_motor_pmsm *m, double iq_ref, double iq)
{
	return (iq_ref - iq) / m->current_tau;
}
/* both rates at once: returns iq_ref, *dz and *diq (either may be NULL) */
double eha_pmsm_control(const eha_motor_pmsm *m, double w_ref, double w, double z, double iq,
                        double *dz, double *diq);

/*
** Losses at shaft speed w (rad/s) and q current iq (A), W, each >= 0; any
** pointer may be NULL.  eqs (29)-(34), see above.
*/
void eha_pmsm_losses(const eha_motor_pmsm *m, double w, double iq,
                     double *copper, double *iron, double *switching, double *conduction);

/* electrical input from the bus: T_m w + N_Cu + N_Fe + N_Dr (negative when regenerating) */
double eha_pmsm_input_power(const eha_motor_pmsm *m, double w, double iq);

/*
** Can the drive hold torque t (N m) at speed w (rad/s) in steady state?
** 0, or -1 with a message naming the component, the operating point and the
** limit it violates (current limit, or voltage against u_dc/sqrt(3)).
*/
int eha_pmsm_check_point(const eha_motor_pmsm *m, double w, double t, eha_err *err);

#endif
