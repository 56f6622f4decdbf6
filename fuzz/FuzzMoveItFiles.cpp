// libFuzzer harness for the MoveIt file readers: every input is read as a planning scene
// (parse_planning_scene), as a motion plan request (parse_motion_plan_request, then resolved
// against the benchmark's Panda) and as an SRDF (parse_srdf, its links checked against the same
// Panda). Any exception other than RaptorError, a crash, a hang or a sanitizer report is a
// finding.
#include <cstdint>
#include <string>

#include "MotionPlanRequest.h"
#include "PlanningScene.h"
#include "Srdf.h"

namespace {

const RAPTOR::Model& panda() {
    static const RAPTOR::Model model = [] {
        RAPTOR::ModelOptions options;
        options.accept_inconsistent_inertia = true;
        options.print_warnings = false;
        return RAPTOR::Model::from_urdf(RAPTOR_FUZZ_PANDA_URDF, options);
    }();
    return model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const RAPTOR::PlanningScene scene = RAPTOR::parse_planning_scene(text, "fuzz.yaml");
        scene.obstacles.validate("fuzz.yaml");
    } catch (const RAPTOR::RaptorError&) {
    }
    try {
        const RAPTOR::MotionPlanRequest request =
            RAPTOR::parse_motion_plan_request(text, "fuzz.yaml");
        RAPTOR::resolve_request(request, panda(), {}, false);
    } catch (const RAPTOR::RaptorError&) {
    }
    try {
        RAPTOR::parse_srdf(text, "fuzz.srdf").check_links(panda());
    } catch (const RAPTOR::RaptorError&) {
    }
    return 0;
}
