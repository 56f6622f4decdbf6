// libFuzzer harness for the URDF planner's task-file parser (planner::load_task): the input
// bytes are written to a temporary YAML file and read; a task that loads also builds its
// problem (Planner::set_parameters), which checks what the parser let through. Robot paths may
// use the ROBOTS/ prefix (the project's Robots folder). Any exception other than RaptorError,
// a crash, a hang or a sanitizer report is a finding.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "Planner.h"
#include "PlannerTask.h"

namespace {

const std::string& input_path() {
    static const std::string path =
        "/tmp/raptor_fuzz_task_" + std::to_string(static_cast<long>(getpid())) + ".yaml";
    return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    {
        std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    try {
        RAPTOR::planner::PlannerTask task = RAPTOR::planner::load_task(input_path());
        if (task.instances <= 64 && task.spheres.size() <= 512) {
            RAPTOR::planner::Planner planner;
            planner.set_parameters(task);
        }
    } catch (const RAPTOR::RaptorError&) {
        // bad input, reported as it must be
    }
    return 0;
}
