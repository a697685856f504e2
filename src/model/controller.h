/*
** controller.h -- position controllers: P, PI and PID with an output stage.
**
** The law works on the position error e = x_ref - x (m):
**     u = kp e + ki integral(e) + kd de/dt + k_ff dx_ref/dt,   |u| <= output_max
** with de/dt = dx_ref/dt - v taken from the measured rod velocity, so the
** derivative needs no filter state.  u is in metres; the output stage turns
** it into what the actuator's drive takes, through exactly one gain:
**     flow_gain          m^2/s      a flow demand q = flow_gain u, which the
**                                   actuator turns into a speed (inverse pump
**                                   map, EHA study Fig. 4) or a displacement
**     speed_gain         1/s        a motor speed command (rad/s per m)
**     voltage_gain       V/m        a motor voltage (Frischemeier 5.3:
**                                   U = K_DC (w - x))
**     displacement_gain  m^3/(rad m) a servopump displacement (Frischemeier
**                                   5.2: V_g,soll = K_Vg (w - x))
** Anti-windup by conditional integration: the integral holds while the
** output (or the drive's command behind it) is at its limit and the error
** would drive it further.
*/
#ifndef EHA_CONTROLLER_H
#define EHA_CONTROLLER_H

#include "model/param.h"

typedef struct eha_pid {
	double kp, ki, kd;        /* 1, 1/s, s */
	double feedforward;       /* k_ff, s: command-velocity feedforward */
	double output_max;        /* m; NAN: no limit of its own */
	double anti_windup;       /* 1: conditional integration, 0: none */
	double flow_gain;         /* m^2/s   } exactly one of these */
	double speed_gain;        /* 1/s     } is given (NAN otherwise) */
	double voltage_gain;      /* V/m     } */
	double displacement_gain; /* m^2/rad } */
	double sample_rate;       /* Hz, discrete (Lua) controllers only */
	double deadband;          /* m: errors within it count as zero (0: none) */
} eha_pid;

typedef enum eha_ctrl_output {
	EHA_CTRL_FLOW, EHA_CTRL_SPEED, EHA_CTRL_VOLTAGE, EHA_CTRL_DISPLACEMENT
} eha_ctrl_output;

extern const eha_component_desc eha_p_desc, eha_pi_desc, eha_pid_desc, eha_ctrl_lua_desc;

/*
** The error the law acts on: zero within +-deadband, e -+ deadband outside
** (continuous, so the solver sees no jump).  A deadband of the order of the
** position sensor's resolution stops the limit cycle a PI loop hunts in
** against static friction, as a real controller's quantised measurement
** does.
*/
static inline double eha_pid_error(const eha_pid *c, double e)
{
	double d = c->deadband;
	if (!(d > 0.0))
		return e;
	return e > d ? e - d : e < -d ? e + d : 0.0;
}

/* which output gain is given, and its value */
eha_ctrl_output eha_pid_output(const eha_pid *c, double *gain);
/* the output gain's name, "flow_gain", ... */
const char *eha_ctrl_output_name(eha_ctrl_output o);

#endif
