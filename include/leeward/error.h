/* error.h: the public name of the error record and status codes (lw_error.h), for programs
 * that include <leeward/error.h>. */
#ifndef LW_PUBLIC_ERROR_H
#define LW_PUBLIC_ERROR_H

#include "lw_error.h"

#endif
