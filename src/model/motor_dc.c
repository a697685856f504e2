/*
** motor_dc.c -- the DC motor's parameter table (see motor_dc.h).
*/
#include "model/motor_dc.h"

#include <math.h>

static int dc_check(void *obj, eha_err *err)
{
	eha_motor_dc *m = obj;
	if (isnan(m->breakaway))
		m->breakaway = m->friction;
	if (m->breakaway < m->friction)
		return eha_err_set(err, "motor.dc: 'breakaway' = %g N m must be >= 'friction' = %g N m "
		                   "(the static torque cannot be below the sliding one)", m->breakaway, m->friction);
	return 0;
}

static const eha_param dc_params[] = {
	{ "k_m", &EHA_DIM_FLUX, offsetof(eha_motor_dc, k_m), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "N m/A", "torque constant, also the back-EMF constant in V s/rad" },
	{ "resistance", &EHA_DIM_RESISTANCE, offsetof(eha_motor_dc, resistance), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "Ohm", "winding resistance" },
	{ "inductance", &EHA_DIM_INDUCTANCE, offsetof(eha_motor_dc, inductance), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "H", "winding inductance" },
	{ "inertia", &EHA_DIM_INERTIA, offsetof(eha_motor_dc, inertia), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "kg m^2", "rotor inertia" },
	{ "viscous", &EHA_DIM_ROT_DAMPING, offsetof(eha_motor_dc, viscous), 0.0, 0, INFINITY,
	  0, "N m s", "viscous friction coefficient d_DC" },
	{ "friction", &EHA_DIM_TORQUE, offsetof(eha_motor_dc, friction), 0.0, 0, INFINITY,
	  0, "N m", "Coulomb friction torque M_DC,fric" },
	{ "breakaway", &EHA_DIM_TORQUE, offsetof(eha_motor_dc, breakaway), 0, 0, INFINITY,
	  EHA_P_OPTIONAL, "N m", "static (break-away) torque (default: friction)" },
	{ "t_pwm", &EHA_DIM_TIME, offsetof(eha_motor_dc, t_pwm), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "s", "time constant of the PWM stage as a first-order lag" },
	{ "u_max", &EHA_DIM_VOLTAGE, offsetof(eha_motor_dc, u_max), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "V", "voltage limit of the PWM stage" },
	{ "i_max", &EHA_DIM_CURRENT, offsetof(eha_motor_dc, i_max), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "A", "current limit of the drive (default: none)" },
	/* Frischemeier names eta_PWM but gives no value; 0.97 is typical of a
	   MOSFET/IGBT PWM stage of a few kW at rated load */
	{ "eta_pwm", &EHA_DIM_NONE, offsetof(eha_motor_dc, eta_pwm), 0.97, 0, 1,
	  EHA_P_LO_OPEN, "", "efficiency of the PWM stage" },
};

const eha_component_desc eha_motor_dc_desc = {
	"motor.dc", dc_params, EHA_NPARAMS(dc_params), sizeof(eha_motor_dc), dc_check
};
