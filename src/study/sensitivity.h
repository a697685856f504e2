/*
** sensitivity.h -- Yang's sample-based sensitivity index (Yang et al. 2024,
** "Quantitative comparative study on the performance of a valve-controlled
** actuator and electro-hydrostatic actuator", Actuators 13, 118, section
** 4.3, "Sensitivity analysis method"), from outputs already sampled.
**
** A parameter x in [x_min, x_max] is normalised to
**   xbar = (x - x_min) / (x_max - x_min)  in [0, 1],
** and sampled at n equidistant points xbar_k = (k - 1)/(n - 1), k = 1..n,
** the other parameters at the middle of their ranges.  With y_k the output
** at sample k, the index of the output to the parameter is
**
**   s = n / sum_k y_k  *  1/(n-1) sum_{k=1}^{n-1} (y_{k+1} - y_k) / (xbar_{k+1} - xbar_k)
**
** the averaged difference quotient of the output over the normalised
** parameter, divided by the mean of the output over the samples.  One
** change from the paper: the mean is taken by its magnitude, |mean y|, so
** that the sign of s is the sign of the trend for outputs of either sign
** (Yang's outputs, power losses and efficiencies, are positive, where both
** agree).  The index is undefined when the mean is 0.
**
** Over environment conditions (Yang's ten oil temperatures, Table 22) the
** indices of one output to one parameter give a mean and a standard
** deviation; the standard deviation is the sample one (divided by m - 1,
** as MATLAB's std and var, which Yang's "var" reads as), 0 for one
** condition.  No Lua here: tests/c/test_sensitivity.c checks it in C.
*/
#ifndef EHA_SENSITIVITY_H
#define EHA_SENSITIVITY_H

#include "core/err.h"

/* the normalised sample k (0-based) of n: k/(n-1) */
double eha_sens_sample(int k, int n);

/* the parameter value of sample k of n on [lo, hi]: lo + (hi - lo) k/(n-1), hi exactly at k = n-1 */
double eha_sens_value(double lo, double hi, int k, int n);

/*
** The index s of outputs y[0..n-1] sampled at xbar_k = k/(n-1).
** Returns 0, or -1 with a message in err: n < 2, a non-finite y, or a
** mean of 0 (then *s is NaN).
*/
int eha_sens_index(const double *y, int n, double *s, eha_err *err);

/* mean and sample standard deviation (m - 1; 0 when m = 1) of s[0..m-1], m >= 1 */
void eha_sens_stats(const double *s, int m, double *mean, double *std);

#endif
