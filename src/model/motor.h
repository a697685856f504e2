/*
** motor.h -- electric motors seen from the pump shaft.
**
** lag2: the motor and its speed controller as a 2nd-order lag from the
** commanded to the actual speed (EHA study, section 3: wn = 20 rad/s,
** zeta = 1), with the command limited to +-speed_max.  The motor is then a
** speed source: its torque is whatever the pump demands, and the shaft
** power T*w is the input of the power ledger.
*/
#ifndef EHA_MOTOR_H
#define EHA_MOTOR_H

#include "model/param.h"

typedef struct eha_motor_lag2 {
	double wn;          /* natural frequency, rad/s */
	double zeta;        /* damping ratio */
	double speed_max;   /* command limit, rad/s */
} eha_motor_lag2;

extern const eha_component_desc eha_motor_lag2_desc;

/* the command after the speed limit */
static inline double eha_motor_lag2_limit(const eha_motor_lag2 *m, double w_cmd)
{
	return w_cmd > m->speed_max ? m->speed_max : w_cmd < -m->speed_max ? -m->speed_max : w_cmd;
}

/* d(dw/dt)/dt of the lag for speed w, its rate wd and the limited command */
static inline double eha_motor_lag2_accel(const eha_motor_lag2 *m, double w, double wd, double w_lim)
{
	return m->wn * m->wn * (w_lim - w) - 2.0 * m->zeta * m->wn * wd;
}

#endif
