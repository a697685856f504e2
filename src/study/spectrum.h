/*
** spectrum.h -- the load-spectrum test (Yang 2024 section 4.1, Table 3): a
** sinusoidal position command against a sinusoidal load, and where the power
** goes, averaged over whole periods.
**
**   command  x_ref(t) = around + a sin(2 pi f t)
**   load     F(t) = offset + F0 sin(2 pi f t + phi)     (positive opposes extension)
**
** phi is the load's lead over the commanded displacement; Yang leads it by
** 90 degrees, F = F0 cos(2 pi f t): in phase with the velocity, so that the
** cylinder always works against it and no power flows back ("to avoid a
** negative load").  The run starts at rest at `around` under F(0), lasts
** settle + periods periods, and samples `samples` times a period, so that
** the window [settle/f, (settle + periods)/f] starts and ends on a sample.
** Over that window (trapezoidal means):
**
**   mean[k]      the mean of every power term of the ledger, W
**   input        the sum of the INPUT terms (electrical; a CVA's supply and
**                reservoir), output the OUTPUT terms (the load), loss the
**                LOSS terms, stored the STORED terms' mean rates
**   stage_loss   the LOSS terms summed by the stage they sit in
**                (eha_pw_stage: drive, motor, pump, lines and valves,
**                cylinder, other)
**   efficiency   output / input
**   with a source of efficiency eta_s (an engine-driven pump, 85 % in Yang;
**   electric generation times distribution, 90 %):
**                input_with_source = input / eta_s, source_loss = the
**                difference, efficiency_with_source = output / input_with_source
**   tracking     the fundamentals of x and x_ref over the window (single-bin
**                DFT): amplitude_error = |X1| - |R1| (m), phase_error =
**                arg X1 - arg R1 wrapped to (-pi, pi] (negative: x lags),
**                max_error = max |x - x_ref| over the window
**   velocity     the fundamental of v, V1, and output_fundamental =
**                F0 |V1| cos(arg V1 - phi) / 2: the mean work of the
**                motion's fundamental against the load (the harmonics of v
**                do no mean work against a pure sine), which the mean of
**                the load's power term must equal
*/
#ifndef EHA_SPECTRUM_H
#define EHA_SPECTRUM_H

#include "core/err.h"
#include "study/run.h"

typedef struct eha_spectrum_opts {
	double amplitude;       /* a, m, > 0 */
	double frequency;       /* f, Hz, > 0 */
	double around;          /* m */
	double load_amplitude;  /* F0, N (any sign) */
	double load_phase;      /* phi, rad: the load's lead over the displacement */
	double load_offset;     /* N */
	int settle;             /* periods discarded, >= 0 (1) */
	int periods;            /* periods averaged, >= 1 (2) */
	int samples;            /* output samples a period, >= 16 (2000) */
	double rtol, hmax;      /* as for eha_run (1e-6, 0) */
	double source_efficiency;   /* (0, 1]; 1: no source */
} eha_spectrum_opts;

typedef struct eha_spectrum_result {
	double t_from, t_to;    /* the window, s */
	int nterms;
	double mean[EHA_MAX_POWER];             /* W, each term of the ledger */
	double input, output, loss, stored;     /* W */
	double stage_loss[EHA_NSTAGES];         /* W */
	double efficiency;
	double input_with_source, source_loss, efficiency_with_source;
	double x_amplitude, x_phase, ref_amplitude, ref_phase;   /* m, rad */
	double amplitude_error, phase_error, max_error;          /* m, rad, m */
	double v_amplitude, v_phase;            /* m/s, rad (NAN without a v channel) */
	double output_fundamental;              /* W */
	double balance_relative;                /* the whole run's energy balance residual */
} eha_spectrum_result;

void eha_spectrum_defaults(eha_spectrum_opts *o);
/* the options' ranges; messages name the option and the accepted range */
int eha_spectrum_check(const eha_spectrum_opts *o, eha_err *err);
/* the command, the load and the run's duration and output interval */
void eha_spectrum_plan(const eha_spectrum_opts *o, eha_signal *command, eha_signal *load, eha_run_opts *run);
/* the averages of a complete run made as planned; -1 with err when the
   window holds no whole period */
int eha_spectrum_analyse(const eha_spectrum_opts *o, const eha_result *r, eha_spectrum_result *out, eha_err *err);

/* the samples k0..k1 of t inside [ta, tb] (to a millionth of the spacing); 0, or -1 when fewer than two */
int eha_result_window(const eha_result *r, double ta, double tb, int *k0, int *k1);

#endif
