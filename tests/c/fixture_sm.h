/*
** fixture_sm.h -- the EHA-SM the C tests share (test_hydrostatic,
** test_powerflow): DC motor, linear pump, dry friction with stiction, P
** control.  Sized for Frischemeier's example requirement (stall 102 kN,
** 3.9 kW at 80 mm/s): A = 4.08e-3 m^2 and a 2 cm^3/rev pump that delivers
** A x 80 mm/s at ~1050 rad/s.
*/
#ifndef EHA_FIXTURE_SM_H
#define EHA_FIXTURE_SM_H

#include <math.h>
#include <string.h>

#include "system/hydrostatic.h"

#define FIX_PI 3.14159265358979323846
static const double AREA = 4.08e-3, D = 2e-6 / (2 * FIX_PI);

static inline void make_sm(eha_hydrostatic *a)
{
	memset(a, 0, sizeof *a);
	a->arch = EHA_ARCH_FPVS;
	eha_params_defaults(&eha_fluid_desc, &a->fluid);
	a->fluid.bulk_modulus = 1.4e9;
	a->fluid.density = 850;
	a->motor_kind = &eha_motor_dc_desc;
	a->dc = (eha_motor_dc){ .k_m = 0.2, .resistance = 0.1, .inductance = 1e-3, .inertia = 5e-4,
	                        .viscous = 1e-4, .friction = 0.05, .breakaway = 0.08, .t_pwm = 2e-4,
	                        .u_max = 270, .i_max = NAN, .eta_pwm = 0.97 };
	a->pump_kind = &eha_pump_linear_desc;
	a->plin = (eha_pump_linear){ .displacement = D, .leak_speed = 0.03, .leak_pressure = 2e-13,
	                             .drain = 0.0, .inertia = 1e-4, .viscous = 5e-5, .friction = 0.1,
	                             .dp_smooth = 1e5 };
	a->rod.cyl = (eha_cylinder){ .area = AREA, .area_b = AREA, .stroke = 0.1, .x_min = -0.05, .x_max = 0.05,
	                             .dead_volume = 5e-5, .line_volume = 1e-4, .leakage = 0.0,
	                             .stop_stiffness = 1e9, .stop_damping = 1e6 };
	a->rod.friction_kind = &eha_coulomb_desc;
	a->rod.dry = (eha_dry_friction){ .coulomb = 1000, .breakaway = 1500, .viscous = 2e4 };
	a->rod.load = (eha_load){ .mass = 500 };
	a->check = (eha_check){ 7.5e-7, 1e5, 1e4 };
	a->has_check = 1;
	a->res.pressure = 5e5;
	a->ctrl = (eha_pid){ .kp = 1, .flow_gain = NAN, .speed_gain = NAN, .voltage_gain = 7.65e4,
	                     .displacement_gain = NAN, .output_max = NAN };
}

#endif
