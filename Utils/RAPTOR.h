#ifndef RAPTOR_RAPTOR_H
#define RAPTOR_RAPTOR_H

// Umbrella header for the whole public API: #include <RAPTOR/RAPTOR.h>.

#include "RaptorError.h"
#include "Utils.h"

#include "ForwardKinematics.h"
#include "FrameKinematics.h"
#include "InverseDynamics.h"
#include "JointTransforms.h"
#include "Model.h"
#include "Rnea.h"
#include "RneaDerivatives.h"
#include "RneaSecondDerivatives.h"
#include "Spatial.h"

#include "ArmourBezierCurves.h"
#include "BezierCurves.h"
#include "FourierCurves.h"
#include "Plain.h"
#include "Polynomial.h"
#include "Trajectories.h"
#include "TrajectoryGroup.h"

#endif
