/*
** controller.h -- position controllers.
**
** pi: the EHA study's controller (Fig. 4): the position error e = x_ref - x
** goes through a PI law u = kp e + ki * integral(e), and the flow gain turns
** u into a flow demand q = flow_gain * u (5.33e-3 m^2/s in the paper).  The
** actuator then asks the pump's inverse speed map for the speed that delivers
** q at the present pressure.  Anti-windup by conditional integration: the
** integral holds while the motor command is at its limit and the error would
** drive it further.
*/
#ifndef EHA_CONTROLLER_H
#define EHA_CONTROLLER_H

#include "model/param.h"

typedef struct eha_pi {
	double kp, ki;        /* proportional (1) and integral (1/s) gains */
	double flow_gain;     /* m^2/s: flow demand per metre of controller output */
	double anti_windup;   /* 1: conditional integration, 0: none */
} eha_pi;

extern const eha_component_desc eha_pi_desc;

#endif
