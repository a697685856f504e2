/*
** limits.c -- motor limit curves for the Operating points screen (see
** limits.h).  The envelopes come from the models' own functions where they
** have one (eha_pmsm_iq_range, eha_induction_torque), so the screen shows
** the limits the simulation applies.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tui/limits.h"

#define PI 3.14159265358979323846
#define RPM (60.0 / (2.0 * PI))

static void reset(eha_motor_limits *m, eha_lim_kind kind, const char *name)
{
	memset(m, 0, sizeof *m);
	m->kind = kind;
	snprintf(m->motor_kind, sizeof m->motor_kind, "%s", name);
	m->displacement = m->area = NAN;
	m->continuous = 0;
}

int eha_limits_dc(eha_motor_limits *m, const eha_motor_dc *dc, eha_err *err)
{
	reset(m, EHA_LIM_DC, "motor.dc");
	m->dc = *dc;
	if (eha_params_check(&eha_motor_dc_desc, &m->dc, err) < 0) {
		m->kind = EHA_LIM_NONE;
		return -1;
	}
	return 0;
}

int eha_limits_pmsm(eha_motor_limits *m, const eha_motor_pmsm *pm, eha_err *err)
{
	reset(m, EHA_LIM_PMSM, "motor.pmsm");
	m->pmsm = *pm;
	if (eha_params_check(&eha_motor_pmsm_desc, &m->pmsm, err) < 0) {
		m->kind = EHA_LIM_NONE;
		return -1;
	}
	/* the machine cannot pass the bus voltage, whatever the drive's reference limiter does */
	m->pmsm.voltage_limit = 1.0;
	return 0;
}

int eha_limits_induction(eha_motor_limits *m, const eha_motor_induction *im, eha_err *err)
{
	reset(m, EHA_LIM_INDUCTION, "motor.induction");
	m->im = *im;
	/* keep a copy of a user curve: the caller's arrays may go away */
	int n = im->curve.n;
	if (n > EHA_LIM_CURVE_MAX) {
		m->kind = EHA_LIM_NONE;
		return eha_err_set(err, "motor.induction: curve has %d points, at most %d", n, EHA_LIM_CURVE_MAX);
	}
	if (n > 0) {
		memcpy(m->curve_x, im->curve.x, sizeof(double) * (size_t)n);
		memcpy(m->curve_y, im->curve.y, sizeof(double) * (size_t)n);
		m->im.curve = (eha_table1){ n, m->curve_x, m->curve_y };
	}
	if (eha_params_check(&eha_motor_induction_desc, &m->im, err) < 0) {
		m->kind = EHA_LIM_NONE;
		return -1;
	}
	return 0;
}

int eha_limits_lag2(eha_motor_limits *m, const eha_motor_lag2 *lag, eha_err *err)
{
	reset(m, EHA_LIM_LAG2, "motor.lag2");
	m->lag2 = *lag;
	if (eha_params_check(&eha_motor_lag2_desc, &m->lag2, err) < 0) {
		m->kind = EHA_LIM_NONE;
		return -1;
	}
	return 0;
}

double eha_limits_kloss(double m_k, double s_k, double s)
{
	double d = s * s + s_k * s_k;
	return d > 0.0 ? 2.0 * m_k * s * s_k / d : 0.0;
}

double eha_limits_dc_voltage_torque(const eha_motor_dc *dc, double u, double w)
{
	return dc->k_m * (u - dc->k_m * w) / dc->resistance;
}

int eha_limits_torque_range(const eha_motor_limits *m, double w, double *lo, double *hi)
{
	switch (m->kind) {
	case EHA_LIM_DC: {
		double tmax = isnan(m->dc.i_max) ? INFINITY : m->dc.k_m * m->dc.i_max;
		double up = eha_limits_dc_voltage_torque(&m->dc, m->dc.u_max, w);
		double down = eha_limits_dc_voltage_torque(&m->dc, -m->dc.u_max, w);
		*hi = fmin(tmax, up);
		*lo = fmax(-tmax, down);
		if (*lo > *hi) {
			/* beyond the no-load speed: no torque range; the nearest one */
			*lo = *hi = w > 0.0 ? *hi : *lo;
			return 1;
		}
		return 0;
	}
	case EHA_LIM_PMSM: {
		double ilo, ihi;
		int rc = eha_pmsm_iq_range(&m->pmsm, w, &ilo, &ihi);
		double kt = eha_pmsm_kt(&m->pmsm);
		*lo = kt * ilo;
		*hi = kt * ihi;
		return rc;
	}
	case EHA_LIM_INDUCTION:
		*lo = *hi = eha_induction_torque(&m->im, w);
		return 0;
	case EHA_LIM_LAG2:
		*lo = -INFINITY;
		*hi = INFINITY;
		if (fabs(w) > m->lag2.speed_max) {
			*lo = *hi = NAN;
			return 1;
		}
		return 0;
	default:
		*lo = *hi = NAN;
		return -1;
	}
}

double eha_limits_peak_torque(const eha_motor_limits *m)
{
	switch (m->kind) {
	case EHA_LIM_DC: {
		/* at standstill the voltage allows k_m u_max / R; the drive's current limit is usually lower */
		double tv = m->dc.k_m * m->dc.u_max / m->dc.resistance;
		return isnan(m->dc.i_max) ? tv : fmin(tv, m->dc.k_m * m->dc.i_max);
	}
	case EHA_LIM_PMSM:
		return eha_pmsm_kt(&m->pmsm) * m->pmsm.i_lim;
	case EHA_LIM_INDUCTION:
		return eha_induction_breakdown_torque(&m->im);
	default:
		return NAN;
	}
}

double eha_limits_speed_max(const eha_motor_limits *m)
{
	switch (m->kind) {
	case EHA_LIM_DC:
		return m->dc.u_max / m->dc.k_m;
	case EHA_LIM_PMSM:
		return eha_pmsm_no_load_speed(&m->pmsm);
	case EHA_LIM_INDUCTION:
		return m->im.w_syn;
	case EHA_LIM_LAG2:
		return m->lag2.speed_max;
	default:
		return NAN;
	}
}

const char *eha_limits_describe(const eha_motor_limits *m, char *buf, size_t n)
{
	switch (m->kind) {
	case EHA_LIM_DC:
		if (isnan(m->dc.i_max))
			snprintf(buf, n, "motor.dc: voltage limit %g V (no current limit), no-load %.0f rpm",
			         m->dc.u_max, eha_limits_speed_max(m) * RPM);
		else
			snprintf(buf, n, "motor.dc: peak %.3g N m (k_m i_max), voltage limit %g V, no-load %.0f rpm",
			         m->dc.k_m * m->dc.i_max, m->dc.u_max, eha_limits_speed_max(m) * RPM);
		break;
	case EHA_LIM_PMSM:
		snprintf(buf, n, "motor.pmsm: peak %.3g N m (1.5 p psi_f i_max), voltage u_dc/sqrt(3) = %.0f V, no-load %.0f rpm",
		         eha_limits_peak_torque(m), eha_pmsm_voltage_max(&m->pmsm), eha_limits_speed_max(m) * RPM);
		break;
	case EHA_LIM_INDUCTION:
		snprintf(buf, n, "motor.induction: %s curve, M_k = %.3g N m at %.0f rpm, n_syn %.0f rpm",
		         m->im.curve.n > 0 ? "stationary" : "Kloss", eha_induction_breakdown_torque(&m->im),
		         eha_induction_breakdown_speed(&m->im) * RPM, m->im.w_syn * RPM);
		break;
	case EHA_LIM_LAG2:
		snprintf(buf, n, "motor.lag2: speed source, speed limit %.0f rpm (torque as the pump demands)",
		         m->lag2.speed_max * RPM);
		break;
	default:
		snprintf(buf, n, "no motor%s%s", m->motor_kind[0] ? ": " : "", m->motor_kind);
		break;
	}
	return buf;
}

int eha_limits_op_motor(const eha_motor_limits *m, double force, double velocity, double *torque, double *speed)
{
	double D = m->displacement, A = m->area;
	if (!(D > 0.0) || !(A > 0.0) || !isfinite(D) || !isfinite(A)) {
		*torque = *speed = NAN;
		return -1;
	}
	*torque = D * force / A;
	*speed = A * velocity / D;
	return 0;
}

/* ------------------------------------------------------------ the spec */

/* a number field of the table at t, or NAN (the spec is normalised: SI numbers) */
static double num_field(lua_State *L, int t, const char *name)
{
	double v = NAN;
	if (lua_getfield(L, t, name) == LUA_TNUMBER)
		v = lua_tonumber(L, -1);
	lua_pop(L, 1);
	return v;
}

/* the parameters of desc from the table at t into obj, defaults first */
static void read_params(lua_State *L, int t, const eha_component_desc *d, void *obj)
{
	eha_params_defaults(d, obj);
	for (int i = 0; i < d->nparams; i++) {
		double v = num_field(L, t, d->params[i].name);
		if (!isnan(v))
			*eha_param_ptr(obj, &d->params[i]) = v;
	}
}

/* curve = { speed = {...}, torque = {...} } of the table at t into the arrays; its length */
static int read_curve(lua_State *L, int t, double *x, double *y, int max)
{
	int n = 0;
	if (lua_getfield(L, t, "curve") == LUA_TTABLE) {
		int c = lua_gettop(L);
		lua_getfield(L, c, "speed");
		lua_getfield(L, c, "torque");
		if (lua_istable(L, -2) && lua_istable(L, -1)) {
			lua_Integer nx = luaL_len(L, -2), ny = luaL_len(L, -1);
			if (nx == ny && nx <= max) {
				for (lua_Integer i = 1; i <= nx; i++) {
					lua_geti(L, -2, i);
					lua_geti(L, -2, i);
					x[n] = lua_tonumber(L, -2);
					y[n] = lua_tonumber(L, -1);
					lua_pop(L, 2);
					n++;
				}
			} else {
				n = -1;
			}
		}
		lua_pop(L, 2);
	}
	lua_pop(L, 1);
	return n;
}

int eha_limits_from_spec(lua_State *L, int idx, eha_motor_limits *m, eha_err *err)
{
	int top = lua_gettop(L);
	idx = lua_absindex(L, idx);
	reset(m, EHA_LIM_NONE, "");
	double D = NAN, A = NAN;
	int rc = -1;
	if (!lua_istable(L, idx)) {
		eha_err_set(err, "the actuator has no spec");
		goto done;
	}
	if (lua_getfield(L, idx, "pump") == LUA_TTABLE)
		D = num_field(L, -1, "displacement");
	lua_pop(L, 1);
	if (lua_getfield(L, idx, "cylinder") == LUA_TTABLE)
		A = num_field(L, -1, "area");
	lua_pop(L, 1);

	if (lua_getfield(L, idx, "motor") != LUA_TTABLE) {
		eha_err_set(err, "no motor in this architecture");
		goto done;
	}
	int mt = lua_gettop(L);
	char kind[32] = "";
	if (lua_getfield(L, mt, "kind") == LUA_TSTRING)
		snprintf(kind, sizeof kind, "%s", lua_tostring(L, -1));
	lua_pop(L, 1);
	if (strcmp(kind, "motor.dc") == 0) {
		eha_motor_dc dc;
		read_params(L, mt, &eha_motor_dc_desc, &dc);
		rc = eha_limits_dc(m, &dc, err);
	} else if (strcmp(kind, "motor.pmsm") == 0) {
		eha_motor_pmsm pm;
		read_params(L, mt, &eha_motor_pmsm_desc, &pm);
		rc = eha_limits_pmsm(m, &pm, err);
	} else if (strcmp(kind, "motor.induction") == 0) {
		double cx[EHA_LIM_CURVE_MAX], cy[EHA_LIM_CURVE_MAX];
		eha_motor_induction im;
		read_params(L, mt, &eha_motor_induction_desc, &im);
		int n = read_curve(L, mt, cx, cy, EHA_LIM_CURVE_MAX);
		im.curve = (eha_table1){ n > 0 ? n : 0, cx, cy };
		rc = n < 0 ? eha_err_set(err, "motor.induction: the curve cannot be read") : eha_limits_induction(m, &im, err);
	} else if (strcmp(kind, "motor.lag2") == 0) {
		eha_motor_lag2 lag;
		read_params(L, mt, &eha_motor_lag2_desc, &lag);
		rc = eha_limits_lag2(m, &lag, err);
	} else {
		eha_err_set(err, "motor kind '%s' has no limit curves", kind);
		reset(m, EHA_LIM_NONE, kind);
	}
	if (rc < 0)
		snprintf(m->motor_kind, sizeof m->motor_kind, "%s", kind);
done:
	m->displacement = D;
	m->area = A;
	lua_settop(L, top);
	return rc;
}
