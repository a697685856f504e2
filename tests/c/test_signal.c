/*
** test_signal.c -- values and break times of each signal kind, and the
** signals eha_signal_check must refuse.  Expected values are worked by hand
** from the definitions in signal.h.
*/
#include "tap.h"

#include "core/signal.h"

#define PI 3.14159265358979323846

static eha_signal sig(eha_signal_kind k)
{
	eha_signal s;
	memset(&s, 0, sizeof s);
	s.kind = k;
	return s;
}

int main(void)
{
	eha_err e = { "" };
	eha_signal s;
	double br[8];
	int nb;

	/* const */
	s = sig(EHA_SIG_CONST);
	s.y0 = 2.5;
	tap_ok(eha_signal_check(&s, &e) == 0, "const accepted");
	tap_near(eha_signal_eval(&s, -3.0), 2.5, 0, "const value");
	tap_ok(eha_signal_breaks(&s, 0, 10, br, 8) == 0, "const has no breaks");

	/* step */
	s = sig(EHA_SIG_STEP);
	s.t0 = 0.1, s.y0 = 0.0, s.y1 = 0.01;
	tap_ok(eha_signal_check(&s, &e) == 0, "step accepted");
	tap_near(eha_signal_eval(&s, 0.0999), 0.0, 0, "step before t0");
	tap_near(eha_signal_eval(&s, 0.1), 0.01, 0, "step at t0 takes the new value");
	tap_near(eha_signal_eval(&s, 5.0), 0.01, 0, "step after t0");
	nb = eha_signal_breaks(&s, 0.0, 1.0, br, 8);
	tap_ok(nb == 1 && br[0] == 0.1, "step break at t0 (%d)", nb);
	tap_ok(eha_signal_breaks(&s, 0.1, 1.0, br, 8) == 0, "break interval is open at ta");
	tap_ok(eha_signal_breaks(&s, 0.0, 0.1, br, 8) == 1, "break interval is closed at tb");

	/* ramp */
	s = sig(EHA_SIG_RAMP);
	s.t0 = 1.0, s.t1 = 3.0, s.y0 = -2.0, s.y1 = 6.0;
	tap_ok(eha_signal_check(&s, &e) == 0, "ramp accepted");
	tap_near(eha_signal_eval(&s, 0.5), -2.0, 0, "ramp before start");
	tap_near(eha_signal_eval(&s, 1.5), 0.0, 1e-15, "ramp quarter way");
	tap_near(eha_signal_eval(&s, 2.0), 2.0, 1e-15, "ramp half way");
	tap_near(eha_signal_eval(&s, 9.0), 6.0, 0, "ramp after end");
	nb = eha_signal_breaks(&s, 0.0, 10.0, br, 8);
	tap_ok(nb == 2 && br[0] == 1.0 && br[1] == 3.0, "ramp breaks at start and end");
	nb = eha_signal_breaks(&s, 0.0, 10.0, br, 1);
	tap_ok(nb == 2 && br[0] == 1.0, "breaks count beyond max like snprintf");
	s.t1 = 1.0;
	tap_ok(eha_signal_check(&s, &e) == -1, "ramp with t1 = t0 refused");
	tap_contains(e.msg, "t1 = 1 must be after start time t0 = 1", "ramp message");

	/* sine */
	s = sig(EHA_SIG_SINE);
	s.t0 = 0.5, s.amplitude = 2.0, s.freq = 4.0, s.phase = 0.3, s.offset = 1.0;
	tap_ok(eha_signal_check(&s, &e) == 0, "sine accepted");
	tap_near(eha_signal_eval(&s, 0.4), 1.0, 0, "sine offset before t0");
	tap_near(eha_signal_eval(&s, 0.5), 1.0 + 2.0 * sin(0.3), 1e-15, "sine at t0");
	tap_near(eha_signal_eval(&s, 0.5625), 1.0 + 2.0 * sin(PI / 2 + 0.3), 1e-14, "sine quarter period");
	tap_near(eha_signal_eval(&s, 0.5 + 10 * 0.25), 1.0 + 2.0 * sin(0.3), 1e-12, "sine after 10 periods");
	nb = eha_signal_breaks(&s, 0.0, 10.0, br, 8);
	tap_ok(nb == 1 && br[0] == 0.5, "sine break at its start");
	s.freq = 0.0;
	tap_ok(eha_signal_check(&s, &e) == -1, "sine with freq 0 refused");
	tap_contains(e.msg, "freq = 0 Hz, must be > 0", "sine freq message");
	s.freq = 4.0, s.amplitude = NAN;
	tap_ok(eha_signal_check(&s, &e) == -1, "sine with NaN amplitude refused");
	tap_contains(e.msg, "amplitude = nan", "NaN message names the field");

	/* chirp 1 -> 5 Hz over [1, 3]: theta = 2 pi (tau + tau^2) */
	s = sig(EHA_SIG_CHIRP);
	s.t0 = 1.0, s.t1 = 3.0, s.amplitude = 1.0, s.freq = 1.0, s.freq1 = 5.0;
	tap_ok(eha_signal_check(&s, &e) == 0, "chirp accepted");
	tap_near(eha_signal_eval(&s, 0.5), 0.0, 0, "chirp offset before t0");
	tap_near(eha_signal_eval(&s, 1.25), sin(2 * PI * (0.25 + 0.0625)), 1e-14, "chirp phase at tau = 0.25");
	tap_near(eha_signal_eval(&s, 2.1), sin(2 * PI * (1.1 + 1.21)), 1e-13, "chirp phase at tau = 1.1");
	tap_near(eha_signal_eval(&s, 3.5), 0.0, 0, "chirp offset after t1");
	tap_near(eha_signal_eval(&s, 2.9), sin(2 * PI * (1.9 + 3.61)), 1e-12, "chirp phase near the end");
	nb = eha_signal_breaks(&s, 0.0, 10.0, br, 8);
	tap_ok(nb == 2 && br[0] == 1.0 && br[1] == 3.0, "chirp breaks at start and end");
	s.freq1 = -1.0;
	tap_ok(eha_signal_check(&s, &e) == -1, "chirp with negative freq1 refused");
	tap_contains(e.msg, "freq1 = -1 Hz", "chirp freq1 message");

	/* piecewise linear */
	static const double pt[] = { 0.0, 1.0, 2.0, 4.0 };
	static const double py[] = { 0.0, 10.0, 10.0, -10.0 };
	s = sig(EHA_SIG_PWL);
	s.n = 4, s.pt = pt, s.py = py;
	tap_ok(eha_signal_check(&s, &e) == 0, "pwl accepted");
	tap_near(eha_signal_eval(&s, -1.0), 0.0, 0, "pwl constant before");
	tap_near(eha_signal_eval(&s, 0.5), 5.0, 1e-15, "pwl first segment");
	tap_near(eha_signal_eval(&s, 1.5), 10.0, 0, "pwl flat segment");
	tap_near(eha_signal_eval(&s, 3.0), 0.0, 1e-15, "pwl falling segment");
	tap_near(eha_signal_eval(&s, 8.0), -10.0, 0, "pwl constant after");
	nb = eha_signal_breaks(&s, 0.0, 3.0, br, 8);
	tap_ok(nb == 2 && br[0] == 1.0 && br[1] == 2.0, "pwl breaks in (0, 3]");
	nb = eha_signal_breaks(&s, -1.0, 10.0, br, 8);
	tap_ok(nb == 4 && br[0] == 0.0 && br[3] == 4.0, "pwl breaks all breakpoints");
	static const double ptbad[] = { 0.0, 2.0, 1.0, 4.0 };
	s.pt = ptbad;
	tap_ok(eha_signal_check(&s, &e) == -1, "pwl unsorted refused");
	tap_contains(e.msg, "[3] = 1 follows [2] = 2", "pwl message names the 1-based index");
	s.pt = pt, s.n = 1;
	tap_ok(eha_signal_check(&s, &e) == -1, "pwl with one point refused");
	s = sig((eha_signal_kind)42);
	tap_ok(eha_signal_check(&s, &e) == -1, "unknown kind refused");
	tap_ok(eha_signal_check(NULL, NULL) == -1, "NULL signal refused");
	tap_rel(eha_signal_eval(&(eha_signal){ .kind = EHA_SIG_CONST, .y0 = 7.0 }, 0.0), 7.0, 0, "compound literal const");

	return tap_done();
}
