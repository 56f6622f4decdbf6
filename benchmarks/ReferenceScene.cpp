// The reference scene (ReferenceScene.h), solved with RAPTOR's KKT solver (or the one named).
//
//   raptor_reference_scene [repeats] [raptor|mumps]
// Prints iterations, total solve time, time in RAPTOR's callbacks, Ipopt's own time and the
// objective, for each repeat.
#include <iostream>

#include "ReferenceScene.h"

using namespace RAPTOR;

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::atoi(argv[1]) : 3;
    const std::string solver = argc > 2 ? argv[2] : "raptor";
    const auto model = std::make_shared<const Model>(
        Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf"));
    for (int r = 0; r < repeats; r++) {
        Ipopt::SmartPtr<bench::ReferenceScene> problem = new bench::ReferenceScene();
        problem->set_parameters(model);
        Ipopt::SmartPtr<Ipopt::IpoptApplication> app = bench::reference_scene_ipopt(solver);
        const auto status = app->OptimizeTNLP(problem);
        double callbacks = 0.0;
        for (const auto& entry : problem->timing) {
            callbacks += entry.seconds;
        }
        std::cout << "reference scene (" << solver << "): status " << static_cast<int>(status)
                  << ", " << problem->iterations << " iterations, total "
                  << 1e3 * problem->solve_time << " ms, callbacks " << 1e3 * callbacks
                  << " ms, Ipopt " << 1e3 * (problem->solve_time - callbacks) << " ms, objective "
                  << problem->obj_value << ", max violation " << problem->max_violation << "\n";
    }
    return 0;
}
