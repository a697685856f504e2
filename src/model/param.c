/*
** param.c -- defaults, lookup, range checks and suggestions over the
** parameter descriptor tables of param.h.
*/
#include "model/param.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void eha_params_defaults(const eha_component_desc *d, void *obj)
{
	for (int i = 0; i < d->nparams; i++) {
		const eha_param *p = &d->params[i];
		*eha_param_ptr(obj, p) = (p->flags & (EHA_P_REQUIRED | EHA_P_OPTIONAL)) ? NAN : p->def;
	}
}

const eha_param *eha_param_find(const eha_component_desc *d, const char *name)
{
	for (int i = 0; i < d->nparams; i++)
		if (strcmp(d->params[i].name, name) == 0)
			return &d->params[i];
	return NULL;
}

const char *eha_param_suggest(const eha_component_desc *d, const char *name)
{
	eha_suggest s;
	eha_suggest_init(&s, name);
	for (int i = 0; i < d->nparams; i++)
		eha_suggest_add(&s, d->params[i].name);
	const char *best = eha_suggest_best(&s);
	const eha_param *p = best ? eha_param_find(d, best) : NULL;
	return p ? p->name : NULL;        /* the descriptor's own string, not the copy */
}

void eha_param_range_text(const eha_param *p, char *buf, size_t n)
{
	const char *u = p->unit && p->unit[0] ? p->unit : "";
	const char *sp = u[0] ? " " : "";
	if (isinf(p->lo) && isinf(p->hi))
		snprintf(buf, n, "any finite value");
	else if (isinf(p->hi))
		snprintf(buf, n, "%s %g%s%s", (p->flags & EHA_P_LO_OPEN) ? ">" : ">=", p->lo, sp, u);
	else if (isinf(p->lo))
		snprintf(buf, n, "%s %g%s%s", (p->flags & EHA_P_HI_OPEN) ? "<" : "<=", p->hi, sp, u);
	else if (!(p->flags & (EHA_P_LO_OPEN | EHA_P_HI_OPEN)))
		snprintf(buf, n, "%g .. %g%s%s", p->lo, p->hi, sp, u);
	else   /* an open end: spelt out, "0 .. 1" would read as closed */
		snprintf(buf, n, "%s %g and %s %g%s%s", (p->flags & EHA_P_LO_OPEN) ? ">" : ">=", p->lo,
		         (p->flags & EHA_P_HI_OPEN) ? "<" : "<=", p->hi, sp, u);
}

int eha_param_check_value(const eha_component_desc *d, const eha_param *p, double v, eha_err *err)
{
	char range[96];
	const char *u = p->unit && p->unit[0] ? p->unit : "";
	if (!isfinite(v))
		return eha_err_set(err, "%s: parameter '%s' = %g must be a finite number (%s%s%s)",
		                   d->name, p->name, v, u[0] ? "in " : "", u, u[0] ? "" : "dimensionless");
	int lo_ok = (p->flags & EHA_P_LO_OPEN) ? v > p->lo : v >= p->lo;
	int hi_ok = (p->flags & EHA_P_HI_OPEN) ? v < p->hi : v <= p->hi;
	if (lo_ok && hi_ok)
		return 0;
	eha_param_range_text(p, range, sizeof range);
	return eha_err_set(err, "%s: parameter '%s' = %g%s%s is out of range (accepted: %s)",
	                   d->name, p->name, v, u[0] ? " " : "", u, range);
}

int eha_params_check(const eha_component_desc *d, void *obj, eha_err *err)
{
	for (int i = 0; i < d->nparams; i++) {
		const eha_param *p = &d->params[i];
		double v = *eha_param_ptr(obj, p);
		if (isnan(v) && (p->flags & EHA_P_OPTIONAL))
			continue;
		if (isnan(v) && (p->flags & EHA_P_REQUIRED))
			return eha_err_set(err, "%s: parameter '%s' is required (%s%s)", d->name, p->name,
			                   p->unit && p->unit[0] ? "in " : "", p->unit && p->unit[0] ? p->unit : "dimensionless");
		if (eha_param_check_value(d, p, v, err) < 0)
			return -1;
	}
	return d->check ? d->check(obj, err) : 0;
}
