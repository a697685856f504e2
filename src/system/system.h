/*
** system.h -- an actuator of one architecture as one ODE, seen from the
** study layer.
**
** An architecture (FPVS, VPFS, CVA, ...) is a class: the number of states and
** root functions, the output channels it writes at each sample, and the terms
** of its power ledger.  One function, eval(), computes the derivatives and,
** on request, the outputs and the power terms from the same intermediate
** values, so that what is plotted, what is integrated and what is accounted
** can never disagree.
**
** Power ledger: every term is a power in W with a kind.  For every run
**     E_input = E_output + E_loss + dE_stored
** where each E is the time integral of its terms and dE_stored uses the
** closed form of the stored energy where one exists (kinetic, springs,
** bristles) and the integral of its rate otherwise (fluid compression with a
** position-dependent volume has no exact energy function in the linear
** capacitance model).
*/
#ifndef EHA_SYSTEM_H
#define EHA_SYSTEM_H

#include "core/err.h"
#include "core/signal.h"

#define EHA_MAX_STATES 32
#define EHA_MAX_OUTPUTS 48
#define EHA_MAX_POWER 32

typedef enum eha_pw_kind { EHA_PW_INPUT, EHA_PW_OUTPUT, EHA_PW_LOSS, EHA_PW_STORED } eha_pw_kind;

typedef struct eha_power_term {
	const char *name;
	eha_pw_kind kind;
	const char *doc;
} eha_power_term;

typedef struct eha_channel {
	const char *name;
	const char *unit;
	const char *doc;
} eha_channel;

typedef struct eha_system eha_system;

typedef struct eha_system_class {
	const char *architecture;
	int nstates, nroots, noutputs, npower;
	const eha_channel *outputs;
	const eha_power_term *power;
	int out_position;      /* index of the controlled position among the outputs */
	int out_command;       /* index of the command */
	void (*tolerances)(const eha_system *s, double *atol);
	/* initial state (and modes) at rest at the command's initial value */
	int (*initial)(eha_system *s, double *y, eha_err *err);
	/* ydot always; out[noutputs] and pw[npower] when not NULL.
	   0 ok, > 0 recoverable (unphysical trial state), < 0 fatal */
	int (*eval)(eha_system *s, double t, const double *y, double *ydot, double *out, double *pw);
	int (*roots)(eha_system *s, double t, const double *y, double *g);
	int (*event)(eha_system *s, double t, double *y, const int *dir);
	/* stored energies E[npower] for the STORED terms with a closed form, NAN otherwise */
	void (*stored_energy)(const eha_system *s, const double *y, double *E);
} eha_system_class;

/* every architecture struct starts with this */
struct eha_system {
	const eha_system_class *cls;
	eha_signal command;     /* the position command (set by the study) */
};

const char *eha_pw_kind_name(eha_pw_kind k);

#endif
