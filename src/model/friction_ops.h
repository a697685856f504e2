/*
** friction_ops.h -- what every friction law does for the rod it brakes:
** one operations table per law, defined next to the laws (friction.c), so
** that the rod calls the operations and never asks which law it has.
**
** Each operation takes the law's struct: eha_lugre (both direction sets)
** for friction.lugre, eha_dry_friction for friction.coulomb and
** friction.stribeck (one law: coulomb is stribeck with stribeck_velocity 0),
** nothing for a rod without friction.  Forces in N, oppose the motion.
*/
#ifndef EHA_FRICTION_OPS_H
#define EHA_FRICTION_OPS_H

typedef struct eha_friction_ops {
	int has_state;             /* a bristle deflection z the system keeps as a state (LuGre) */
	/* the friction force at velocity v and bristle deflection z, sliding in
	   direction dir (the rod's stick/slip mode, else the sign of v); writes dz/dt */
	double (*force)(const void *law, double v, double z, double dir, double *zdot);
	/* the bristles' spring force at z (sigma0 z): its power is stored, not lost */
	double (*spring)(const void *law, double z);
	double (*energy)(const void *law, double z);    /* bristle spring energy at z, J */
	/* the static force that holds the rod at rest in a stuck mode, switched
	   at roots (0: no stick/slip modes; LuGre's stiction is in its bristles) */
	double (*breakaway)(const void *law);
	/* z in steady sliding at v (dz/dt = 0): the state of a rod that moves at t = 0 */
	double (*sliding_state)(const void *law, double v);
} eha_friction_ops;

/* lugre takes eha_lugre; dry (coulomb, stribeck) eha_dry_friction; none takes nothing (a rod without friction) */
extern const eha_friction_ops eha_friction_lugre_ops, eha_friction_dry_ops, eha_friction_none_ops;

#endif
