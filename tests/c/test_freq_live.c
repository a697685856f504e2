/*
** test_freq_live.c -- the sine dwell in the background, point by point
** (study/freq_live.h), and the upper Bode bound with its verdict
** (study/bode_bound.h).
**
** The system is test_freq.c's mass on a spring to the command with a
** damper (20 Hz, zeta 0.3), whose sweep eha_freq_response computes: the
** background sweep must give the same points bit for bit and the same
** derived figures, keep the points done when it is stopped (and only them,
** each still bit for bit), keep a failed point as failed beside the
** others, and refuse a prototype it cannot copy.  The bound and the verdict
** are worked out by hand from the formula in bode_bound.h (that of
** lua/ehalab/test.lua's t:bode_upper).
*/
#include "tap.h"

#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "study/bode_bound.h"
#include "study/freq.h"
#include "study/freq_live.h"
#include "study/run.h"

#define PI 3.14159265358979323846

#include "fixture_msd.h"

/* 20 Hz, zeta 0.3, as test_freq.c's */
static void make_msd(msd *a)
{
	make_msd_at(a, 20.0, 0.3);
}

static void msd_opts(eha_freq_opts *o, const double *f, int n)
{
	eha_freq_defaults(o);
	o->freq = f;
	o->n = n;
	o->amplitude = 1e-3;
	o->rtol = 1e-8;
	o->copy = copy_msd;
	o->copy_size = sizeof(msd);
	o->workers = 2;
}

/* eha_freq_response's sweep of the same options */
static int reference(msd *a, const eha_freq_opts *o, eha_freq_point *pts, eha_freq_result *r)
{
	int nw = eha_freq_workers(o);
	size_t len = eha_freq_buffer_len(a->base.cls, o);
	double *buf[8];
	void *sto[8];
	for (int w = 0; w < nw; w++) {
		buf[w] = malloc(sizeof(double) * len);
		sto[w] = malloc(sizeof(msd));
	}
	memset(r, 0, sizeof *r);
	r->pt = pts;
	eha_err err;
	int rc = eha_freq_response(&a->base, o, buf, sto, r, &err);
	for (int w = 0; w < nw; w++) {
		free(buf[w]);
		free(sto[w]);
	}
	return rc;
}

static void nap(double s)
{
	struct timespec ts = { (time_t)s, (long)((s - (double)(time_t)s) * 1e9) };
	nanosleep(&ts, NULL);
}

static int same_point(const eha_freq_point *a, const eha_freq_point *b)
{
	return memcmp(&a->gain, &b->gain, sizeof(double)) == 0 && memcmp(&a->gain_db, &b->gain_db, sizeof(double)) == 0 &&
	       memcmp(&a->thd, &b->thd, sizeof(double)) == 0 && memcmp(&a->explained, &b->explained, sizeof(double)) == 0 &&
	       memcmp(a->harmonic, b->harmonic, sizeof a->harmonic) == 0 && a->stats.steps == b->stats.steps &&
	       a->failed == b->failed;
}

static void test_same_as_response(void)
{
	msd a;
	make_msd(&a);
	enum { N = 9 };
	double f[N];
	for (int i = 0; i < N; i++)
		f[i] = 5.0 * pow(10.0, i / 8.0);
	eha_freq_opts o;
	msd_opts(&o, f, N);
	o.copy_user = &a;
	eha_freq_point ref[N], pts[N];
	eha_freq_result rr, r = { .pt = pts };
	tap_ok(reference(&a, &o, ref, &rr) == 0 && rr.nfailed == 0, "the reference sweep runs");
	eha_err err = { "" };
	eha_freq_live *lv = eha_freq_live_start(&a.base, &o, &err);
	tap_ok(lv != NULL, "a background sweep starts (%s)", err.msg);
	if (lv == NULL)
		return;
	tap_ok(eha_freq_live_workers(lv) == 2, "on the 2 workers asked for (%d)", eha_freq_live_workers(lv));
	int polls = 0;
	while (eha_freq_live_busy(lv) && polls < 20000) {
		nap(0.001);
		polls++;
	}
	unsigned char st[N];
	int done = eha_freq_live_read(lv, &r, st);
	tap_ok(done == N && !eha_freq_live_busy(lv), "every frequency done (%d of %d)", done, N);
	int same = 1, all_done = 1;
	for (int i = 0; i < N; i++) {
		same = same && same_point(&pts[i], &ref[i]) && memcmp(&pts[i].phase, &ref[i].phase, sizeof(double)) == 0;
		all_done = all_done && st[i] == EHA_LIVE_DONE;
	}
	tap_ok(same, "each point bit for bit eha_freq_response's, phase unwrapped the same");
	tap_ok(all_done, "each point's state is DONE");
	tap_ok(memcmp(&r.bandwidth, &rr.bandwidth, sizeof(double)) == 0 && memcmp(&r.f_phase90, &rr.f_phase90, sizeof(double)) == 0 &&
	       memcmp(&r.peak_db, &rr.peak_db, sizeof(double)) == 0 && r.nfailed == 0,
	       "the derived figures: -3 dB %.6g Hz, -90 deg %.6g Hz, peak %.4g dB, as eha_freq_response's", r.bandwidth,
	       r.f_phase90, r.peak_db);
	eha_freq_live_free(lv);
	tap_ok(a.base.cls == &msd_class && a.base.command.kind == 0, "the prototype is left as it was");
}

static void test_stop_keeps(void)
{
	msd a;
	make_msd(&a);
	/* long runs: periods of 0.1 s and more, the settling doubled up to 8 s when not periodic */
	enum { N = 24 };
	double f[N];
	for (int i = 0; i < N; i++)
		f[i] = 0.1 * pow(300.0, i / (double)(N - 1));
	eha_freq_opts o;
	msd_opts(&o, f, N);
	o.copy_user = &a;
	o.measure_time = 0.0;          /* four whole periods always: 40 s at 0.1 Hz */
	eha_freq_point ref[N], pts[N];
	eha_freq_result rr, r = { .pt = pts };
	reference(&a, &o, ref, &rr);
	eha_err err = { "" };
	eha_freq_live *lv = eha_freq_live_start(&a.base, &o, &err);
	unsigned char st[N];
	int done = 0, polls = 0;
	while (done < 1 && polls < 20000) {
		nap(0.0005);
		done = eha_freq_live_read(lv, &r, st);
		polls++;
	}
	eha_freq_live_stop(lv);
	polls = 0;
	while (eha_freq_live_busy(lv) && polls < 2000) {
		nap(0.001);
		polls++;
	}
	tap_ok(!eha_freq_live_busy(lv), "stop: the workers end (within %d ms)", polls);
	done = eha_freq_live_read(lv, &r, st);
	int kept = 1, pending = 0;
	for (int i = 0; i < N; i++) {
		if (st[i] == EHA_LIVE_DONE)
			kept = kept && same_point(&pts[i], &ref[i]);
		else {
			pending++;
			kept = kept && st[i] == EHA_LIVE_PENDING && pts[i].failed && isnan(pts[i].gain_db) &&
			       strstr(pts[i].message, "not run yet") != NULL;
		}
	}
	tap_ok(done >= 1 && done + pending == N, "stopped: %d points done, %d not run", done, pending);
	tap_ok(kept, "the points done are kept bit for bit; the others say 'not run yet', and are not failures");
	tap_ok(r.nfailed == 0, "no failure counted (%d)", r.nfailed);
	eha_freq_live_free(lv);
}

static void test_failure_kept(void)
{
	msd a;
	make_msd(&a);
	a.fail_freq = 7.0;
	static const double f[] = { 5, 7, 9 };
	eha_freq_opts o;
	msd_opts(&o, f, 3);
	o.copy_user = &a;
	eha_err err = { "" };
	eha_freq_live *lv = eha_freq_live_start(&a.base, &o, &err);
	while (eha_freq_live_busy(lv))
		nap(0.001);
	eha_freq_point pts[3];
	eha_freq_result r = { .pt = pts };
	unsigned char st[3];
	int done = eha_freq_live_read(lv, &r, st);
	tap_ok(done == 3 && r.nfailed == 1 && pts[1].failed && !pts[0].failed && !pts[2].failed,
	       "a solver failure at 7 Hz is a point done and failed; 5 and 9 Hz kept (failed: %d)", r.nfailed);
	tap_contains(pts[1].message, "at 7 Hz:", "the failure names the frequency");
	eha_freq_live_free(lv);

	eha_freq_opts bad = o;
	bad.copy = NULL;
	lv = eha_freq_live_start(&a.base, &bad, &err);
	tap_ok(lv == NULL, "no copy function: refused");
	tap_contains(err.msg, "copy", "... saying it needs a copy");
	bad = o;
	bad.amplitude = -1;
	lv = eha_freq_live_start(&a.base, &bad, &err);
	tap_ok(lv == NULL && strstr(err.msg, "amplitude") != NULL, "bad options: refused as eha_freq_check does (%s)", err.msg);
	eha_freq_live_free(NULL);
}

static void test_bound(void)
{
	const eha_bode_bound b = { EHA_BOUND_FIG8_CORNER_HZ, EHA_BOUND_FIG8_SLOPE_DB, EHA_BOUND_FIG8_LEVEL_DB };
	tap_near(eha_bode_upper_bound(0.1, 4, -12, 1), 1.0, 0, "bound: +1 dB below the corner");
	tap_near(eha_bode_upper_bound(4.0, 4, -12, 1), 1.0, 0, "bound: +1 dB at the corner");
	tap_near(eha_bode_upper_bound(40.0, 4, -12, 1), -11.0, 1e-12, "bound: a decade above: 1 - 12 dB");
	tap_near(eha_bode_upper_bound(30.0, 4, -12, 1), 1 - 12 * log10(7.5), 1e-12, "bound: 30 Hz: 1 - 12 log10(7.5) dB");
	tap_ok(isnan(eha_bode_upper_bound(0.0, 4, -12, 1)), "bound: none at 0 Hz");

	double f[4] = { 1, 4, 10, 30 }, g[4] = { 0.5, -2, -5, -12 };
	eha_bode_verdict v;
	tap_ok(eha_bode_upper_verdict(f, g, NULL, 4, &b, &v) == 0 && v.checked == 4, "verdict: 4 frequencies checked");
	/* margins: 0.5, 3, 1 - 12 log10 2.5 + 5 = 1.2245, 1 - 12 log10 7.5 + 12 = 2.4991 */
	tap_ok(v.pass && v.worst == 0 && v.freq == 1.0 && v.value == 0.5 && v.limit == 1.0,
	       "verdict: PASS, worst at 1 Hz (margin %.4g dB)", v.margin);
	char text[256];
	eha_bode_verdict_text(&v, &b, text, sizeof text);
	tap_ok(strcmp(text, "PASS: worst at 1 Hz: 0.5 dB, <= 1 dB at 1 Hz (1 dB, -12 dB/decade from 4 Hz)") == 0,
	       "verdict text as test.lua's bode_upper: \"%s\"", text);
	g[2] = -3;                       /* 10 Hz: limit -3.775 */
	eha_bode_upper_verdict(f, g, NULL, 4, &b, &v);
	tap_ok(!v.pass && v.worst == 2 && fabs(v.margin - (1 - 12 * log10(2.5) + 3)) < 1e-12,
	       "verdict: FAIL at 10 Hz, %.4g dB over", -v.margin);
	g[2] = NAN;                      /* a failed point fails, as in test.lua */
	eha_bode_upper_verdict(f, g, NULL, 4, &b, &v);
	tap_ok(!v.pass && v.worst == 2 && isinf(v.margin), "verdict: a point without a gain fails");
	unsigned char skip[4] = { 0, 0, 1, 0 };
	eha_bode_upper_verdict(f, g, skip, 4, &b, &v);
	tap_ok(v.pass && v.checked == 3, "verdict: a point left out (not run) does not count");
	memset(skip, 1, sizeof skip);
	tap_ok(eha_bode_upper_verdict(f, g, skip, 4, &b, &v) < 0 && v.checked == 0, "verdict: none checked, no verdict");
	eha_bode_verdict_text(&v, &b, text, sizeof text);
	tap_ok(strcmp(text, "no frequency to check") == 0, "verdict text without a verdict");
}

int main(void)
{
	test_same_as_response();
	test_stop_keeps();
	test_failure_kept();
	test_bound();
	return tap_done();
}
