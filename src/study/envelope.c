/*
** envelope.c -- the motor's envelope of a built actuator (envelope.h).  The
** curves are the motor kind's operations; this file only finds the parts
** and maps the operating points through the pump and the cylinder.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/cylinder.h"
#include "model/motor_ops.h"
#include "model/pump_ops.h"
#include "model/registry.h"
#include "study/envelope.h"
#include "system/system.h"

/*
** Any positive viscosity for reading the displacement: only D of the pump
** point is used, and a zero one would make a gear pump's leakage 0/0.
** 10 mPa s is an aviation oil near its working temperature.
*/
#define MU_ANY 0.01

/* the pump's displacement at full stroke (a servopump's largest), NAN without one */
static double pump_displacement(const eha_system *sys)
{
	const eha_component_desc *kind = NULL;
	const void *pump = sys->cls->component(sys, "pump", &kind);
	const eha_pump_ops *ops = eha_kind_ops(kind, "pump");
	if (pump == NULL || ops == NULL)
		return NAN;
	eha_pump_point pt;
	ops->eval(pump, 1.0, 0.0, 1.0, 1.0, MU_ANY, &pt);
	return pt.D;
}

/* the cylinder's extending area, NAN without one */
static double cylinder_area(const eha_system *sys)
{
	const eha_component_desc *kind = NULL;
	const void *cyl = sys->cls->component(sys, "cylinder", &kind);
	return cyl != NULL && kind == &eha_cylinder_desc ? ((const eha_cylinder *)cyl)->area : NAN;
}

/* the kind has every operation the envelope calls */
static int has_envelope(const eha_motor_ops *ops)
{
	return ops != NULL && ops->torque_range && ops->peak_torque && ops->speed_max && ops->describe;
}

int eha_envelope_from_system(eha_envelope *e, const eha_system *sys, eha_err *err)
{
	memset(e, 0, sizeof *e);
	e->shape = EHA_ENV_NONE;
	e->kind = "";
	e->displacement = e->area = NAN;
	e->continuous = 0;   /* no model carries a thermal rating (envelope.h) */
	if (sys == NULL || sys->cls == NULL)
		return eha_err_set(err, "no actuator");
	/* an architecture that exposes no components (yet) has no motor to show */
	if (sys->cls->component == NULL)
		return eha_err_set(err, "no motor in this architecture");
	e->displacement = pump_displacement(sys);
	e->area = cylinder_area(sys);

	const eha_component_desc *kind = NULL;
	const void *motor = sys->cls->component(sys, "motor", &kind);
	if (motor == NULL || kind == NULL)
		return eha_err_set(err, "no motor in this architecture");
	e->kind = kind->name;
	const eha_motor_ops *ops = eha_kind_ops(kind, "motor");
	if (!has_envelope(ops))
		return eha_err_set(err, "motor kind '%s' has no limit curves", kind->name);
	e->ops = ops;
	e->motor = motor;
	e->shape = ops->speed_source ? EHA_ENV_SPEED : ops->input == EHA_MOTOR_FIXED ? EHA_ENV_CURVE : EHA_ENV_LIMITS;
	return 0;
}

int eha_envelope_torque_range(const eha_envelope *e, double w, double *lo, double *hi)
{
	if (e->ops == NULL) {
		*lo = *hi = NAN;
		return -1;
	}
	return e->ops->torque_range(e->motor, w, lo, hi);
}

double eha_envelope_peak_torque(const eha_envelope *e)
{
	return e->ops ? e->ops->peak_torque(e->motor) : NAN;
}

double eha_envelope_speed_max(const eha_envelope *e)
{
	return e->ops ? e->ops->speed_max(e->motor) : NAN;
}

const char *eha_envelope_describe(const eha_envelope *e, char *buf, size_t n)
{
	if (e->ops)
		return e->ops->describe(e->motor, buf, n);
	snprintf(buf, n, "no motor%s%s", e->kind[0] ? ": " : "", e->kind);
	return buf;
}

int eha_envelope_op_motor(const eha_envelope *e, double force, double velocity, double *torque, double *speed)
{
	double D = e->displacement, A = e->area;
	if (!(D > 0.0) || !(A > 0.0) || !isfinite(D) || !isfinite(A)) {
		*torque = *speed = NAN;
		return -1;
	}
	*torque = D * force / A;
	*speed = A * velocity / D;
	return 0;
}
