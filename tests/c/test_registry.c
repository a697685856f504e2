/*
** test_registry.c -- the component registry (model/registry.h): every kind
** is one complete record, found by name, fitting the binding's scratch
** struct, and the pump and motor kinds carry their family's operations.
*/
#include <math.h>
#include <string.h>

#include "model/motor_dc.h"
#include "model/motor_ops.h"
#include "model/friction_ops.h"
#include "model/pump_ops.h"
#include "model/registry.h"
#include "model/servovalve_ops.h"
#include "model/supply_ops.h"
#include "tap.h"

static void test_rows(void)
{
	int complete = 1, unique = 1, fits = 1, found = 1;
	for (int i = 0; i < eha_registry_count; i++) {
		const eha_component_desc *k = eha_registry[i];
		if (!(k->name && k->family && k->doc && k->doc[0] && k->params && k->nparams > 0 && k->size > 0)) {
			complete = 0;
			printf("# incomplete record: %s\n", k->name ? k->name : "?");
		}
		if (k->size > EHA_KIND_MAX_SIZE) {
			fits = 0;
			printf("# %s: %zu bytes > EHA_KIND_MAX_SIZE\n", k->name, k->size);
		}
		if (eha_kind_find(k->name) != k)
			found = 0;
		for (int j = 0; j < i; j++)
			if (strcmp(eha_registry[j]->name, k->name) == 0)
				unique = 0;
		/* a kind of a family is named <family>.<kind>, or is the family */
		size_t fl = strlen(k->family);
		if (strncmp(k->name, k->family, fl) != 0 || (k->name[fl] != '\0' && k->name[fl] != '.')) {
			complete = 0;
			printf("# %s is not in family %s\n", k->name, k->family);
		}
	}
	tap_ok(eha_registry_count >= 29, "the registry has %d kinds", eha_registry_count);
	tap_ok(complete, "every row has a name, family, doc, parameters and a size");
	tap_ok(unique, "no kind is registered twice");
	tap_ok(fits, "every kind fits EHA_KIND_MAX_SIZE (%d bytes)", EHA_KIND_MAX_SIZE);
	tap_ok(found, "eha_kind_find finds every row by its name");
	tap_ok(eha_kind_find("pump.gearr") == NULL, "an unknown name is NULL");
	tap_ok(eha_kind_in_family("motor.dc", "pump") == NULL && eha_kind_in_family("motor.dc", "motor") == &eha_motor_dc_desc,
	       "eha_kind_in_family checks the family");
}

static void test_ops(void)
{
	int pumps = 0, motors = 0, ok = 1;
	for (int i = 0; i < eha_registry_count; i++) {
		const eha_component_desc *k = eha_registry[i];
		if (strcmp(k->family, "pump") == 0) {
			const eha_pump_ops *o = k->ops;
			pumps++;
			ok &= o && o->eval && o->speed_for && o->inertia && o->drain && o->breakaway;
			/* a variable pump has its displacement lag, a fixed one none */
			ok &= o && (o->variable ? o->max_displacement && o->displacement_rates
			                        : !o->max_displacement && !o->displacement_rates);
		}
		if (strcmp(k->family, "motor") == 0) {
			const eha_motor_ops *o = k->ops;
			motors++;
			ok &= o && o->inertia && o->breakaway && o->command_for_speed && o->command_limit && o->base_speed &&
			      o->eval && o->hold && o->rest_torque && o->steady_speed && o->torque_range && o->peak_torque &&
			      o->speed_max && o->describe;
			/* a kind with a stuck mode has the torque it holds it with */
			ok &= o->stuck_state == NULL || o->rest_torque != NULL;
		}
	}
	tap_ok(pumps == 4 && motors == 4, "4 pump and 4 motor kinds (%d, %d)", pumps, motors);
	tap_ok(ok, "every pump and motor kind has each operation of its family");
	/* the other families whose systems call operations */
	int others = 1, n = 0;
	for (int i = 0; i < eha_registry_count; i++) {
		const eha_component_desc *k = eha_registry[i];
		if (strcmp(k->family, "supply") == 0) {
			const eha_supply_ops *o = k->ops;
			n++;
			others &= o && o->desc == k && o->nominal && o->volume && o->eval && o->initial && o->rest &&
			          o->relief_state && o->leaks;
		} else if (strcmp(k->family, "servovalve") == 0) {
			const eha_servovalve_ops *o = k->ops;
			n++;
			others &= o && o->desc == k && o->spool && o->flows && o->check && o->flow_gain;
		} else if (strcmp(k->family, "friction") == 0) {
			const eha_friction_ops *o = k->ops;
			n++;
			others &= o && o->force && o->spring && o->energy && o->breakaway && o->sliding_state;
		}
	}
	tap_ok(others && n == 9, "every supply, servo valve and friction kind has its family's operations (%d kinds)", n);
	tap_ok(eha_kind_ops(&eha_motor_dc_desc, "motor") == &eha_motor_dc_ops && eha_kind_ops(&eha_motor_dc_desc, "pump") == NULL &&
	       eha_kind_ops(NULL, "motor") == NULL, "eha_kind_ops: the ops of a kind of the family, else NULL");
	char buf[128];
	tap_ok(strcmp(eha_kind_list("motor", buf, sizeof buf), "motor.lag2, motor.dc, motor.induction, motor.pmsm") == 0,
	       "the motor kinds in registry order: %s", buf);
}

/* the DC motor's operations against its equations (motor_dc.h) */
static void test_dc_ops(void)
{
	eha_motor_dc m = { .k_m = 0.2, .resistance = 0.1, .inductance = 1e-3, .inertia = 5e-4, .viscous = 1e-4,
	                   .friction = 0.05, .breakaway = 0.08, .t_pwm = 2e-4, .u_max = 270, .i_max = 50, .eta_pwm = 0.97 };
	const eha_motor_ops *o = &eha_motor_dc_ops;
	double ms[EHA_MS_COUNT] = { 0 }, cmd, w_req;
	eha_err err;
	/* holding 5 N m at 100 rad/s: T_m = 5 + 1e-4*100 + 0.05 = 5.06 N m, I = 25.3 A, U = R I + k_m w = 22.53 V */
	tap_ok(o->hold(&m, 100.0, 5.0, ms, &cmd, &w_req, &err) == 0, "dc: holds 5 N m at 100 rad/s");
	tap_near(ms[EHA_MS_CURRENT], 25.3, 1e-12, "dc hold: I = (T + d w + M) / k_m");
	tap_near(cmd, 22.53, 1e-12, "dc hold: U = R I + k_m w");
	tap_near(w_req, 112.65, 1e-12, "dc hold: the speed the voltage stands for, U / k_m");
	/* 12 N m needs 60.25 A > i_max = 50 A */
	tap_ok(o->hold(&m, 100.0, 12.0, ms, &cmd, &w_req, &err) < 0 && strstr(err.msg, "k_m i_max"),
	       "dc: refuses a torque above k_m i_max: %s", err.msg);
	/* at the held state the derivatives vanish */
	o->hold(&m, 100.0, 5.0, ms, &cmd, &w_req, &err);
	eha_motor_in in = { .w = 100.0, .cmd = cmd, .t_load = 5.0, .j_load = 1e-4, .dir = 1.0 };
	eha_motor_out out = { 0 };
	double dms[EHA_MS_COUNT] = { 0 };
	o->eval(&m, ms, &in, dms, &out);
	tap_near(out.wdot, 0.0, 1e-9, "dc eval at the held state: dw/dt = 0");
	tap_near(dms[EHA_MS_CURRENT], 0.0, 1e-9, "dc eval at the held state: dI/dt = 0");
	tap_near(dms[EHA_MS_VOLTAGE], 0.0, 1e-9, "dc eval at the held state: dU/dt = 0");
	/* the balance: P_el = stage + copper + friction + shaft power to the pump (steady) */
	double shaft = 5.0 * 100.0;
	tap_near(out.pw[EHA_MT_ELECTRICAL], out.pw[EHA_MT_STAGE] + out.pw[EHA_MT_COPPER] + out.pw[EHA_MT_FRICTION] + shaft,
	         1e-9, "dc eval: the electrical power splits into its losses and the shaft's");
	/* envelope: 10 N m (k_m i_max) at standstill; the voltage line k_m (u_max - k_m w)/R at speed */
	double lo, hi;
	o->torque_range(&m, 0.0, &lo, &hi);
	tap_near(hi, 10.0, 1e-12, "dc envelope at 0 rad/s: k_m i_max");
	o->torque_range(&m, 1340.0, &lo, &hi);
	tap_near(hi, 0.2 * (270 - 0.2 * 1340) / 0.1, 1e-9, "dc envelope at 1340 rad/s: the voltage limit line");
	tap_near(o->speed_max(&m), 1350.0, 1e-9, "dc no-load speed u_max / k_m");
}

int main(void)
{
	test_rows();
	test_ops();
	test_dc_ops();
	return tap_done();
}
