/*
** cylinder.h -- hydraulic cylinders.
**
** symmetric: a double-rod cylinder of piston area A with two chambers whose
** volumes include the dead volume and the connecting lines (EHA study eq. 5;
** Frischemeier 5.1):
**     V_A(x) = V_0 + A (x - x_min),   V_B(x) = V_0 + A (x_max - x)
** with x measured from mid-stroke by default.  Internal (piston) leakage is
** laminar, q = leakage * (p_A - p_B).  The end stops are a stiff spring and
** damper that act only while the piston is beyond x_min or x_max (contact is
** switched by root functions, so the force law is smooth inside each mode).
*/
#ifndef EHA_CYLINDER_H
#define EHA_CYLINDER_H

#include "model/param.h"

typedef struct eha_cylinder {
	double area;            /* piston annulus area, m^2 */
	double stroke;          /* x_max - x_min, m */
	double x_min, x_max;    /* stroke limits, m (default -stroke/2, +stroke/2) */
	double dead_volume;     /* per chamber, m^3 */
	double line_volume;     /* lines and pump port volume per side, m^3 */
	double leakage;         /* internal leakage coefficient, m^3/(s Pa) */
	double stop_stiffness;  /* end stop contact stiffness, N/m */
	double stop_damping;    /* end stop contact damping, N s/m */
} eha_cylinder;

extern const eha_component_desc eha_cylinder_desc;

/* chamber volumes at position x */
static inline void eha_cylinder_volumes(const eha_cylinder *c, double x, double *va, double *vb)
{
	double v0 = c->dead_volume + c->line_volume;
	*va = v0 + c->area * (x - c->x_min);
	*vb = v0 + c->area * (c->x_max - x);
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

#endif
