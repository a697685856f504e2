/*
** analytic.c -- Yang's hydraulic natural frequency, damping and velocity
** gain from the actuator's own parameters (see analytic.h).
*/
#include <math.h>
#include <string.h>

#include "model/cylinder.h"
#include "model/fluid.h"
#include "model/load.h"
#include "model/pump_ops.h"
#include "model/registry.h"
#include "model/servovalve_ops.h"
#include "model/supply_ops.h"
#include "study/analytic.h"
#include "system/system.h"

/* the part in slot of kind family (NULL when the architecture has none) */
static const void *part(const eha_system *sys, const char *slot, const eha_component_desc **kind)
{
	*kind = NULL;
	return sys->cls->component ? sys->cls->component(sys, slot, kind) : NULL;
}

/* a pump's leakage coefficient -dq/dp at rest: its gap flow (1 bar either way; laminar, linear in dp) */
static double pump_leakage(const eha_pump_ops *ops, const void *pump, double mu)
{
	const double h = 1e5;
	eha_pump_point up, down;
	ops->eval(pump, 0.0, h, 1.0, 0.0, mu, &up);
	ops->eval(pump, 0.0, -h, 1.0, 0.0, mu, &down);
	return -(up.q - down.q) / (2.0 * h);
}

/* a servo valve's -dq_L/dp_L at null with the supply's nominal rise, q_L = (q_A - q_B)/2 */
static double valve_kc(const eha_servovalve_ops *ops, const void *valve, double rho, double ps)
{
	const double h = 1e-3 * ps;
	eha_servovalve_flows up, down;
	ops->flows(valve, rho, 0.0, ps, 0.0, 0.5 * (ps + h), 0.5 * (ps - h), &up);
	ops->flows(valve, rho, 0.0, ps, 0.0, 0.5 * (ps - h), 0.5 * (ps + h), &down);
	double ql_up = 0.5 * (up.q_a - up.q_b), ql_down = 0.5 * (down.q_a - down.q_b);
	return -(ql_up - ql_down) / (2.0 * h);
}

int eha_hydraulic_model_of(const eha_system *sys, eha_hydraulic_model *m, eha_err *err)
{
	const eha_component_desc *kc, *kl, *kf, *kp, *kv, *ks;
	const eha_cylinder *cyl = part(sys, "cylinder", &kc);
	const eha_load *load = part(sys, "load", &kl);
	const eha_fluid *fluid = part(sys, "fluid", &kf);
	memset(m, 0, sizeof *m);
	m->kq = m->kc = m->kv = m->displacement = NAN;
	if (cyl == NULL || load == NULL || fluid == NULL)
		return eha_err_set(err, "%s: no cylinder, load and fluid to form the power element", sys->cls->architecture);
	m->area = cyl->area;
	m->mass = load->mass;
	m->volume = 2.0 * (cyl->dead_volume + cyl->line_volume) + cyl->area * cyl->stroke;   /* at mid-stroke, as eha_cylinder_volumes */
	m->beta = fluid->bulk_modulus;
	const double A = m->area, M = m->mass, V = m->volume, beta = m->beta;

	const void *pump = part(sys, "pump", &kp);
	const void *valve = part(sys, "valve", &kv);
	const eha_pump_ops *pops = eha_kind_ops(kp, "pump");
	const eha_servovalve_ops *vops = eha_kind_ops(kv, "servovalve");
	if (pump != NULL && pops != NULL) {
		/* the oil's viscosity at its temperature: a gear pump's gap flow needs it, the others ignore it */
		const eha_component_desc *kvis;
		const eha_viscosity *visc = part(sys, "viscosity", &kvis);
		double nu, mu = visc ? eha_viscosity_eval(visc, visc->temperature, fluid->density, &nu) : NAN;
		if (!(mu > 0.0))
			return eha_err_set(err, "%s: no viscosity for the pump's leakage", sys->cls->architecture);
		m->formula = "Yang 2024 eqs 40-44 (EHA)";
		eha_pump_point pt;
		pops->eval(pump, 1.0, 0.0, 1.0, 1.0, mu, &pt);
		m->displacement = pt.D;
		/* C_t = C_c + C_p, the pump's C_p = C_ip (gap flow A to B) + C_ep (its case drain) */
		m->leakage = cyl->leakage + cyl->external_leakage + pump_leakage(pops, pump, mu) + pops->drain(pump);
		m->omega_h = sqrt(2.0 * beta * A * A / (M * V));
		m->zeta_h = m->leakage / A * sqrt(beta * M / (2.0 * V));
		m->velocity_gain = pt.D / A;
		m->velocity_gain_unit = "m/s per rad/s";
	} else if (valve != NULL && vops != NULL) {
		const void *supply = part(sys, "supply", &ks);
		const eha_supply_ops *sops = eha_kind_ops(ks, "supply");
		if (supply == NULL || sops == NULL)
			return eha_err_set(err, "%s: a servo valve without a supply", sys->cls->architecture);
		double ps = sops->nominal(supply);
		m->formula = "Yang 2024 eqs 16-20 (CVA)";
		m->kq = vops->flow_gain(valve, fluid->density, ps);
		m->kc = valve_kc(vops, valve, fluid->density, ps);
		m->kv = vops->spool(valve)->command_gain;
		m->leakage = m->kc + cyl->leakage + 0.5 * cyl->external_leakage;            /* K_ct = K_c + C_t1 */
		m->omega_h = sqrt(4.0 * beta * A * A / (M * V));
		m->zeta_h = m->leakage / A * sqrt(beta * M / V);
		m->velocity_gain = m->kq * m->kv / A;
		m->velocity_gain_unit = "m/s per V";
	} else
		return eha_err_set(err, "%s: neither a pump nor a servo valve meters the flow", sys->cls->architecture);
	m->f_h = m->omega_h / (2.0 * 3.14159265358979323846);
	return 0;
}
