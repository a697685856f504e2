/*
** l_copy.c -- an actuator copied for a worker thread (see l_copy.h); the
** same copy act:bode makes for its workers (l_freq.c).
*/
#include "lua/l_copy.h"

#include <string.h>

#include "lua/l_actuator.h"

size_t lx_actuator_copy_size(void)
{
	return sizeof(lx_actuator);
}

eha_system *lx_actuator_copy(void *user, const eha_system *proto, void *storage, eha_err *err)
{
	const lx_actuator *a = user;
	lx_actuator *c = storage;
	(void)proto;
	memcpy(c, a, sizeof *c);
	/* the class and the layout are inside the struct: rebuild them in the copy */
	int rc = c->is_cva ? eha_cva_init(&c->cva, err) : eha_hydrostatic_init(&c->hyd, err);
	if (rc < 0)
		return NULL;
	eha_system *s = lx_actuator_system(c);
	s->command_fn = NULL;
	s->load_fn = NULL;
	s->sample_fn = NULL;
	s->fn_user = NULL;
	return s;
}
