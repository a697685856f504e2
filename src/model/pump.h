/*
** pump.h -- hydraulic pumps.
**
** map: a fixed-displacement pump described by the maps of its datasheet, as
** in the EHA study (section 3, eqs 1-4): delivered flow Q(w, dp) and shaft
** torque T(w, dp), given over the first quadrant (w >= 0, dp >= 0), and the
** inverse speed map w(Q, dp) that the controller uses to ask for a flow
** (derived from the flow map when it is not given).  The internal leakage
** coefficient is recovered from the flow map at every evaluation, eq. (3):
**     k_in(w, dp) = (D w - Q(w, dp)) / dp,   q_leak = k_in * dp,
** so laminar leakage flows from the high- to the low-pressure port whatever
** the direction of rotation.  The torque map is split into the ideal part
** D*dp and a friction part that always opposes rotation, which extends the
** maps to all four quadrants.  A separate drain (eq. 4) leaks from each port
** to the case, which is at reservoir pressure.
*/
#ifndef EHA_PUMP_H
#define EHA_PUMP_H

#include "core/table.h"
#include "model/param.h"

typedef struct eha_pump_map {
	double displacement;  /* D, m^3/rad (9.94 cm^3/rev = 1.582e-6 m^3/rad) */
	double drain;         /* case drain coefficient, m^3/(s Pa), each port to the case */
	eha_table2 flow;      /* delivered flow, m^3/s, over (speed rad/s, dp Pa) */
	eha_table2 torque;    /* shaft torque, N m, over (speed rad/s, dp Pa) */
	eha_table2 speed;     /* speed rad/s needed for a flow, over (flow m^3/s, dp Pa) */
	double dp_floor;      /* first positive dp breakpoint: k_in is not evaluated below it */
} eha_pump_map;

extern const eha_component_desc eha_pump_map_desc;

/* axes, quadrant, monotone flow, no flow above D*w, no torque below D*dp */
int eha_pump_map_check_tables(eha_pump_map *p, eha_err *err);
/* size of the derived speed map: flow axis length (the dp axis is the flow map's) */
int eha_pump_map_speed_rows(const eha_pump_map *p);
/* fill a derived speed map: q_axis[rows], z[rows * ny]; sets p->speed */
void eha_pump_map_derive_speed(eha_pump_map *p, double *q_axis, double *z);

/* internal leakage coefficient k_in at |w|, |dp| (eq. 3), m^3/(s Pa) */
double eha_pump_map_leak_coeff(const eha_pump_map *p, double aw, double adp);
/* ideal flow D*w minus internal leakage; *q_leak = k_in * dp (from A to B) */
double eha_pump_map_flow(const eha_pump_map *p, double w, double dp, double *q_leak);
/* shaft torque; *t_loss = friction part (>= 0, opposing rotation) */
double eha_pump_map_torque(const eha_pump_map *p, double w, double dp, double *t_loss);
/* speed for a wanted net flow q at dp = pA - pB, extended to four quadrants */
double eha_pump_map_speed_for(const eha_pump_map *p, double q, double dp);

#endif
