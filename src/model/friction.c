/*
** friction.c -- friction parameter tables, and each law's operations for
** the rod (friction_ops.h).
*/
#include "model/friction.h"

#include <math.h>

#include "model/friction_ops.h"

static int lugre_check(void *obj, eha_err *err)
{
	eha_lugre_set *s = obj;
	if (s->Fs < s->Fc)
		return eha_err_set(err, "friction.lugre: static force Fs = %g N must be >= Coulomb force Fc = %g N", s->Fs, s->Fc);
	return 0;
}

static const eha_param lugre_params[] = {
	{ "Fc", &EHA_DIM_FORCE, offsetof(eha_lugre_set, Fc), 0, 0, INFINITY, EHA_P_REQUIRED | EHA_P_LO_OPEN, "N", "Coulomb force" },
	{ "Fs", &EHA_DIM_FORCE, offsetof(eha_lugre_set, Fs), 0, 0, INFINITY, EHA_P_REQUIRED | EHA_P_LO_OPEN, "N", "static (break-away) force" },
	{ "vs", &EHA_DIM_VELOCITY, offsetof(eha_lugre_set, vs), 0, 0, INFINITY, EHA_P_REQUIRED | EHA_P_LO_OPEN, "m/s", "Stribeck velocity" },
	{ "sigma0", &EHA_DIM_STIFFNESS, offsetof(eha_lugre_set, sigma0), 0, 0, INFINITY, EHA_P_REQUIRED | EHA_P_LO_OPEN, "N/m", "bristle stiffness" },
	{ "sigma1", &EHA_DIM_DAMPING, offsetof(eha_lugre_set, sigma1), 0, 0, INFINITY, EHA_P_REQUIRED, "N s/m", "bristle damping" },
	{ "sigma2", &EHA_DIM_DAMPING, offsetof(eha_lugre_set, sigma2), 0, 0, INFINITY, EHA_P_REQUIRED, "N s/m", "viscous coefficient" },
	{ "alpha", &EHA_DIM_NONE, offsetof(eha_lugre_set, alpha), 2.0, 0, 10, EHA_P_LO_OPEN, "", "Stribeck shape exponent" },
};

const eha_component_desc eha_lugre_set_desc = {
	.name = "friction.lugre",
	.family = "friction",
	.doc = "LuGre dynamic friction of the rod, one parameter set per direction",
	.params = lugre_params,
	.nparams = EHA_NPARAMS(lugre_params),
	.size = sizeof(eha_lugre_set),
	.check = lugre_check,
	.ops = &eha_friction_lugre_ops,     /* they take the two sets, eha_lugre */
};

static int dry_check(void *obj, eha_err *err)
{
	eha_dry_friction *f = obj;
	if (isnan(f->breakaway))
		f->breakaway = f->coulomb;
	if (f->breakaway < f->coulomb)
		return eha_err_set(err, "friction: break-away force 'breakaway' = %g N must be >= 'coulomb' = %g N",
		                   f->breakaway, f->coulomb);
	return 0;
}

static const eha_param coulomb_params[] = {
	{ "coulomb", &EHA_DIM_FORCE, offsetof(eha_dry_friction, coulomb), 0, 0, INFINITY,
	  EHA_P_REQUIRED, "N", "Coulomb (sliding) friction force Fc" },
	{ "breakaway", &EHA_DIM_FORCE, offsetof(eha_dry_friction, breakaway), 0, 0, INFINITY,
	  EHA_P_OPTIONAL, "N", "static (break-away) force Fs (default: coulomb)" },
	{ "viscous", &EHA_DIM_DAMPING, offsetof(eha_dry_friction, viscous), 0.0, 0, INFINITY,
	  0, "N s/m", "viscous friction coefficient d_Z" },
};

const eha_component_desc eha_coulomb_desc = {
	.name = "friction.coulomb",
	.family = "friction",
	.doc = "Coulomb and viscous friction with stiction (break-away force)",
	.params = coulomb_params,
	.nparams = EHA_NPARAMS(coulomb_params),
	.size = sizeof(eha_dry_friction),
	.check = dry_check,
	.ops = &eha_friction_dry_ops,
};

static const eha_param stribeck_params[] = {
	{ "coulomb", &EHA_DIM_FORCE, offsetof(eha_dry_friction, coulomb), 0, 0, INFINITY,
	  EHA_P_REQUIRED, "N", "Coulomb friction force Fc, reached at high speed" },
	{ "breakaway", &EHA_DIM_FORCE, offsetof(eha_dry_friction, breakaway), 0, 0, INFINITY,
	  EHA_P_REQUIRED, "N", "static (break-away) force Fs" },
	{ "stribeck_velocity", &EHA_DIM_VELOCITY, offsetof(eha_dry_friction, stribeck_velocity), 0, 0, INFINITY,
	  EHA_P_REQUIRED | EHA_P_LO_OPEN, "m/s", "Stribeck velocity vs" },
	{ "viscous", &EHA_DIM_DAMPING, offsetof(eha_dry_friction, viscous), 0.0, 0, INFINITY,
	  0, "N s/m", "viscous friction coefficient" },
};

const eha_component_desc eha_stribeck_desc = {
	.name = "friction.stribeck",
	.family = "friction",
	.doc = "Stribeck curve friction with stiction (break-away force)",
	.params = stribeck_params,
	.nparams = EHA_NPARAMS(stribeck_params),
	.size = sizeof(eha_dry_friction),
	.check = dry_check,
	.ops = &eha_friction_dry_ops,
};

/* ---------------------------------------------------------- operations */

static double lugre_force(const void *law, double v, double z, double dir, double *zdot)
{
	return eha_lugre_eval(law, v, z, zdot);
}

static double lugre_spring(const void *law, double z)
{
	return eha_lugre_sigma0(law, z) * z;
}

static double lugre_energy(const void *law, double z)
{
	return eha_lugre_energy(law, z);
}

static double lugre_sliding_state(const void *law, double v)
{
	if (v == 0.0)
		return 0.0;
	double zd0, zd1;     /* dz/dt is linear in z at a given v: its zero */
	eha_lugre_eval(law, v, 0.0, &zd0);
	eha_lugre_eval(law, v, 1e-6, &zd1);
	return -zd0 * 1e-6 / (zd1 - zd0);
}

/* the laws without bristles: no spring force, no stored energy, no state */
static double no_bristles(const void *law, double z) { return 0.0; }
static double no_breakaway(const void *law) { return 0.0; }
static double no_sliding_state(const void *law, double v) { return 0.0; }

const eha_friction_ops eha_friction_lugre_ops = {
	1, lugre_force, lugre_spring, lugre_energy, no_breakaway, lugre_sliding_state
};

static double dry_force(const void *law, double v, double z, double dir, double *zdot)
{
	*zdot = 0.0;
	return eha_dry_slip_force(law, v, dir);
}

static double dry_breakaway(const void *law)
{
	return ((const eha_dry_friction *)law)->breakaway;
}

const eha_friction_ops eha_friction_dry_ops = {
	0, dry_force, no_bristles, no_bristles, dry_breakaway, no_sliding_state
};

static double no_force(const void *law, double v, double z, double dir, double *zdot)
{
	*zdot = 0.0;
	return 0.0;
}

const eha_friction_ops eha_friction_none_ops = {
	0, no_force, no_bristles, no_bristles, no_breakaway, no_sliding_state
};
