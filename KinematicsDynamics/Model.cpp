#include "Model.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace RAPTOR {

const char* to_string(JointType type) {
    switch (type) {
        case JointType::Revolute:
            return "revolute";
        case JointType::Continuous:
            return "continuous";
        case JointType::Prismatic:
            return "prismatic";
    }
    return "unknown";
}

namespace {

const double kInf = std::numeric_limits<double>::infinity();

/// Collects urdfdom's console_bridge errors, which it reports only on the console, so that they
/// end up in the exception message instead.
class CapturingOutputHandler : public console_bridge::OutputHandler {
  public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
            errors.push_back(text);
        }
    }
    std::vector<std::string> errors;
};

std::string join(const std::vector<std::string>& parts) {
    std::string out;
    for (const auto& part : parts) {
        out += (out.empty() ? "" : "; ") + part;
    }
    return out;
}

Transform to_transform(const urdf::Pose& pose) {
    const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
    return Transform(q.normalized().toRotationMatrix(),
                     Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z));
}

bool finite_pose(const urdf::Pose& pose) {
    return std::isfinite(pose.position.x) && std::isfinite(pose.position.y) &&
           std::isfinite(pose.position.z) && std::isfinite(pose.rotation.x) &&
           std::isfinite(pose.rotation.y) && std::isfinite(pose.rotation.z) &&
           std::isfinite(pose.rotation.w);
}

/// Owns a urdfdom model and frees it. urdfdom's links hold their children by shared_ptr, so a
/// link that is the child of two joints (a kinematic loop, refused below) closes a cycle that
/// would never be freed (found by LeakSanitizer on tests/data/kinematic_loop.urdf): the links'
/// child and parent-joint pointers are cleared first.
class UrdfModel {
  public:
    UrdfModel() = default;
    UrdfModel(const UrdfModel&) = delete;
    UrdfModel& operator=(const UrdfModel&) = delete;
    ~UrdfModel() {
        if (model) {
            for (auto& [name, link] : model->links_) {
                if (link) {
                    link->child_links.clear();
                    link->child_joints.clear();
                    link->parent_joint.reset();
                }
            }
        }
    }
    urdf::ModelInterface* operator->() const { return model.get(); }
    urdf::ModelInterface& operator*() const { return *model; }

    urdf::ModelInterfaceSharedPtr model;
};

}  // namespace

/// Walks the urdfdom tree, validates it and fills a Model.
class ModelBuilder {
  public:
    ModelBuilder(const std::string& path, const ModelOptions& options)
        : path_(path), options_(options) {}

    Model build() {
        UrdfModel urdf;
        parse(urdf);
        model_.name_ = urdf->getName();
        model_.source_ = path_;
        check_single_tree(*urdf);
        for (const auto& [name, link] : urdf->links_) {
            check_inertial(*link);
        }
        check_mimics(*urdf);
        resolve_locks(*urdf);
        for (const auto& [name, joint] : urdf->joints_) {
            check_joint(*joint);
        }
        add_link(*urdf, *urdf->getRoot(), -1, Transform());
        finish();
        return std::move(model_);
    }

  private:
    [[noreturn]] void fail(const std::string& reason) const {
        throw RaptorError(path_ + ": " + reason);
    }

    void warn(const std::string& message) {
        model_.warnings_.push_back(message);
        if (options_.print_warnings) {
            std::cerr << "RAPTOR warning: " << path_ << ": " << message << "\n";
        }
    }

    /// Every movable joint's <mimic> names a movable joint, with finite numbers, and following
    /// the masters never comes back (a mimic of a mimic is fine, a loop is not).
    void check_mimics(const urdf::ModelInterface& urdf) const {
        for (const auto& [name, joint] : urdf.joints_) {
            if (!joint->mimic || joint->type == urdf::Joint::FIXED) {
                continue;
            }
            const std::string where =
                "joint '" + name + "': <mimic joint=\"" + joint->mimic->joint_name + "\">: ";
            const auto master = urdf.joints_.find(joint->mimic->joint_name);
            if (master == urdf.joints_.end()) {
                fail(where + "no joint of that name in the file");
            }
            if (master->second->type == urdf::Joint::FIXED) {
                fail(where + "that joint is fixed; a mimic needs a movable joint to follow");
            }
            if (!std::isfinite(joint->mimic->multiplier) || !std::isfinite(joint->mimic->offset)) {
                fail(where + "multiplier and offset must be finite, got " +
                     to_string(joint->mimic->multiplier) + " and " +
                     to_string(joint->mimic->offset));
            }
            std::string path = name;
            const urdf::Joint* at = joint.get();
            for (size_t steps = 0; at->mimic; steps++) {
                at = urdf.joints_.at(at->mimic->joint_name).get();
                path += " -> " + at->name;
                if (at->name == name || steps > urdf.joints_.size()) {
                    fail("mimic loop: " + path +
                         " (a mimic chain must end at a joint without "
                         "<mimic>)");
                }
                if (at->type == urdf::Joint::FIXED || !at->mimic ||
                    urdf.joints_.count(at->mimic->joint_name) == 0) {
                    break;  // reported for that joint itself
                }
            }
        }
    }

    /// The values of the locked joints: the options' (checked), then the mimics of locked
    /// joints, through chains (a mimic of a mimic), until nothing changes.
    void resolve_locks(const urdf::ModelInterface& urdf) {
        for (const auto& [name, value] : options_.locked_joints) {
            const auto it = urdf.joints_.find(name);
            if (it == urdf.joints_.end()) {
                fail("locked_joints: unknown joint '" + name + "'");
            }
            if (it->second->type == urdf::Joint::FIXED) {
                fail("locked_joints: joint '" + name + "' is fixed already");
            }
            check_lock_value(*it->second, value, "locked_joints");
            locked_[name] = value;
        }
        for (bool changed = true; changed;) {
            changed = false;
            for (const auto& [name, joint] : urdf.joints_) {
                if (!joint->mimic || joint->type == urdf::Joint::FIXED) {
                    continue;
                }
                const auto master = locked_.find(joint->mimic->joint_name);
                if (master == locked_.end() || locked_.count(name) > 0) {
                    continue;
                }
                const double value =
                    joint->mimic->multiplier * master->second + joint->mimic->offset;
                check_lock_value(*joint, value,
                                 "locked_joints: '" + name + "' mimics '" + master->first +
                                     "' (q = " + to_string(joint->mimic->multiplier) + " * " +
                                     to_string(master->second) + " + " +
                                     to_string(joint->mimic->offset) + ")");
                locked_[name] = value;
                changed = true;
            }
        }
        for (const auto& [name, value] : locked_) {
            const urdf::Joint& joint = *urdf.joints_.at(name);
            if (joint.mimic && locked_.count(joint.mimic->joint_name) == 0) {
                fail("locked_joints: '" + name + "' mimics '" + joint.mimic->joint_name +
                     "', which is not locked: lock '" + joint.mimic->joint_name +
                     "' instead (its mimics follow)");
            }
        }
        model_.locked_joints_ = locked_;
    }

    void check_lock_value(const urdf::Joint& joint, double value, const std::string& where) const {
        if (!std::isfinite(value)) {
            fail(where + ": joint '" + joint.name + "' locked at a non-finite value");
        }
        if (joint.type != urdf::Joint::CONTINUOUS && joint.limits &&
            (value < joint.limits->lower || value > joint.limits->upper)) {
            fail(where + ": joint '" + joint.name + "' locked at " + to_string(value) +
                 ", outside its limits [" + to_string(joint.limits->lower) + ", " +
                 to_string(joint.limits->upper) + "]");
        }
    }

    /// The pose a locked joint welds its child at: the joint's motion by `value` after its
    /// origin.
    static Transform locked_motion(const urdf::Joint& joint, double value) {
        const Eigen::Vector3d axis =
            Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z).normalized();
        if (joint.type == urdf::Joint::PRISMATIC) {
            return Transform(Eigen::Matrix3d::Identity(), axis * value);
        }
        return Transform(Eigen::AngleAxisd(value, axis).toRotationMatrix(),
                         Eigen::Vector3d::Zero());
    }

    /// The link's <collision> elements, on frame `frame`.
    void add_collisions(const urdf::Link& link, int frame) {
        std::vector<urdf::CollisionSharedPtr> elements = link.collision_array;
        if (elements.empty() && link.collision) {
            elements.push_back(link.collision);
        }
        for (const auto& element : elements) {
            if (!element || !element->geometry) {
                continue;
            }
            const std::string where = "link '" + link.name + "': collision ";
            if (!finite_pose(element->origin)) {
                fail(where + "origin holds a non-finite value");
            }
            CollisionShape shape;
            shape.frame = frame;
            shape.origin = to_transform(element->origin);
            const urdf::Geometry& g = *element->geometry;
            switch (g.type) {
                case urdf::Geometry::SPHERE:
                    shape.type = CollisionShape::Type::Sphere;
                    shape.size.x() = static_cast<const urdf::Sphere&>(g).radius;
                    break;
                case urdf::Geometry::BOX: {
                    const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
                    shape.type = CollisionShape::Type::Box;
                    shape.size = Eigen::Vector3d(d.x, d.y, d.z);
                    break;
                }
                case urdf::Geometry::CYLINDER: {
                    const auto& c = static_cast<const urdf::Cylinder&>(g);
                    shape.type = CollisionShape::Type::Cylinder;
                    shape.size = Eigen::Vector3d(c.radius, c.length, 0.0);
                    break;
                }
                case urdf::Geometry::MESH: {
                    const auto& m = static_cast<const urdf::Mesh&>(g);
                    shape.type = CollisionShape::Type::Mesh;
                    shape.size = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
                    shape.mesh_uri = m.filename;
                    break;
                }
                default:
                    fail(where + "has an unknown geometry type");
            }
            const int dims = shape.type == CollisionShape::Type::Sphere     ? 1
                             : shape.type == CollisionShape::Type::Cylinder ? 2
                                                                            : 3;
            for (int k = 0; k < dims; k++) {
                if (!std::isfinite(shape.size(k)) ||
                    (shape.type != CollisionShape::Type::Mesh && !(shape.size(k) > 0.0))) {
                    fail(where + "geometry needs finite sizes > 0, got (" +
                         to_string(shape.size(0)) + ", " + to_string(shape.size(1)) + ", " +
                         to_string(shape.size(2)) + ")");
                }
            }
            model_.collision_shapes_.push_back(shape);
        }
    }

    void parse(UrdfModel& urdf) {
        std::error_code ec;
        if (!std::filesystem::exists(path_, ec)) {
            fail("file does not exist");
        }
        if (!std::filesystem::is_regular_file(path_, ec)) {
            fail("is not a regular file");
        }
        std::ifstream in(path_);
        if (!in) {
            fail("cannot be opened for reading");
        }
        std::stringstream buffer;
        buffer << in.rdbuf();

        check_utf8(buffer.str());
        check_joint_graph(buffer.str());

        // console_bridge's handler is process-wide: serialize parses.
        static std::mutex parse_mutex;
        std::lock_guard<std::mutex> lock(parse_mutex);
        CapturingOutputHandler handler;
        console_bridge::useOutputHandler(&handler);
        try {
            urdf.model = urdf::parseURDF(buffer.str());
        } catch (const std::exception& e) {
            handler.errors.push_back(e.what());
        }
        console_bridge::restorePreviousOutputHandler();

        // urdfdom returns a model for some bad values (mass="abc" becomes 0) and only logs the
        // error: any logged error fails the load.
        if (!handler.errors.empty()) {
            fail("invalid URDF: " + join(handler.errors));
        }
        if (!urdf.model) {
            fail("invalid URDF (urdfdom returned no model)");
        }
        if (urdf->links_.empty()) {
            fail("no links");
        }
    }

    /// URDF is UTF-8 text. TinyXML (ours below and urdfdom's) trusts the length that a UTF-8 lead
    /// byte announces and reads past the end of the text when the sequence is cut short (found
    /// by fuzz_urdf under ASan: a heap-buffer-overflow in TiXmlBase::ReadName), so malformed
    /// bytes, and NUL, which XML does not allow, are refused before any parser sees them.
    void check_utf8(const std::string& text) const {
        const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
        const size_t n = text.size();
        for (size_t i = 0; i < n;) {
            const unsigned char c = bytes[i];
            size_t length = 0;
            if (c == 0) {
                fail("a NUL byte at byte " + std::to_string(i) + " (a URDF is UTF-8 text)");
            } else if (c < 0x80) {
                length = 1;
            } else if (c >= 0xC2 && c <= 0xDF) {
                length = 2;
            } else if (c >= 0xE0 && c <= 0xEF) {
                length = 3;
            } else if (c >= 0xF0 && c <= 0xF4) {
                length = 4;
            }
            bool valid = length > 0 && i + length <= n;
            for (size_t k = 1; valid && k < length; k++) {
                valid = (bytes[i + k] & 0xC0) == 0x80;
            }
            if (!valid) {
                fail("not valid UTF-8 at byte " + std::to_string(i) + " (a URDF is UTF-8 text)");
            }
            i += length;
        }
    }

    /// Before urdfdom sees the file: the joints must form a tree of links. urdfdom builds the
    /// links' shared_ptr parent/child graph before it checks for a root, so a loop of joints
    /// (found by fuzzing: a joint whose child is an ancestor) leaks inside urdfdom when it then
    /// fails. XML errors are left to urdfdom, which reports them.
    void check_joint_graph(const std::string& text) const {
        TiXmlDocument document;
        document.Parse(text.c_str());
        const TiXmlElement* robot =
            document.Error() ? nullptr : document.FirstChildElement("robot");
        if (robot == nullptr) {
            return;
        }
        std::map<std::string, std::pair<std::string, std::string>>
            parent_of;  // child -> (joint, parent)
        for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
             joint = joint->NextSiblingElement("joint")) {
            const char* name = joint->Attribute("name");
            const TiXmlElement* parent = joint->FirstChildElement("parent");
            const TiXmlElement* child = joint->FirstChildElement("child");
            const char* parent_link = parent != nullptr ? parent->Attribute("link") : nullptr;
            const char* child_link = child != nullptr ? child->Attribute("link") : nullptr;
            if (name == nullptr || parent_link == nullptr || child_link == nullptr) {
                continue;  // urdfdom reports it
            }
            const auto [it, inserted] =
                parent_of.emplace(child_link, std::make_pair(std::string(name), parent_link));
            if (!inserted) {
                fail(std::string("kinematic loop: link '") + child_link +
                     "' is the child of two joints ('" + it->second.first + "' and '" + name +
                     "'); RAPTOR needs a tree");
            }
        }
        for (const auto& [link, joint_and_parent] : parent_of) {
            std::string at = link;
            for (size_t steps = 0; parent_of.count(at) > 0; steps++) {
                if (steps > parent_of.size()) {
                    fail("kinematic loop: the joints from link '" + link +
                         "' up to the root lead back to it (joint '" + joint_and_parent.first +
                         "'); RAPTOR needs a tree");
                }
                at = parent_of.at(at).second;
            }
        }
    }

    /// urdfdom lets a link be the child of two joints (the last one wins), which hides a
    /// kinematic loop; it also tolerates joints naming links that are never reached.
    void check_single_tree(const urdf::ModelInterface& urdf) const {
        std::map<std::string, std::string> parent_joint_of;
        for (const auto& [name, joint] : urdf.joints_) {
            const auto [it, inserted] = parent_joint_of.emplace(joint->child_link_name, name);
            if (!inserted) {
                fail("kinematic loop: link '" + joint->child_link_name +
                     "' is the child of two joints ('" + it->second + "' and '" + name +
                     "'); RAPTOR needs a tree");
            }
        }
        std::vector<std::string> roots;
        for (const auto& [name, link] : urdf.links_) {
            if (parent_joint_of.count(name) == 0) {
                roots.push_back(name);
            }
        }
        if (roots.size() != 1) {
            fail(roots.empty() ? "kinematic loop: no root link"
                               : "several root links ('" + roots[0] + "' and '" + roots[1] +
                                     "'); RAPTOR needs a single tree");
        }
    }

    void check_inertial(const urdf::Link& link) {
        if (!link.inertial) {
            return;
        }
        const urdf::Inertial& in = *link.inertial;
        const std::string where = "link '" + link.name + "': ";
        const double values[] = {in.mass, in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz};
        for (double v : values) {
            if (!std::isfinite(v)) {
                fail(where + "inertial holds a non-finite value");
            }
        }
        if (!finite_pose(in.origin)) {
            fail(where + "inertial origin holds a non-finite value");
        }
        Eigen::Matrix3d I;
        I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
        const double scale = std::max(1e-12, I.cwiseAbs().maxCoeff());
        if (in.mass < 0.0) {
            fail(where + "negative mass " + RAPTOR::to_string(in.mass));
        }
        if (in.mass == 0.0 && I.cwiseAbs().maxCoeff() > 0.0) {
            fail(where + "zero mass but non-zero inertia");
        }
        const Eigen::Vector3d moments =
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
        const double tol = 1e-9 * scale;
        // With accept_inconsistent_inertia, violations up to inertia_tolerance of the largest
        // moment are warnings; larger ones are refused as in the strict mode.
        const double lenient = options_.accept_inconsistent_inertia
                                   ? options_.inertia_tolerance * moments.cwiseAbs().maxCoeff()
                                   : 0.0;
        const auto report = [&](double violation, const std::string& what) {
            if (violation <= tol) {
                return;
            }
            if (violation <= lenient + tol) {
                warn(where + what + " by " + RAPTOR::to_string(violation) +
                     ", accepted (ModelOptions::accept_inconsistent_inertia)");
                return;
            }
            fail(where + what +
                 (options_.accept_inconsistent_inertia
                      ? " by " + RAPTOR::to_string(violation) +
                            ", more than inertia_tolerance allows"
                      : std::string(" (ModelOptions::accept_inconsistent_inertia accepts small "
                                    "violations with a warning)")));
        };
        report(-moments.minCoeff(),
               "inertia is not positive semi-definite (smallest principal "
               "moment " +
                   RAPTOR::to_string(moments.minCoeff()) + ")");
        for (int k = 0; k < 3; k++) {
            report(moments(k) - moments((k + 1) % 3) - moments((k + 2) % 3),
                   "inertia breaks the triangle inequality (principal moments " +
                       RAPTOR::to_string(moments(0)) + ", " + RAPTOR::to_string(moments(1)) + ", " +
                       RAPTOR::to_string(moments(2)) + ")");
        }
    }

    void check_joint(const urdf::Joint& joint) {
        const std::string where = "joint '" + joint.name + "': ";
        switch (joint.type) {
            case urdf::Joint::REVOLUTE:
            case urdf::Joint::CONTINUOUS:
            case urdf::Joint::PRISMATIC:
            case urdf::Joint::FIXED:
                break;
            case urdf::Joint::FLOATING:
                fail(where +
                     "unsupported joint type 'floating' (RAPTOR models fixed-base arms: "
                     "revolute, continuous, prismatic and fixed joints)");
            case urdf::Joint::PLANAR:
                fail(where +
                     "unsupported joint type 'planar' (RAPTOR supports revolute, "
                     "continuous, prismatic and fixed joints)");
            default:
                fail(where + "unknown joint type");
        }
        if (joint.mimic && joint.type == urdf::Joint::FIXED) {
            warn(where + "<mimic> on a fixed joint means nothing; ignored");
        }
        if (!finite_pose(joint.parent_to_joint_origin_transform)) {
            fail(where + "origin holds a non-finite value");
        }
        if (joint.type == urdf::Joint::FIXED) {
            return;
        }
        const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
        if (!axis.allFinite() || axis.norm() < 1e-12) {
            fail(where + "axis must be a finite non-zero vector");
        }
        if (joint.limits) {
            const urdf::JointLimits& lim = *joint.limits;
            if (joint.type != urdf::Joint::CONTINUOUS) {
                if (std::isnan(lim.lower) || std::isnan(lim.upper)) {
                    fail(where + "position limit is NaN");
                }
                if (lim.lower > lim.upper) {
                    fail(where + "lower limit " + RAPTOR::to_string(lim.lower) +
                         " is above upper limit " + RAPTOR::to_string(lim.upper));
                }
            }
            if (std::isnan(lim.velocity) || lim.velocity < 0.0) {
                fail(where + "velocity limit must be >= 0, got " + RAPTOR::to_string(lim.velocity));
            }
            if (std::isnan(lim.effort) || lim.effort < 0.0) {
                fail(where + "effort limit must be >= 0, got " + RAPTOR::to_string(lim.effort));
            }
        }
        if (joint.dynamics) {
            const urdf::JointDynamics& dyn = *joint.dynamics;
            if (!std::isfinite(dyn.damping) || dyn.damping < 0.0) {
                fail(where + "damping must be finite and >= 0, got " +
                     RAPTOR::to_string(dyn.damping));
            }
            if (!std::isfinite(dyn.friction) || dyn.friction < 0.0) {
                fail(where + "friction must be finite and >= 0, got " +
                     RAPTOR::to_string(dyn.friction));
            }
        }
    }

    /// Adds a link's frame and inertia to body `body` (-1: base), where X_body_link is the pose
    /// of the link frame in that body's joint frame, then recurses into the link's children.
    void add_link(const urdf::ModelInterface& urdf, const urdf::Link& link, int body,
                  const Transform& X_body_link) {
        model_.frames_.push_back(Frame{link.name, body, X_body_link});
        add_collisions(link, static_cast<int>(model_.frames_.size()) - 1);
        if (link.inertial && link.inertial->mass > 0.0) {
            const urdf::Inertial& in = *link.inertial;
            RigidBodyInertia local;
            local.mass = in.mass;
            local.inertia_com << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz,
                in.izz;
            // The inertia tensor is given in the inertial frame, placed by <origin> in the link.
            const RigidBodyInertia in_link = local.transformed(to_transform(in.origin));
            RigidBodyInertia& target = body < 0 ? model_.base_inertia_ : inertias_[body];
            target = target + in_link.transformed(X_body_link);
        }

        // Siblings in name order, so the tree order does not depend on urdfdom's containers.
        std::vector<urdf::JointSharedPtr> children = link.child_joints;
        std::sort(children.begin(), children.end(),
                  [](const auto& a, const auto& b) { return a->name < b->name; });
        for (const auto& joint : children) {
            const urdf::LinkConstSharedPtr child = urdf.getLink(joint->child_link_name);
            const Transform X_body_joint =
                X_body_link * to_transform(joint->parent_to_joint_origin_transform);
            if (joint->type == urdf::Joint::FIXED) {
                add_link(urdf, *child, body, X_body_joint);
                continue;
            }
            const auto locked = locked_.find(joint->name);
            if (locked != locked_.end()) {
                add_link(urdf, *child, body, X_body_joint * locked_motion(*joint, locked->second));
                continue;
            }
            const int index = static_cast<int>(body_joint_names_.size());
            body_joint_names_.push_back(joint->name);
            mimic_of_.push_back(joint->mimic ? joint->mimic->joint_name : std::string());
            mimic_multiplier_.push_back(joint->mimic ? joint->mimic->multiplier : 1.0);
            mimic_offset_.push_back(joint->mimic ? joint->mimic->offset : 0.0);
            body_names_.push_back(child->name);
            parents_.push_back(body);
            placements_.push_back(X_body_joint);
            axes_.push_back(
                Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized());
            inertias_.push_back(RigidBodyInertia());
            JointType type = JointType::Revolute;
            double lower = -kInf, upper = kInf, velocity = kInf, effort = kInf;
            if (joint->type == urdf::Joint::CONTINUOUS) {
                type = JointType::Continuous;
            } else if (joint->type == urdf::Joint::PRISMATIC) {
                type = JointType::Prismatic;
            }
            if (joint->limits) {
                if (type != JointType::Continuous) {
                    lower = joint->limits->lower;
                    upper = joint->limits->upper;
                }
                // URDF writes 0 for "not given" in several generators; keep 0 as given.
                velocity = joint->limits->velocity;
                effort = joint->limits->effort;
            }
            types_.push_back(type);
            body_lower_.push_back(lower);
            body_upper_.push_back(upper);
            body_velocity_.push_back(velocity);
            body_effort_.push_back(effort);
            body_damping_.push_back(joint->dynamics ? joint->dynamics->damping : 0.0);
            body_friction_.push_back(joint->dynamics ? joint->dynamics->friction : 0.0);
            add_link(urdf, *child, index, Transform());
        }
    }

    static VecX to_vec(const std::vector<double>& v) {
        return Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()));
    }

    /// Body b's DOF, multiplier and offset, following its chain of masters (a mimic of a
    /// mimic composes: k2 (k1 q + c1) + c2). Masters are movable and unlocked here: a locked
    /// master locked its mimics (resolve_locks), loops were refused (check_mimics).
    void resolve_body(int b, const std::map<std::string, int>& body_of, std::vector<int>& dof,
                      std::vector<double>& k, std::vector<double>& c) const {
        if (dof[b] >= 0 || mimic_of_[b].empty()) {
            return;
        }
        const int master = body_of.at(mimic_of_[b]);
        resolve_body(master, body_of, dof, k, c);
        dof[b] = dof[master];
        k[b] = mimic_multiplier_[b] * k[master];
        c[b] = mimic_multiplier_[b] * c[master] + mimic_offset_[b];
    }

    /// Narrows DOF d's limits so that its mimic body b (q_b = k q + c) stays inside its own,
    /// and folds b's damping and friction into d (exact: the mimic's forces k^2 d v and
    /// |k| f sign(v) seen by the DOF).
    void fold_mimic_into_dof(int b, int d, double k, double c) {
        const std::string& name = body_joint_names_[b];
        const std::string& master = joint_names_[d];
        const double old_lower = lower_[d], old_upper = upper_[d], old_velocity = velocity_[d];
        if (types_[b] != JointType::Continuous) {
            if (k == 0.0) {
                if (c < body_lower_[b] || c > body_upper_[b]) {
                    fail("joint '" + name + "' mimics '" + master + "' with multiplier 0: its " +
                         "offset " + to_string(c) + " is outside its limits [" +
                         to_string(body_lower_[b]) + ", " + to_string(body_upper_[b]) + "]");
                }
            } else {
                double lo = (body_lower_[b] - c) / k, hi = (body_upper_[b] - c) / k;
                if (k < 0.0) {
                    std::swap(lo, hi);
                }
                lower_[d] = std::max(lower_[d], lo);
                upper_[d] = std::min(upper_[d], hi);
                if (lower_[d] > upper_[d]) {
                    fail("joint '" + name + "' mimics '" + master + "' (q = " + to_string(k) +
                         " * q_" + master + " + " + to_string(c) + "): no value of '" + master +
                         "' in [" + to_string(old_lower) + ", " + to_string(old_upper) +
                         "] keeps it inside its limits [" + to_string(body_lower_[b]) + ", " +
                         to_string(body_upper_[b]) + "]");
                }
            }
        }
        if (k != 0.0) {
            velocity_[d] = std::min(velocity_[d], body_velocity_[b] / std::abs(k));
        }
        damping_[d] += k * k * body_damping_[b];
        friction_[d] += std::abs(k) * body_friction_[b];
        const auto changed = [](double a, double b) {
            return std::abs(a - b) > 1e-12 * std::max(1.0, std::abs(a));
        };
        if (changed(old_lower, lower_[d]) || changed(old_upper, upper_[d]) ||
            changed(old_velocity, velocity_[d])) {
            warn("joint '" + master + "': position limits [" + to_string(old_lower) + ", " +
                 to_string(old_upper) + "] and velocity limit " + to_string(old_velocity) +
                 " narrowed to [" + to_string(lower_[d]) + ", " + to_string(upper_[d]) + "] and " +
                 to_string(velocity_[d]) + " so that its mimic '" + name +
                 "' stays within its own limits");
        }
    }

    void finish() {
        const int nb = static_cast<int>(body_joint_names_.size());
        std::map<std::string, int> body_of;
        for (int b = 0; b < nb; b++) {
            body_of[body_joint_names_[b]] = b;
        }
        std::vector<int> dof(nb, -1);
        std::vector<double> k(nb, 1.0), c(nb, 0.0);
        for (int b = 0; b < nb; b++) {
            if (mimic_of_[b].empty()) {
                dof[b] = static_cast<int>(joint_names_.size());
                joint_names_.push_back(body_joint_names_[b]);
                model_.dof_bodies_.push_back(b);
                lower_.push_back(body_lower_[b]);
                upper_.push_back(body_upper_[b]);
                velocity_.push_back(body_velocity_[b]);
                effort_.push_back(body_effort_[b]);
                damping_.push_back(body_damping_[b]);
                friction_.push_back(body_friction_[b]);
            }
        }
        for (int b = 0; b < nb; b++) {
            resolve_body(b, body_of, dof, k, c);
        }
        for (int b = 0; b < nb; b++) {
            if (!mimic_of_[b].empty()) {
                fold_mimic_into_dof(b, dof[b], k[b], c[b]);
            }
        }
        model_.nv_ = static_cast<int>(joint_names_.size());
        model_.joint_names_ = joint_names_;
        model_.body_joint_names_ = body_joint_names_;
        model_.body_names_ = body_names_;
        model_.parents_ = parents_;
        model_.joint_placements_ = placements_;
        model_.joint_axes_ = axes_;
        model_.joint_types_ = types_;
        model_.inertias_ = inertias_;
        model_.body_dofs_ = dof;
        model_.body_multipliers_ = to_vec(k);
        model_.body_offsets_ = to_vec(c);
        model_.position_lower_ = to_vec(lower_);
        model_.position_upper_ = to_vec(upper_);
        model_.velocity_limits_ = to_vec(velocity_);
        model_.effort_limits_ = to_vec(effort_);
        model_.damping_ = to_vec(damping_);
        model_.friction_ = to_vec(friction_);
        model_.armature_ = VecX::Zero(model_.nv_);
    }

    std::string path_;
    ModelOptions options_;
    std::map<std::string, double> locked_;
    Model model_;
    // Per body (movable joint, mimics included), in tree order:
    std::vector<std::string> body_joint_names_, body_names_;
    std::vector<std::string> mimic_of_;  // the master joint's name, empty for a DOF
    std::vector<double> mimic_multiplier_, mimic_offset_;
    std::vector<double> body_lower_, body_upper_, body_velocity_, body_effort_, body_damping_,
        body_friction_;
    std::vector<int> parents_;
    std::vector<Transform> placements_;
    std::vector<Eigen::Vector3d> axes_;
    std::vector<JointType> types_;
    std::vector<RigidBodyInertia> inertias_;
    // Per DOF:
    std::vector<std::string> joint_names_;
    std::vector<double> lower_, upper_, velocity_, effort_, damping_, friction_;
};

Model Model::from_urdf(const std::string& path) {
    return ModelBuilder(path, ModelOptions()).build();
}

Model Model::from_urdf(const std::string& path, const ModelOptions& options) {
    if (!(options.inertia_tolerance >= 0.0) || !std::isfinite(options.inertia_tolerance)) {
        throw RaptorError(path + ": ModelOptions::inertia_tolerance = " +
                          RAPTOR::to_string(options.inertia_tolerance) +
                          ", expected a finite value >= 0");
    }
    return ModelBuilder(path, options).build();
}

int Model::frame_id(const std::string& frame_name) const {
    for (size_t i = 0; i < frames_.size(); i++) {
        if (frames_[i].name == frame_name) {
            return static_cast<int>(i);
        }
    }
    throw RaptorError("Model '" + name_ + "' (" + source_ + "): unknown frame '" + frame_name +
                      "'");
}

int Model::joint_id(const std::string& joint_name) const {
    for (int i = 0; i < nv_; i++) {
        if (joint_names_[i] == joint_name) {
            return i;
        }
    }
    for (int b = 0; b < nb(); b++) {
        if (body_joint_names_[b] == joint_name) {
            throw RaptorError("Model '" + name_ + "' (" + source_ + "): joint '" + joint_name +
                              "' is a mimic of '" + joint_names_[body_dofs_[b]] +
                              "', not a degree of freedom");
        }
    }
    throw RaptorError("Model '" + name_ + "' (" + source_ + "): unknown joint '" + joint_name +
                      "'");
}

int Model::body_id(const std::string& joint_name) const {
    for (int b = 0; b < nb(); b++) {
        if (body_joint_names_[b] == joint_name) {
            return b;
        }
    }
    throw RaptorError("Model '" + name_ + "' (" + source_ + "): no movable joint '" + joint_name +
                      "'");
}

std::vector<int> Model::coupled_dofs(int dof) const {
    if (dof < 0 || dof >= nv_) {
        throw RaptorError(name_ + ": coupled_dofs: dof " + std::to_string(dof) + " is not in [0, " +
                          std::to_string(nv_) + ")");
    }
    const auto on_branch = [&](int a, int b) {  // a is b or one of its ancestors
        for (int k = b; k >= 0; k = parents_[k]) {
            if (k == a) {
                return true;
            }
        }
        return false;
    };
    std::vector<bool> coupled(nv_, false);
    for (int b = 0; b < nb(); b++) {
        if (body_dofs_[b] != dof) {
            continue;
        }
        for (int other = 0; other < nb(); other++) {
            if (on_branch(b, other) || on_branch(other, b)) {
                coupled[body_dofs_[other]] = true;
            }
        }
    }
    std::vector<int> out;
    for (int i = 0; i < nv_; i++) {
        if (coupled[i]) {
            out.push_back(i);
        }
    }
    return out;
}

std::vector<Eigen::Vector3d> Model::segment_ends(int body) const {
    if (body < -1 || body >= nb()) {
        throw RaptorError(name_ + ": segment_ends: body " + std::to_string(body) +
                          " is not -1 (the base) or a body index below " + std::to_string(nb()));
    }
    std::vector<Eigen::Vector3d> ends;
    for (int child = 0; child < nb(); child++) {
        if (parents_[child] == body) {
            ends.push_back(joint_placements_[child].p);
        }
    }
    for (const Frame& frame : frames_) {
        if (frame.body == body) {
            ends.push_back(frame.placement.p);
        }
    }
    return ends;
}

double Model::total_mass() const {
    double mass = base_inertia_.mass;
    for (const auto& inertia : inertias_) {
        mass += inertia.mass;
    }
    return mass;
}

Model Model::with_armature(const VecX& armature) const {
    check_size("Model::with_armature", "armature", armature.size(), nv_);
    check_finite("Model::with_armature", "armature", armature);
    if (armature.size() > 0 && armature.minCoeff() < 0.0) {
        throw RaptorError("Model::with_armature: armature must be >= 0");
    }
    Model copy = *this;
    copy.armature_ = armature;
    return copy;
}

Model Model::with_gravity(const Eigen::Vector3d& gravity) const {
    check_finite("Model::with_gravity", "gravity", gravity);
    Model copy = *this;
    copy.gravity_ = gravity;
    return copy;
}

std::string Model::summary() const {
    std::ostringstream out;
    out << "Model '" << name_ << "' from " << source_ << "\n";
    out << "  nq = " << nq() << ", nv = " << nv();
    if (has_mimic_joints()) {
        out << ", nb = " << nb() << " moving bodies (mimic joints follow a DOF)";
    }
    out << ", total mass = " << total_mass() << " kg, gravity = (" << gravity_.transpose() << ")\n";
    size_t width = 6;
    for (const auto& name : body_joint_names_) {
        width = std::max(width, name.size() + 2);
    }
    out << "  " << std::left << std::setw(4) << "#" << std::setw(width) << "joint" << std::setw(11)
        << "type" << std::setw(8) << "parent" << std::setw(10) << "lower" << std::setw(10)
        << "upper" << std::setw(10) << "velocity" << std::setw(9) << "effort" << std::setw(9)
        << "mass"
        << "body\n";
    out << std::fixed << std::setprecision(4);
    for (int b = 0; b < nb(); b++) {
        const int d = body_dofs_[b];
        out << "  " << std::setw(4) << b << std::setw(width) << body_joint_names_[b]
            << std::setw(11) << RAPTOR::to_string(joint_types_[b]) << std::setw(8) << parents_[b];
        if (dof_bodies_[d] == b) {
            out << std::setw(10) << position_lower_(d) << std::setw(10) << position_upper_(d)
                << std::setw(10) << velocity_limits_(d) << std::setw(9) << effort_limits_(d);
        } else {
            std::ostringstream rule;
            rule << std::defaultfloat << "= " << body_multipliers_(b) << " q" << d << " + "
                 << body_offsets_(b);
            out << std::setw(39) << rule.str();
        }
        out << std::setw(9) << inertias_[b].mass << body_names_[b] << "\n";
    }
    out << "  frames:";
    for (const auto& frame : frames_) {
        out << " " << frame.name << "(" << frame.body << ")";
    }
    out << "\n";
    return out.str();
}

}  // namespace RAPTOR
