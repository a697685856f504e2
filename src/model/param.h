/*
** param.h -- parameter descriptors shared by every component family.
**
** Each component struct has a static table of eha_param rows: the name the
** engineer writes, its physical dimension, where it lives in the struct, its
** default and its accepted range.  One table serves four purposes: reading
** parameters from Lua (units, unknown names), validating them with a message
** that names component, parameter, value and range, documenting them, and
** letting the workbench browse and edit them.
*/
#ifndef EHA_PARAM_H
#define EHA_PARAM_H

#include <stddef.h>

#include "core/err.h"
#include "core/suggest.h"
#include "core/units.h"

enum {
	EHA_P_REQUIRED = 1 << 0,   /* no default: must be given */
	EHA_P_LO_OPEN  = 1 << 1,   /* value > lo  (else value >= lo) */
	EHA_P_HI_OPEN  = 1 << 2,   /* value < hi  (else value <= hi) */
	EHA_P_ANGULAR  = 1 << 3,   /* an angular rate: "Hz" is refused as ambiguous */
	EHA_P_OPTIONAL = 1 << 4,   /* NAN default means "not given"; range checked only when given */
	EHA_P_INTEGER  = 1 << 5    /* a count (pole pairs, teeth, switches): a whole number */
};

typedef struct eha_param {
	const char *name;
	const eha_dim *dim;
	size_t offset;        /* offsetof(struct, field): a double */
	double def;           /* default (ignored when EHA_P_REQUIRED) */
	double lo, hi;        /* accepted range; -INFINITY / INFINITY when open-ended */
	unsigned flags;
	const char *unit;     /* SI unit shown to the engineer, e.g. "m^2" */
	const char *doc;      /* one line for the man page and the workbench */
} eha_param;

/*
** A component kind: one record, defined next to its model and registered by
** one row of the registry (model/registry.c).  The name is what the engineer
** writes (eha.pump.gear{...}); the family says which slot of an actuator it
** fills and which operations table `ops` points at (eha_pump_ops for the
** pumps, eha_motor_ops for the motors, ...; NULL for families whose systems
** need no kind-specific code).
*/
typedef struct eha_component_desc {
	const char *name;              /* "cylinder", "pump.map", ... */
	const char *family;            /* "pump", "motor", ...; NULL for a part that is not a kind of its own */
	const char *doc;               /* one line for eha.kinds(), the man page and the workbench */
	const eha_param *params;
	int nparams;
	size_t size;                   /* sizeof the struct */
	/* cross-parameter checks after every value passed its range; may be NULL */
	int (*check)(void *obj, eha_err *err);
	const void *ops;               /* the family's operations of this kind, or NULL */
	/* a second parameter table read from the same Lua table into a second
	   struct (the fluid's viscosity law), or NULL */
	const struct eha_component_desc *more;
} eha_component_desc;

#define EHA_NPARAMS(a) ((int)(sizeof(a) / sizeof((a)[0])))

static inline double *eha_param_ptr(void *obj, const eha_param *p)
{
	return (double *)((char *)obj + p->offset);
}

/* fill every parameter with its default (NAN for required/optional ones) */
void eha_params_defaults(const eha_component_desc *d, void *obj);
/* find a parameter by name, or NULL */
const eha_param *eha_param_find(const eha_component_desc *d, const char *name);
/* the nearest parameter name by edit distance (for "did you mean"), or NULL if none is close */
const char *eha_param_suggest(const eha_component_desc *d, const char *name);
/* range check of one value: "cylinder: parameter 'area' = -1 m^2 is out of range (must be > 0 m^2)" */
int eha_param_check_value(const eha_component_desc *d, const eha_param *p, double v, eha_err *err);
/* every parameter set, finite and in range, then the component's own check */
int eha_params_check(const eha_component_desc *d, void *obj, eha_err *err);
/* "> 0 m^2", "0 .. 1", ">= 0 Pa" */
void eha_param_range_text(const eha_param *p, char *buf, size_t n);

/*
** Plausibility.  The accepted range above refuses the impossible (a
** negative mass); the plausible range flags the absurd that is still
** possible (a bulk modulus of 1e-300 Pa, a stroke of 1e300 m): almost
** always a wrong unit or a typo, so it is warned about, not refused.
** A parameter's plausible range is its own row of the table in param.c
** (physically justified there) or, when it has none, the generic range of
** its dimension, which bounds only the magnitude of a non-zero value.
*/
typedef struct eha_plausible {
	double lo, hi;        /* the range; of |v| when magnitude is set */
	int magnitude;        /* 1: the dimension's generic range, |v| for v != 0 */
	const char *why;      /* the justification, one line */
} eha_plausible;

/* the plausible range of p (a parameter of d); 0 when it has none (unnamed dimensions) */
int eha_param_plausible(const eha_component_desc *d, const eha_param *p, eha_plausible *out);
/* a valid v outside its plausible range: 1 and the warning in msg ("fluid:
   parameter 'bulk_modulus' = 1e-300 Pa is outside the plausible range
   1e+08 .. 3e+09 Pa (...)"), else 0 */
int eha_param_implausible(const eha_component_desc *d, const eha_param *p, double v, char *msg, size_t n);
/* the rows of the plausibility table, for the test that each names a parameter */
int eha_plausible_rows(const char **kind, const char **param, int i);


#endif
