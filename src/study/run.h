/*
** run.h -- one simulation run of an actuator, and its result.
**
** A run integrates the actuator's ODE from rest, samples every output
** channel, every power term and every energy integral at a fixed output
** interval, and closes the power ledger.  The sample storage belongs to the
** caller (the Lua layer puts it in a userdata so the garbage collector and
** the memory budget see it); nothing here allocates per sample.
**
** Result channels, in order: "t", the architecture's outputs, then "P_<term>"
** (W) for every power term and "E_<term>" (J) for its running integral.
*/
#ifndef EHA_RUN_H
#define EHA_RUN_H

#include <signal.h>
#include <stddef.h>

#include "core/ode.h"
#include "system/system.h"

struct eha_result;

typedef struct eha_run_opts {
	double duration;       /* s, > 0 */
	double dt_out;         /* output interval, s, > 0 */
	double rtol;           /* CVODE relative tolerance */
	double hmax;           /* 0: no limit */
	volatile sig_atomic_t *abort_flag;
	eha_ode_stop_fn should_stop;
	void *stop_user;
	/* called with the partial result every progress_every s of wall time
	   (a live plot); non-zero stops the run and keeps what was computed */
	int (*progress)(void *user, const struct eha_result *r);
	void *progress_user;
	double progress_every;
} eha_run_opts;

typedef struct eha_balance {
	double input, output, loss, stored;   /* J */
	double residual;                      /* input - output - loss - stored */
	double relative;                      /* residual / |input| */
} eha_balance;

typedef struct eha_result {
	const eha_system_class *cls;
	int nch;              /* channels */
	int cap;              /* samples the buffer holds */
	int n;                /* samples written */
	double *data;         /* data[c * cap + k]; caller-owned, nch * cap doubles */
	double energy[EHA_MAX_POWER];        /* final integral of each power term, J */
	double stored_delta[EHA_MAX_POWER];  /* change of each stored term (closed form where it has one) */
	eha_balance balance;
	eha_ode_stats stats;
	double wall_time;     /* s */
	eha_ode_status status;
	double t_reached;
	char message[EHA_ERR_MSG + 32];   /* why the run stopped early, "" when complete: "<architecture>: <reason>" */
} eha_result;

/* number of samples and channels a run will produce */
int eha_run_samples(const eha_run_opts *o);
int eha_result_channels(const eha_system_class *cls);
/* name and unit of a result channel; the name is written to buf */
const char *eha_result_channel(const eha_system_class *cls, int c, char *buf, size_t n, const char **unit);
/* index of the channel called name, or -1 */
int eha_result_find(const eha_system_class *cls, const char *name);
static inline const double *eha_result_series(const eha_result *r, int c) { return r->data + (size_t)c * (size_t)r->cap; }

int eha_run_check_opts(const eha_run_opts *o, eha_err *err);

/*
** Where a run cavitated: each pressure node with a channel gas_<node> whose
** free-gas fraction exceeded EHA_CAVITATION_MIN at a sample, with the first
** and last such sample times, the largest fraction and the least gauge
** pressure p_<node> (NAN when the result has no such channel).  Returns the
** number of nodes written to out (at most max).
*/
#define EHA_CAVITATION_MIN 1e-6
typedef struct eha_cavitation {
	char node[8];
	double t_first, t_last, gas_max, p_min;
} eha_cavitation;
int eha_result_cavitation(const eha_result *r, eha_cavitation *out, int max);
/*
** Run.  r->data must point at eha_result_channels(cls) * eha_run_samples(o)
** doubles and r->cap be set.  Returns 0 when the run completed; otherwise -1
** with the reason in err and r->message, and the samples up to r->t_reached
** kept in r (r->n of them).
*/
int eha_run(eha_system *s, const eha_run_opts *o, eha_result *r, eha_err *err);

#endif
