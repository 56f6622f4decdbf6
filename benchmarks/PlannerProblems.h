// The URDF planner's example tasks as problems (the library's Planning component).
#ifndef RAPTOR_BENCHMARKS_PLANNER_PROBLEMS_H
#define RAPTOR_BENCHMARKS_PLANNER_PROBLEMS_H

#include <string>

#include "Planner.h"

namespace RAPTOR {
namespace bench {

/// "panda_task" (Examples/URDF/tasks/franka_panda.yaml) or "kinova_task" (kinova_gen3.yaml).
inline Ipopt::SmartPtr<Optimizer> planner_problem(const std::string& which) {
    if (which != "panda_task" && which != "kinova_task") {
        throw RaptorError("planner_problem: unknown task '" + which + "'");
    }
    planner::PlannerTask task =
        planner::load_task(std::string(RAPTOR_EXAMPLES_DIR) + "/URDF/tasks/" +
                           (which == "panda_task" ? "franka_panda.yaml" : "kinova_gen3.yaml"));
    Ipopt::SmartPtr<planner::Planner> problem = new planner::Planner();
    problem->set_parameters(task);
    return Ipopt::SmartPtr<Optimizer>(GetRawPtr(problem));
}

}  // namespace bench
}  // namespace RAPTOR

#endif
