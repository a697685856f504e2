/*
** servovalve.c -- servo valve: spool, linearised flow (Yang eq 16) and the
** orifice law per metering edge.  See servovalve.h.
**
** Chosen values, and why:
**  - cd = 0.61: von Mises' free-streamline result pi/(pi + 2) = 0.611 for a
**    sharp-edged slot at high Reynolds number, the value Merritt (Hydraulic
**    Control Systems, 1967, ch. 5) recommends for spool-valve ports.
**  - dp_transition = 1 bar: at a 1 bar drop the jet velocity sqrt(2 dp/rho)
**    is 15 m/s and an opening of 0.1-1 mm (hydraulic diameter about twice
**    the opening) has a Reynolds number of 200-2000 at 14 mm^2/s, where
**    sharp-edged orifice flow turns laminar.  Above 10 bar the regularised
**    root differs from sqrt by less than 0.25 %, nothing against a 280 bar
**    supply; below it the slope stays finite (C_d A sqrt(2/rho)/sqrt(dp_t)),
**    which BDF's Newton iteration needs.
**  - rated_dp = 70 bar: the rating convention of servo valves (ISO 10770-1)
**    and Yang Table 1's "nominal flow @ 70 bar differential pressure".
**  - leak_dp = 10 MPa: Yang Table 1 quotes the leakage "@ 100 bar".
**  - leak_flow = 0: no leakage unless stated (Yang Table 1: 0.5 L/min).
**  - underlap = 0: a critical-centre valve, the usual servo-valve spool.
**  - the spool has no lag unless one is given: Yang eq 19 treats the valve
**    as a proportional element (its response, <= 10 ms, Table 1/10, is far
**    faster than the cylinder's).
**
** Null flow-pressure coefficient from the leakage (eha_servovalve_linear_kc):
** a centred valve whose four edges all pass the same leakage conductance k
** (q = k sqrt(dp)), ports at p_A = p_s/2 + p_L/2, p_B = p_s/2 - p_L/2:
**   q_A = k sqrt(p_s - p_A) - k sqrt(p_A),   d q_A / d p_A = -k/sqrt(p_s/2) at p_L = 0,
**   q_L = -K_c p_L with K_c = (k/sqrt(p_s/2)) / 2 = k / sqrt(2 p_s),
** and the leakage P -> T is two paths of k sqrt(p_s/2): q_leak = k sqrt(2 p_s).
** Hence K_c0 = q_leak / (2 p_s), with q_leak = leak_flow sqrt(p_s / leak_dp).
*/
#include "model/servovalve.h"

#include <math.h>

#include "model/servovalve_ops.h"

/* spool position per volt: m/V = kg^-1 m^-1 s^3 A */
static const eha_dim DIM_M_PER_V = { -1, -1, 3, 1, 0 };
/* the spool parameters, shared by both models (offsets into the first member) */
#define SPOOL_PARAMS(T) \
	{ "command_gain", &DIM_M_PER_V, offsetof(T, spool.command_gain), 0, 0, INFINITY, \
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m/V", "spool travel per command volt K_v (Yang eq 19; Table 1: 0.5 mm/V)" }, \
	{ "stroke", &EHA_DIM_LENGTH, offsetof(T, spool.stroke), 0, 0, INFINITY, \
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m", "spool travel limit: the spool moves within +-stroke" }, \
	{ "time_constant", &EHA_DIM_TIME, offsetof(T, spool.time_constant), 0, 0, INFINITY, \
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "s", "first-order spool lag (default: none, Yang eq 19)" }, \
	{ "natural_freq", &EHA_DIM_FREQ, offsetof(T, spool.natural_freq), 0, 0, INFINITY, \
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN | EHA_P_ANGULAR, "rad/s", "second-order spool natural frequency (instead of time_constant)" }, \
	{ "damping", &EHA_DIM_NONE, offsetof(T, spool.damping), 0, 0, INFINITY, \
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "", "second-order spool damping ratio (with natural_freq)" }

#define LEAK_PARAMS(T) \
	{ "leak_flow", &EHA_DIM_FLOW, offsetof(T, leak_flow), 0.0, 0, INFINITY, \
	  0, "m^3/s", "internal leakage of the centred valve P -> T at leak_dp (Yang Table 1: 0.5 L/min)" }, \
	{ "leak_dp", &EHA_DIM_PRESSURE, offsetof(T, leak_dp), 10e6, 0, INFINITY, \
	  EHA_P_LO_OPEN, "Pa", "P -> T pressure drop at which leak_flow is rated (Yang Table 1: 100 bar)" }, \
	{ "dp_transition", &EHA_DIM_PRESSURE, offsetof(T, dp_transition), 1e5, 0, INFINITY, \
	  EHA_P_LO_OPEN, "Pa", "laminar regularisation of the orifice law near dp = 0 (numerical)" }

static int spool_check(const char *name, const eha_spool *s, eha_err *err)
{
	int tau = !isnan(s->time_constant), wn = !isnan(s->natural_freq), z = !isnan(s->damping);
	if (tau && wn)
		return eha_err_set(err, "%s: give 'time_constant' (first-order spool) or 'natural_freq' (second order), not both", name);
	if (wn && !z)
		return eha_err_set(err, "%s: 'natural_freq' = %g rad/s needs 'damping' (the second-order spool's damping ratio, > 0)",
		                   name, s->natural_freq);
	if (z && !wn)
		return eha_err_set(err, "%s: 'damping' is only used with 'natural_freq'", name);
	return 0;
}

/* --------------------------------------------------------------- spool */

int eha_spool_order(const eha_spool *s)
{
	return !isnan(s->natural_freq) ? 2 : !isnan(s->time_constant) ? 1 : 0;
}

static double clamp(double x, double m)
{
	return x > m ? m : x < -m ? -m : x;
}

double eha_spool_target(const eha_spool *s, double u)
{
	return clamp(s->command_gain * u, s->stroke);      /* Yang eq 19 */
}

void eha_spool_rhs(const eha_spool *s, double u, const double *y, double *ydot)
{
	double xt = eha_spool_target(s, u);
	switch (eha_spool_order(s)) {
	case 1:
		ydot[0] = (xt - y[0]) / s->time_constant;
		break;
	case 2: {
		double w = s->natural_freq;
		ydot[0] = y[1];
		ydot[1] = w * w * (xt - y[0]) - 2.0 * s->damping * w * y[1];
		break;
	}
	default:
		break;
	}
}

double eha_spool_position(const eha_spool *s, double u, const double *y)
{
	if (eha_spool_order(s) == 0)
		return eha_spool_target(s, u);
	return clamp(y[0], s->stroke);
}

double eha_servovalve_reg_sqrt(double dp, double dpt)
{
	return dp / sqrt(sqrt(dp * dp + dpt * dpt));
}

double eha_servovalve_yang_loss(double ps, double pt, double p1, double p2, double q)
{
	return (ps - pt - fabs(p1 - p2)) * fabs(q);    /* Yang eq 11 */
}

/* -------------------------------------------------- servovalve.linear */

static int linear_check(void *obj, eha_err *err)
{
	eha_servovalve_linear *sv = obj;
	return spool_check("servovalve.linear", &sv->spool, err);
}

static const eha_param linear_params[] = {
	SPOOL_PARAMS(eha_servovalve_linear),
	{ "flow_gain", &EHA_DIM_FLOW_GAIN, offsetof(eha_servovalve_linear, flow_gain), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m^2/s", "flow gain K_q (Yang eq 16; Table 1: 8 L/min per mm)" },
	{ "flow_pressure_coeff", &EHA_DIM_LEAK, offsetof(eha_servovalve_linear, flow_pressure), 0, 0, INFINITY,
	  EHA_P_OPTIONAL, "m^3/(Pa s)", "flow-pressure coefficient K_c (Yang eq 16; default: leak_flow / (2 sqrt(dp_s leak_dp)))" },
	LEAK_PARAMS(eha_servovalve_linear),
};

const eha_component_desc eha_servovalve_linear_desc = {
	.name = "servovalve.linear",
	.family = "servovalve",
	.doc = "servo valve with a linearised flow gain and pressure gain",
	.params = linear_params,
	.nparams = EHA_NPARAMS(linear_params),
	.size = sizeof(eha_servovalve_linear),
	.check = linear_check,
	.ops = &eha_servovalve_linear_ops,
};

double eha_servovalve_linear_kc(const eha_servovalve_linear *sv, double dp_s)
{
	if (!isnan(sv->flow_pressure))
		return sv->flow_pressure;
	if (!(sv->leak_flow > 0.0) || !(dp_s > 0.0))
		return 0.0;
	return sv->leak_flow / (2.0 * sqrt(dp_s * sv->leak_dp));
}

double eha_servovalve_linear_leak(const eha_servovalve_linear *sv, double dp)
{
	/* leak_flow at leak_dp, as sqrt(dp) */
	return sv->leak_flow / sqrt(sv->leak_dp) * eha_servovalve_reg_sqrt(dp, sv->dp_transition);
}

double eha_servovalve_linear_qL(const eha_servovalve_linear *sv, double xv, double ps, double pt, double pa, double pb)
{
	return sv->flow_gain * xv - eha_servovalve_linear_kc(sv, ps - pt) * (pa - pb);   /* Yang eq 16 */
}

void eha_servovalve_linear_flows(const eha_servovalve_linear *sv, double xv, double ps, double pt,
                                 double pa, double pb, eha_servovalve_flows *o)
{
	double qL = eha_servovalve_linear_qL(sv, xv, ps, pt, pa, pb);
	double ql = eha_servovalve_linear_leak(sv, ps - pt);
	for (int i = 0; i < EHA_SV_EDGES; i++)
		o->q[i] = o->loss[i] = 0.0;
	if (qL >= 0.0) {
		o->q[EHA_SV_PA] = o->q[EHA_SV_BT] = qL;
		o->loss[EHA_SV_PA] = (ps - pa) * qL;
		o->loss[EHA_SV_BT] = (pb - pt) * qL;
	} else {
		o->q[EHA_SV_PB] = o->q[EHA_SV_AT] = -qL;
		o->loss[EHA_SV_PB] = (ps - pb) * -qL;
		o->loss[EHA_SV_AT] = (pa - pt) * -qL;
	}
	o->q_a = qL;
	o->q_b = -qL;
	o->q_p = o->q_t = fabs(qL) + ql;
	o->q_leak = ql;
	o->loss_leak = (ps - pt) * ql;
	o->loss_throttle = o->loss[0] + o->loss[1] + o->loss[2] + o->loss[3];
	o->loss_total = o->loss_throttle + o->loss_leak;
}

/* ------------------------------------------------- servovalve.orifice */

static const char *const edge_name[EHA_SV_EDGES] = { "underlap_pa", "underlap_bt", "underlap_pb", "underlap_at" };

/* the per-edge underlap as given (NAN when not) */
static double edge_given(const eha_servovalve_orifice *sv, int edge)
{
	switch (edge) {
	case EHA_SV_PA: return sv->underlap_pa;
	case EHA_SV_BT: return sv->underlap_bt;
	case EHA_SV_PB: return sv->underlap_pb;
	default:        return sv->underlap_at;
	}
}

static double edge_lap(const eha_servovalve_orifice *sv, int edge)
{
	double u = edge_given(sv, edge);
	return isnan(u) ? sv->underlap : u;
}

static int orifice_check(void *obj, eha_err *err)
{
	eha_servovalve_orifice *sv = obj;
	if (spool_check("servovalve.orifice", &sv->spool, err) < 0)
		return -1;
	int w = !isnan(sv->area_gradient), q = !isnan(sv->rated_flow);
	if (!w && !q)
		return eha_err_set(err, "servovalve.orifice: give 'area_gradient' (in m) or 'rated_flow' (in m^3/s, at rated_dp "
		                   "total valve drop)");
	if (w && q)
		return eha_err_set(err, "servovalve.orifice: give 'area_gradient' or 'rated_flow', not both");
	double x = sv->spool.stroke;
	for (int e = 0; e < EHA_SV_EDGES; e++) {
		double u = edge_lap(sv, e);
		const char *nm = isnan(edge_given(sv, e)) ? "underlap" : edge_name[e];
		if (!(u > -x && u < x))
			return eha_err_set(err, "servovalve.orifice: parameter '%s' = %g m is out of range (accepted: -%g .. %g m, "
			                   "strictly inside the spool stroke: an overlap of the whole stroke never opens, an "
			                   "underlap of it never closes)", nm, u, x, x);
	}
	return 0;
}

static const eha_param orifice_params[] = {
	SPOOL_PARAMS(eha_servovalve_orifice),
	{ "cd", &EHA_DIM_NONE, offsetof(eha_servovalve_orifice, cd), 0.61, 0, 1,
	  EHA_P_LO_OPEN, "", "discharge coefficient C_d (0.61: sharp-edged slot, von Mises)" },
	{ "area_gradient", &EHA_DIM_LENGTH, offsetof(eha_servovalve_orifice, area_gradient), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m", "area gradient w: port width per edge (or give rated_flow)" },
	{ "rated_flow", &EHA_DIM_FLOW, offsetof(eha_servovalve_orifice, rated_flow), 0, 0, INFINITY,
	  EHA_P_OPTIONAL | EHA_P_LO_OPEN, "m^3/s", "rated flow at full stroke and rated_dp (Yang Table 1: 24 L/min)" },
	{ "rated_dp", &EHA_DIM_PRESSURE, offsetof(eha_servovalve_orifice, rated_dp), 7e6, 0, INFINITY,
	  EHA_P_LO_OPEN, "Pa", "total valve pressure drop of the rating, both edges (70 bar, ISO 10770-1, Yang Table 1)" },
	{ "underlap", &EHA_DIM_LENGTH, offsetof(eha_servovalve_orifice, underlap), 0.0, -INFINITY, INFINITY,
	  0, "m", "underlap of every edge (> 0 underlap, < 0 overlap, 0 critical centre)" },
	{ "underlap_pa", &EHA_DIM_LENGTH, offsetof(eha_servovalve_orifice, underlap_pa), 0, -INFINITY, INFINITY,
	  EHA_P_OPTIONAL, "m", "underlap of edge P->A (default: underlap)" },
	{ "underlap_bt", &EHA_DIM_LENGTH, offsetof(eha_servovalve_orifice, underlap_bt), 0, -INFINITY, INFINITY,
	  EHA_P_OPTIONAL, "m", "underlap of edge B->T (default: underlap)" },
	{ "underlap_pb", &EHA_DIM_LENGTH, offsetof(eha_servovalve_orifice, underlap_pb), 0, -INFINITY, INFINITY,
	  EHA_P_OPTIONAL, "m", "underlap of edge P->B (default: underlap)" },
	{ "underlap_at", &EHA_DIM_LENGTH, offsetof(eha_servovalve_orifice, underlap_at), 0, -INFINITY, INFINITY,
	  EHA_P_OPTIONAL, "m", "underlap of edge A->T (default: underlap)" },
	LEAK_PARAMS(eha_servovalve_orifice),
};

const eha_component_desc eha_servovalve_orifice_desc = {
	.name = "servovalve.orifice",
	.family = "servovalve",
	.doc = "four-way servo valve as sharp-edged orifices with spool dynamics",
	.params = orifice_params,
	.nparams = EHA_NPARAMS(orifice_params),
	.size = sizeof(eha_servovalve_orifice),
	.check = orifice_check,
	.ops = &eha_servovalve_orifice_ops,
};

double eha_servovalve_orifice_gain(const eha_servovalve_orifice *sv, double rho)
{
	if (!isnan(sv->area_gradient))
		return sv->cd * sv->area_gradient * sqrt(2.0 / rho);
	/* q_r = k x_max sqrt(dp_r / 2): each of the two edges takes half the drop */
	return sv->rated_flow / (sv->spool.stroke * sqrt(0.5 * sv->rated_dp));
}

double eha_servovalve_area_gradient(const eha_servovalve_orifice *sv, double rho)
{
	if (!isnan(sv->area_gradient))
		return sv->area_gradient;
	return sv->rated_flow / (sv->cd * sv->spool.stroke * sqrt(sv->rated_dp / rho));
}

double eha_servovalve_orifice_leak_gain(const eha_servovalve_orifice *sv)
{
	/* centred, A and B blocked: q_leak = 2 k_l sqrt(leak_dp / 2) */
	return sv->leak_flow / sqrt(2.0 * sv->leak_dp);
}

double eha_servovalve_opening(const eha_servovalve_orifice *sv, int edge, double xv)
{
	double s = (edge == EHA_SV_PA || edge == EHA_SV_BT) ? xv : -xv;
	return s + edge_lap(sv, edge);
}

void eha_servovalve_orifice_flows(const eha_servovalve_orifice *sv, double rho, double xv, double ps, double pt,
                                  double pa, double pb, eha_servovalve_flows *o)
{
	double k = eha_servovalve_orifice_gain(sv, rho), kl = eha_servovalve_orifice_leak_gain(sv);
	double dp[EHA_SV_EDGES] = { ps - pa, pb - pt, ps - pb, pa - pt };
	double x = clamp(xv, sv->spool.stroke);
	double qleak[EHA_SV_EDGES];
	o->loss_leak = 0.0;
	for (int e = 0; e < EHA_SV_EDGES; e++) {
		double open = eha_servovalve_opening(sv, e, x);
		double r = eha_servovalve_reg_sqrt(dp[e], sv->dp_transition);
		qleak[e] = kl * r;
		o->q[e] = (k * (open > 0.0 ? open : 0.0)) * r + qleak[e];
		o->loss[e] = dp[e] * o->q[e];
		o->loss_leak += dp[e] * qleak[e];
	}
	o->q_a = o->q[EHA_SV_PA] - o->q[EHA_SV_AT];
	o->q_b = o->q[EHA_SV_PB] - o->q[EHA_SV_BT];
	o->q_p = o->q[EHA_SV_PA] + o->q[EHA_SV_PB];
	o->q_t = o->q[EHA_SV_AT] + o->q[EHA_SV_BT];
	o->q_leak = qleak[EHA_SV_PA] + qleak[EHA_SV_PB];
	o->loss_total = o->loss[0] + o->loss[1] + o->loss[2] + o->loss[3];
	o->loss_throttle = o->loss_total - o->loss_leak;
}

/* ---------------------------------------------------------- operations */

static const eha_spool *linear_spool(const void *valve)
{
	return &((const eha_servovalve_linear *)valve)->spool;
}

static void linear_flows(const void *valve, double rho, double xv, double ps, double pt, double pa, double pb,
                         eha_servovalve_flows *f)
{
	eha_servovalve_linear_flows(valve, xv, ps, pt, pa, pb, f);
}

static int linear_assembly_check(const void *valve, double area_a, double area_b, double rho, eha_err *err)
{
	/* q_L = K_q x_v - K_c p_L into A and out of B (Yang eq 16) conserves volume only when both
	   sides move the same: on a single-rod cylinder the mean pressure would run away */
	if (area_b != area_a)
		return eha_err_set(err, "servovalve.linear (the load flow q_L of Yang eq 16) needs a symmetric cylinder, "
		                   "'area_b' = 'area' (here %g and %g m^2); use servovalve.orifice for a single-rod cylinder",
		                   area_b, area_a);
	return 0;
}

static double linear_flow_gain(const void *valve, double rho, double p_nominal)
{
	return ((const eha_servovalve_linear *)valve)->flow_gain;
}

const eha_servovalve_ops eha_servovalve_linear_ops = {
	&eha_servovalve_linear_desc, linear_spool, linear_flows, linear_assembly_check, linear_flow_gain
};

static const eha_spool *orifice_spool(const void *valve)
{
	return &((const eha_servovalve_orifice *)valve)->spool;
}

static void orifice_flows(const void *valve, double rho, double xv, double ps, double pt, double pa, double pb,
                          eha_servovalve_flows *f)
{
	eha_servovalve_orifice_flows(valve, rho, xv, ps, pt, pa, pb, f);
}

static int orifice_assembly_check(const void *valve, double area_a, double area_b, double rho, eha_err *err)
{
	double k = eha_servovalve_orifice_gain(valve, rho);
	if (!(k > 0.0) || !isfinite(k))
		return eha_err_set(err, "servovalve.orifice needs 'area_gradient' (> 0 m) or 'rated_flow' (> 0 m^3/s at "
		                   "rated_dp > 0 Pa)");
	return 0;
}

static double orifice_flow_gain(const void *valve, double rho, double p_nominal)
{
	/* no load, each of the two open edges takes half the supply drop */
	return eha_servovalve_orifice_gain(valve, rho) * sqrt(0.5 * p_nominal);
}

const eha_servovalve_ops eha_servovalve_orifice_ops = {
	&eha_servovalve_orifice_desc, orifice_spool, orifice_flows, orifice_assembly_check, orifice_flow_gain
};
