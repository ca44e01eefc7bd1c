/* water.h: the one definition of valid water (lw_water, hydro_types.h) for every module that
 * takes it -- the case, the wave field -- and the library's two default densities. */
#ifndef LW_WATER_H
#define LW_WATER_H

#include "lw_error.h"
#include "hydro_types.h"

/* Upper limits (each quantity must also be finite and > 0):
 *  - depth: the deepest ocean (Challenger Deep, about 10,935 m) rounded up;
 *  - density: above any liquid water with sediment (about 1,300-2,000 kg/m^3), loose
 *    enough for scaled or hypothetical studies, still refusing a slip of units;
 *  - gravity: m/s^2, ten times the Earth's (Jupiter's is about 25). */
#define LW_WATER_DEPTH_MAX 11000.0
#define LW_WATER_DENSITY_MAX 20000.0
#define LW_WATER_GRAVITY_MAX 100.0

/* Default densities, kg/m^3: a case's water (README "Case file reference": the seed's flume is
 * fresh water) and the stand-alone wave field and terminal parameters (sea water), which a case
 * always overrides with its own water. */
#define LW_FRESH_WATER_DENSITY 1000.0
#define LW_SEA_WATER_DENSITY 1025.0

/* The first invalid member of w (checked in the order depth, density, gravity): its name
 * ("depth", "density", "gravity"), value, allowed maximum and unit; NULL when w is valid. */
typedef struct lw_water_fault {
    const char *name;
    const char *unit;
    double value;
    double max;
} lw_water_fault;
const char *lw_water_check(const lw_water *w, lw_water_fault *fault);

/* The same as an error: "water.depth = 15000 m: must be in (0, 11000]" (LW_EINVAL). */
int lw_water_validate(const lw_water *w, lw_error *err);

#endif
