/*
** modes.h -- the modes of the parts every architecture shares, in words, and
** what a linear model makes of them (system.h: the modes operation).
**
** The text is a list "part: mode; part: mode; ...".  For a linear model
** (the EHA_HOLD flags) the rod is fixed in a mode that is smooth about its
** state:
**   dry friction with a break-away force (rod.h): stuck, it stays stuck
**       (AS_IS: x and v do not move) or, with SLIDING, slides: its Coulomb
**       and Stribeck parts, a constant while it slides one way, are dropped
**       and the stick/slip modes switched off, so that the friction force is
**       its viscous part d v on both sides of v = 0 (rod.c would otherwise
**       limit a just-released rod's friction to the driving force, which is
**       not smooth at v = 0).  Sliding already, it keeps its direction.
**   LuGre has no stuck mode: at rest its bristles are a spring sigma0 with
**       the damping sigma1 + sigma2 (pre-sliding; at v = 0 and z = 0 the two
**       direction sets meet, and a central difference takes their mean).
**       With EHA_HOLD_SLIDING the bristles no longer act (sigma0 = sigma1 = 0: the
**       friction is sigma2 v, and z, which nothing reads any more, is an
**       integrator of v: an eigenvalue 0 of its own).
** The end stops are in contact or free; a linear model keeps the mode.
** The position controller's deadband (controller.h): an error within it has
** no gain; with EHA_HOLD_DEADBAND it is taken outside it (the deadband set
** to 0: the error's full gain, as for an error beyond it).
*/
#ifndef EHA_MODES_H
#define EHA_MODES_H

#include <stddef.h>

#include "system/rod.h"
#include "system/system.h"

typedef struct eha_modes_text {
	char *buf;
	size_t n;
	int len;           /* what the entries take in all (buf holds at most n - 1 of it), as snprintf */
} eha_modes_text;

void eha_modes_init(eha_modes_text *t, char *buf, size_t n);
/* append one "part: mode" entry, "; " before all but the first */
void eha_modes_add(eha_modes_text *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* the rod at velocity v: its friction's mode and its end stops'; with hold,
   first fixed for a linear model as above (that changes r: a copy's) */
void eha_rod_modes(eha_rod *r, double v, int hold, eha_modes_text *t);
/* the position controller at the error e (before its deadband); with hold, as above */
void eha_pid_modes(eha_pid *c, double e, int hold, eha_modes_text *t);

#endif
