#ifndef RAPTOR_RNEA_H
#define RAPTOR_RNEA_H

#include <memory>
#include <vector>

#include "Model.h"

namespace RAPTOR {

/// Recursive Newton-Euler inverse dynamics (Featherstone, Rigid Body Dynamics Algorithms,
/// 2008, table 5.1), in body coordinates:
///   tau = M(q) a + C(q, v) v + g(q) + d .* v + Ia .* a + f .* sign(v)
/// with the model's gravity, viscous damping d, armature Ia and Coulomb friction f
/// (sign(0) = 0). Works on any tree of revolute, continuous and prismatic joints; with mimic
/// joints the recursion runs on the nb bodies at q_body = G q + c (Model) and
/// tau = G^T tau_body, the generalized force of each DOF by virtual work.
/// Allocates in its constructor only.
class Rnea {
  public:
    explicit Rnea(std::shared_ptr<const Model> model);
    virtual ~Rnea() = default;

    /// Fills tau; q, v, a have dim nv (RaptorError otherwise).
    void compute(const VecX& q, const VecX& v, const VecX& a);

    /// From now on computes with these body parameters instead of the model's inertias, in this
    /// class and the derivative classes built on it: dim 10 nb, per body (m, h_x, h_y, h_z, Ixx,
    /// Ixy, Ixz, Iyy, Iyz, Izz) with h = m c and the rotational inertia about the body's origin,
    /// the layout of SystemIdentification's Regressor. Any values are accepted: the recursions
    /// are linear in them, so tau(pi) = Y pi + joint terms, and a weighted sum of regressor
    /// columns can be differentiated through the recursions (ExcitationCost does). The model's
    /// damping, friction and armature still apply.
    void set_body_parameters(const VecX& parameters);

    std::shared_ptr<const Model> model;
    /// Joint torques (forces for prismatic joints), dim nv.
    VecX tau;

  protected:
    void check_inputs(const char* who, const VecX& q, const VecX& v, const VecX& a) const;
    /// The body-level inputs: q, v, a themselves without mimic joints, else G q + c, G v, G a
    /// in q_b_, v_b_, a_b_.
    struct BodyInputs {
        const VecX& q;
        const VecX& v;
        const VecX& a;
    };
    BodyInputs to_bodies(const VecX& q, const VecX& v, const VecX& a);
    /// With mimic joints the passes write body-level results under the public names: this
    /// swaps the public results with their body-sized buffers (O(1)) before a pass and back
    /// after it, then the buffers are mapped by G. Without mimic joints it is never called, so
    /// the passes fill the results directly.
    void swap_body_buffers() { tau.swap(tau_b_); }
    /// The recursion itself on body-level inputs, into tau (body level), without the
    /// joint-space terms (damping, armature, friction).
    void rigid_body_pass(const VecX& q, const VecX& v, const VecX& a);
    /// Adds damping, armature and friction to tau (DOF level, dim nv).
    void add_joint_terms(const VecX& v, const VecX& a);

    int n_ = 0;           // moving bodies (nb)
    int nv_ = 0;          // degrees of freedom
    bool mimic_ = false;  // nb != nv: inputs and outputs go through G
    VecX q_b_, v_b_, a_b_, tau_b_;
    std::vector<Vec6> S_;                  // motion subspaces, body frames
    std::vector<SpatialInertia> inertia_;  // body inertias, body frames
    Vec6 a_base_;                          // -gravity, the base's fictitious acceleration
    // Results of the last pass, per body (body frames):
    std::vector<Transform> X_;   // body i in its parent
    std::vector<Vec6> v_, a_;    // velocity and acceleration
    std::vector<Vec6> Uv_, Ua_;  // the parent's velocity and acceleration seen in body i
    std::vector<Vec6> F_;        // force transmitted by joint i (body i and its subtree)
    std::vector<Vec6> Iv_;       // momentum I_i v_i
};

/// tau = RNEA(q, v, a) in one call (allocates; use Rnea in loops).
VecX rnea(std::shared_ptr<const Model> model, const VecX& q, const VecX& v, const VecX& a);

}  // namespace RAPTOR

#endif
