/*
** motor_induction.h -- the uncontrolled AC induction motor on its stationary
** torque-speed curve (Frischemeier 3.1 and 5.4, the EHA-SP drive).
**
** The motor runs straight off the network: its synchronous speed is fixed by
** the supply frequency and the pole pairs (Frischemeier 3.1: n_syn = f_net/p,
** here w_syn = 2 pi f / p in rad/s), or given directly.  Its torque is a
** function of the slip s = 1 - w/w_syn alone, either Kloss's formula
**     M / M_k = 2 / (s/s_k + s_k/s)  =  2 s s_k / (s^2 + s_k^2)         (3.1)
** (written in the second form, which is finite at s = 0 and odd in s, so it
** holds for motoring 0 < s < 1, generating s < 0 and braking/plugging s > 1),
** or a user-supplied normalised curve M/M_k over n/n_syn (Frischemeier:
** "use real characteristic, normalized M(n) curves"), see `curve` below.
** The shaft dynamics are the system's (Frischemeier 5.4):
**     (J_AC + J_P) dw/dt = M(w) - M_P,stat - d_P w - M_P,fric  (< M_k)
**
** Power flow.  The air-gap power is P_ag = M w_syn; the shaft gets M w; the
** difference M (w_syn - w) = s P_ag is the rotor copper (slip) loss, >= 0 on
** every branch because M and s have the same sign.  Stator copper, iron and
** stray losses (and the friction and windage that a measured stationary curve
** already contains) are lumped in one stator efficiency eta_s:
**     P_el = P_ag / eta_s   when P_ag >= 0 (motoring),
**     P_el = P_ag * eta_s   when P_ag <  0 (generating: less comes back),
** so that P_el = M w + P_slip + P_stator with every loss >= 0.  A constant
** eta_s makes these losses proportional to the load; a real motor's iron
** loss stays at no load.  That is the price of a stationary-curve model with
** no inner data (Frischemeier 5.4: stator and rotor resistances and
** inductances are not available from manufacturers, the curves are).
**
** The stable operating range is |s| < s_k: there dM/dw < 0.  A load above
** the break-down torque M_k pulls the motor over the peak into stall.
**
** Usage: set the parameters (and `curve` if any), then run eha_params_check
** with eha_motor_induction_desc once: it derives w_syn and, for a curve, its
** peak.  The evaluation functions rely on that and neither allocate nor report.
*/
#ifndef EHA_MOTOR_INDUCTION_H
#define EHA_MOTOR_INDUCTION_H

#include "core/table.h"
#include "model/param.h"

typedef struct eha_motor_induction {
	double sync_speed;        /* w_syn, rad/s (optional: else from frequency and pole pairs) */
	double supply_frequency;  /* f_net, Hz (optional) */
	double pole_pairs;        /* p (optional; needed with supply_frequency) */
	double breakdown_torque;  /* M_k (Kipp torque), N m */
	double breakdown_slip;    /* s_k, in (0, 1) */
	double inertia;           /* rotor inertia J_AC, kg m^2 */
	double stator_efficiency; /* eta_s = P_ag / P_el when motoring */
	/*
	** Optional normalised stationary curve: x = n/n_syn (= w/w_syn), y =
	** M/M_k.  n = 0: Kloss.  The x axis must be strictly increasing and end
	** at exactly 1 (synchronous speed) with y = 0 there; y >= 0 below it and
	** its peak, the break-down point, between 0.9 and 1.1 (it is normalised
	** to M_k).  Above synchronous speed the curve is continued point-
	** symmetrically, M(1 + d) = -M(1 - d), as Kloss's formula is; below the
	** first point it is clamped.  The caller owns the arrays (eha_table1).
	*/
	eha_table1 curve;
	/* derived by the check (not parameters) */
	double w_syn;             /* rad/s */
	double curve_peak_x;      /* n/n_syn of the curve's maximum */
	double curve_peak_y;      /* its M/M_k */
} eha_motor_induction;

extern const eha_component_desc eha_motor_induction_desc;   /* "motor.induction" */

/* the curve's own checks (also run by the component check when curve.n > 0);
   sets curve_peak_x/y */
int eha_induction_check_curve(eha_motor_induction *m, eha_err *err);

/* slip s = 1 - w/w_syn (s > 0 motoring, s < 0 generating, s > 1 reversed) */
static inline double eha_induction_slip(const eha_motor_induction *m, double w)
{
	return 1.0 - w / m->w_syn;
}

/* stationary shaft torque at shaft speed w (rad/s), any w */
double eha_induction_torque(const eha_motor_induction *m, double w);

/* break-down torque (M_k, or M_k times the curve's peak) and the speed where it occurs */
double eha_induction_breakdown_torque(const eha_motor_induction *m);
double eha_induction_breakdown_speed(const eha_motor_induction *m);

/* 1 when w lies beyond the break-down point, on the unstable side
   (|s| > s_k for Kloss, n/n_syn below the curve's peak or above its mirror) */
int eha_induction_beyond_breakdown(const eha_motor_induction *m, double w);

/*
** Power terms at speed w (W).  Each pointer may be NULL.
**   *p_el     electrical input from the network (negative when generating)
**   *p_slip   rotor copper loss M (w_syn - w), >= 0
**   *p_stator stator losses lumped in eta_s, >= 0
** Returns the shaft torque M(w); P_el = M w + P_slip + P_stator exactly.
*/
double eha_induction_power(const eha_motor_induction *m, double w, double *p_el, double *p_slip, double *p_stator);

/* the three terms one by one */
static inline double eha_induction_airgap_power(const eha_motor_induction *m, double w)
{
	return eha_induction_torque(m, w) * m->w_syn;
}
double eha_induction_slip_loss(const eha_motor_induction *m, double w);
double eha_induction_input_power(const eha_motor_induction *m, double w);

/*
** The stable steady-state speed at which the motor delivers the load torque
** t_load (N m; negative: the load drives, generating branch).  Kloss: the
** small-slip root of M(s) = t_load,
**     s = s_k (M_k/M - sqrt((M_k/M)^2 - 1)) = s_k m / (1 + sqrt(1 - m^2)),  m = M/M_k
** (the second form has no cancellation for small loads and gives s = 0 at
** m = 0).  Curve: the crossing nearest synchronous speed on the branch
** between the peak and n_syn.  0 and *w on success; -1 and a message naming
** the component, the load and the break-down torque when |t_load| exceeds it.
*/
int eha_induction_steady_speed(const eha_motor_induction *m, double t_load, double *w, eha_err *err);

/* 0 when |t_load| <= break-down torque, else -1 with the message of steady_speed */
int eha_induction_check_load(const eha_motor_induction *m, double t_load, eha_err *err);

/* dw/dt of the shaft for load torque t_load and extra inertia j_load (pump), Frischemeier 5.4 */
static inline double eha_induction_accel(const eha_motor_induction *m, double w, double t_load, double j_load)
{
	return (eha_induction_torque(m, w) - t_load) / (m->inertia + j_load);
}

#endif
