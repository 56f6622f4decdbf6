#include <RAPTOR/RAPTOR.h>

#include <iostream>

int main() {
    const RAPTOR::Model model =
        RAPTOR::Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf");
    std::cout << "consumer: " << model.name() << " has " << model.nv() << " joints\n";
    return model.nv() == 7 ? 0 : 1;
}
