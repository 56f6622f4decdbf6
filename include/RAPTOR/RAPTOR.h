#ifndef RAPTOR_RAPTOR_H
#define RAPTOR_RAPTOR_H

// Umbrella header for the whole public API: #include <RAPTOR/RAPTOR.h>.

#include "EvaluationCache.h"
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
#include "RotationLog.h"
#include "Spatial.h"

#include "AccelerationLimits.h"
#include "CollisionAvoidance.h"
#include "CollisionGeometry.h"
#include "Constraints.h"
#include "JointLimits.h"
#include "KinematicsConstraints.h"
#include "LinearConstraints.h"
#include "SignedDistance.h"
#include "TorqueLimits.h"
#include "TrajectoryLimits.h"
#include "TrajectoryTerminalConstraints.h"
#include "VelocityLimits.h"

#include "Costs.h"
#include "MinimizeDuration.h"
#include "MinimizeInitialAcceleration.h"
#include "MinimizeInitialVelocity.h"
#include "MinimizeJerk.h"
#include "MinimizePathLength.h"
#include "MinimizePower.h"
#include "MinimizeTorque.h"
#include "TargetConfiguration.h"
#include "TargetPose.h"
#include "TrajectorySquares.h"

#include "IpoptSetup.h"
#include "KktSolver.h"
#include "Ma27Adapter.h"
#include "MeshFiles.h"
#include "Optimizer.h"
#include "TrajectoryViewer.h"

#include "ArmourBezierCurves.h"
#include "BezierCurves.h"
#include "FourierCurves.h"
#include "Plain.h"
#include "Polynomial.h"
#include "TimeScaled.h"
#include "Trajectories.h"
#include "TrajectoryGroup.h"

#endif
