/*
** l_signal.h -- signals (commands, load profiles) from Lua values.
*/
#ifndef EHA_L_SIGNAL_H
#define EHA_L_SIGNAL_H

#include "core/signal.h"
#include "lua/lx.h"

#define LX_SIGNAL_MAXPWL 4096

/* the signal table (or number) at idx into s; pwl breakpoints go to buf
   (2 * maxpts doubles, caller-owned); values checked against dim (NULL: any).
   Raises on error. */
int lx_to_signal(lua_State *L, int idx, const eha_dim *dim, const char *what, eha_signal *s, double *buf, int maxpts);

#endif
