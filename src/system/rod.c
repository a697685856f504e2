/*
** rod.c -- piston, rod, friction, load and end stops (see rod.h).
*/
#include "system/rod.h"

#include "model/registry.h"
#include "system/system.h"

#include <math.h>

static double sgn(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }

/* the static force that holds the rod in its stuck mode (dry friction) */
static double breakaway(const eha_rod *r)
{
	return r->friction_ops->breakaway(eha_rod_friction_law(r));
}

void eha_rod_setup(eha_rod *r)
{
	const eha_friction_ops *ops = eha_kind_ops(r->friction_kind, "friction");
	r->friction_ops = ops != NULL ? ops : &eha_friction_none_ops;    /* no law: no friction */
	r->hybrid = breakaway(r) > 0.0;
}

int eha_rod_nroots(const eha_rod *r)
{
	return r->hybrid ? 4 : 2;
}

void eha_rod_reset(eha_rod *r)
{
	r->stop = 0;
	r->mode = 0;
}

void eha_rod_eval(const eha_rod *r, double x, double v, double z, double pa, double pb, double f_ext,
                  eha_rod_forces *f)
{
	f->f_load = eha_load_force(&r->load, x, v) + f_ext;
	f->f_stop = eha_cylinder_stop_force(&r->cyl, r->stop, x, v);
	f->f_damp = r->has_damper ? eha_damper_force(&r->damper, v) : 0.0;
	f->f_drive = r->cyl.area * pa - r->cyl.area_b * pb - f->f_load - f->f_stop - f->f_damp;
	int stuck = r->hybrid && r->mode == 0;
	if (stuck) {
		/* stuck: friction takes whatever drives */
		f->f_fric = f->f_drive;
		f->zd = 0.0;
	} else {
		/* sliding: the law in the mode's direction (with stick/slip modes), else in v's */
		double dir = r->hybrid ? (double)r->mode : sgn(v);
		f->f_fric = r->friction_ops->force(eha_rod_friction_law(r), v, z, dir, &f->zd);
		/* just released (v not yet in the mode's direction): friction
		   cannot exceed what drives, or it would push the rod backwards */
		if (r->hybrid && r->mode * v <= 0.0 && fabs(f->f_fric) > fabs(f->f_drive))
			f->f_fric = f->f_drive;
	}
	f->xdot = stuck ? 0.0 : v;
	f->acc = stuck ? 0.0 : (f->f_drive - f->f_fric) / r->load.mass;
}

void eha_rod_power_terms(const eha_rod *r, double v, double z, const eha_rod_forces *f, eha_rod_power *p)
{
	/* LuGre: sigma0 z dz/dt is the bristle spring's, the rest of F v dissipates */
	double s0z = r->friction_ops->spring(eha_rod_friction_law(r), z);
	p->load = f->f_load * v;
	p->friction = f->f_fric * v - s0z * f->zd;
	p->damper = f->f_damp * v;
	p->end_stop = r->stop ? r->cyl.stop_damping * v * v : 0.0;
	p->kinetic = r->load.mass * v * f->acc;
	p->bristle = s0z * f->zd;
	p->end_stop_spring = r->stop ? (f->f_stop - r->cyl.stop_damping * v) * v : 0.0;
}

double eha_rod_drive_at_rest(const eha_rod *r, double x, double pa, double pb, double f_ext)
{
	return r->cyl.area * pa - r->cyl.area_b * pb - eha_load_force(&r->load, x, 0.0) - f_ext -
	       eha_cylinder_stop_force(&r->cyl, r->stop, x, 0.0);
}

/*
** g0 crosses zero at x_max, g1 at x_min (in either contact mode); with
** stick/slip, while stuck g2, g3 = driving force -+ F_s, while sliding
** g2 = v (g3 a constant).
*/
void eha_rod_roots(const eha_rod *r, double x, double v, double f_rest, double *g)
{
	g[0] = x - r->cyl.x_max;
	g[1] = x - r->cyl.x_min;
	if (!r->hybrid)
		return;
	eha_stick_roots(r->mode, f_rest, v, breakaway(r), &g[2]);
}

void eha_stick_roots(int mode, double drive, double v, double fb, double *g)
{
	if (mode == 0) {
		g[0] = drive - fb;
		g[1] = drive + fb;
	} else {
		g[0] = mode * v;
		g[1] = 1.0;
	}
}

int eha_stick_next(int mode, double drive, double fb)
{
	double a = fabs(drive);
	if (mode == 0 ? a < (1.0 - EHA_STICK_EPS) * fb : a <= (1.0 - 2.0 * EHA_STICK_EPS) * fb)
		return 0;
	return drive > 0 ? 1 : -1;
}

void eha_rod_event(eha_rod *r, const int *dir, double f_rest, double *v)
{
	if (dir != NULL) {
		if (dir[0] != 0)
			r->stop = dir[0] > 0 ? 1 : 0;
		if (dir[1] != 0)
			r->stop = dir[1] < 0 ? -1 : 0;
	}
	if (!r->hybrid)
		return;
	int at_rest = r->mode == 0 || (dir != NULL && dir[2] != 0);
	if (!at_rest)
		return;            /* sliding, and this event is not its velocity's zero */
	/* at rest: exactly zero velocity (a stuck rod keeps it; at the zero of
	   a sliding one it crossed it), then stick, slide or reverse */
	*v = 0.0;
	r->mode = eha_stick_next(r->mode, f_rest, breakaway(r));
}

void eha_rod_stored(const eha_rod *r, double x, double v, double z, double *kinetic, double *bristle, double *stop_spring)
{
	*kinetic = 0.5 * r->load.mass * v * v;
	*bristle = r->friction_ops->energy(eha_rod_friction_law(r), z);
	double d = r->stop > 0 ? x - r->cyl.x_max : r->stop < 0 ? x - r->cyl.x_min : 0.0;
	*stop_spring = 0.5 * r->cyl.stop_stiffness * d * d;
}

/*
** A_A p_A - A_B p_B = F with p_A = p_mean + a, p_B = p_mean - b and the
** pressure force split evenly, A_A a = A_B b (on a symmetric cylinder the
** two sides are p_mean +- F/(2A)).
*/
void eha_rod_rest_pressures(const eha_rod *r, double x0, double f_ext, double p_mean, double *pa, double *pb)
{
	double AA = r->cyl.area, AB = r->cyl.area_b;
	double rest = f_ext + eha_load_force(&r->load, x0, 0.0) - (AA - AB) * p_mean;
	*pa = p_mean + 0.5 * rest / AA;
	*pb = p_mean - 0.5 * rest / AB;
}

void eha_rod_force_outputs(const eha_rod_forces *f, double f_ext, double *out)
{
	out[0] = f->f_fric;
	out[1] = f->f_load;
	out[2] = f_ext;
	out[3] = f->f_damp;
	out[4] = f->f_stop;
}

void eha_rod_power_rows(const eha_rod_power *p, const eha_rod_rows *rows, double *full)
{
	full[rows->load] = p->load;
	full[rows->friction] = p->friction;
	full[rows->damper] = p->damper;
	full[rows->end_stop] = p->end_stop;
	full[rows->kinetic] = p->kinetic;
	full[rows->bristle] = p->bristle;
	full[rows->end_stop_spring] = p->end_stop_spring;
}

/* ------------------------------------------------------------ the rig */

double eha_rod_external(const eha_rod *r, eha_system *s, double t, double x, double v, const double *rs)
{
	return r->has_rig ? eha_rig_force(&r->rig, rs) : eha_system_load(s, t, x, v);
}

void eha_rod_rig_rates(const eha_rod *r, eha_system *s, double beta, double t, double x, double v, const double *rs,
                       double *drs, eha_rig_out *out)
{
	double f_ref = eha_system_load(s, t, x, v);
	/* the command's rate for the derivative: a signal's own; a function of the run has none (0) */
	double rate = s->has_load && s->load_fn == NULL ? eha_signal_rate(&s->load, t) : 0.0;
	eha_rig_eval(&r->rig, beta, rs, x, v, f_ref, rate, drs, out);
}

void eha_rod_rig_outputs(const eha_rig_out *o, double *out)
{
	out[0] = o->force + o->error;
	out[1] = o->error;
	out[2] = o->command;
}
