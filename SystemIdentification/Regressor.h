#ifndef RAPTOR_REGRESSOR_H
#define RAPTOR_REGRESSOR_H

#include <memory>
#include <string>
#include <vector>

#include "Model.h"

namespace RAPTOR {

/// Parameters per body: mass m, first moment h = m c (3), rotational inertia about the body's
/// origin in the body frame (Ixx, Ixy, Ixz, Iyy, Iyz, Izz).
constexpr int kBodyParameters = 10;
/// Parameters per degree of freedom: Coulomb friction f_c, viscous friction f_v, armature I_a,
/// torque offset tau_0 (the joint-space terms tau += f_c sign(v) + f_v v + I_a a + tau_0).
constexpr int kJointParameters = 4;

/// The parameter vector of a model: pi = [pi_body(0) .. pi_body(nb-1), pi_joint(0) ..
/// pi_joint(nv-1)], dim 10 nb + 4 nv, from the model's inertias, friction, damping and armature
/// (offsets zero unless given, dim nv).
VecX model_parameters(const Model& model, const VecX& offsets = VecX());
/// (m, h, Ixx, Ixy, Ixz, Iyy, Iyz, Izz) of one body (dim 10).
VecX body_parameters(const RigidBodyInertia& inertia);
/// The inverse of body_parameters: mass, centre of mass h/m and inertia about it. RaptorError
/// when the mass is not positive.
RigidBodyInertia inertia_from_parameters(const VecX& body_parameters);
/// "link_3.m", "link_3.hx", ..., "joint_2.coulomb", ... in the order of model_parameters.
std::vector<std::string> parameter_names(const Model& model);

/// The regressor of inverse dynamics: tau = Y(q, v, a) pi, linear in the parameters above
/// (Atkeson, An and Hollerbach 1986; Khalil and Dombre, Modeling, Identification and Control of
/// Robots, 2002, ch. 12), computed recursively: one forward pass for the body velocities and
/// accelerations, then each body's 6 x 10 force block F_i = A_i(v_i, a_i) pi_i is carried to the
/// root through its ancestors' joints. With mimic joints the body rows map to the DOFs by G^T,
/// as in Rnea. The directional derivatives use forward-mode dual numbers through the same pass
/// (exact, not finite differences). Allocates in its constructor only, except the dual passes.
class Regressor {
  public:
    explicit Regressor(std::shared_ptr<const Model> model);
    virtual ~Regressor();

    /// Y (nv x num_parameters) at q, v, a (dim nv each).
    void compute(const VecX& q, const VecX& v, const VecX& a);
    /// dY = d/de Y(q + e dq, v + e dv, a + e da) at e = 0 (nv x num_parameters); the Coulomb
    /// column sign(v) is taken as locally constant.
    void compute_directional_derivative(const VecX& q, const VecX& v, const VecX& a, const VecX& dq,
                                        const VecX& dv, const VecX& da);
    /// The momentum form (no accelerations): Y_momentum with M(q) v = Y_momentum pi (inertial
    /// and armature columns; dim nv x num_parameters), and Y_momentum_rate with
    /// Y_momentum_rate pi = C(q, v)^T v - g(q) = dp/dt - tau_rigid, computed as the directional
    /// derivative of Y_momentum along q in direction v minus Y(q, v, 0) without joint terms.
    /// With p = Y_momentum pi: tau_rigid = dp/dt - Y_momentum_rate pi.
    void compute_momentum(const VecX& q, const VecX& v);

    int num_parameters() const { return num_parameters_; }

    std::shared_ptr<const Model> model;
    MatX Y;                // nv x num_parameters
    MatX dY;               // nv x num_parameters
    MatX Y_momentum;       // nv x num_parameters
    MatX Y_momentum_rate;  // nv x num_parameters

  private:
    int num_parameters_ = 0;
    MatX Y_body_;      // nb x num_parameters, before the map to DOFs
    struct Workspace;  // the forward pass's per-body buffers
    std::unique_ptr<Workspace> work_;
};

}  // namespace RAPTOR

#endif
