/*
** pump_ops.h -- what every pump kind does for the system that drives it:
** one operations table per kind, defined next to the kind's model (pump.c:
** map, linear, servo; pump_gear.c: gear), so that a system calls the
** operations and never asks which kind it has.
**
** Sign conventions as in the models: positive flow goes from B to A at
** positive speed, dp = p_A - p_B, the internal leakage runs from high to
** low, the friction torque opposes rotation (dir: the sign of w, or of the
** tendency to move when w = 0).
*/
#ifndef EHA_PUMP_OPS_H
#define EHA_PUMP_OPS_H

/* the pump at one operating point */
typedef struct eha_pump_point {
	double D;          /* displacement now, m^3/rad */
	double q;          /* delivered B to A, m^3/s */
	double q_leak;     /* internal leakage A to B, m^3/s */
	double t_ideal;    /* D dp, N m */
	double t_fric;     /* friction torque, in the direction of rotation, N m */
} eha_pump_point;

typedef struct eha_pump_ops {
	const char *kind;          /* "pump.map", ... */
	int variable;              /* a servopump: the displacement follows a command eps in [-1, 1] */
	int needs_viscosity;       /* the losses depend on the oil's dynamic viscosity mu */
	/* at speed w (rad/s), dp (Pa), displacement fraction eps (variable pumps;
	   1 otherwise), direction dir, viscosity mu (Pa s) */
	void (*eval)(const void *pump, double w, double dp, double eps, double dir, double mu, eha_pump_point *p);
	/* the speed at full displacement that delivers the net flow q at dp */
	double (*speed_for)(const void *pump, double q, double dp, double mu);
	double (*inertia)(const void *pump);      /* rotor inertia added to the motor's, kg m^2 */
	double (*drain)(const void *pump);        /* case drain of each port to the reservoir, m^3/(s Pa) */
	double (*breakaway)(const void *pump);    /* static friction torque that holds the shaft, N m */
	/* a variable pump (variable = 1; NULL for the fixed ones): its largest
	   displacement, m^3/rad, and its displacement lag: the rates of eps
	   (fraction of D_max) and of the lag's rate state r under the command
	   eps_cmd */
	double (*max_displacement)(const void *pump);
	void (*displacement_rates)(const void *pump, double eps, double r, double eps_cmd, double *deps, double *dr);
} eha_pump_ops;

extern const eha_pump_ops eha_pump_map_ops, eha_pump_linear_ops, eha_pump_servo_ops, eha_pump_gear_ops;

#endif
