/*
** friction.h -- cylinder friction laws.
**
** lugre: the LuGre model (Canudas de Wit et al. 1995) with direction-
** dependent parameters as identified by Silva (2023), EHA study Table 2:
**     g(v)  = Fc + (Fs - Fc) exp(-|v/vs|^alpha)
**     dz/dt = v - sigma0 |v| z / g(v)
**     F     = sigma0 z + sigma1 dz/dt + sigma2 v
** The "positive" set applies while v > 0 (g, sigma1, sigma2) and while the
** bristle deflection z > 0 (sigma0), the "negative" set otherwise.  Choosing
** sigma0 by the sign of z keeps the bristle energy sigma0 z^2 / 2 continuous
** and the friction force continuous at a reversal (z passes zero there),
** where switching sigma0 on the sign of v would make the force jump.
*/
#ifndef EHA_FRICTION_H
#define EHA_FRICTION_H

#include <math.h>

#include "model/param.h"

typedef struct eha_lugre_set {
	double Fc, Fs, vs, sigma0, sigma1, sigma2, alpha;
} eha_lugre_set;

typedef struct eha_lugre {
	eha_lugre_set set[2];   /* [0] positive, [1] negative direction */
} eha_lugre;

extern const eha_component_desc eha_lugre_set_desc;

/* dz/dt and the friction force at velocity v and bristle state z */
static inline double eha_lugre_eval(const eha_lugre *f, double v, double z, double *zdot)
{
	const eha_lugre_set *sv = &f->set[v >= 0.0 ? 0 : 1];
	double s0 = f->set[z >= 0.0 ? 0 : 1].sigma0;
	double g = sv->Fc + (sv->Fs - sv->Fc) * exp(-pow(fabs(v / sv->vs), sv->alpha));
	double zd = v - s0 * fabs(v) * z / g;
	*zdot = zd;
	return s0 * z + sv->sigma1 * zd + sv->sigma2 * v;
}

/* the bristle stiffness that applies at deflection z */
static inline double eha_lugre_sigma0(const eha_lugre *f, double z)
{
	return f->set[z >= 0.0 ? 0 : 1].sigma0;
}

/* bristle stored energy */
static inline double eha_lugre_energy(const eha_lugre *f, double z)
{
	return 0.5 * f->set[z >= 0.0 ? 0 : 1].sigma0 * z * z;
}


/*
** coulomb, stribeck: dry friction with stiction (Frischemeier 5.1).  While
** the rod sticks (v = 0) it stays stuck as long as the net force stays within
** the break-away force Fs; once it slides in direction dir the friction is
**     F = dir * g(v) + d v,   g(v) = Fc                          (coulomb)
**                             g(v) = Fc + (Fs - Fc) exp(-(v/vs)^2) (stribeck)
** The stick and slip phases are separate modes switched by root functions
** (the system's), so each mode's law is smooth and no regularisation of
** sign(v) is needed.
*/
typedef struct eha_dry_friction {
	double coulomb;             /* Fc, N */
	double breakaway;           /* Fs, N (>= Fc) */
	double viscous;             /* d, N s/m */
	double stribeck_velocity;   /* vs, m/s; 0 for pure Coulomb */
} eha_dry_friction;

extern const eha_component_desc eha_coulomb_desc, eha_stribeck_desc;

/* friction force while sliding in direction dir (+1, -1) at velocity v */
static inline double eha_dry_slip_force(const eha_dry_friction *f, double v, double dir)
{
	double g = f->coulomb;
	if (f->stribeck_velocity > 0.0) {
		double r = v / f->stribeck_velocity;
		g += (f->breakaway - f->coulomb) * exp(-r * r);
	}
	return dir * g + f->viscous * v;
}

#endif
