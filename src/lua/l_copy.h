/*
** l_copy.h -- a copy of an actuator for a worker thread, in the shape
** eha_freq_opts.copy takes (study/freq.h), for C callers outside the Lua
** bindings (the workbench's Frequency screen).
**
** An lx_actuator is a plain struct whose class and state layout live inside
** it: the copy is the struct, rebound by its architecture's init.  Its pump
** maps, viscosity tables and curves point at the arrays of the original,
** which are read only; the original must outlive every copy.  The copy has
** no Lua hooks (command, load and sample functions cleared): an actuator
** with a control.lua law, which calls Lua at its sample rate, must not be
** copied (act:bode runs its frequencies in its own thread instead).
*/
#ifndef EHA_L_COPY_H
#define EHA_L_COPY_H

#include <stddef.h>

#include "core/err.h"
#include "system/system.h"

/* bytes of storage a copy takes */
size_t lx_actuator_copy_size(void);

/* user: the const lx_actuator * to copy; the copy's system, or NULL with err */
eha_system *lx_actuator_copy(void *user, const eha_system *proto, void *storage, eha_err *err);

#endif
