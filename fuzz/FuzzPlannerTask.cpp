// libFuzzer harness for the URDF planner's task-file parser (planner::load_task): the input
// bytes are written to a temporary YAML file and read; a task that loads also builds its
// problem (Planner::set_parameters), which checks what the parser let through. Robot paths may
// use the ROBOTS/ prefix (the project's Robots folder). Any exception other than RaptorError,
// a crash, a hang or a sanitizer report is a finding.
#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "Planner.h"
#include "PlannerTask.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& input = write_fuzz_input(data, size, ".yaml");
    try {
        RAPTOR::planner::PlannerTask task = RAPTOR::planner::load_task(input);
        if (task.instances <= 64 && task.spheres.size() <= 512) {
            RAPTOR::planner::Planner planner;
            planner.set_parameters(task);
        }
    } catch (const RAPTOR::RaptorError&) {
        // bad input, reported as it must be
    }
    return 0;
}
