#ifndef RAPTOR_RAPTOR_H
#define RAPTOR_RAPTOR_H

// Umbrella header for the whole public API: #include <RAPTOR/RAPTOR.h>.

#include "RaptorError.h"
#include "Utils.h"

#include "Model.h"
#include "Spatial.h"

#endif
