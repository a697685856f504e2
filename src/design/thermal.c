/*
** thermal.c -- the thermal rating of an EHA (thermal.h, Frischemeier 3.3,
** eqs 5-7).
*/
#include <math.h>
#include <string.h>

#include "design/thermal.h"

/* Frischemeier 3.3, eq 6: the heat to the environment at the mean excess dTheta/2, plus the heat stored */
double eha_thermal_eq6(double alphaA, double c_m, double dtheta, double t_op)
{
	return alphaA * dtheta * t_op / 2.0 + c_m * dtheta;
}

/* Frischemeier 3.3, eq 7 */
double eha_thermal_eq7(double dE, double c_m, double dtheta, double kappa, double alpha_acc, double t_op)
{
	return 2.0 * kappa * (dE - c_m * dtheta) / (alpha_acc * dtheta * t_op);
}

/* eq 6 solved for alpha_EHA A_EHA */
double eha_thermal_alphaA(double dE, double c_m, double dtheta, double t_op)
{
	return 2.0 * (dE - c_m * dtheta) / (dtheta * t_op);
}

/* eq 6 solved for T*_op, the energy fixed */
double eha_thermal_t_spread(double dE, double c_m, double dtheta, double alphaA)
{
	return 2.0 * (dE - c_m * dtheta) / (alphaA * dtheta);
}

/* eq 6 solved for T*_op with dE = P T*_op: P T = alphaA dtheta T / 2 + c_m dtheta */
double eha_thermal_t_reach(double P, double c_m, double dtheta, double alphaA)
{
	double net = P - alphaA * dtheta / 2.0;   /* the power left for heating the actuator */
	return net > 0.0 ? c_m * dtheta / net : INFINITY;
}

static int positive(double v)
{
	return v > 0.0 && isfinite(v);
}

int eha_thermal_check(const eha_thermal_in *in, eha_err *err)
{
	if (in->n < 1 || in->points == NULL)
		return eha_err_set(err, "thermal: the duty list is empty: eq 5 needs at least one operating point");
	for (int i = 0; i < in->n; i++) {
		const eha_thermal_point *p = &in->points[i];
		if (!isfinite(p->dE))
			return eha_err_set(err, "thermal: duty point %d: its energy dE = %g J must be finite", i + 1, p->dE);
		if (!positive(p->t_op))
			return eha_err_set(err, "thermal: duty point %d: its operating time T_op = %g s must be > 0 and finite",
			                   i + 1, p->t_op);
	}
	if (!positive(in->theta_env))
		return eha_err_set(err, "thermal: theta_env_max = %g K must be > 0 K and finite", in->theta_env);
	if (!(in->theta_fluid > in->theta_env) || !isfinite(in->theta_fluid))
		return eha_err_set(err, "thermal: theta_fluid_max = %g K (%.2f degC) must be above theta_env_max = %g K "
		                   "(%.2f degC) (accepted: theta_fluid_max > theta_env_max; eq 6's dTheta_min = %g K)",
		                   in->theta_fluid, in->theta_fluid - 273.15, in->theta_env, in->theta_env - 273.15,
		                   in->theta_fluid - in->theta_env);
	if (!(in->kappa > 0.0 && in->kappa <= 1.0))
		return eha_err_set(err, "thermal: kappa_loss = %g is out of range (accepted: (0, 1], the accumulator's share "
		                   "of the heat given to the environment)", in->kappa);
	if (!positive(in->alpha_acc))
		return eha_err_set(err, "thermal: alpha_acc = %g W/(m^2 K) is out of range (accepted: > 0 and finite)",
		                   in->alpha_acc);
	if (!positive(in->c_f))
		return eha_err_set(err, "thermal: c_f = %g J/(kg K) is out of range (accepted: > 0 and finite)", in->c_f);
	if (!positive(in->mass))
		return eha_err_set(err, "thermal: mass = %g kg is out of range (accepted: > 0 and finite)", in->mass);
	if (!isnan(in->t_op) && !positive(in->t_op))
		return eha_err_set(err, "thermal: t_op = %g s is out of range (accepted: > 0 and finite)", in->t_op);
	/* a design is both of alpha_EHA and A_EHA: one alone is a forgotten field, not a choice */
	if (isnan(in->alpha_eha) != isnan(in->area_eha))
		return eha_err_set(err, "thermal: alpha_eha and area_eha come together (eq 6's alpha_EHA A_EHA): %s is "
		                   "missing", isnan(in->alpha_eha) ? "alpha_eha" : "area_eha");
	if (!isnan(in->alpha_eha) && !positive(in->alpha_eha))
		return eha_err_set(err, "thermal: alpha_eha = %g W/(m^2 K) is out of range (accepted: > 0 and finite)",
		                   in->alpha_eha);
	if (!isnan(in->area_eha) && !positive(in->area_eha))
		return eha_err_set(err, "thermal: area_eha = %g m^2 is out of range (accepted: > 0 and finite)", in->area_eha);
	return 0;
}

int eha_thermal_rate(const eha_thermal_in *in, eha_thermal *o, eha_thermal_pt_out *pt, eha_err *err)
{
	memset(o, 0, sizeof *o);
	o->reach_point = -1;
	if (eha_thermal_check(in, err) < 0)
		return -1;
	/* eq 5: the largest dissipated energy; the first of equal ones */
	o->worst = 0;
	for (int i = 1; i < in->n; i++)
		if (in->points[i].dE > in->points[o->worst].dE)
			o->worst = i;
	o->dE_max = in->points[o->worst].dE;
	o->dtheta = in->theta_fluid - in->theta_env;
	/* T*_op: given, or the worst point's own time (its energy is dissipated over it) */
	o->t_op = isnan(in->t_op) ? in->points[o->worst].t_op : in->t_op;
	const double c_m = in->c_f * in->mass;
	o->heat_capacity = c_m * o->dtheta;
	o->bracket = o->dE_max - o->heat_capacity;
	/* bracket <= 0: the heat capacity alone keeps the worst cycle below Theta_fluid,max */
	o->self_sufficient = o->bracket <= 0.0;
	o->area_acc = o->self_sufficient ? 0.0 : eha_thermal_eq7(o->dE_max, c_m, o->dtheta, in->kappa, in->alpha_acc, o->t_op);
	o->alphaA_req = o->self_sufficient ? 0.0 : eha_thermal_alphaA(o->dE_max, c_m, o->dtheta, o->t_op);
	o->has_design = !isnan(in->alpha_eha);
	o->t_reach = INFINITY;
	if (o->has_design) {
		o->alphaA = in->alpha_eha * in->area_eha;
		o->E_cap = eha_thermal_eq6(o->alphaA, c_m, o->dtheta, o->t_op);
		o->theta_end = in->theta_env + o->dE_max / (o->alphaA * o->t_op / 2.0 + c_m);
		o->t_spread = o->self_sufficient ? 0.0 : eha_thermal_t_spread(o->dE_max, c_m, o->dtheta, o->alphaA);
		o->p_carry = o->alphaA * o->dtheta / 2.0;
	}
	for (int i = 0; i < in->n; i++) {
		double P = in->points[i].dE / in->points[i].t_op;
		double tr = o->has_design ? eha_thermal_t_reach(P, c_m, o->dtheta, o->alphaA) : NAN;
		if (pt != NULL)
			pt[i] = (eha_thermal_pt_out){ P, tr };
		if (o->has_design && tr < o->t_reach) {
			o->t_reach = tr;
			o->reach_point = i;
		}
	}
	return 0;
}
