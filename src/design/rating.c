/*
** rating.c -- the stationary rating of an EHA (rating.h, Frischemeier 3).
*/
#include <math.h>
#include <string.h>

#include "design/rating.h"

double eha_kloss(double s, double s_k)
{
	return 2.0 * s * s_k / (s * s + s_k * s_k);
}

double eha_kloss_slip(double m, double s_k)
{
	/* M/M_k = m on the stable branch: s = s_k m / (1 + sqrt(1 - m^2)), no cancellation at small m */
	if (m <= 0.0)
		return 0.0;
	if (m >= 1.0)
		return s_k;
	return s_k * m / (1.0 + sqrt(1.0 - m * m));
}

int eha_rating_check(const eha_rating_req *r, const eha_rating_pump *p, eha_err *err)
{
	if (!(r->F0 > 0.0) || !isfinite(r->F0))
		return eha_err_set(err, "design: the stall load F0 = %g N must be > 0 and finite", r->F0);
	if (!(r->F1 >= 0.0) || !(r->F2 >= 0.0) || !isfinite(r->F1) || !isfinite(r->F2))
		return eha_err_set(err, "design: the loads must be >= 0 and finite: F1 = %g N, F2 = %g N (a load that aids "
		                   "the motion is not a sizing point)", r->F1, r->F2);
	if (!(r->v1 > 0.0) || !isfinite(r->v1))
		return eha_err_set(err, "design: the OP1 speed v1 = %g m/s must be > 0 and finite", r->v1);
	if (!(r->v2 >= r->v1) || !isfinite(r->v2))
		return eha_err_set(err, "design: the OP2 speed v2 = %g mm/s is below the OP1 speed v1 = %g mm/s: OP2 is the "
		                   "largest speed (accepted: v2 >= v1)", r->v2 * 1e3, r->v1 * 1e3);
	if (!(r->p_max > 0.0) || !isfinite(r->p_max))
		return eha_err_set(err, "design: p_max = %g Pa must be > 0 and finite", r->p_max);
	if (!(r->k_by >= 0.0) || !isfinite(r->k_by))
		return eha_err_set(err, "design: the damper's k_by = %g N s^2/m^2 must be >= 0", r->k_by);
	if (!(p->K_Lin >= 0.0 && p->K_Lin < 1.0))
		return eha_err_set(err, "design: pump leak_speed = %g is out of range (accepted: [0, 1))", p->K_Lin);
	if (!(p->K_Lp >= 0.0) || !isfinite(p->K_Lp))
		return eha_err_set(err, "design: pump leak_pressure = %g m^3/(s Pa) must be >= 0", p->K_Lp);
	if (!(p->eta_hm > 0.0 && p->eta_hm <= 1.0))
		return eha_err_set(err, "design: pump eta_hm = %g is out of range (accepted: (0, 1])", p->eta_hm);
	if (p->vol_map.nx > 0 && eha_table2_check("design: pump eta_vol map", &p->vol_map, err) < 0)
		return -1;
	if (p->hm_map.nx > 0 && eha_table2_check("design: pump eta_hm map", &p->hm_map, err) < 0)
		return -1;
	for (int k = 0; k < p->vol_map.nx * p->vol_map.ny; k++)
		if (!(p->vol_map.z[k] <= 1.0))
			return eha_err_set(err, "design: pump eta_vol map value %d = %g is out of range (accepted: <= 1; <= 0 "
			                   "where the leakage takes all the flow)", k + 1, p->vol_map.z[k]);
	for (int k = 0; k < p->hm_map.nx * p->hm_map.ny; k++)
		if (!(p->hm_map.z[k] > 0.0 && p->hm_map.z[k] <= 1.0))
			return eha_err_set(err, "design: pump eta_hm map value %d = %g is out of range (accepted: (0, 1])", k + 1,
			                   p->hm_map.z[k]);
	return 0;
}

/* the loads with the damper, the pressures, the area; -1 when a load needs more than p_max */
static int common(const eha_rating_req *r, eha_rating *o, eha_err *err)
{
	o->F1 = r->F1 + r->k_by * r->v1 * r->v1;
	o->F2 = r->F2 + r->k_by * r->v2 * r->v2;
	o->area = r->F0 / r->p_max;
	o->pL0 = r->p_max;
	o->pL1 = o->F1 / o->area;
	o->pL2 = o->F2 / o->area;
	o->q_max = o->area * r->v2;
	for (int k = 1; k <= 2; k++) {
		double F = k == 1 ? o->F1 : o->F2, pL = k == 1 ? o->pL1 : o->pL2;
		if (pL > r->p_max)
			return eha_err_set(err, "design: OP%d's load %g kN (with the damper) needs %g MPa, above p_max = %g MPa: "
			                   "the stall load %g kN sizes the cylinder for less (OP%d exceeds it by %g kN)",
			                   k, F * 1e-3, pL * 1e-6, r->p_max * 1e-6, r->F0 * 1e-3, k, (F - r->F0) * 1e-3);
	}
	return 0;
}

/* the pump's efficiencies at (n, p_L) from its maps (rating.h) */
static double map_vol(const eha_rating_pump *p, double n, double pL)
{
	return eha_table2_eval(&p->vol_map, n / p->n_ref, pL / p->p_ref);
}

/* the hydro-mechanical efficiency at (n, p_L): the map's, or the constant */
static double hm(const eha_rating_pump *p, double n, double pL)
{
	return p->hm_map.nx > 0 ? eha_table2_eval(&p->hm_map, n / p->n_ref, pL / p->p_ref) : p->eta_hm;
}

/* eq 1: the displacement that delivers A v at p_L at the speed n (the leakage law or the map) */
static double displacement(const eha_rating_pump *p, double A, double v, double pL, double n)
{
	if (p->vol_map.nx > 0)
		return A * v / (n * map_vol(p, n, pL));
	return (A * v + p->K_Lp * pL) / (n * (1.0 - p->K_Lin));
}

/* the pump speed that delivers A v at p_L with the displacement D; *iter counts the map's fixed point */
static double speed_it(const eha_rating_pump *p, double A, double v, double pL, double D, int *iter)
{
	if (p->vol_map.nx == 0)
		return (A * v + p->K_Lp * pL) / (D * (1.0 - p->K_Lin));
	if (v == 0.0) {
		/* the creeping speed: where the map's eta_vol at p_L reaches 0, by bisection on [0, n_ref] */
		double lo = 0.0, hi = p->n_ref;
		if (map_vol(p, 0.0, pL) >= 0.0)
			return 0.0;
		for (int k = 0; k < 200 && hi - lo > 1e-12 * p->n_ref; k++) {
			double mid = 0.5 * (lo + hi);
			if (map_vol(p, mid, pL) < 0.0)
				lo = mid;
			else
				hi = mid;
			if (iter)
				(*iter)++;
		}
		return 0.5 * (lo + hi);
	}
	double n = A * v / D;        /* no leakage: the first guess */
	for (int k = 0; k < EHA_RATING_MAX_ITER; k++) {
		double n_new = A * v / (D * map_vol(p, n, pL));
		if (iter)
			(*iter)++;
		if (fabs(n_new - n) <= 1e-12 * p->n_ref) {
			n = n_new;
			break;
		}
		n = n_new;
	}
	return n;
}

/* a displacement eq 1 gave: finite and > 0, else the map's efficiency at that point took all the flow */
static int check_D(double D, int point, double n, double pL, eha_err *err)
{
	if (D > 0.0 && isfinite(D))
		return 0;
	return eha_err_set(err, "design: at OP%d (%g rpm, %g MPa) the pump's eta_vol leaves no flow for the rod: eq 1 "
	                   "has no displacement", point, n * 60.0 / (2.0 * 3.14159265358979323846), pL * 1e-6);
}

/* the volumetric efficiency: the rod's flow over the displaced one */
static double eta_vol(double A, double v, double D, double n)
{
	return A * v / (D * n);
}

int eha_rate_sp(const eha_rating_req *r, const eha_rating_pump *p, const eha_rating_sp *m, eha_rating *o,
                eha_err *err)
{
	memset(o, 0, sizeof *o);
	o->kind = EHA_RATING_SP;
	if (eha_rating_check(r, p, err) < 0)
		return -1;
	if (!(m->n_syn > 0.0) || !(m->s_k > 0.0 && m->s_k < 1.0) || !(m->S_AC >= 1.0) || !(m->margin >= 1.0))
		return eha_err_set(err, "design: the induction motor needs n_syn > 0, 0 < breakdown_slip < 1, safety >= 1 "
		                   "and margin >= 1 (got %g rad/s, %g, %g, %g)", m->n_syn, m->s_k, m->S_AC, m->margin);
	if (common(r, o, err) < 0)
		return -1;
	eha_rating_pump pm = *p;     /* the maps over n / n_syn */
	pm.n_ref = m->n_syn;
	pm.p_ref = r->p_max;
	p = &pm;
	const double A = o->area;
	/* 3.1: the design load M_90 = 0.9 M_k at n_90 */
	o->s_90 = eha_kloss_slip(0.9, m->s_k);
	o->n_90 = (1.0 - o->s_90) * m->n_syn;
	/* eq 1 and eq 3 at OP1, n_1 = n_90 */
	o->n1 = o->n_90;
	o->D1 = displacement(p, A, r->v1, o->pL1, o->n1);
	if (check_D(o->D1, 1, o->n1, o->pL1, err) < 0)
		return -1;
	o->M1 = o->D1 * o->pL1 / hm(p, o->n1, o->pL1);
	o->M_k1 = m->S_AC * o->M1 / 0.9;
	/* eq 4: OP2's speed and torque, from n_90 on */
	double n2 = o->n_90, M_k = o->M_k1, dn = INFINITY;
	int it;
	for (it = 1; it <= EHA_RATING_MAX_ITER; it++) {
		double D2 = displacement(p, A, r->v2, o->pL2, n2);
		if (check_D(D2, 2, n2, o->pL2, err) < 0)
			return -1;
		double D = fmax(o->D1, D2);
		double M2 = D2 * o->pL2 / hm(p, n2, o->pL2);  /* the servopump at D2 of D */
		M_k = fmax(o->M_k1, m->S_AC * M2 / 0.9);
		double n2_new = (1.0 - eha_kloss_slip(M2 / M_k, m->s_k)) * m->n_syn;
		dn = fabs(n2_new - n2);
		n2 = n2_new;
		o->D2 = D2;
		o->M2 = M2;
		o->D = D;
		if (dn <= 1e-12 * m->n_syn)
			break;
	}
	o->iterations = it > EHA_RATING_MAX_ITER ? EHA_RATING_MAX_ITER : it;
	o->residual = dn;
	if (dn > 1e-9 * m->n_syn)
		return eha_err_set(err, "design: OP2's speed did not converge in %d iterations of eq 4 (the last change "
		                   "%g rad/s)", EHA_RATING_MAX_ITER, dn);
	o->n2 = n2;
	o->D2 = displacement(p, A, r->v2, o->pL2, n2);
	o->M_k2 = m->S_AC * o->M2 / 0.9;
	o->M_k = fmax(o->M_k1, o->M_k2);
	o->sizing_point = o->D2 > o->D1 ? 2 : 1;
	o->D = m->margin * fmax(o->D1, o->D2);
	o->eps2 = o->D2 / o->D;
	o->eta_vol1 = eta_vol(A, r->v1, o->D1, o->n1);
	o->eta_vol2 = eta_vol(A, r->v2, o->D2, o->n2);
	o->P1 = o->M1 * o->n1;
	o->P2 = o->M2 * o->n2;
	/* holding the stall load: the servopump swivels back to its leakage, no motor torque */
	o->n0 = m->n_syn;
	o->M0 = 0.0;
	return 0;
}

/* a normalised curve's value at x (1 without a curve) */
static double curve_at(const eha_table1 *c, double x)
{
	return c->n > 0 ? eha_table1_eval(c, x) : 1.0;
}

static int check_curve(const eha_table1 *c, const char *name, eha_err *err)
{
	if (c->n == 0)
		return 0;
	if (c->n < 2)
		return eha_err_set(err, "design: the %s torque curve needs at least 2 points", name);
	for (int i = 0; i < c->n; i++) {
		if (!isfinite(c->x[i]) || !isfinite(c->y[i]) || c->x[i] < 0.0 || c->y[i] < 0.0)
			return eha_err_set(err, "design: the %s torque curve's point %d (n/n_max = %g, M = %g) must be finite and "
			                   ">= 0", name, i + 1, c->x[i], c->y[i]);
		if (i > 0 && !(c->x[i] > c->x[i - 1]))
			return eha_err_set(err, "design: the %s torque curve's n/n_max must increase: point %d (%g) follows %g", name,
			                   i + 1, c->x[i], c->x[i - 1]);
		if (i > 0 && c->y[i] > c->y[i - 1])
			return eha_err_set(err, "design: the %s torque curve must not rise with the speed: point %d has %g after %g "
			                   "(a motor's torque limit falls as the back-EMF grows)", name, i + 1, c->y[i], c->y[i - 1]);
	}
	return 0;
}

/* the SM rating at one OP1 speed share (the body of eha_rate_sm) */
static int rate_sm_at(const eha_rating_req *r, const eha_rating_pump *p, const eha_rating_sm *m, double share,
                      eha_rating *o, eha_err *err);

/*
** op1_share <= 0: the share of least continuous power M_cont n_max (3.2:
** "combinations of [M1(n1), M2(n2)] with minimum DC motor power").  The
** torques scale with 1/n_1 through eq 1, the curve lowers them towards
** n_max: P_cont(share) is searched on a grid of 200 shares, then refined by
** golden section in the grid cell around the least.
*/
int eha_rate_sm(const eha_rating_req *r, const eha_rating_pump *p, const eha_rating_sm *m, eha_rating *o,
                eha_err *err)
{
	if (m->op1_share > 0.0)
		return rate_sm_at(r, p, m, m->op1_share, o, err);
	const int N = 200;
	double best = INFINITY, best_share = NAN;
	eha_rating t;
	eha_err e2;
	int evaluations = 0;
	for (int k = 1; k <= N; k++) {
		double share = (double)k / N;
		evaluations++;
		if (rate_sm_at(r, p, m, share, &t, &e2) == 0 && t.P_cont < best) {
			best = t.P_cont;
			best_share = share;
		}
	}
	if (isnan(best_share))
		return rate_sm_at(r, p, m, 1.0, o, err);      /* no share works: say why at full speed */
	double a = fmax(best_share - 1.0 / N, 1e-6), b = fmin(best_share + 1.0 / N, 1.0);
	const double g = 0.5 * (sqrt(5.0) - 1.0);
	while (b - a > 1e-10) {
		double c = b - g * (b - a), d = a + g * (b - a), pc = INFINITY, pd = INFINITY;
		evaluations += 2;
		if (rate_sm_at(r, p, m, c, &t, &e2) == 0)
			pc = t.P_cont;
		if (rate_sm_at(r, p, m, d, &t, &e2) == 0)
			pd = t.P_cont;
		if (pc <= pd)
			b = d;
		else
			a = c;
	}
	double share = 0.5 * (a + b);
	if (rate_sm_at(r, p, m, share, o, err) < 0 || o->P_cont > best)
		return rate_sm_at(r, p, m, best_share, o, err);
	o->iterations = evaluations;
	return 0;
}

static int rate_sm_at(const eha_rating_req *r, const eha_rating_pump *p, const eha_rating_sm *m, double share,
                      eha_rating *o, eha_err *err)
{
	memset(o, 0, sizeof *o);
	o->kind = EHA_RATING_SM;
	if (eha_rating_check(r, p, err) < 0)
		return -1;
	if (!(m->n_max > 0.0) || !(share > 0.0 && share <= 1.0) || !(m->S_DC >= 1.0))
		return eha_err_set(err, "design: the DC motor needs speed_max > 0, 0 < op1_speed <= 1 and safety >= 1 (got "
		                   "%g rad/s, %g, %g)", m->n_max, share, m->S_DC);
	if (m->u_bus > 0.0 && !(m->emf_share > 0.0 && m->emf_share < 1.0))
		return eha_err_set(err, "design: emf_share = %g is out of range (accepted: (0, 1))", m->emf_share);
	if (check_curve(&m->cont, "continuous", err) < 0 || check_curve(&m->peak, "peak", err) < 0)
		return -1;
	if (common(r, o, err) < 0)
		return -1;
	eha_rating_pump pm = *p;     /* the maps over n / n_max */
	pm.n_ref = m->n_max;
	pm.p_ref = r->p_max;
	p = &pm;
	const double A = o->area;
	/* eq 1 at OP1 (n_1 = op1_share n_max) and at OP2 (at most n_max): the larger */
	o->op1_share = share;
	o->D1 = displacement(p, A, r->v1, o->pL1, share * m->n_max);
	o->D2 = displacement(p, A, r->v2, o->pL2, m->n_max);
	if (check_D(o->D1, 1, share * m->n_max, o->pL1, err) < 0 || check_D(o->D2, 2, m->n_max, o->pL2, err) < 0)
		return -1;
	o->sizing_point = o->D2 > o->D1 ? 2 : 1;
	o->D = fmax(o->D1, o->D2);
	/* the speeds with that displacement, eq 2's torques */
	o->n1 = speed_it(p, A, r->v1, o->pL1, o->D, &o->map_iterations);
	o->n2 = speed_it(p, A, r->v2, o->pL2, o->D, &o->map_iterations);
	if (o->n2 > m->n_max * (1.0 + 1e-9))
		return eha_err_set(err, "design: OP2 needs %g rpm, above the motor's %g rpm (the map's efficiency at OP2)",
		                   o->n2 * 60.0 / (2.0 * 3.14159265358979323846), m->n_max * 60.0 / (2.0 * 3.14159265358979323846));
	o->eta_vol1 = eta_vol(A, r->v1, o->D, o->n1);
	o->eta_vol2 = eta_vol(A, r->v2, o->D, o->n2);
	o->M1 = o->D * o->pL1 / hm(p, o->n1, o->pL1);
	o->M2 = o->D * o->pL2 / hm(p, o->n2, o->pL2);
	o->P1 = o->M1 * o->n1;
	o->P2 = o->M2 * o->n2;
	/* (0): the stall load held at the speed that feeds the pressure leakage */
	o->n0 = speed_it(p, A, 0.0, r->p_max, o->D, &o->map_iterations);
	o->M0 = o->D * r->p_max / hm(p, o->n0, r->p_max);
	/* the ratings over the normalised curves */
	double c1 = curve_at(&m->cont, o->n1 / m->n_max), c2 = curve_at(&m->cont, o->n2 / m->n_max);
	double c0 = curve_at(&m->peak, o->n0 / m->n_max);
	if (!(c1 > 0.0) || !(c2 > 0.0))
		return eha_err_set(err, "design: the continuous torque curve gives no torque at OP%d (n/n_max = %g): the motor "
		                   "never reaches it", c1 > 0.0 ? 2 : 1, (c1 > 0.0 ? o->n2 : o->n1) / m->n_max);
	if (!(c0 > 0.0))
		return eha_err_set(err, "design: the peak torque curve gives no torque at the stall speed n_0/n_max = %g",
		                   o->n0 / m->n_max);
	o->M_cont = m->S_DC * fmax(o->M1 / c1, o->M2 / c2);
	o->M_peak = m->S_DC * o->M0 / c0;
	o->P_cont = o->M_cont * m->n_max;
	if (m->u_bus > 0.0) {
		o->K_M = m->emf_share * m->u_bus / m->n_max;
		o->I1 = o->M1 / o->K_M;
		o->I2 = o->M2 / o->K_M;
		o->I0 = o->M0 / o->K_M;
	}
	return 0;
}
