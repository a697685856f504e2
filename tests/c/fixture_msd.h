/*
** fixture_msd.h -- a mass-spring-damper as an eha_system of its own, for the
** frequency-response tests (test_freq.c, test_freq_live.c): the command
** drives the spring's far end, the external load pushes the mass; its
** transfer function is known in closed form, so a sine dwell on it can be
** checked against H(j 2 pi f).
*/
#ifndef EHA_FIXTURE_MSD_H
#define EHA_FIXTURE_MSD_H

#include <string.h>

#include "system/system.h"

typedef struct msd {
	eha_system base;
	double m, k, c;
	double fail_freq;        /* eval fails (fatal) after 0.2 s when the command's frequency is this */
} msd;

static const eha_channel msd_out[] = {
	{ "x_ref", "m", "command" }, { "x", "m", "position" }, { "v", "m/s", "velocity" },
};
static const eha_power_term msd_power[] = {
	{ "kinetic", EHA_PW_STORED, EHA_STAGE_CYLINDER, "kinetic energy of the mass" },
};

static void msd_tolerances(const eha_system *s, double *nominal)
{
	nominal[0] = 1e-3;       /* m: the amplitude's scale */
	nominal[1] = 0.1;        /* m/s */
}

static int msd_initial(eha_system *s, double *y, eha_err *err)
{
	msd *a = (msd *)s;
	double xr, f;
	if (eha_system_rest(s, -1.0, 1.0, &xr, &f, err) < 0)
		return -1;
	y[0] = xr - f / a->k;    /* the spring carries the load */
	y[1] = 0.0;
	return 0;
}

static int msd_eval(eha_system *s, double t, const double *y, double *ydot, double *out, double *pw)
{
	msd *a = (msd *)s;
	if (a->fail_freq > 0.0 && s->command.freq == a->fail_freq && t > 0.2)
		return -1;
	double u = eha_system_command(s, t), F = eha_system_load(s, t, y[0], y[1]);
	double acc = (a->k * (u - y[0]) - a->c * y[1] - F) / a->m;
	ydot[0] = y[1];
	ydot[1] = acc;
	if (out) {
		out[0] = u;
		out[1] = y[0];
		out[2] = y[1];
	}
	if (pw)
		pw[0] = a->m * y[1] * acc;
	return 0;
}

static void msd_stored(const eha_system *s, const double *y, double *E)
{
	E[0] = 0.5 * ((const msd *)s)->m * y[1] * y[1];
}

static const eha_system_class msd_class = {
	.architecture = "msd", .nstates = 2, .nroots = 0, .noutputs = 3, .npower = 1,
	.outputs = msd_out, .power = msd_power, .out_position = 1, .out_command = 0,
	.tolerances = msd_tolerances, .initial = msd_initial, .eval = msd_eval, .stored_energy = msd_stored,
};

/* m = 10 kg with natural frequency fn (Hz) and damping ratio zeta */
static inline void make_msd_at(msd *a, double fn, double zeta)
{
	const double mass = 10.0, wn = 2 * 3.14159265358979323846 * fn;
	memset(a, 0, sizeof *a);
	a->base.cls = &msd_class;
	a->m = mass;
	a->k = mass * wn * wn;
	a->c = mass * 2 * zeta * wn;
}

/* eha_freq_opts.copy: the struct is all there is */
static inline eha_system *copy_msd(void *user, const eha_system *proto, void *storage, eha_err *err)
{
	memcpy(storage, proto, sizeof(msd));
	return storage;
}

#endif
