/*
** linear.h -- the linear model of an actuator at an operating point.
**
**     d(dy)/dt = A dy + B du,      dz = C dy + D du
**
** about the state y0 that the class's `initial` finds for a constant command
** and a constant external load (the loaded steady state a run starts from),
** with the inputs u = (command, load) and the outputs z, channels chosen by
** name.  A, B, C and D are central differences of the class's eval, one
** state or input at a time, with the step
**
**     h_i = rel_step * max(|y0_i|, nominal_i)          (rel_step 1e-6)
**
** where nominal_i is the state's nominal size from `tolerances`: h is then
** the solver's absolute tolerance for the state at its default rtol (10 Pa
** on a pressure, 1e-8 m on a 0.1 m stroke), the resolution the model is
** integrated to anyway.  A central difference errs by (h/l)^2/6 (relative)
** where the model curves on the scale l, and by ~eps nominal/h = 2e-10 from
** rounding: at l = 1e-2 nominal (the pump's dp_smooth of 1e5 Pa on 1e7 Pa,
** the sharpest smooth corner of the models) the two are 2e-9 and 2e-10, and
** halving or doubling h moves the eigenvalues by far less than 1e-6
** (tests/c/test_linear.c).  The divisor is the step as represented,
** (y0 + h) - (y0 - h).
**
** The parts that switch modes (stick/slip, end stops) are evaluated in the
** mode the linearisation holds them in, and the result says which
** (system.h, modes): as they are at y0, or with a stuck rod or motor shaft
** taken as sliding (its Coulomb part a constant, its viscous part kept);
** and an error within the controller's deadband as it is (no gain) or as
** outside it.
**
** Eigenvalues and right eigenvectors by LAPACK dgeev; each mode's natural
** frequency wn = |lambda|, damping ratio zeta = -Re(lambda)/|lambda|, the
** time constant -1/lambda of a real one, and the state that dominates its
** eigenvector once each component is divided by its state's nominal size,
** and the state with the largest participation factor (left times right
** eigenvector, which no choice of units or nominal sizes changes).
** The frequency response G(jw) = C (jw I - A)^-1 B + D by LAPACK zgesv.
**
** The linearisation works on a copy of the actuator (cls->size): the
** caller's command, load and modes are left as they were.  Nothing here
** allocates but that copy and LAPACK's workspace for dgeev, once per call;
** the frequency response allocates nothing.
*/
#ifndef EHA_LINEAR_H
#define EHA_LINEAR_H

#include "system/system.h"

enum { EHA_LIN_COMMAND, EHA_LIN_LOAD, EHA_LIN_NIN };
#define EHA_LIN_MAX_OUT 16
#define EHA_LIN_STEP 1e-6

typedef enum eha_lin_friction {
	EHA_LIN_SLIDING,          /* a stuck rod or shaft taken as sliding (EHA_HOLD_SLIDING) */
	EHA_LIN_AS_IS             /* every part in the mode it is in at the operating point */
} eha_lin_friction;

typedef struct eha_lin_opts {
	double command;           /* closed loop: the position command x_ref, m; open loop: the drive's own input */
	double command_scale;     /* the command's nominal size for its step; 0: the position state's
	                             nominal (closed loop), max(|command|, 1) (open loop) */
	double load;              /* the external load force, N (positive opposes extension) */
	int open_loop;            /* 1: the command drives the motor or valve directly */
	eha_lin_friction friction;
	int deadband_as_is;       /* 0: an error within the controller's deadband taken outside it
	                             (EHA_HOLD_DEADBAND); 1: as it is (no gain) */
	int noutputs;             /* 0: the rod position "x" alone */
	const char *outputs[EHA_LIN_MAX_OUT];   /* output channels by name */
	double rel_step;          /* 0: EHA_LIN_STEP */
} eha_lin_opts;

typedef struct eha_lin_mode {
	double re, im;            /* the eigenvalue, 1/s */
	double wn, f;             /* natural frequency |lambda|, rad/s, and wn / 2 pi, Hz */
	double zeta;              /* damping ratio -re / |lambda|; NAN for lambda = 0 */
	double tau;               /* time constant -1/re of a real eigenvalue (INFINITY at 0); NAN for a complex one */
	int state;                /* the dominant state: the largest |v_i| / nominal_i of the right eigenvector */
	int participant;          /* the state with the largest participation factor (below) */
} eha_lin_mode;

typedef struct eha_linear {
	const char *architecture;
	int n, no;                                  /* states, outputs */
	eha_channel states[EHA_MAX_STATES];
	eha_channel outputs[EHA_LIN_MAX_OUT];
	int open_loop;
	eha_lin_friction friction;
	int deadband_as_is;
	double y0[EHA_MAX_STATES];                  /* the operating point */
	double ydot0[EHA_MAX_STATES];               /* f there, in the held modes (0 at an equilibrium) */
	double nominal[EHA_MAX_STATES], h[EHA_MAX_STATES];
	double u0[EHA_LIN_NIN], hu[EHA_LIN_NIN];    /* the inputs and their steps */
	double z0[EHA_LIN_MAX_OUT];                 /* the outputs at the operating point */
	double A[EHA_MAX_STATES][EHA_MAX_STATES];
	double B[EHA_MAX_STATES][EHA_LIN_NIN];
	double C[EHA_LIN_MAX_OUT][EHA_MAX_STATES];
	double D[EHA_LIN_MAX_OUT][EHA_LIN_NIN];
	/* the eigenvalues in ascending natural frequency (a complex pair with
	   the positive imaginary part first), and their right eigenvectors
	   (vec_re[k][i] + j vec_im[k][i], component i of mode k) scaled so that
	   the largest |v_i| / nominal_i is 1, real, at the dominant state */
	eha_lin_mode eig[EHA_MAX_STATES];
	double vec_re[EHA_MAX_STATES][EHA_MAX_STATES], vec_im[EHA_MAX_STATES][EHA_MAX_STATES];
	/* participation factors |w_i v_i| / sum_i |w_i v_i| of state i in mode k
	   (w the left eigenvector): independent of the states' units and scales */
	double participation[EHA_MAX_STATES][EHA_MAX_STATES];
	char modes[1024];                           /* the modes, as linearised (system.h modes) */
	int evals;                                  /* eval calls */
	double wall_time;                           /* s, the whole linearisation */
} eha_linear;

/* the output channel of the class called name, -1 if absent */
int eha_lin_output(const eha_system_class *cls, const char *name);

/*
** Linearise s at the operating point of o.  0, or -1 with the reason in err
** (an operating point outside the stroke, an unknown output, no equilibrium,
** a discrete controller, a model value that is not finite there).
*/
int eha_linearize(const eha_system *s, const eha_lin_opts *o, eha_linear *L, eha_err *err);

/* G(j 2 pi f_hz) for every output and input: re[k * EHA_LIN_NIN + i], im[...]; 0 or -1 */
int eha_linear_response(const eha_linear *L, double f_hz, double *re, double *im, eha_err *err);

/*
** The frequency response of output `output` to input `input` at nf
** frequencies (Hz, > 0): the gain |G| (and 20 log10 |G|, dB) and the phase
** in degrees, unwrapped along the list (each within 180 degrees of the one
** before; the first in (-180, 180]).  Any pointer but f_hz may be NULL.
*/
int eha_linear_bode(const eha_linear *L, int input, int output, const double *f_hz, int nf,
                    double *gain, double *gain_db, double *phase_deg, eha_err *err);

#endif
