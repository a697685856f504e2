/*
** cylinder.h -- hydraulic cylinders.
**
** A cylinder of piston area A_A on side A (extending) and A_B on side B:
** symmetric (double rod, A_B = A_A, the default) or differential (single
** rod, A_B the annulus).  Each chamber volume includes the dead volume and
** the connecting lines (EHA study eq. 5; Frischemeier 5.1):
**     V_A(x) = V_0 + A_A (x - x_min),   V_B(x) = V_0 + A_B (x_max - x)
** so the hydraulic capacitance seen by the load, C_H = (V_A V_B/(V_A + V_B))/K,
** varies with position as in Frischemeier's C_H(x).
** with x measured from mid-stroke by default.  Internal (piston) leakage is
** laminar, q = leakage * (p_A - p_B); external leakage (rod seals) goes
** from each chamber to ambient, q = external_leakage * p (gauge).  The end stops are a stiff spring and
** damper that act only while the piston is beyond x_min or x_max (contact is
** switched by root functions, so the force law is smooth inside each mode).
*/
#ifndef EHA_CYLINDER_H
#define EHA_CYLINDER_H

#include "model/param.h"

typedef struct eha_cylinder {
	double area;            /* piston area of side A, m^2 */
	double area_b;          /* piston area of side B (annulus of a single-rod cylinder), m^2 */
	double stroke;          /* x_max - x_min, m */
	double x_min, x_max;    /* stroke limits, m (default -stroke/2, +stroke/2) */
	double dead_volume;     /* per chamber, m^3 */
	double line_volume;     /* lines and pump port volume per side, m^3 */
	double leakage;         /* internal leakage coefficient, m^3/(s Pa) */
	double external_leakage;/* each chamber to ambient, m^3/(s Pa) */
	double stop_stiffness;  /* end stop contact stiffness, N/m */
	double stop_damping;    /* end stop contact damping, N s/m */
} eha_cylinder;

extern const eha_component_desc eha_cylinder_desc;

/* chamber volumes at position x */
static inline void eha_cylinder_volumes(const eha_cylinder *c, double x, double *va, double *vb)
{
	double v0 = c->dead_volume + c->line_volume;
	*va = v0 + c->area * (x - c->x_min);
	*vb = v0 + c->area_b * (c->x_max - x);
}

/* end stop force (opposing penetration) in contact mode `stop` (-1 at x_min, +1 at x_max, 0 free) */
static inline double eha_cylinder_stop_force(const eha_cylinder *c, int stop, double x, double v)
{
	if (stop > 0)
		return c->stop_stiffness * (x - c->x_max) + c->stop_damping * v;
	if (stop < 0)
		return c->stop_stiffness * (x - c->x_min) + c->stop_damping * v;
	return 0.0;
}

/*
** damper: a parallel passive cylinder with its bypass orifice engaged
** (Frischemeier Fig. 3 and 5.5, damping mode): F = k_by v |v|, opposing motion.
*/
typedef struct eha_damper {
	double coefficient;     /* k_by, N s^2/m^2 */
} eha_damper;

extern const eha_component_desc eha_damper_desc;

static inline double eha_damper_force(const eha_damper *d, double v)
{
	return d->coefficient * v * (v < 0.0 ? -v : v);
}

#endif
