/*
** tap.h -- a minimal TAP producer for ehalab's C unit tests.
** Each test binary prints "ok N - name" / "not ok N - name" lines and a
** trailing plan, and exits non-zero when a test failed, so prove(1) and a
** plain shell both see the verdict.  Numeric checks print the measured
** value, the expected value and the tolerance on failure.
*/
#ifndef EHA_TAP_H
#define EHA_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int tap_count, tap_failed;

static inline int tap_ok(int cond, const char *fmt, ...)
{
	va_list ap;
	tap_count++;
	if (!cond)
		tap_failed++;
	printf("%s %d - ", cond ? "ok" : "not ok", tap_count);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
	fflush(stdout);
	return cond;
}

/* |got - want| <= tol; NaN never passes. */
static inline int tap_near(double got, double want, double tol, const char *name)
{
	int cond = fabs(got - want) <= tol;
	tap_ok(cond, "%s: %.10g (want %.10g +- %.3g)", name, got, want, tol);
	return cond;
}

/* relative tolerance: |got - want| <= rel * |want| */
static inline int tap_rel(double got, double want, double rel, const char *name)
{
	int cond = fabs(got - want) <= rel * fabs(want);
	tap_ok(cond, "%s: %.10g (want %.10g +- %.3g %%)", name, got, want, rel * 100.0);
	return cond;
}

/* the string contains the fragment (for error messages) */
static inline int tap_contains(const char *s, const char *frag, const char *name)
{
	int cond = s != NULL && strstr(s, frag) != NULL;
	tap_ok(cond, "%s: \"%s\" contains \"%s\"", name, s ? s : "(null)", frag);
	return cond;
}

static inline int tap_done(void)
{
	printf("1..%d\n", tap_count);
	if (tap_failed)
		printf("# %d of %d failed\n", tap_failed, tap_count);
	return tap_failed ? 1 : 0;
}

#endif
