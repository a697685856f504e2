/*
** freq_live.h -- a sine-dwell sweep (study/freq.h) run in the background,
** one frequency at a time, for a display that draws each point as it
** completes and may stop the sweep at any moment.
**
** The sweep runs on eha_freq_workers(o) POSIX threads of its own (none of
** them the caller's): each takes the next frequency of the list (the
** longest run first, as eha_freq_response orders them), runs it as a sweep
** of that one frequency -- eha_freq_response on the worker's own copy of the
** prototype, made by o->copy -- and publishes the point under a lock.  The
** runs are eha_freq_response's, so every point is bit for bit the one
** act:bode gives for the same options; eha_freq_live_read puts the points
** together and derives the curve's figures (eha_freq_derive) over the
** points done so far.
**
** eha_freq_live_stop asks the workers to stop: a run in progress sees it
** within 16 solver steps and ends; its point goes back to "not run", every
** point completed before is kept.  Nothing writes the prototype, and the
** caller must not either (nor free it) until eha_freq_live_free returned.
**
** A copy function is required: an actuator that calls Lua during a run
** cannot run on threads (the caller runs its frequencies one by one
** itself, e.g. through act:bode).
*/
#ifndef EHA_FREQ_LIVE_H
#define EHA_FREQ_LIVE_H

#include "study/freq.h"

/* what a frequency of the list is doing */
enum { EHA_LIVE_PENDING = 0, EHA_LIVE_RUNNING, EHA_LIVE_DONE };

typedef struct eha_freq_live eha_freq_live;

/*
** Start the sweep of o (its frequency list is copied; o->copy must be set;
** o->should_stop, if any, is asked too, from the workers).  NULL with err
** set on bad options or when out of memory or no thread could start.
*/
eha_freq_live *eha_freq_live_start(eha_system *proto, const eha_freq_opts *o, eha_err *err);

/*
** The sweep so far into r: r->pt must hold o->n points.  A point not done
** yet is marked failed with the message "not run yet" (derive skips it);
** state[i] (may be NULL) says which is which.  r's figures are derived over
** the points done.  Returns the number done.
*/
int eha_freq_live_read(eha_freq_live *lv, eha_freq_result *r, unsigned char *state);

/* 1 while a worker still runs (0: every point done, or stopped and quiet) */
int eha_freq_live_busy(eha_freq_live *lv);

/* the threads the sweep runs on */
int eha_freq_live_workers(const eha_freq_live *lv);

/* ask the workers to stop (returns at once; safe from any thread) */
void eha_freq_live_stop(eha_freq_live *lv);

/* stop, wait for the workers, free everything (NULL is fine) */
void eha_freq_live_free(eha_freq_live *lv);

#endif
