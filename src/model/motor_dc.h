/*
** motor_dc.h -- the brushless DC motor with its PWM power stage, as a
** voltage-controlled DC machine (Frischemeier 5.3, the EHA-SM drive):
**     (J_DC + J_P) dw/dt = K_M I - T_pump - (d_DC + d_P) w - (M_DC + M_P) sign(w)
**     L dI/dt           = U - R I - K_M w
**     T_PWM dU/dt + U   = U_cmd,   |U_cmd| <= U_max
**     P_DC              = U I / eta_PWM   (motoring; U I eta_PWM regenerating)
** One constant K_M serves as torque and back-EMF constant: in SI units
** (N m/A = V s/rad) the two are the same number for an ideal machine, which
** is what energy conservation between the electrical and the mechanical side
** requires (Frischemeier: "K_ind can be assumed to be of the same size as
** K_M").  Movement starts only when |K_M I - T_pump| exceeds the break-away
** torque of motor and pump; the stick/slip switching is the system's (roots).
**
** Current limit: a PWM drive limits its current.  Quasi-statically, the
** winding current stays within +-i_max while the commanded voltage stays
** within K_M w +- R i_max, so the command is clamped to that band (and to
** +-U_max) before the PWM lag; without it a voltage step into a stalled
** motor would draw U/R, hundreds of amperes.
*/
#ifndef EHA_MOTOR_DC_H
#define EHA_MOTOR_DC_H

#include "model/param.h"

typedef struct eha_motor_dc {
	double k_m;          /* torque = back-EMF constant, N m/A = V s/rad */
	double resistance;   /* winding resistance R, Ohm */
	double inductance;   /* winding inductance L, H */
	double inertia;      /* rotor inertia J_DC, kg m^2 */
	double viscous;      /* d_DC, N m s/rad */
	double friction;     /* Coulomb torque M_DC,fric, N m */
	double breakaway;    /* static torque of motor (pump's added by the system), N m */
	double t_pwm;        /* PWM lag time constant, s */
	double u_max;        /* voltage limit, V */
	double i_max;        /* current limit of the drive, A (NAN: none) */
	double eta_pwm;      /* power stage efficiency */
} eha_motor_dc;

extern const eha_component_desc eha_motor_dc_desc;

/* the voltage command after the limit */
static inline double eha_motor_dc_limit(const eha_motor_dc *m, double u_cmd)
{
	return u_cmd > m->u_max ? m->u_max : u_cmd < -m->u_max ? -m->u_max : u_cmd;
}

/* the voltage command within the current limit at speed w */
static inline double eha_motor_dc_current_limit(const eha_motor_dc *m, double u_cmd, double w)
{
	if (!(m->i_max > 0.0))
		return u_cmd;
	double emf = m->k_m * w, band = m->resistance * m->i_max;
	return u_cmd > emf + band ? emf + band : u_cmd < emf - band ? emf - band : u_cmd;
}

/* dI/dt at voltage u, current i, speed w */
static inline double eha_motor_dc_current_rate(const eha_motor_dc *m, double u, double i, double w)
{
	return (u - m->resistance * i - m->k_m * w) / m->inductance;
}

/* electrical input power of the power stage for the terminal power u*i */
static inline double eha_motor_dc_input(const eha_motor_dc *m, double ui)
{
	return ui >= 0.0 ? ui / m->eta_pwm : ui * m->eta_pwm;
}

#endif
