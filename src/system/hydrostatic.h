/*
** hydrostatic.h -- the electro-hydrostatic actuators as one ODE each: a motor
** drives a pump in a closed circuit with the cylinder (Frischemeier Fig. 2
** and 7; EHA study Fig. 3a; Yang 2024 Fig. 6-7).
**
**   fpvs  fixed pump, variable-speed motor (EHA-SM; Yang's EHA): motor.lag2,
**         motor.dc or motor.pmsm with pump.map, pump.linear or pump.gear
**   vpfs  variable pump, fixed-speed motor (EHA-SP): pump.servo with
**         motor.induction (or a speed-controlled motor held at motor_speed)
**   vpvs  both variable: pump.servo with a speed-controlled motor whose speed
**         follows the demanded flow, never below motor_speed
**
** Common to all: a symmetric or single-rod cylinder with end stops, friction
** (LuGre, Coulomb/Stribeck with stiction, or none), an optional parallel
** damping cylinder, the load, cross-port relief valves, make-up check valves
** and a shuttle valve from a pressurised reservoir, and a P/PI/PID or
** discrete Lua position controller with one output gain (controller.h).
**
** Sign conventions: positive pump flow moves fluid from B to A and extends
** the rod; dp = p_A - p_B; a positive load force opposes extension; pressures
** are gauge.
*/
#ifndef EHA_HYDROSTATIC_H
#define EHA_HYDROSTATIC_H

#include "model/accumulator.h"
#include "model/thermal_lumped.h"
#include "model/controller.h"
#include "model/fluid.h"
#include "model/motor.h"
#include "model/motor_dc.h"
#include "model/motor_induction.h"
#include "model/motor_ops.h"
#include "model/motor_pmsm.h"
#include "model/pump.h"
#include "model/pump_gear.h"
#include "model/pump_ops.h"
#include "model/supply.h"
#include "model/valve.h"
#include "system/rod.h"
#include "system/system.h"

typedef enum { EHA_ARCH_FPVS, EHA_ARCH_VPFS, EHA_ARCH_VPVS } eha_hyd_arch;

typedef struct eha_hydrostatic {
	eha_system base;
	eha_system_class cls;          /* this instance's class (its layout) */
	eha_layout layout;
	eha_hyd_arch arch;
	eha_fluid fluid;
	eha_viscosity viscosity;       /* the oil's viscosity at its temperature (gear pump losses) */
	/* the motor and the pump: each its kind's record (model/registry.h), and
	   the parameters of that kind in a union (every member at the union's
	   address, which the kind's operations take) */
	const eha_component_desc *motor_kind;
	union {
		eha_motor_lag2 lag2;
		eha_motor_dc dc;
		eha_motor_induction im;
		eha_motor_pmsm pmsm;
	};
	const eha_component_desc *pump_kind;
	union {
		eha_pump_map pmap;
		eha_pump_linear plin;      /* pump.linear and pump.servo */
		eha_pump_gear gear;
	};
	eha_rod rod;                   /* cylinder, friction, damper, load, end stops */
	eha_relief relief;
	int has_relief;
	eha_check check;
	int has_check;
	eha_shuttle shuttle;
	int has_shuttle;
	eha_reservoir res;             /* the boost source, unless the circuit has an accumulator: */
	eha_accumulator acc;           /* then it draws from and returns to the accumulator */
	int has_accumulator;
	eha_thermal_lumped thermal;           /* a lumped oil temperature the run carries (thermal_lumped.h) */
	int has_thermal;
	eha_pid ctrl;
	double motor_speed;            /* vpfs: the constant speed; vpvs: the least speed; rad/s */
	/* the shaft's modes, switched at roots (the rod has its own) */
	int shaft;                     /* motor shaft with break-away torque: 0 stuck, +1/-1 */
	int shaft_hybrid;              /* whether those modes exist */
	int root_shaft;                /* index of its first root (after the rod's) */
	int root_acc;                  /* the accumulator's root (it runs dry), -1 without one */
	double acc_start;              /* the liquid in the accumulator at the start, m^3 */
	/* derived */
	const eha_pump_ops *pump_ops;  /* the kinds' operations (pump_ops.h, motor_ops.h); they take the */
	const eha_motor_ops *motor_ops; /* unions above (no pointer into the struct is kept: a copy stays valid) */
	eha_ctrl_output out_kind;
	double out_gain;
	double mu;                     /* dynamic viscosity at the fluid's temperature, Pa s */
	double j_pump;                 /* the pump's rotor inertia on the shaft, kg m^2 (from its kind, by init) */
} eha_hydrostatic;

/*
** Check the combination of components for the architecture (a servopump
** needs vpfs or vpvs, a voltage gain needs a DC motor, ...), and lay out the
** states, channels and ledger terms this actuator has.  Call once after the
** components are filled in and whenever one changes.
*/
int eha_hydrostatic_init(eha_hydrostatic *a, eha_err *err);

const char *eha_hyd_arch_name(eha_hyd_arch arch);

/* the index of a state / an output by name in this instance's layout, -1 if absent */
int eha_hydrostatic_output(const eha_hydrostatic *a, const char *name);

#endif
