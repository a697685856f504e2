/*
** fluid.h -- the hydraulic fluid: bulk modulus and density.  (Viscosity as a
** function of temperature comes with the loss models of the line family.)
*/
#ifndef EHA_FLUID_H
#define EHA_FLUID_H

#include "model/param.h"

typedef struct eha_fluid {
	double bulk_modulus;   /* effective bulk modulus, Pa */
	double density;        /* kg/m^3 */
} eha_fluid;

extern const eha_component_desc eha_fluid_desc;

#endif
