// Model::from_urdf, part 4: the tree walk: moving bodies, inertias lumped over fixed joints,
// frames kept by name, collision shapes (detail/ModelBuilder.h).
#include "detail/ModelBuilder.h"

#include <algorithm>

namespace RAPTOR {

using namespace detail;

void ModelBuilder::add_link(const urdf::ModelInterface& urdf, const urdf::Link& link, int body,
                            const Transform& X_body_link) {
    model_.frames_.push_back(Frame{link.name, body, X_body_link});
    add_collisions(link, static_cast<int>(model_.frames_.size()) - 1);
    if (link.inertial && link.inertial->mass > 0.0) {
        const urdf::Inertial& in = *link.inertial;
        RigidBodyInertia local;
        local.mass = in.mass;
        local.inertia_com << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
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
            model_.fixed_joint_names_.push_back(joint->name);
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
        axes_.push_back(Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z).normalized());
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

void ModelBuilder::add_collisions(const urdf::Link& link, int frame) {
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
                fail(where + "geometry needs finite sizes > 0, got (" + to_string(shape.size(0)) +
                     ", " + to_string(shape.size(1)) + ", " + to_string(shape.size(2)) + ")");
            }
        }
        model_.collision_shapes_.push_back(shape);
    }
}

}  // namespace RAPTOR
