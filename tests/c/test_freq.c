/*
** test_freq.c -- the sine dwell (study/freq.h) on a system whose transfer
** function is known: a mass on a spring to the command, with a damper,
**
**   m x'' = k (u - x) - c x' - F
**
** so that, with w_n^2 = k/m and 2 zeta w_n = c/m, the position response is
**   X/U = w_n^2 / (w_n^2 - w^2 + 2 j zeta w_n w)
** and the dynamic compliance (the displacement in the force's direction, -x,
** over the force)
**   -X/F = 1 / (k - m w^2 + j c w).
** Closed forms of the second-order lag (zeta < 1/sqrt 2): the resonance at
** w_r = w_n sqrt(1 - 2 zeta^2) with |H| = 1/(2 zeta sqrt(1 - zeta^2)); -90
** degrees at w_n exactly; the gain falls to a level L (|H|^-2 = R) where
** r^2 = (1 - 2 zeta^2) + sqrt((1 - 2 zeta^2)^2 - 1 + R), r = w/w_n.
** Also: a sweep on 4 threads is bit for bit the serial one (this system
** and the EHA-SM of fixture_sm.h, stick-slip and all); a failing frequency
** keeps the others; phase unwrapping and the derived figures on a made-up
** curve; the option checks.
*/
#include "tap.h"

#include <stdlib.h>
#include <string.h>

#include "fixture_sm.h"
#include "study/freq.h"
#include "study/run.h"

#define PI 3.14159265358979323846

/* ------------------------------------------------- the test system */

#include "fixture_msd.h"

/* 20 Hz, zeta 0.3: its transient (time constant 1/(zeta w_n) = 27 ms) is gone after the default 0.5 s */
static const double FN = 20.0, ZETA = 0.3;    /* the mass is fixture_msd.h's 10 kg */

static void make_msd(msd *a)
{
	make_msd_at(a, FN, ZETA);
}

/* the analytic H(j 2 pi f): gain and phase (degrees) */
static void h_pos_at(double f, double fn, double zeta, double *gain, double *phase)
{
	double r = f / fn;
	double re = 1 - r * r, im = 2 * zeta * r;
	*gain = 1 / hypot(re, im);
	*phase = -atan2(im, re) * 180 / PI;
}

static void h_pos(double f, double *gain, double *phase)
{
	h_pos_at(f, FN, ZETA, gain, phase);
}

/* the sweep with buffers and copies of its own; 0 or -1 */
static int sweep(eha_system *proto, size_t size, eha_freq_opts *o, eha_freq_point *pts, eha_freq_result *r, eha_err *err)
{
	int nw = eha_freq_workers(o);
	size_t len = eha_freq_buffer_len(proto->cls, o);
	double *buf[64];
	void *sto[64];
	for (int w = 0; w < nw; w++) {
		buf[w] = malloc(sizeof(double) * len);
		sto[w] = malloc(size);
	}
	memset(r, 0, sizeof *r);
	r->pt = pts;
	int rc = eha_freq_response(proto, o, buf, sto, r, err);
	for (int w = 0; w < nw; w++) {
		free(buf[w]);
		free(sto[w]);
	}
	return rc;
}

static void msd_opts(eha_freq_opts *o, const double *f, int n, msd *a)
{
	eha_freq_defaults(o);
	o->freq = f;
	o->n = n;
	o->amplitude = 1e-3;
	o->rtol = 1e-8;
	o->copy = copy_msd;
	o->copy_size = sizeof(msd);
	o->copy_user = a;
}

/* ------------------------------------------------- the tests */

static void test_known_response(void)
{
	msd a;
	make_msd(&a);
	/* 12 frequencies around the resonance (18.1 Hz) */
	static const double f[] = { 4, 8, 12, 15, 17, 18, 19, 20, 21, 23, 27, 40 };
	enum { N = sizeof f / sizeof f[0] };
	eha_freq_opts o;
	msd_opts(&o, f, N, &a);
	eha_freq_point pts[N];
	eha_freq_result r;
	eha_err err = { "" };
	int rc = sweep(&a.base, sizeof a, &o, pts, &r, &err);
	tap_ok(rc == 0 && r.nfailed == 0, "sine dwell of the mass-spring-damper runs (%s)", err.msg);
	double wg = 0, wp = 0, wthd = 0, wexp = 1;
	for (int i = 0; i < N; i++) {
		double g, p;
		h_pos(f[i], &g, &p);
		wg = fmax(wg, fabs(pts[i].gain_db - 20 * log10(g)));
		wp = fmax(wp, fabs(pts[i].phase - p));
		wthd = fmax(wthd, pts[i].thd);
		wexp = fmin(wexp, pts[i].explained);
	}
	tap_ok(wg <= 0.1, "gain within 0.1 dB of |H(j 2 pi f)| at %d frequencies 4..40 Hz (worst %.2e dB)", N, wg);
	tap_ok(wp <= 0.5, "phase within 0.5 deg of arg H(j 2 pi f), unwrapped (worst %.2e deg)", wp);
	tap_ok(wthd < 1e-3, "THD of the linear system < 1e-3 (largest %.2e)", wthd);
	tap_ok(wexp > 0.999, "explained share of the linear system > 0.999 (least %.9f)", wexp);
	tap_ok(pts[0].t_settle >= 0.5 && pts[0].periods == 4 && pts[N - 1].periods == 4,
	       "defaults: settled %.4f s (>= 0.5 s), %d periods measured", pts[0].t_settle, pts[0].periods);
	tap_near(r.amplitude, 1e-3, 0, "the amplitude is kept with the result (m)");
	tap_ok(r.workers >= 1, "workers that ran: %d", r.workers);
}

static void test_derived(void)
{
	msd a;
	make_msd(&a);
	/* 61 frequencies, 1 to 100 Hz (8 % apart) */
	enum { N = 61 };
	double f[N];
	for (int i = 0; i < N; i++)
		f[i] = pow(10.0, 2.0 * i / (N - 1));
	eha_freq_opts o;
	msd_opts(&o, f, N, &a);
	eha_freq_point pts[N];
	eha_freq_result r;
	eha_err err = { "" };
	int rc = sweep(&a.base, sizeof a, &o, pts, &r, &err);
	tap_ok(rc == 0 && r.nfailed == 0, "61-point sweep runs (%s)", err.msg);
	double g0, p0;
	h_pos(f[0], &g0, &p0);
	tap_near(r.ref_db, 20 * log10(g0), 1e-3, "reference gain: the lowest frequency's (dB)");
	/* -3 dB below the reference: |H|^-2 = R0 10^0.3 */
	double R = pow(10.0, 0.3) / (g0 * g0), q = 1 - 2 * ZETA * ZETA;
	double fb = FN * sqrt(q + sqrt(q * q - 1 + R));
	tap_rel(r.bandwidth, fb, 0.005, "bandwidth (-3 dB, linear in log f between points 8 % apart) vs closed form (Hz)");
	tap_rel(r.f_phase90, FN, 0.002, "-90 deg frequency vs f_n (Hz)");
	double mr = 1 / (2 * ZETA * sqrt(1 - ZETA * ZETA));
	tap_near(r.peak_db, 20 * log10(mr) - r.ref_db, 0.02, "resonance peak above the reference vs 20 log10 M_r (dB)");
	tap_rel(r.peak_freq, FN * sqrt(1 - 2 * ZETA * ZETA), 0.01, "resonance frequency (parabola in log f) vs f_n sqrt(1 - 2 zeta^2) (Hz)");
	/* below the resonance: no -3 dB, no -90 deg; the gain rises to the last point, which is the peak */
	static const double fl[] = { 0.5, 1, 2 };
	msd_opts(&o, fl, 3, &a);
	eha_freq_point pl[3];
	rc = sweep(&a.base, sizeof a, &o, pl, &r, &err);
	tap_ok(rc == 0 && isnan(r.bandwidth) && isnan(r.f_phase90) && r.peak_freq == 2.0 &&
	       r.peak_db == pl[2].gain_db - pl[0].gain_db,
	       "0.5..2 Hz: bandwidth and -90 deg NaN; the largest gain is the last point's (%.4f dB at %g Hz)",
	       r.peak_db, r.peak_freq);
}

static void test_adaptive_settle(void)
{
	/* zeta 0.02: the transient decays with 1/(zeta w_n) = 0.4 s, so 0.5 s of
	   settling leaves 29 % of it; the residual doubles the settling */
	msd a;
	make_msd_at(&a, FN, 0.02);
	static const double f[] = { 10, 19, 20, 21, 30 };
	eha_freq_opts o;
	msd_opts(&o, f, 5, &a);
	eha_freq_point pts[5], fixed[5];
	eha_freq_result r;
	eha_err err = { "" };
	sweep(&a.base, sizeof a, &o, pts, &r, &err);
	o.settle_tol = 0;
	sweep(&a.base, sizeof a, &o, fixed, &r, &err);
	double wg = 0, wp = 0, fg = 0, fp = 0, wres = 0;
	int tries = 0;
	for (int i = 0; i < 5; i++) {
		double g, p;
		h_pos_at(f[i], FN, 0.02, &g, &p);
		wg = fmax(wg, fabs(pts[i].gain_db - 20 * log10(g)));
		wp = fmax(wp, fabs(pts[i].phase - p));
		fg = fmax(fg, fabs(fixed[i].gain_db - 20 * log10(g)));
		fp = fmax(fp, fabs(fixed[i].phase - p));
		wres = fmax(wres, pts[i].residual);
		tries = tries > pts[i].tries ? tries : pts[i].tries;
	}
	tap_ok(fg > 0.1 || fp > 0.5, "zeta 0.02, 0.5 s of settling only: off by %.3f dB, %.3f deg", fg, fp);
	tap_ok(wg <= 0.1 && wp <= 0.5, "... with the residual check (settling doubled up to %d times, to %.1f s): "
	       "within 0.1 dB and 0.5 deg (worst %.2e dB, %.2e deg)", tries - 1, pts[2].t_settle, wg, wp);
	tap_ok(wres <= 1e-2, "... every residual below settle_tol 1e-2 (largest %.2e)", wres);
}

static void test_peak_none(void)
{
	/* the curve by hand: falling, no point above the first */
	eha_freq_point p[4];
	memset(p, 0, sizeof p);
	double f[] = { 1, 2, 4, 8 }, g[] = { 1, 0.9, 0.5, 0.1 }, ph[] = { -10, -60, -120, 170 };
	for (int i = 0; i < 4; i++) {
		p[i].freq = f[i];
		p[i].gain = g[i];
		p[i].phase = ph[i];
	}
	eha_freq_result r = { .n = 4, .pt = p };
	eha_freq_derive(&r);
	tap_near(p[3].phase, -190, 1e-12, "unwrapping: +170 deg after -120 deg becomes -190 deg");
	tap_ok(r.peak_db == 0.0 && isnan(r.peak_freq), "no point above the reference: peak 0 dB, frequency NaN");
	/* -90 between 2 Hz (-60) and 4 Hz (-120): halfway in log f = 2 sqrt 2 Hz */
	tap_rel(r.f_phase90, 2 * sqrt(2.0), 1e-12, "-90 deg interpolated linearly in log f");
	/* -3 dB: 20 log10 0.9 = -0.915, 20 log10 0.5 = -6.02 dB */
	double d1 = 20 * log10(0.9), d2 = 20 * log10(0.5);
	double fb = exp(log(2.0) + (-3 - d1) / (d2 - d1) * (log(4.0) - log(2.0)));
	tap_rel(r.bandwidth, fb, 1e-12, "-3 dB interpolated linearly in log f");
	/* a failed point is skipped by unwrapping and by the crossings */
	p[1].failed = 1;
	p[2].phase = -120;
	p[3].phase = 170;
	eha_freq_derive(&r);
	tap_near(p[3].phase, -190, 1e-12, "unwrapping skips a failed point");
	tap_rel(r.f_phase90, exp(log(1.0) + 80.0 / 110.0 * log(4.0)), 1e-12, "-90 deg between the points that ran");
}

static void test_stiffness(void)
{
	msd a;
	make_msd(&a);
	static const double f[] = { 2, 18, 50 };
	eha_freq_opts o;
	msd_opts(&o, f, 3, &a);
	o.kind = EHA_FREQ_STIFFNESS;
	o.amplitude = 1000.0;      /* N */
	o.load = 500.0;            /* the mean force */
	eha_freq_point pts[3];
	eha_freq_result r;
	eha_err err = { "" };
	int rc = sweep(&a.base, sizeof a, &o, pts, &r, &err);
	tap_ok(rc == 0 && r.nfailed == 0, "stiffness kind runs (%s)", err.msg);
	double wg = 0, wp = 0;
	for (int i = 0; i < 3; i++) {
		double w = 2 * PI * f[i], re = a.k - a.m * w * w, im = a.c * w;
		wg = fmax(wg, fabs(pts[i].gain_db - 20 * log10(1 / hypot(re, im))));
		wp = fmax(wp, fabs(pts[i].phase - (-atan2(im, re) * 180 / PI)));
	}
	tap_ok(wg <= 0.1 && wp <= 0.5, "compliance -x/F vs 1/(k - m w^2 + j c w): worst %.2e dB, %.2e deg", wg, wp);
	tap_near(pts[0].mean, -500.0 / a.k, 1e-9, "the mean position under the mean load F0 is -F0/k (m)");
}

static void test_parallel_identical(void)
{
	msd a;
	make_msd(&a);
	enum { N = 9 };
	double f[N];
	for (int i = 0; i < N; i++)
		f[i] = 5.0 * pow(10.0, i / 8.0);
	eha_freq_opts o;
	msd_opts(&o, f, N, &a);
	eha_freq_point p1[N], p4[N];
	eha_freq_result r1, r4;
	eha_err err;
	o.workers = 1;
	sweep(&a.base, sizeof a, &o, p1, &r1, &err);
	o.workers = 4;
	sweep(&a.base, sizeof a, &o, p4, &r4, &err);
	int same = r4.workers == 4;
	for (int i = 0; i < N; i++)
		same = same && memcmp(&p1[i].gain, &p4[i].gain, sizeof(double)) == 0 &&
		       memcmp(&p1[i].phase, &p4[i].phase, sizeof(double)) == 0 &&
		       memcmp(&p1[i].thd, &p4[i].thd, sizeof(double)) == 0 &&
		       memcmp(&p1[i].explained, &p4[i].explained, sizeof(double)) == 0 &&
		       p1[i].stats.steps == p4[i].stats.steps;
	tap_ok(same, "mass-spring-damper: 4 workers (%d ran) give bit for bit the serial result", r4.workers);
}

static eha_system *copy_sm(void *user, const eha_system *proto, void *storage, eha_err *err)
{
	eha_hydrostatic *c = storage;
	memcpy(c, proto, sizeof *c);
	return eha_hydrostatic_init(c, err) < 0 ? NULL : &c->base;
}

static void test_parallel_sm(void)
{
	eha_hydrostatic a;
	make_sm(&a);
	eha_err err = { "" };
	tap_ok(eha_hydrostatic_init(&a, &err) == 0, "EHA-SM fixture builds (%s)", err.msg);
	static const double f[] = { 1, 3, 10, 30 };
	eha_freq_opts o;
	eha_freq_defaults(&o);
	o.freq = f;
	o.n = 4;
	o.amplitude = 2e-3;
	o.settle_time = 0.2;
	o.measure = 2;
	o.copy = copy_sm;
	o.copy_size = sizeof a;
	eha_freq_point p1[4], p4[4];
	eha_freq_result r1, r4;
	o.workers = 1;
	int rc1 = sweep(&a.base, sizeof a, &o, p1, &r1, &err);
	o.workers = 4;
	int rc4 = sweep(&a.base, sizeof a, &o, p4, &r4, &err);
	int same = rc1 == 0 && rc4 == 0 && r1.nfailed == 0 && r4.workers == 4;
	for (int i = 0; i < 4; i++)
		same = same && memcmp(&p1[i].gain, &p4[i].gain, sizeof(double)) == 0 &&
		       memcmp(&p1[i].phase, &p4[i].phase, sizeof(double)) == 0 &&
		       memcmp(p1[i].harmonic, p4[i].harmonic, sizeof p1[i].harmonic) == 0 &&
		       p1[i].stats.steps == p4[i].stats.steps && p1[i].stats.events == p4[i].stats.events;
	tap_ok(same, "EHA-SM (stick-slip, events): 4 threads give bit for bit the serial result (%s)", err.msg);
	tap_ok(p1[0].gain_db < 0.1 && p1[0].gain_db > -1.5 && p1[3].gain_db < -5,
	       "EHA-SM at 2 mm: %.3f dB at 1 Hz, %.3f dB at 30 Hz", p1[0].gain_db, p1[3].gain_db);
	tap_ok(a.base.cls == &a.cls, "the prototype is left as it was");
}

static void test_failure_kept(void)
{
	msd a;
	make_msd(&a);
	a.fail_freq = 7.0;
	static const double f[] = { 5, 7, 9 };
	eha_freq_opts o;
	msd_opts(&o, f, 3, &a);
	o.workers = 2;
	eha_freq_point pts[3];
	eha_freq_result r;
	eha_err err = { "" };
	int rc = sweep(&a.base, sizeof a, &o, pts, &r, &err);
	tap_ok(rc == 0 && r.nfailed == 1 && pts[1].failed && !pts[0].failed && !pts[2].failed,
	       "a solver failure at 7 Hz keeps 5 and 9 Hz (failed: %d)", r.nfailed);
	tap_contains(pts[1].message, "at 7 Hz: msd:", "the failure names the frequency and the system");
	tap_ok(isnan(pts[1].gain_db) && isnan(pts[1].phase) && isfinite(pts[2].phase),
	       "the failed point is NaN; the others are numbers");
}

static void test_checks(void)
{
	eha_freq_opts o;
	eha_err err;
	double f[] = { 1, 2, 2 };
	eha_freq_defaults(&o);
	o.amplitude = 1e-3;
	o.freq = f;
	o.n = 0;
	tap_ok(eha_freq_check(&o, &err) < 0, "empty list refused");
	tap_contains(err.msg, "empty", "  ... says so");
	o.n = 3;
	tap_ok(eha_freq_check(&o, &err) < 0, "non-increasing list refused");
	tap_contains(err.msg, "frequency 3 = 2 Hz follows 2 Hz", "  ... naming the frequency");
	f[0] = -1;
	o.n = 2;
	eha_freq_check(&o, &err);
	tap_contains(err.msg, "frequency 1 = -1 Hz must be > 0 Hz", "a non-positive frequency refused");
	f[0] = 1;
	o.dt = 0.01;
	o.n = 2;
	f[1] = 20;
	tap_ok(eha_freq_check(&o, &err) < 0, "f above 1/(8 dt) refused");
	tap_contains(err.msg, "at most 1/(8 dt) = 12.5 Hz", "  ... stating the limit");
	o.dt = 0;
	o.amplitude = 0;
	eha_freq_check(&o, &err);
	tap_contains(err.msg, "'amplitude' = 0 m must be > 0", "a zero amplitude refused");
	o.amplitude = 1e-3;
	o.measure = 0;
	eha_freq_check(&o, &err);
	tap_contains(err.msg, "'measure' = 0 periods is out of range (accepted: 1 .. 10000)", "no measured period refused");
	/* the plan: at 0.1 Hz one measured period after 0.5 s, at 30 Hz 4 after 15 periods */
	eha_freq_defaults(&o);
	double ts, dt;
	int np, ns;
	eha_freq_plan(&o, 0.1, &ts, &np, &dt, &ns);
	tap_ok(np == 1 && fabs(ts - 0.625) < 1e-12 && dt == 10.0 / 64 && ns == 69,
	       "plan at 0.1 Hz: settle %g s (0.5 s up to a sample), %d period, dt %g s, %d samples", ts, np, dt, ns);
	eha_freq_plan(&o, 32, &ts, &np, &dt, &ns);
	tap_ok(np == 4 && fabs(ts - 0.5) < 1e-12 && ns == 64 * 20 + 1,
	       "plan at 32 Hz: settle %g s (16 periods), %d periods, %d samples", ts, np, ns);
}

int main(void)
{
	test_known_response();
	test_derived();
	test_adaptive_settle();
	test_peak_none();
	test_stiffness();
	test_parallel_identical();
	test_parallel_sm();
	test_failure_kept();
	test_checks();
	return tap_done();
}
