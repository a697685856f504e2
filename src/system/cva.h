/*
** cva.h -- the valve-controlled actuator (CVA, also EHS) as one ODE: a
** central hydraulic supply, a pressure line to the servo valve's port P, the
** four-way servo valve, the cylinder, and from port T a return line to the
** reservoir (Yang 2024 Fig. 1 and 5, section 2.2 (1)).
**
**   supply     supply.constant     an ideal pressure source (Yang 2.1: 28 MPa)
**              supply.compensated  the engine-driven pressure-compensated pump,
**                                  static characteristic, or with `volume` its
**                                  outlet pressure as a state
**              supply.relief       a fixed pump and a relief valve feeding a
**                                  supply volume (its pressure a state)
**              supply.pump         a fixed pump with leakage into a supply
**                                  volume, its relief valve an orifice with a
**                                  spool lag (the opening a state)
**   lines      eha_line pressure_line (supply -> P), return_line (T -> tank);
**              either may be absent (direct_p, direct_t: a valve flanged on
**              the supply manifold, a port T open to the tank), and then its
**              node is the supply's or the reservoir's: no p_P or p_T state,
**              no line term in the ledger
**   valve      servovalve.linear (Yang eq 16) or servovalve.orifice (per edge),
**              spool lag of order 0, 1 or 2 (eha_spool_order)
**   cylinder   the shared rod (rod.h): symmetric or single-rod, internal and
**              external leakage, friction, damper, load, end stops
**
** Sign conventions as in hydrostatic.h: pressures are gauge; the supply laws
** of supply.h give the pressure rise over the pump, so the pump outlet is
** p_S = p_reservoir + dp; positive valve opening connects P to A and B to T
** and extends the rod; a positive load force opposes extension.
**
** Fluid volumes (each a pressure state with p V/beta dp/dt in the ledger):
**   V_A(x), V_B(x)  the chambers, eha_cylinder_volumes (dead_volume plus
**                   line_volume: the valve-to-cylinder passages, which Yang
**                   neglects because the valve sits on the cylinder)
**   V_P = port_volume + V(pressure_line)/2, V_T = port_volume + V(return_line)/2
**   V_S = supply volume + V(pressure_line)/2 (state supplies only); without
**         a pressure line port P's passage joins the supply: V_S = supply
**         volume + port_volume (and without a return line port T's passage
**         is part of the reservoir)
** Each line is lumped as a pi-section: its resistance (eha_line_dp, Yang
** eqs 1-10) between two halves of its volume; the half at a stiff end (an
** ideal source, the reservoir) is absorbed by it.
**
** Command: closed loop, x_ref - x through the P/PI/PID law of controller.h;
** its output u (m) becomes the valve command (V) through the controller's
** voltage_gain (V/m, the valve command directly) or flow_gain (m^2/s: a flow
** demand, divided by the valve's no-load flow gain K_v K_q0 at the nominal
** supply pressure).  Open loop (base.open_loop): the command signal is the
** valve command in V (Yang ran the CVA's velocity steps open loop, 3.2).
** A discrete controller (base.sample_fn) returns u in m as for the EHA.
** voltage_gain = 1/command_gain makes u the spool position demand in m
** (examples/position_servo.lua), output_max then its limit.
**
** Start: at rest at the command (the equilibrium of the chambers, the spool
** and the supply; at base.start_x when given), or with base.has_start_p at
** stated pressures, no equilibrium (a circuit switched on: every node at
** start_p, spool centred, relief at its opening for start_p, integral 0).
*/
#ifndef EHA_CVA_H
#define EHA_CVA_H

#include "model/controller.h"
#include "model/fluid.h"
#include "model/line.h"
#include "model/servovalve.h"
#include "model/servovalve_ops.h"
#include "model/supply.h"
#include "model/supply_ops.h"
#include "system/rod.h"
#include "system/system.h"


typedef struct eha_cva {
	eha_system base;
	eha_system_class cls;          /* this instance's class (its layout) */
	eha_layout layout;
	eha_fluid fluid;
	eha_viscosity viscosity;       /* at viscosity.temperature, constant over a run */
	/* the supply: its kind's record (model/registry.h) says which one the union holds */
	const eha_component_desc *supply_kind;
	union {
		eha_supply_constant sup_const;
		eha_supply_compensated sup_comp;
		eha_supply_relief sup_relief;
		eha_supply_pump sup_pump;
	};
	eha_reservoir res;             /* the tank the return line ends in and the pump draws from */
	eha_line pressure_line;        /* supply -> valve port P */
	eha_line return_line;          /* valve port T -> reservoir */
	int direct_p;                  /* 1: no pressure line, port P is the supply's outlet (pressure_line = false) */
	int direct_t;                  /* 1: no return line, port T is the reservoir (return_line = false) */
	/* the servo valve: its kind's record says which one the union holds */
	const eha_component_desc *valve_kind;
	union {
		eha_servovalve_linear sv_lin;
		eha_servovalve_orifice sv_orf;
	};
	double port_volume;            /* fluid volume of each valve port passage, P and T, m^3 (>= 0) */
	eha_rod rod;                   /* cylinder, friction, damper, load, end stops */
	eha_pid ctrl;                  /* voltage_gain or flow_gain; none needed open loop */
	/* derived by eha_cva_init */
	const eha_supply_ops *supply_ops;      /* the supply's operations (supply_ops.h), from its kind */
	const eha_servovalve_ops *valve_ops;   /* the valve's (servovalve_ops.h), from its kind; both take
	                                          the struct their union holds (no pointer into the actuator
	                                          is kept, so a copied actuator stays valid) */
	double nu;                     /* kinematic viscosity at the temperature, m^2/s */
	double vol_p, vol_t, vol_s;    /* port node volumes and supply volume (0: no supply state), m^3 */
	double kq0;                    /* no-load valve flow gain at the nominal supply, m^2/s */
	double p_nominal;              /* nominal supply pressure rise, Pa */
	eha_ctrl_output out_kind;
	double out_gain;
} eha_cva;

/*
** Check the combination (a supply and a valve chosen, supply pressure above
** the reservoir, a spool stroke and command gain, line sizes, a control gain
** the valve can take, ...), derive the volumes and the viscosity, and lay
** out the states, channels and ledger terms this actuator has.  Call once
** after the components are filled in and whenever one changes.  The
** component structs are expected to be filled with their parameter tables'
** defaults (eha_params_defaults) and checked (eha_params_check).
*/
int eha_cva_init(eha_cva *a, eha_err *err);


/* the index of an output by name in this instance's layout, -1 if absent */
int eha_cva_output(const eha_cva *a, const char *name);

#endif
