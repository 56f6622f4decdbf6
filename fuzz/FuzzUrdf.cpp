// libFuzzer harness for Model::from_urdf: the input bytes are written to a temporary file and
// loaded. A loaded model is then used (RNEA with derivatives, the pose of every frame), so that
// what the validation lets through is exercised too. Any exception other than RaptorError, a
// crash, a hang or a sanitizer report is a finding.
#include <cstdint>
#include <string>

#include "FrameKinematics.h"
#include "FuzzInput.h"
#include "Model.h"
#include "RneaDerivatives.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& input = write_fuzz_input(data, size, ".urdf");
    try {
        const auto model = std::make_shared<const RAPTOR::Model>(RAPTOR::Model::from_urdf(input));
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
    } catch (const RAPTOR::RaptorError&) {
        // bad input, reported as it must be
    }
    return 0;
}
