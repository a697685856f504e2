/*
** bode_bound.h -- an upper bound on the gain of a Bode, and its verdict.
**
** Frischemeier's Fig. 4b and 8 bound the closed loop's gain from above by
** h_u: flat up to a corner frequency, then falling by a slope in dB per
** decade, valid for every amplitude.  The bound at f (Hz):
**
**   level_db                                  f <= corner_hz
**   level_db + slope * log10(f / corner_hz)   f >  corner_hz
**
** The verdict over a Bode is lua/ehalab/test.lua's t:bode_upper: every
** frequency is compared, the one with the least margin (bound - gain) is the
** worst, and the Bode passes when that margin is >= 0.  A frequency without
** a gain (a failed point: NAN) has no margin at all and fails, as in
** test.lua; a caller may leave points out (not run yet) with `skip`.
*/
#ifndef EHA_BODE_BOUND_H
#define EHA_BODE_BOUND_H

#include <stddef.h>

/* the bound of Frischemeier's Fig. 8 as examples/frischemeier_bode.lua
   states it (the paper gives neither the level below the corner nor the
   low-frequency end): +1 dB, then -12 dB per decade from 4 Hz */
#define EHA_BOUND_FIG8_CORNER_HZ 4.0
#define EHA_BOUND_FIG8_SLOPE_DB -12.0      /* dB per decade */
#define EHA_BOUND_FIG8_LEVEL_DB 1.0

typedef struct eha_bode_bound {
	double corner_hz;         /* > 0 */
	double slope_db;          /* dB per decade above the corner (negative: falling) */
	double level_db;          /* dB up to the corner */
} eha_bode_bound;

/* the bound at f Hz (f > 0; NAN otherwise) */
double eha_bode_upper_bound(double f, double corner_hz, double slope_db_per_decade, double level_db);

typedef struct eha_bode_verdict {
	int checked;              /* frequencies compared (0: no verdict) */
	int pass;                 /* every one at or below the bound */
	int worst;                /* the index of the one with the least margin */
	double freq, value, limit;/* there: Hz, gain dB (NAN for a failed point), bound dB */
	double margin;            /* limit - value, dB; -INFINITY for a failed point */
} eha_bode_verdict;

/*
** The verdict of n frequencies f[i] (Hz, > 0) with gains gain_db[i] against
** bound b; skip[i] != 0 leaves frequency i out (skip may be NULL).  0, or -1
** when no frequency was compared (v->checked = 0).
*/
int eha_bode_upper_verdict(const double *f, const double *gain_db, const unsigned char *skip, int n,
                           const eha_bode_bound *b, eha_bode_verdict *v);

/*
** The verdict as one line, as test.lua's bode_upper reports it:
**   "PASS: worst at 0.1 Hz: -0.01396 dB, <= 1 dB at 0.1 Hz (1 dB, -12 dB/decade from 4 Hz)"
** ("no frequency to check" when none was).  Returns the length snprintf gives.
*/
int eha_bode_verdict_text(const eha_bode_verdict *v, const eha_bode_bound *b, char *buf, size_t n);

#endif
