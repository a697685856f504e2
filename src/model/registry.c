/*
** registry.c -- the table of component kinds (see registry.h).  One row per
** kind; the order is the order eha.kinds() and the man page list them in.
*/
#include "model/registry.h"

#include <stdio.h>
#include <string.h>

#include "model/accumulator.h"
#include "model/controller.h"
#include "model/cylinder.h"
#include "model/fluid.h"
#include "model/friction.h"
#include "model/line.h"
#include "model/load.h"
#include "model/motor.h"
#include "model/motor_dc.h"
#include "model/motor_induction.h"
#include "model/motor_pmsm.h"
#include "model/pump.h"
#include "model/pump_gear.h"
#include "model/rig.h"
#include "model/thermal_lumped.h"
#include "model/servovalve.h"
#include "model/supply.h"
#include "model/valve.h"

const eha_component_desc *const eha_registry[] = {
	&eha_fluid_desc,
	&eha_cylinder_desc,
	&eha_lugre_set_desc,
	&eha_coulomb_desc,
	&eha_stribeck_desc,
	&eha_damper_desc,
	&eha_load_desc,
	&eha_motor_lag2_desc,
	&eha_motor_dc_desc,
	&eha_motor_induction_desc,
	&eha_motor_pmsm_desc,
	&eha_pump_map_desc,
	&eha_pump_linear_desc,
	&eha_pump_servo_desc,
	&eha_pump_gear_desc,
	&eha_relief_desc,
	&eha_check_desc,
	&eha_shuttle_desc,
	&eha_reservoir_desc,
	&eha_accumulator_desc,
	&eha_line_desc,
	&eha_servovalve_linear_desc,
	&eha_servovalve_orifice_desc,
	&eha_supply_constant_desc,
	&eha_supply_compensated_desc,
	&eha_supply_relief_desc,
	&eha_supply_pump_desc,
	&eha_p_desc,
	&eha_pi_desc,
	&eha_pid_desc,
	&eha_ctrl_lua_desc,
	&eha_rig_desc,
	&eha_thermal_lumped_desc,
};

const int eha_registry_count = (int)(sizeof eha_registry / sizeof eha_registry[0]);

const eha_component_desc *eha_kind_find(const char *name)
{
	for (int i = 0; i < eha_registry_count; i++)
		if (strcmp(eha_registry[i]->name, name) == 0)
			return eha_registry[i];
	return NULL;
}

const eha_component_desc *eha_kind_in_family(const char *name, const char *family)
{
	const eha_component_desc *k = eha_kind_find(name);
	return k != NULL && strcmp(k->family, family) == 0 ? k : NULL;
}

const void *eha_kind_ops(const eha_component_desc *k, const char *family)
{
	return k != NULL && k->family != NULL && strcmp(k->family, family) == 0 ? k->ops : NULL;
}

const char *eha_kind_list(const char *family, char *buf, size_t n)
{
	size_t used = 0;
	if (n > 0)
		buf[0] = '\0';
	for (int i = 0; i < eha_registry_count && used < n; i++) {
		if (strcmp(eha_registry[i]->family, family) != 0)
			continue;
		int w = snprintf(buf + used, n - used, "%s%s", used ? ", " : "", eha_registry[i]->name);
		if (w < 0)
			break;
		used += (size_t)w;
	}
	return buf;
}
