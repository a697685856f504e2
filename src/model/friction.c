/*
** friction.c -- friction parameter tables.
*/
#include "model/friction.h"

#include <math.h>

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
	"friction.lugre", lugre_params, EHA_NPARAMS(lugre_params), sizeof(eha_lugre_set), lugre_check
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
	"friction.coulomb", coulomb_params, EHA_NPARAMS(coulomb_params), sizeof(eha_dry_friction), dry_check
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
	"friction.stribeck", stribeck_params, EHA_NPARAMS(stribeck_params), sizeof(eha_dry_friction), dry_check
};
