/*
** step.h -- the metrics of a step test (what act:step reports).
**
** Two readings of the same response of the controlled position to a step
** from `from` to `to` at `at`:
**   command   what a requirement reads: against the command (y_init =
**             from, y_final = to), so a rod that never moved has no rise
**             time and is not settled, and one that stops short of the band
**             is not settled either; its final_value and steady_state_error
**             are the response's (the last sample, to minus it);
**   stepinfo  MATLAB's stepinfo: against the last sample; all NAN but the
**             final value when the response ended where it started.
** Definitions of each field: core/metrics.h.
*/
#ifndef EHA_STUDY_STEP_H
#define EHA_STUDY_STEP_H

#include "core/metrics.h"
#include "study/run.h"

/* 0, or -1 with err ("no samples after the step", or the metrics' reason) */
int eha_step_metrics(const eha_result *r, double at, double from, double to, const eha_stepinfo_opts *o,
                     eha_stepinfo *command, eha_stepinfo *stepinfo, eha_err *err);

#endif
