// Robots and random states shared by the kinematics and dynamics tests.
#ifndef RAPTOR_TESTS_DYNAMICS_FIXTURES_H
#define RAPTOR_TESTS_DYNAMICS_FIXTURES_H

#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include "Model.h"

namespace RAPTOR {
namespace test {

inline std::shared_ptr<const Model> load(const std::string& path) {
    return std::make_shared<const Model>(Model::from_urdf(path));
}
inline std::shared_ptr<const Model> kinova() {
    return load(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf");
}
inline std::shared_ptr<const Model> tree_robot() {
    return load(std::string(RAPTOR_TEST_DATA_DIR) + "/tree_robot.urdf");
}

/// Writes a URDF to a file under the build's temporary folder and returns its path.
inline std::string write_urdf(const std::string& name, const std::string& xml) {
    const std::string path = std::string("/tmp/raptor_test_") + name + ".urdf";
    std::ofstream(path) << xml;
    return path;
}

/// A link with a random, physically valid inertia (rotated principal axes, offset centre).
inline void write_random_link(std::ostream& x, std::mt19937& rng, const std::string& name) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 1.0);
    // Principal moments (b+c, a+c, a+b) satisfy the triangle inequality for a, b, c > 0.
    const double a = pos(rng) * 0.05, b = pos(rng) * 0.05, c = pos(rng) * 0.05;
    x << "<link name=\"" << name << "\"><inertial><origin xyz=\"" << 0.2 * u(rng) << " "
      << 0.2 * u(rng) << " " << 0.2 * u(rng) << "\" rpy=\"" << 3 * u(rng) << " " << 1.5 * u(rng)
      << " " << 3 * u(rng) << "\"/><mass value=\"" << 0.5 + 2 * pos(rng) << "\"/><inertia ixx=\""
      << b + c << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << a + c << "\" iyz=\"0\" izz=\"" << a + b
      << "\"/></inertial></link>\n";
}

/// A random serial chain: random origins (xyz, rpy), unit axes in any direction, revolute,
/// continuous and prismatic joints, fixed joints in the middle (with massive links, so that
/// lumping is exercised), physically valid random inertias with rotated principal axes.
inline std::string random_chain_urdf(unsigned seed, int n_moving, bool with_dynamics = false) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 1.0);
    std::ostringstream x;
    x.precision(17);
    const auto link = [&](const std::string& name) { write_random_link(x, rng, name); };
    x << "<?xml version=\"1.0\"?>\n<robot name=\"random_chain_" << seed << "\">\n";
    link("link_0");
    int links = 1, moving = 0;
    while (moving < n_moving) {
        const double r = 0.5 * (u(rng) + 1.0);
        const bool fixed = r < 0.15 && moving > 0;
        const std::string type = fixed      ? "fixed"
                                 : r < 0.45 ? "revolute"
                                 : r < 0.7  ? "continuous"
                                            : "prismatic";
        const std::string child = "link_" + std::to_string(links);
        x << "<joint name=\"joint_" << links << "\" type=\"" << type << "\"><origin xyz=\""
          << 0.3 * u(rng) << " " << 0.3 * u(rng) << " " << 0.3 * u(rng) << "\" rpy=\"" << 3 * u(rng)
          << " " << 1.5 * u(rng) << " " << 3 * u(rng) << "\"/><parent link=\"link_" << links - 1
          << "\"/><child link=\"" << child << "\"/>";
        if (!fixed) {
            const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
            x << "<axis xyz=\"" << axis.x() << " " << axis.y() << " " << axis.z() << "\"/>"
              << "<limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"10\"/>";
            if (with_dynamics) {
                x << "<dynamics damping=\"" << pos(rng) << "\" friction=\"" << pos(rng) << "\"/>";
            }
            moving++;
        }
        x << "</joint>\n";
        link(child);
        links++;
    }
    // A fixed tool frame at the end.
    x << "<joint name=\"tool_joint\" type=\"fixed\"><origin xyz=\"0.1 0.02 0.05\" rpy=\"0.3 0.2 "
         "0.1\"/>"
      << "<parent link=\"link_" << links - 1
      << "\"/><child link=\"tool\"/></joint><link name=\"tool\"/>\n";
    x << "</robot>\n";
    return x.str();
}

/// A random tree with every kind of mimic joint (random origins, axes, inertias, multipliers,
/// offsets, damping and friction): j3 mimics its own ancestor j1 on the same chain (a revolute
/// following a revolute), the gripper pair f1 / f2 (f2 = k f1 + c on a sibling branch, both
/// prismatic), and r mimics f2 (a revolute following a prismatic mimic: a mimic of a mimic).
/// Loads as nv = 4 DOFs (j1, j2, j4, f1) on nb = 7 bodies.
inline std::string random_mimic_tree_urdf(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 1.0);
    std::ostringstream x;
    x.precision(17);
    const auto link = [&](const std::string& name) { write_random_link(x, rng, name); };
    const auto joint = [&](const std::string& name, const std::string& type,
                           const std::string& parent, const std::string& child,
                           const std::string& mimic) {
        const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
        x << "<joint name=\"" << name << "\" type=\"" << type << "\"><origin xyz=\"" << 0.3 * u(rng)
          << " " << 0.3 * u(rng) << " " << 0.3 * u(rng) << "\" rpy=\"" << 3 * u(rng) << " "
          << 1.5 * u(rng) << " " << 3 * u(rng) << "\"/><parent link=\"" << parent
          << "\"/><child link=\"" << child << "\"/><axis xyz=\"" << axis.x() << " " << axis.y()
          << " " << axis.z()
          << "\"/>"
          // Wide limits on the mimics, so that they never narrow their DOF's.
          << (mimic.empty()
                  ? "<limit lower=\"-30\" upper=\"30\" effort=\"100\" velocity=\"100\"/>"
                  : "<limit lower=\"-1e4\" upper=\"1e4\" effort=\"100\" velocity=\"1e4\"/>")
          << "<dynamics damping=\"" << pos(rng) << "\" friction=\"" << pos(rng) << "\"/>";
        if (!mimic.empty()) {
            x << "<mimic joint=\"" << mimic << "\" multiplier=\"" << 2.0 * u(rng) << "\" offset=\""
              << 0.3 * u(rng) << "\"/>";
        }
        x << "</joint>\n";
        link(child);
    };
    x << "<?xml version=\"1.0\"?>\n<robot name=\"random_mimic_tree_" << seed << "\">\n";
    link("base");
    joint("j1", "revolute", "base", "l1", "");
    joint("j2", "prismatic", "l1", "l2", "");
    joint("j3", "revolute", "l2", "l3", "j1");
    joint("j4", "continuous", "l3", "l4", "");
    joint("f1", "prismatic", "l4", "finger_1", "");
    joint("f2", "prismatic", "l4", "finger_2", "f1");
    joint("r", "revolute", "finger_2", "tip", "f2");
    x << "<joint name=\"tool_joint\" type=\"fixed\"><origin xyz=\"0.1 0.02 0.05\" "
      << "rpy=\"0.3 0.2 0.1\"/><parent link=\"tip\"/><child link=\"tool\"/></joint>\n"
      << "<link name=\"tool\"/>\n</robot>\n";
    return x.str();
}
inline std::shared_ptr<const Model> mimic_tree(unsigned seed) {
    return load(write_urdf("mimic_tree_" + std::to_string(seed), random_mimic_tree_urdf(seed)));
}

inline Eigen::VectorXd random_state(int n, std::mt19937& rng, double scale = 1.0) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; i++) {
        v(i) = u(rng);
    }
    return v;
}

}  // namespace test
}  // namespace RAPTOR

#endif
