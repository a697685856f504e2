/*
** line.c -- pipeline pressure drop (Yang 2024 eqs 1-10), see line.h.
**
** Choices, and why:
**  - Blasius coefficient 0.316, as Yang's eq 2 prints it (the textbook value
**    is 0.3164; the difference is 0.13 %).
**  - Transition bridge from Re 2300 (Yang eq 2) to Re 4000: the classic
**    upper end of the transitional range of pipe flow (the "critical zone" of
**    the Moody chart, 2000-4000).  The bridge interpolates F = lambda Re^2,
**    to which the friction drop is proportional (dp_1 = F rho nu^2 l /
**    (2 d^3)), by a cubic Hermite in Re with the slopes of both laws at the
**    ends.  With the defaults its slope stays between 64 and 1.26 times the
**    secant slope, so F is strictly increasing and never below 64 Re.  The
**    component check refuses Re bounds whose bridge would not be monotone.
**  - Filters: Yang names the filter drop P_h4 but gives no law.  A filter
**    element is a porous medium with pore Reynolds numbers far below 1, so
**    its drop follows Darcy's law, proportional to flow and viscosity --
**    which is how filter catalogues scale the element drop they quote at
**    a rated flow and viscosity.  A housing loss coefficient xi_filter
**    (quadratic, like eqs 4-5) can be added.
**  - n_elbows, n_adaptors, n_filters are counts: whole numbers.
**  - Defaults xi_1 = 0.14 (Yang eq 4, Table 1; elbow radius four pipe
**    diameters); no elbows, adaptors or filters unless given.
*/
#include "model/line.h"

#include <math.h>

#define PI 3.14159265358979323846
#define BLASIUS 0.316   /* Yang eq 2 */

static int line_check(void *obj, eha_err *err);

static const eha_param line_params[] = {
	{ "length", &EHA_DIM_LENGTH, offsetof(eha_line, length), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "pipe length l_p (Yang eq 3; Table 1: 10 m each side)" },
	{ "diameter", &EHA_DIM_LENGTH, offsetof(eha_line, diameter), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "inner diameter d_p (Yang eq 1; Table 1: 10 mm pressure, 16 mm return)" },
	{ "re_laminar", &EHA_DIM_NONE, offsetof(eha_line, re_laminar), 2300.0, 100.0, 1e5,
	  0, "", "Reynolds number up to which lambda = 64/Re (Yang eq 2)" },
	{ "re_turbulent", &EHA_DIM_NONE, offsetof(eha_line, re_turbulent), 4000.0, 100.0, 1e6,
	  0, "", "Reynolds number from which lambda = 0.316 Re^-0.25; bridged smoothly in between" },
	{ "n_elbows", &EHA_DIM_NONE, offsetof(eha_line, n_elbows), 0.0, 0, 1e4,
	  EHA_P_INTEGER, "", "number of elbows k_2 (Yang eq 8; Table 1: 6)" },
	{ "xi_elbow", &EHA_DIM_NONE, offsetof(eha_line, xi_elbow), 0.14, 0, INFINITY,
	  0, "", "loss coefficient of one elbow xi_1 (Yang eq 4: 0.14 for a bend radius of 4 d)" },
	{ "n_adaptors", &EHA_DIM_NONE, offsetof(eha_line, n_adaptors), 0.0, 0, 1e4,
	  EHA_P_INTEGER, "", "number of pipe adaptors k_3 (Yang eq 8; Table 1: 4)" },
	{ "adaptor_diameter", &EHA_DIM_LENGTH, offsetof(eha_line, adaptor_diameter), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m", "inner diameter d_a of an adaptor, <= diameter (Table 1: 6 mm, 9.6 mm)" },
	{ "xi_contraction", &EHA_DIM_NONE, offsetof(eha_line, xi_contraction), 0, 0, INFINITY,
	  EHA_P_OPTIONAL, "", "xi_2 of an adaptor (default: Yang eq 6 from (d_a/d_p)^2)" },
	{ "xi_expansion", &EHA_DIM_NONE, offsetof(eha_line, xi_expansion), 0, 0, INFINITY,
	  EHA_P_OPTIONAL, "", "xi_3 of an adaptor (default: Yang eq 7, ((d_p/d_a)^2 - 1)^2)" },
	{ "n_filters", &EHA_DIM_NONE, offsetof(eha_line, n_filters), 0.0, 0, 1e3,
	  EHA_P_INTEGER, "", "number of filters k_4 (Yang eq 8; Table 1: 1)" },
	{ "filter_dp", &EHA_DIM_PRESSURE, offsetof(eha_line, filter_dp), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "Pa", "element pressure drop of one filter at filter_flow (Darcy: linear in flow and viscosity)" },
	{ "filter_flow", &EHA_DIM_FLOW, offsetof(eha_line, filter_flow), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^3/s", "flow at which filter_dp is rated" },
	{ "filter_nu", &EHA_DIM_VISCOSITY_KIN, offsetof(eha_line, filter_nu), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^2/s", "kinematic viscosity at which filter_dp is rated (default: no viscosity scaling)" },
	{ "xi_filter", &EHA_DIM_NONE, offsetof(eha_line, xi_filter), 0.0, 0, INFINITY,
	  0, "", "quadratic loss coefficient of one filter housing, at the pipe velocity" },
};

const eha_component_desc eha_line_desc = {
	.name = "line",
	.family = "line",
	.doc = "hydraulic line: lumped capacitance, resistance and inertance",
	.params = line_params,
	.nparams = EHA_NPARAMS(line_params),
	.size = sizeof(eha_line),
	.check = line_check,
};

/* ------------------------------------------------------------- the laws */

double eha_line_xi_contraction(double r)
{
	/* Yang eq 6 */
	if (r <= 0.4) return 0.42;
	if (r <= 0.6) return 0.35;
	if (r <= 0.8) return 0.25;
	return 0.15;
}

double eha_line_xi_expansion(double r)
{
	/* Yang eq 7: ((d_p/d_a)^2 - 1)^2 */
	double k = 1.0 / r - 1.0;
	return k * k;
}

/* the bridge's Hermite data: F and dF/dRe at both ends */
static void bridge_ends(const eha_line *l, double *f1, double *m1, double *f2, double *m2)
{
	double r1 = l->re_laminar, r2 = l->re_turbulent;
	*f1 = 64.0 * r1;
	*m1 = 64.0;
	*f2 = BLASIUS * pow(r2, 1.75);
	*m2 = 1.75 * BLASIUS * pow(r2, 0.75);
}

double eha_line_friction_number(const eha_line *l, double re, double *slope)
{
	double F, dF;
	if (re <= l->re_laminar) {
		F = 64.0 * re;                       /* lambda = 64/Re */
		dF = 64.0;
	} else if (re >= l->re_turbulent) {
		double q = pow(re, 0.75);            /* lambda = 0.316 Re^-0.25 */
		F = BLASIUS * q * re;
		dF = 1.75 * BLASIUS * q;
	} else {
		double f1, m1, f2, m2, h = l->re_turbulent - l->re_laminar;
		bridge_ends(l, &f1, &m1, &f2, &m2);
		double t = (re - l->re_laminar) / h, t2 = t * t, t3 = t2 * t;
		F = (2 * t3 - 3 * t2 + 1) * f1 + (t3 - 2 * t2 + t) * h * m1
		  + (-2 * t3 + 3 * t2) * f2 + (t3 - t2) * h * m2;
		dF = ((6 * t2 - 6 * t) * f1 + (3 * t2 - 4 * t + 1) * h * m1
		    + (-6 * t2 + 6 * t) * f2 + (3 * t2 - 2 * t) * h * m2) / h;
	}
	if (slope)
		*slope = dF;
	return F;
}

static double xi2(const eha_line *l)
{
	if (!isnan(l->xi_contraction))
		return l->xi_contraction;
	double r = l->adaptor_diameter / l->diameter;
	return eha_line_xi_contraction(r * r);
}

static double xi3(const eha_line *l)
{
	if (!isnan(l->xi_expansion))
		return l->xi_expansion;
	double r = l->adaptor_diameter / l->diameter;
	return eha_line_xi_expansion(r * r);
}

/* linear filter coefficient, Pa s/m^3 (0 when no element drop is given) */
static double filter_linear(const eha_line *l, double nu)
{
	if (l->n_filters <= 0.0 || isnan(l->filter_dp))
		return 0.0;
	double scale = isnan(l->filter_nu) ? 1.0 : nu / l->filter_nu;
	return l->n_filters * l->filter_dp / l->filter_flow * scale;
}

void eha_line_dp_parts(const eha_line *l, double nu, double rho, double q, eha_line_parts *o)
{
	double d = l->diameter, s = q > 0 ? 1.0 : q < 0 ? -1.0 : 0.0;
	double V = 4.0 * q / (PI * d * d);                       /* eq 1 */
	double re = fabs(V) * d / nu;
	double dyn = 0.5 * rho * V * fabs(V);                     /* rho V|V|/2 */
	double F = eha_line_friction_number(l, re, NULL);
	o->velocity = V;
	o->re = re;
	o->lambda = re > 0.0 ? F / (re * re) : INFINITY;
	o->friction = s * F * rho * nu * nu * l->length / (2.0 * d * d * d);   /* eq 3 */
	o->elbows = l->n_elbows * l->xi_elbow * dyn;                             /* eq 4 */
	o->adaptors = l->n_adaptors > 0.0 ? l->n_adaptors * (xi2(l) + xi3(l)) * dyn : 0.0;   /* eq 5 */
	o->filters = filter_linear(l, nu) * q + l->n_filters * l->xi_filter * dyn;
	o->total = o->friction + o->elbows + o->adaptors + o->filters;            /* eq 8 */
}

double eha_line_dp(const eha_line *l, double nu, double rho, double q, double *ddp_dq)
{
	double d = l->diameter, A = 0.25 * PI * d * d, aq = fabs(q);
	double re = aq * d / (A * nu), dF;
	double F = eha_line_friction_number(l, re, &dF);
	double cf = rho * nu * nu * l->length / (2.0 * d * d * d);       /* dp_1 = cf F(Re) */
	double kq = l->n_elbows * l->xi_elbow
	          + (l->n_adaptors > 0.0 ? l->n_adaptors * (xi2(l) + xi3(l)) : 0.0)
	          + l->n_filters * l->xi_filter;                         /* sum of xi */
	double c2 = kq * 0.5 * rho / (A * A);                            /* sum xi rho V^2/2 = c2 q^2 */
	double c1 = filter_linear(l, nu);
	if (ddp_dq)
		*ddp_dq = cf * dF * d / (A * nu) + 2.0 * c2 * aq + c1;
	double mag = cf * F + c2 * aq * aq + c1 * aq;
	return q < 0 ? -mag : mag;
}

double eha_line_power(const eha_line *l, double nu, double rho, double q)
{
	return eha_line_dp(l, nu, rho, q, NULL) * q;
}

double eha_line_volume(const eha_line *l)
{
	return 0.25 * PI * l->diameter * l->diameter * l->length;
}

/*
** Inverse of the odd, strictly increasing dp(q).  Each term of dp is
** increasing and >= 0 for q >= 0, so the flow at which any one term alone
** reaches |dp| bounds the answer from above; the laminar one is used first
** and the bracket widened if the bridge is below 64 Re (user Re bounds).
** Then Newton from the upper end, falling back to bisection whenever a
** step leaves the bracket or does not halve it.
*/
double eha_line_flow(const eha_line *l, double nu, double rho, double dp)
{
	if (isnan(dp))
		return NAN;
	if (dp == 0.0)
		return 0.0;
	double target = fabs(dp), sgn = dp < 0 ? -1.0 : 1.0, slope;
	if (isinf(target))
		return sgn * INFINITY;
	eha_line_dp(l, nu, rho, 0.0, &slope);                 /* laminar + filter slope at 0 */
	double lo = 0.0, hi = target / slope;
	{
		double d = l->diameter, A = 0.25 * PI * d * d;
		double kq = l->n_elbows * l->xi_elbow
		          + (l->n_adaptors > 0.0 ? l->n_adaptors * (xi2(l) + xi3(l)) : 0.0)
		          + l->n_filters * l->xi_filter;
		if (kq > 0.0) {
			double qq = A * sqrt(2.0 * target / (kq * rho));   /* quadratic terms alone */
			if (qq < hi)
				hi = qq;
		}
	}
	for (int k = 0; k < 2100 && eha_line_dp(l, nu, rho, hi, NULL) < target; k++) {
		lo = hi;
		hi *= 2.0;
		if (isinf(hi))
			return sgn * hi;
	}
	double x = hi;
	for (int it = 0; it < 200; it++) {
		double g, f = eha_line_dp(l, nu, rho, x, &g) - target;
		if (f == 0.0)
			return sgn * x;
		if (f > 0.0)
			hi = x;
		else
			lo = x;
		double xn = x - f / g;
		double width = hi - lo;
		if (!(xn > lo && xn < hi) || fabs(xn - x) > 0.5 * width)
			xn = 0.5 * (lo + hi);
		if (fabs(xn - x) <= 1e-14 * xn || width <= 1e-14 * hi)
			return sgn * xn;
		x = xn;
	}
	return sgn * x;
}

/* --------------------------------------------------------------- checks */

static int whole(const char *name, double v, eha_err *err)
{
	if (v != floor(v))
		return eha_err_set(err, "line: parameter '%s' = %g is a count and must be a whole number", name, v);
	return 0;
}

static int line_check(void *obj, eha_err *err)
{
	eha_line *l = obj;
	if (whole("n_elbows", l->n_elbows, err) < 0 || whole("n_adaptors", l->n_adaptors, err) < 0 ||
	    whole("n_filters", l->n_filters, err) < 0)
		return -1;
	if (!(l->re_turbulent > l->re_laminar))
		return eha_err_set(err, "line: parameter 're_turbulent' = %g is out of range (accepted: > re_laminar = %g)",
		                   l->re_turbulent, l->re_laminar);
	/* the bridge must increase: slope of the normalised Hermite > 0 on [0, 1] */
	{
		double f1, m1, f2, m2, h = l->re_turbulent - l->re_laminar;
		bridge_ends(l, &f1, &m1, &f2, &m2);
		double S = (f2 - f1) / h;
		int ok = S > 0.0;
		if (ok) {
			double a = m1 / S, b = m2 / S;
			/* p'(t) = a + (6 - 4a - 2b) t + (3a + 3b - 6) t^2 */
			double c0 = a, c1 = 6 - 4 * a - 2 * b, c2 = 3 * a + 3 * b - 6;
			double mn = a < b ? a : b;
			if (c2 > 0.0) {
				double tv = -c1 / (2 * c2);
				if (tv > 0.0 && tv < 1.0) {
					double pv = c0 + c1 * tv + c2 * tv * tv;
					if (pv < mn) mn = pv;
				}
			}
			ok = mn > 0.0;
		}
		if (!ok)
			return eha_err_set(err, "line: re_laminar = %g and re_turbulent = %g do not allow a monotone laminar-turbulent "
			                   "transition (the Blasius drop at re_turbulent must exceed the laminar drop at re_laminar "
			                   "by enough: keep re_turbulent >= 1190 and not far below re_laminar)",
			                   l->re_laminar, l->re_turbulent);
	}
	if (l->n_adaptors > 0.0) {
		int have = !isnan(l->xi_contraction) && !isnan(l->xi_expansion);
		if (isnan(l->adaptor_diameter) && !have)
			return eha_err_set(err, "line: %g adaptors need 'adaptor_diameter' (in m), or both 'xi_contraction' and 'xi_expansion'",
			                   l->n_adaptors);
	}
	if (!isnan(l->adaptor_diameter) && l->adaptor_diameter > l->diameter)
		return eha_err_set(err, "line: parameter 'adaptor_diameter' = %g m is larger than 'diameter' = %g m: Yang's adaptor "
		                   "(eqs 5-7) narrows the pipe and widens it again (accepted: <= %g m)",
		                   l->adaptor_diameter, l->diameter, l->diameter);
	if (!isnan(l->filter_dp) != !isnan(l->filter_flow))
		return eha_err_set(err, "line: give 'filter_dp' together with 'filter_flow' (the flow at which it is rated)");
	if (!isnan(l->filter_nu) && isnan(l->filter_dp))
		return eha_err_set(err, "line: 'filter_nu' needs 'filter_dp' and 'filter_flow'");
	if (l->n_filters > 0.0 && isnan(l->filter_dp) && !(l->xi_filter > 0.0))
		return eha_err_set(err, "line: %g filters need 'filter_dp' with 'filter_flow', or 'xi_filter'", l->n_filters);
	return 0;
}
