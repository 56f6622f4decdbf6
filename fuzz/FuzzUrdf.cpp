// libFuzzer harness for Model::from_urdf: the input bytes are written to a temporary file and
// loaded (strictly, then leniently with the first movable joint locked). A loaded model is then
// used (RNEA with derivatives, the pose of every frame, the spheres covering its <collision>
// geometry), so that what the validation lets through is exercised too. Any exception other than
// RaptorError, a crash, a hang or a sanitizer report is a finding.
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "CollisionGeometry.h"
#include "FrameKinematics.h"
#include "FuzzInput.h"
#include "Model.h"
#include "RneaDerivatives.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& input = write_fuzz_input(data, size, ".urdf");
    try {
        RAPTOR::ModelOptions strict;
        strict.print_warnings = false;
        const auto model =
            std::make_shared<const RAPTOR::Model>(RAPTOR::Model::from_urdf(input, strict));
        const int n = model->nv();
        if (n > 0 && n <= 64) {
            const RAPTOR::VecX q = RAPTOR::VecX::Constant(n, 0.3);
            const RAPTOR::VecX v = RAPTOR::VecX::Constant(n, -0.2);
            const RAPTOR::VecX a = RAPTOR::VecX::Constant(n, 0.1);
            RAPTOR::RneaDerivatives dynamics(model);
            dynamics.compute(q, v, a);
            for (const RAPTOR::Frame& frame : model->frames()) {
                RAPTOR::FrameKinematics kinematics(model, frame.name);
                kinematics.compute(q, true);
            }
        }
        RAPTOR::SphereCoverSettings quiet;
        quiet.print_warnings = false;  // kept in the result; printing would flood the log
        RAPTOR::collision_spheres_from_urdf(*model, quiet);
    } catch (const RAPTOR::RaptorError&) {
        // bad input, reported as it must be
    }
    try {
        RAPTOR::ModelOptions options;
        options.accept_inconsistent_inertia = true;
        options.print_warnings = false;
        const RAPTOR::Model strict_or_not = RAPTOR::Model::from_urdf(input, options);
        if (strict_or_not.nv() > 0) {
            options.locked_joints[strict_or_not.joint_names()[0]] =
                std::isfinite(strict_or_not.position_lower()(0)) ? strict_or_not.position_lower()(0)
                                                                 : 0.0;
            RAPTOR::Model::from_urdf(input, options);
        }
    } catch (const RAPTOR::RaptorError&) {
    }
    return 0;
}
