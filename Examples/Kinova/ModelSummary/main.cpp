// Loads the Kinova Gen3 description and prints what RAPTOR read from it: joints in tree order,
// limits (URDF figures and the user-guide figures the planners use), body masses, frames.
//
//   kinova_model_summary [path/to/gen3.urdf]
#include <iomanip>
#include <iostream>

#include "KinovaConstants.h"
#include "RAPTOR.h"

int main(int argc, char** argv) {
    const std::string path =
        argc > 1 ? argv[1] : std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
    try {
        const RAPTOR::Model model = RAPTOR::Model::from_urdf(path);
        std::cout << model.summary();

        std::cout
            << "\nUser-guide limits used by the Kinova planners (rad, rad/s, rad/s^2, N m):\n";
        std::cout << std::fixed << std::setprecision(4);
        for (int i = 0; i < model.nv(); i++) {
            std::cout << "  " << std::left << std::setw(10) << model.joint_names()[i]
                      << " position [" << std::setw(8) << RAPTOR::Kinova::JOINT_LIMITS_LOWER[i]
                      << ", " << std::setw(8) << RAPTOR::Kinova::JOINT_LIMITS_UPPER[i]
                      << "]  velocity " << RAPTOR::Kinova::VELOCITY_LIMITS[i] << "  acceleration "
                      << RAPTOR::Kinova::ACCELERATION_LIMITS[i] << "  torque "
                      << RAPTOR::Kinova::TORQUE_LIMITS[i] << "\n";
        }

        const RAPTOR::Frame& ee = model.frame("end_effector_link");
        std::cout << "\nend_effector_link sits on the body of joint '"
                  << model.body_joint_names()[ee.body] << "' at (" << ee.placement.p.transpose()
                  << ")\n";
    } catch (const RAPTOR::RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
