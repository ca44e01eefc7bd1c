/* leeward.h: every public header of libleeward (pkg-config --cflags leeward; #include
 * <leeward/leeward.h>). */
#ifndef LW_LEEWARD_H
#define LW_LEEWARD_H

#include "version.h"
#include "error.h"
#include "lw_alloc.h"
#include "case.h"
#include "case_yaml.h"
#include "hydro.h"
#include "mooring.h"
#include "motion.h"
#include "spectrum.h"
#include "wavefield.h"
#include "terminal.h"
#include "downtime.h"
#include "pipeline.h"

#endif
