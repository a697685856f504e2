/*
** modes.c -- the shared parts' modes in words, and for a linear model (see modes.h).
*/
#include "system/modes.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

void eha_modes_init(eha_modes_text *t, char *buf, size_t n)
{
	t->buf = buf;
	t->n = n;
	t->len = 0;
	if (n > 0)
		buf[0] = '\0';
}

void eha_modes_add(eha_modes_text *t, const char *fmt, ...)
{
	char entry[256];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(entry, sizeof entry, fmt, ap);
	va_end(ap);
	size_t at = (size_t)t->len;          /* past the end once the text was cut: nothing more is written */
	int k = snprintf(at < t->n ? t->buf + at : NULL, at < t->n ? t->n - at : 0, "%s%s", t->len > 0 ? "; " : "", entry);
	if (k > 0)
		t->len += k;
}

static char dir_sign(double d) { return d > 0 ? '+' : '-'; }

void eha_rod_modes(eha_rod *r, double v, int hold, eha_modes_text *t)
{
	const eha_friction_ops *ops = r->friction_ops;
	const int slide = (hold & EHA_HOLD_SLIDING) != 0;
	if (ops->has_state) {
		/* LuGre: the bristles are a state, no stuck mode */
		eha_lugre *f = &r->lugre;
		const char *at = v == 0.0 ? "at rest" : v > 0.0 ? "sliding +" : "sliding -";
		if (slide) {
			for (int k = 0; k < 2; k++)
				f->set[k].sigma0 = f->set[k].sigma1 = 0.0;
			eha_modes_add(t, "rod: %s (LuGre), taken as sliding: bristles and Coulomb level dropped, viscous "
			              "sigma2 = %g/%g N s/m (+/-) kept, z an integrator of v", at, f->set[0].sigma2, f->set[1].sigma2);
		} else if (v == 0.0)
			eha_modes_add(t, "rod: at rest (LuGre pre-sliding: bristle stiffness sigma0 = %g/%g N/m (+/-))",
			              f->set[0].sigma0, f->set[1].sigma0);
		else
			eha_modes_add(t, "rod: %s (LuGre)", at);
	} else if (r->hybrid) {
		/* dry friction with a break-away force: stuck or sliding (rod.h) */
		eha_dry_friction *f = &r->dry;
		if (r->mode == 0 && slide) {
			eha_modes_add(t, "rod: stuck (break-away %g N), taken as sliding: Coulomb %g N a constant (dropped), "
			              "viscous %g N s/m kept", f->breakaway, f->coulomb, f->viscous);
			f->coulomb = f->breakaway = 0.0;
			r->hybrid = 0;
		} else if (r->mode == 0)
			eha_modes_add(t, "rod: stuck (break-away %g N): x and v do not move in this model", f->breakaway);
		else
			eha_modes_add(t, "rod: sliding %c (Coulomb %g N a constant, viscous %g N s/m)", dir_sign(r->mode),
			              f->coulomb, f->viscous);
	} else if (ops == &eha_friction_none_ops)
		eha_modes_add(t, "rod: no friction");
	else
		eha_modes_add(t, "rod: viscous friction only");
	if (r->stop == 0)
		eha_modes_add(t, "end stops: free");
	else
		eha_modes_add(t, "end stops: in contact at %s (stiffness %g N/m)", r->stop > 0 ? "x_max" : "x_min",
		              r->cyl.stop_stiffness);
}

void eha_pid_modes(eha_pid *c, double e, int hold, eha_modes_text *t)
{
	const double d = c->deadband;
	if (!(d > 0.0))
		return;
	if (fabs(e) > d)
		eha_modes_add(t, "position controller: error %.4g mm outside its deadband of +-%g mm", e * 1e3, d * 1e3);
	else if (hold & EHA_HOLD_DEADBAND) {
		c->deadband = 0.0;
		eha_modes_add(t, "position controller: error %.4g mm within its deadband of +-%g mm, taken outside it "
		              "(the error's full gain)", e * 1e3, d * 1e3);
	} else
		eha_modes_add(t, "position controller: error %.4g mm within its deadband of +-%g mm: no gain from the "
		              "position in this model", e * 1e3, d * 1e3);
}
