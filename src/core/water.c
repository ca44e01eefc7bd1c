/* water.c: the one water validator (water.h). */
#include "water.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>

const char *lw_water_check(const lw_water *w, lw_water_fault *fault)
{
    const lw_water_fault all[3] = {
        {"depth", "m", w->depth, LW_WATER_DEPTH_MAX},
        {"density", "kg/m^3", w->density, LW_WATER_DENSITY_MAX},
        {"gravity", "m/s^2", w->gravity, LW_WATER_GRAVITY_MAX},
    };
    for (int i = 0; i < 3; ++i)
        if (!(isfinite(all[i].value) && all[i].value > 0 && all[i].value <= all[i].max)) {
            if (fault)
                *fault = all[i];
            return all[i].name;
        }
    return NULL;
}

int lw_water_validate(const lw_water *w, lw_error *err)
{
    lw_water_fault f;
    if (!lw_water_check(w, &f))
        return LW_OK;
    char key[32];
    snprintf(key, sizeof key, "water.%s", f.name);
    return lw_fail_key(err, LW_EINVAL, key, "water.%s = %g %s: must be in (0, %g]", f.name, f.value,
                       f.unit, f.max);
}
