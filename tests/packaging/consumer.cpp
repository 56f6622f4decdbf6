#include <RAPTOR/RAPTOR.h>

#include <iostream>

int main() {
    const RAPTOR::Model model =
        RAPTOR::Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf");
    RAPTOR::Polynomial traj(1.0, 10, model.nv(), RAPTOR::Chebyshev, 3);
    traj.compute(Eigen::VectorXd::Ones(traj.varLength));
    std::cout << "consumer: " << model.name() << " has " << model.nv()
              << " joints, q(T) = " << traj.q(traj.N - 1).transpose() << "; RAPTOR "
              << RAPTOR::version() << ", robots in " << RAPTOR::robots_directory() << "\n";
    return model.nv() == 7 && std::string(RAPTOR::version()) == RAPTOR_EXPECTED_VERSION ? 0 : 1;
}
