/* cmparse.h - the public header of the parser layer (all that cli/ includes
 * from parser/): infofiles, diagnostics, project resolution, overrides. */
#ifndef CMSIM_CMPARSE_H
#define CMSIM_CMPARSE_H

#include "diag.h"
#include "infofile.h"
#include "override.h"
#include "project.h"

#endif
