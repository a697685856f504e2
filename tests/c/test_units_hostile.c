/*
** test_units_hostile.c -- the units parser and the parameter checks against
** input that was silently accepted or answered unclearly (issue 12): bare
** numbers (SI), subnormal and non-finite values, "did you mean" for a
** product written without its space ("kNm"), whole-number parameters,
** plausibility ranges, and numbers read the same whatever LC_NUMERIC says.
*/
#include "tap.h"

#include <locale.h>
#include <stdlib.h>

#include "core/table.h"
#include "core/units.h"
#include "model/param.h"
#include "model/registry.h"

static void bad(const char *text, const char *frag)
{
	eha_err e = { "" };
	eha_quantity q;
	int rc = eha_units_parse(text, &q, &e);
	tap_ok(rc == -1, "'%s' refused", text);
	tap_contains(e.msg, frag, text);
}

/* the kind's parameter by name (the registry's own rows) */
static const eha_param *param(const char *kind, const char *name, const eha_component_desc **d)
{
	*d = eha_kind_find(kind);
	return *d ? eha_param_find(*d, name) : NULL;
}

int main(void)
{
	eha_err e = { "" };
	eha_quantity q;
	double v = 0;

	/* ---- a bare number is SI, in whatever dimension is expected (units.h grammar) */
	tap_ok(eha_units_convert("50", EHA_DIM_MASS, &v, &e) == 0 && v == 50.0, "'50' as a mass is 50 kg");
	tap_ok(eha_units_convert(" 2.5e-3 ", EHA_DIM_AREA, &v, &e) == 0 && v == 2.5e-3, "' 2.5e-3 ' as an area");
	tap_ok(eha_units_parse("50", &q, &e) == 0 && q.bare && eha_dim_eq(q.dim, EHA_DIM_NONE), "'50' parses as bare");
	tap_ok(eha_units_parse("50 kg", &q, &e) == 0 && !q.bare, "'50 kg' is not bare");
	tap_ok(eha_units_convert("50 %", EHA_DIM_MASS, &v, &e) == -1, "'50 %' is not a mass (a unit was given)");

	/* ---- subnormal and non-finite values are refused */
	bad("5e-324 m^2", "subnormal");
	bad("1e-310", "subnormal");
	bad("1e-300 um^2", "subnormal");      /* 1e-312 in SI */
	bad("inf Pa", "finite");
	bad("nan", "finite");
	bad("1e308 km", "out of range");
	tap_ok(eha_units_parse("2.3e-308 m", &q, &e) == 0, "the smallest normal numbers pass");
	tap_ok(eha_units_parse("0 m", &q, &e) == 0 && q.value == 0.0, "zero is not subnormal");

	/* ---- a product without its space: the split is suggested, not the nearest symbol */
	bad("12 kNm", "did you mean 'kN m'?");
	bad("3 Nms", "did you mean 'Nm s'?");
	bad("5 kWs", "did you mean 'kW s'?");
	bad("2 mms", "did you mean 'mm s'?");     /* the longest first symbol */
	bad("28 Mpa", "did you mean 'MPa'?");     /* a case slip still wins */
	bad("1 hpm", "unknown unit 'hpm'");       /* a refused symbol is no part of a split */
	eha_units_parse("1 hpm", &q, &e);
	tap_ok(strstr(e.msg, "'hp m'") == NULL, "... and not suggested: 'hp' is refused as ambiguous");
	{
		char longsym[64];
		memset(longsym, 'k', sizeof longsym - 1);
		longsym[sizeof longsym - 1] = '\0';
		char text[80];
		snprintf(text, sizeof text, "1 %s", longsym);
		bad(text, "unknown unit");            /* no split of an over-long symbol, no overflow */
	}

	/* ---- whole-number parameters: a fraction is refused, never rounded */
	const eha_component_desc *d;
	const eha_param *p = param("motor.pmsm", "pole_pairs", &d);
	tap_ok(p && (p->flags & EHA_P_INTEGER), "motor.pmsm pole_pairs is a whole number");
	if (p) {
		tap_ok(eha_param_check_value(d, p, 4.0, &e) == 0, "pole_pairs = 4 accepted");
		tap_ok(eha_param_check_value(d, p, 4.5, &e) == -1, "pole_pairs = 4.5 refused");
		tap_contains(e.msg, "must be an integer", "the message says an integer");
		tap_ok(eha_param_check_value(d, p, 4294967300.0, &e) == -1, "pole_pairs = 2^32 + 4 out of range");
	}
	p = param("pump.gear", "teeth", &d);
	tap_ok(p && (p->flags & EHA_P_INTEGER) && eha_param_check_value(d, p, 11.25, &e) == -1,
	       "pump.gear teeth = 11.25 refused");
	p = param("line", "n_elbows", &d);
	tap_ok(p && (p->flags & EHA_P_INTEGER), "line n_elbows is a whole number");

	/* ---- subnormal parameter values are refused by the range check itself */
	p = param("cylinder", "area", &d);
	tap_ok(p && eha_param_check_value(d, p, 5e-324, &e) == -1, "cylinder area = 5e-324 refused");
	tap_contains(e.msg, "subnormal", "... as subnormal");
	tap_contains(e.msg, "'area'", "... naming the parameter");

	/* ---- plausibility: valid but absurd values get a warning, real ones none */
	char msg[512];
	p = param("fluid", "bulk_modulus", &d);
	tap_ok(p && eha_param_implausible(d, p, 1e-300, msg, sizeof msg), "bulk_modulus = 1e-300 Pa is implausible");
	tap_contains(msg, "fluid: parameter 'bulk_modulus' = 1e-300 Pa", "the warning names component, parameter, value");
	tap_contains(msg, "1e+08 .. 3e+09 Pa", "... and the plausible range");
	tap_ok(p && !eha_param_implausible(d, p, 1.3e9, msg, sizeof msg), "bulk_modulus = 1.3 GPa is plausible");
	tap_ok(p && eha_param_implausible(d, p, 1.3e6, msg, sizeof msg), "bulk_modulus = 1.3 MPa (MPa for GPa) is not");
	p = param("fluid", "density", &d);
	tap_ok(p && eha_param_implausible(d, p, 1.5e9, msg, sizeof msg), "density = 1.5e9 kg/m^3 is implausible");
	tap_ok(p && !eha_param_implausible(d, p, 870, msg, sizeof msg), "density = 870 kg/m^3 is plausible");
	p = param("cylinder", "stroke", &d);
	tap_ok(p && eha_param_implausible(d, p, 1e300, msg, sizeof msg), "stroke = 1e300 m is implausible");
	tap_ok(p && !eha_param_implausible(d, p, 0.1, msg, sizeof msg), "stroke = 0.1 m is plausible");
	p = param("load", "force", &d);     /* generic: |v| of the force dimension, zero always plausible */
	tap_ok(p && !eha_param_implausible(d, p, 0.0, msg, sizeof msg), "load force = 0 is plausible");
	tap_ok(p && !eha_param_implausible(d, p, -2e4, msg, sizeof msg), "load force = -20 kN is plausible");
	tap_ok(p && eha_param_implausible(d, p, -1e200, msg, sizeof msg), "load force = -1e200 N is not");
	tap_contains(msg, "|value|", "a generic range bounds the magnitude");
	/* every row of the table names a parameter that exists (a typo would silently disable it) */
	const char *kind, *name;
	int rows = 0, found = 0;
	for (int i = 0; eha_plausible_rows(&kind, &name, i); i++) {
		rows++;
		const eha_component_desc *k = eha_kind_find(kind);
		found += k && (eha_param_find(k, name) || (k->more && eha_param_find(k->more, name)));
	}
	tap_ok(rows > 0 && found == rows, "all %d plausibility rows name a parameter (%d found)", rows, found);
	/* and every default of every kind is plausible: the table's ranges fit the models' own values */
	int bad_defaults = 0;
	for (int i = 0; i < eha_registry_count; i++) {
		const eha_component_desc *k = eha_registry[i];
		for (int j = 0; j < k->nparams; j++) {
			const eha_param *pp = &k->params[j];
			if (pp->flags & (EHA_P_REQUIRED | EHA_P_OPTIONAL))
				continue;
			if (eha_param_implausible(k, pp, pp->def, msg, sizeof msg)) {
				bad_defaults++;
				printf("# %s\n", msg);
			}
		}
	}
	tap_ok(bad_defaults == 0, "no default is outside its plausible range (%d)", bad_defaults);

	/* ---- 1-based indices in the table messages (the tables are Lua lists) */
	static const double unsorted[] = { 0.0, 2.0, 1.0 };
	tap_ok(eha_table_check_axis("speed", unsorted, 3, &e) == -1, "an unsorted axis is refused");
	tap_contains(e.msg, "[3] = 1 follows [2] = 2", "... with 1-based indices");

	/* ---- numbers are read with '.', whatever LC_NUMERIC says (tests/input_hostile.t
	   provides de_DE.UTF-8 through LOCPATH; without it the check is skipped) */
	if (setlocale(LC_NUMERIC, "de_DE.UTF-8") != NULL || setlocale(LC_NUMERIC, "de_DE.utf8") != NULL) {
		tap_ok(localeconv()->decimal_point[0] == ',', "LC_NUMERIC is German: the decimal point is ','");
		tap_ok(eha_units_convert("0.5 m", EHA_DIM_LENGTH, &v, &e) == 0 && v == 0.5, "'0.5 m' is 0.5 m under it");
		tap_ok(eha_units_parse("0,5 m", &q, &e) == -1, "'0,5 m' is refused under it too");
		setlocale(LC_NUMERIC, "C");
	} else {
		printf("ok %d # skip no de_DE.UTF-8 locale (tests/input_hostile.t generates one)\n", ++tap_count);
	}
	return tap_done();
}
