/*
** rating.h -- the stationary rating of an EHA from its requirements
** (Frischemeier section 3): cylinder, pump displacement and motor, for the
** EHA-SM (fixed pump, speed-controlled DC motor: fpvs) and the EHA-SP
** (servopump, uncontrolled induction motor: vpfs).
**
** Requirements (section 2, Fig 3): the stall load F0 (OP0), the point of
** maximum mechanical power (F1, v1) (OP1), the maximum speed with its load
** (v2, F2) (OP2), the maximum pressure p_max; a parallel damping cylinder
** adds k_by v^2 to the loads at OP1 and OP2 (Fig 3 a: force fighting or
** damping by the redundant actuator).
**
**   cylinder   A = F0 / p_max                                    (section 3)
**              Q_max = A v_max, v_max = max(v1, v2)
**   pump       eq 1: V_g = A v / (n eta_vol), with the linear leakage of
**              eq 10, Q_leak = K_Lin V_g n + K_Lp p_L, so at (n, p_L):
**              V_g = (A v + K_Lp p_L) / (n (1 - K_Lin))
**              the largest of OP1 and OP2 (V_g,max = max(V_g,1, V_g,2))
**   torque     eq 2: M = V_g p_L / eta_hm (per radian: V_g in m^3/rad)
**
** EHA-SP (section 3.1).  Kloss, M/M_k = 2 s s_k / (s^2 + s_k^2); the design
** load M_90 = 0.9 M_k at the slip
**     s_90 = s_k (M_k/M - sqrt((M_k/M)^2 - 1)) at M/M_k = 0.9,
** n_90 = (1 - s_90) n_syn.  OP1 at n_90 with the full displacement gives
** eq 1 for V_g,max; eq 3: M_k,1 = S_AC M_1 / 0.9.  OP2 (eq 4): the speed
** n_2 the motor settles at under M_2 (Kloss, small-slip root), and the
** torque at n_2, iterated from n_90 until |dn| < 1e-12 n_syn; M_k,2 =
** S_AC M_2 / 0.9 with the torque at the iterated speed.  M_k = the
** largest.  Holding the stall load needs no motor torque (the servopump
** swivels back to its leakage): V_g n = K_Lin V_g n + K_Lp p_max.
** The displacement is eq 1's, times a margin (1.1: the P loop keeps
** authority at full speed).
**
** EHA-SM (section 3.2).  The motor's speed at OP1 is a fraction of its
** largest speed n_max (0.9 by default: the back-EMF leaves the drive a
** margin); eq 1 at OP1 and OP2 gives V_g (the largest; the other point's
** speed follows from it); eq 2 the torques M_1, M_2; (0) holding the stall
** load at the creeping speed n_0 = K_Lp p_max / (V_g (1 - K_Lin)) needs
** M_0 = V_g p_max / eta_hm.
**
** With the pump's efficiency maps eta_vol(n, p_L), eta_hm(n, p_L) instead
** of the leakage law (eq 1's eta_vol(n_1,2, p_L1,2, V_g)): V_g = A v /
** (n eta_vol(n, p_L)) at a given speed, and the speed for a given V_g by
** the fixed point n = A v / (V_g eta_vol(n, p_L)) (to 1e-12 n_ref; the
** iterations are counted in map_iterations); the creeping speed n_0 where
** eta_vol(n, p_max) = 0, by bisection (0 when the map has no leakage).  The continuous torque rating is S_DC times the
** largest of M_1 and M_2 over the continuous curve m_c(n/n_max), the peak
** rating S_DC M_0 over the peak curve m_p(n_0/n_max) (normalised curves,
** 1 at standstill; both 1 without curves).  The motor constant that puts
** the back-EMF at n_max at `emf_share` of the bus: K_M = emf_share U / n_max;
** the currents I = M / K_M.  With op1_share <= 0 the share of least
** continuous power M_cont n_max is searched (3.2's "combinations ... with
** minimum DC motor power"); with one eta_hm and the linear leakage the
** paper's corrected-efficiency iteration has nothing to correct: eq 1 and
** eq 2 are solved exactly at every share.
*/
#ifndef EHA_RATING_H
#define EHA_RATING_H

#include "core/err.h"
#include "core/table.h"

typedef enum eha_rating_kind { EHA_RATING_SM = 0, EHA_RATING_SP } eha_rating_kind;

#define EHA_RATING_MAX_ITER 100

typedef struct eha_rating_req {
	double F0;             /* stall load, N (OP0), > 0 */
	double F1, v1;         /* OP1: load N (>= 0), speed m/s (> 0) */
	double F2, v2;         /* OP2: v2 >= v1 */
	double p_max;          /* Pa */
	double k_by;           /* parallel damper, N s^2/m^2 (0: none) */
} eha_rating_req;

typedef struct eha_rating_pump {
	double K_Lin;          /* speed-related leakage, share of the displaced flow, [0, 1) */
	double K_Lp;           /* pressure-related leakage, m^3/(s Pa) */
	double eta_hm;         /* hydro-mechanical efficiency, (0, 1] */
	/* or the pump's efficiency maps over (n / n_ref, p_L / p_max), n_ref the
	   motor's n_max (fpvs) or n_syn (vpfs): eta_vol replaces the leakage law,
	   eta_hm the constant (nx = 0: none) */
	eha_table2 vol_map, hm_map;
	double n_ref, p_ref;   /* set by the rater */
} eha_rating_pump;

typedef struct eha_rating_sp {
	double n_syn;          /* synchronous speed, rad/s */
	double s_k;            /* break-down slip, (0, 1) */
	double S_AC;           /* safety factor >= 1 */
	double margin;         /* displacement margin >= 1 */
} eha_rating_sp;

typedef struct eha_rating_sm {
	double n_max;          /* the motor's largest speed, rad/s */
	double op1_share;      /* n_1 / n_max, (0, 1]; <= 0: the share of least continuous power */
	double S_DC;           /* safety factor >= 1 */
	double u_bus;          /* V (0: no motor constant) */
	double emf_share;      /* back-EMF at n_max over the bus, (0, 1) */
	eha_table1 cont, peak; /* normalised torque over n/n_max (n = 0: none, 1 throughout) */
} eha_rating_sm;

typedef struct eha_rating {
	eha_rating_kind kind;
	/* the requirement as used (damper included) */
	double F1, F2;         /* N */
	double pL0, pL1, pL2;  /* load pressures, Pa */
	double area, q_max;    /* m^2, m^3/s */
	double D, D1, D2;      /* displacement and eq 1 at OP1, OP2, m^3/rad */
	int sizing_point;      /* 1 or 2: the OP that set D */
	double n1, n2, n0;     /* motor speeds at OP1, OP2 and holding OP0, rad/s */
	double eta_vol1, eta_vol2;
	double M1, M2, M0;     /* shaft torques, N m */
	double P1, P2;         /* shaft powers, W */
	/* SP */
	double s_90, n_90, M_k, M_k1, M_k2;
	int iterations;        /* of eq 4 */
	int map_iterations;    /* of the speeds on the efficiency maps, in all */
	double residual;       /* |n_2 change| at the end of eq 4, rad/s */
	double eps2;           /* the displacement share at OP2 */
	/* SM */
	double op1_share;      /* n_1 / n_max as rated (searched when op1_share <= 0: its evaluations in iterations) */
	double M_cont, M_peak; /* ratings, N m */
	double P_cont;         /* M_cont n_max, W */
	double K_M;            /* N m/A (0: no bus given) */
	double I1, I2, I0;     /* A */
} eha_rating;

int eha_rating_check(const eha_rating_req *r, const eha_rating_pump *p, eha_err *err);
/* the EHA-SP rating; -1 with the point that fails and by how much */
int eha_rate_sp(const eha_rating_req *r, const eha_rating_pump *p, const eha_rating_sp *m, eha_rating *out,
                eha_err *err);
/* the EHA-SM rating */
int eha_rate_sm(const eha_rating_req *r, const eha_rating_pump *p, const eha_rating_sm *m, eha_rating *out,
                eha_err *err);

/* Kloss: M/M_k at slip s, and the small-slip root s of M/M_k = m (m in [0, 1]) */
double eha_kloss(double s, double s_k);
double eha_kloss_slip(double m, double s_k);

#endif
