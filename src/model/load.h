/*
** load.h -- the load on the rod: moved mass, a spring (aerodynamic hinge
** moment growing with deflection, EHA study eq. 7: F = k x), a parallel
** viscous damper and a constant external force.  Positive force opposes
** positive motion.
*/
#ifndef EHA_LOAD_H
#define EHA_LOAD_H

#include "model/param.h"

typedef struct eha_load {
	double mass;      /* total moved mass incl. piston and rod, kg */
	double spring;    /* N/m, about x = 0 */
	double damping;   /* N s/m */
	double force;     /* constant external force, N */
} eha_load;

extern const eha_component_desc eha_load_desc;

static inline double eha_load_force(const eha_load *l, double x, double v)
{
	return l->spring * x + l->damping * v + l->force;
}

#endif
