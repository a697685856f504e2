/*
** powerflow.h -- the power-flow stages of a run, what the Power screen
** shows (study layer: no curses, no Lua).
**
** A run's ledger (system.h) is a flat list of named power terms.  The screen
** shows them as a chain, the way the power travels:
**
**     input -> drive -> motor -> pump -> lines and valves -> cylinder -> output
**
** Each term belongs to the stage the architecture gave it (eha_power_term's
** stage, system.h); an INPUT term enters the chain at its stage (electrical at the drive, a
** speed-source motor's shaft power at the pump, the CVA's supply and the
** reservoir at the lines), LOSS and STORED terms leave it there, and what
** comes out of a stage is what goes into the next:
**
**     in(k)  = out(k - 1) + entering(k)
**     out(k) = in(k) - loss(k) - stored(k)
**
** The OUTPUT stage receives out(cylinder); its out is the output terms
** (load), and the difference is the balance residual, input - output - loss
** - stored.  A term of EHA_STAGE_OTHER lands in the "other" stage, between
** the cylinder and the output, so it still shows and still counts.
**
** Two values of everything, indexed by EHA_PF_INST and EHA_PF_AVG:
**   instantaneous   the P_<term> channel at the chosen sample, W
**   average         E_<term>(t) / t, the mean power over [0, t], W (NAN at t = 0)
** and each term also in % of the input (the sum of the INPUT terms; NAN when
** that is not positive: nothing drawn, or the load drives the actuator).
*/
#ifndef EHA_STUDY_POWERFLOW_H
#define EHA_STUDY_POWERFLOW_H

#include "study/run.h"
#include "system/system.h"

enum { EHA_PF_INST = 0, EHA_PF_AVG = 1 };

/* the stages in chain order: those of the ledger (system.h) */
typedef enum eha_pf_stage_id {
	EHA_PF_DRIVE = EHA_STAGE_DRIVE,
	EHA_PF_MOTOR = EHA_STAGE_MOTOR,
	EHA_PF_PUMP = EHA_STAGE_PUMP,
	EHA_PF_LINES = EHA_STAGE_LINES,
	EHA_PF_CYLINDER = EHA_STAGE_CYLINDER,
	EHA_PF_OTHER = EHA_STAGE_OTHER,
	EHA_PF_OUTPUT = EHA_STAGE_OUTPUT,
	EHA_PF_NSTAGES = EHA_NSTAGES
} eha_pf_stage_id;

typedef struct eha_pf_term {
	const char *name;      /* the ledger term ("motor_copper"); the class's string */
	eha_pw_kind kind;
	int stage;             /* eha_pf_stage_id */
	int ch_p, ch_e;        /* its P_ and E_ channels in the result, -1 if absent */
	double w[2];           /* W, [EHA_PF_INST] and [EHA_PF_AVG] */
	double pct[2];         /* % of the input */
} eha_pf_term;

typedef struct eha_pf_stage {
	const char *name;      /* "drive", "motor", "pump", "lines and valves", "cylinder", "other", "output" */
	int nterm;
	int term[EHA_MAX_POWER];   /* indices into eha_powerflow.term, in ledger order */
	double entering[2];    /* INPUT terms of this stage, W */
	double in[2];          /* out of the stage before plus entering */
	double loss[2];        /* LOSS terms */
	double stored[2];      /* rate of the STORED terms */
	double out[2];         /* in - loss - stored; for the output stage the OUTPUT terms */
} eha_pf_stage;

typedef struct eha_powerflow {
	int k;                 /* the sample used, -1 when the result has none */
	double t;              /* its time, s */
	double t_end;          /* time of the last sample, s */
	int nterm;
	eha_pf_term term[EHA_MAX_POWER];
	eha_pf_stage stage[EHA_PF_NSTAGES];
	/* totals by kind, W */
	double input[2], output[2], loss[2], stored[2];
	double residual[2];    /* input - output - loss - stored, W */
	double residual_pct[2];/* in % of the input */
	eha_balance balance;   /* the result's balance of the whole run (J), copied */
} eha_powerflow;

/* "drive", ..., "output" */
const char *eha_pf_stage_name(int stage);

/* the sample nearest t (NAN or t at or past the end: the last one); -1 without samples */
int eha_pf_sample(const eha_result *r, double t);

/*
** Fill pf from the result at the sample nearest t (NAN: the last sample, as
** while running).  Reads only r->n samples, so a partial result is fine.
** Returns 0, or -1 when the result has no samples (pf->k = -1, terms and
** stages named, values NAN).
*/
int eha_powerflow_compute(eha_powerflow *pf, const eha_result *r, double t);

#endif
