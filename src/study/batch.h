/*
** batch.h -- independent runs of one actuator on all cores.
**
** The studies (load spectra, velocity steps, load holding) each make a few
** runs of the same actuator under different commands and loads.  The runs
** do not depend on each other: they go to up to `workers` POSIX threads,
** each run on a fresh copy of the prototype made by the caller's copy
** function, and each writes into the result buffer the caller gave it.  A
** run is the same whichever thread makes it, so the results do not depend
** on the number of workers (bit for bit).  Without a copy function (an
** actuator whose controller calls Lua) the runs are made on the prototype,
** one after the other, in the calling thread.
*/
#ifndef EHA_BATCH_H
#define EHA_BATCH_H

#include <signal.h>
#include <stddef.h>

#include "core/err.h"
#include "study/run.h"

#define EHA_BATCH_MAX_WORKERS 256

/* one run: what drives it, and where its samples go */
typedef struct eha_batch_job {
	eha_signal command;     /* a position (closed loop) or the drive's input (open loop) */
	eha_signal load;        /* N, positive opposes extension */
	int open_loop;
	eha_run_opts run;       /* duration, dt_out, rtol, hmax (the limits come from the batch) */
	eha_result *result;     /* data and cap set by the caller: eha_run_samples(&run) samples */
	/* out */
	int rc;                 /* eha_run's: 0, or -1 with err (the partial samples kept) */
	int ran;                /* 0: not run (the batch was stopped first) */
	eha_err err;
} eha_batch_job;

typedef struct eha_batch_opts {
	int workers;            /* 0: one per online core; capped by the number of runs */
	/* a copy of proto in storage (copy_size bytes), as eha_freq_opts.copy;
	   NULL: every run on proto, in the calling thread */
	eha_system *(*copy)(void *user, const eha_system *proto, void *storage, eha_err *err);
	size_t copy_size;
	void *copy_user;
	volatile sig_atomic_t *abort_flag;
	eha_ode_stop_fn should_stop;   /* safe to call from any thread */
	void *stop_user;
} eha_batch_opts;

/* the threads a batch of n runs uses */
int eha_batch_workers(const eha_batch_opts *o, int n);

/*
** Run the n jobs; storage[w] is worker w's copy storage (copy_size bytes,
** 16-aligned), for w < eha_batch_workers(o, n).  Returns 0 when every run
** was made (each job's rc says how it went), -1 when the batch was stopped
** (interrupted or past the time limit: the runs not made have ran = 0) or
** could not start, with err.
*/
int eha_batch_run(eha_system *proto, eha_batch_job *jobs, int n, const eha_batch_opts *o, void *const *storage,
                  eha_err *err);

#endif
