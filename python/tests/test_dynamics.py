# The model, dynamics and kinematics bindings: the C++ values to rounding, derivatives against
# finite differences computed here, and bad inputs.
import json
import os

import numpy as np
import pytest

import raptor
from conftest import BUILD, GEN3, PANDA_MIMIC, central_difference, relative_error, run


def ramp(n, first, step):
    return first + step * np.arange(n)


@pytest.mark.parametrize("urdf", [GEN3, PANDA_MIMIC])
def test_every_value_agrees_with_the_cpp_library(urdf):
    ref = json.loads(run(os.path.join(BUILD, "python", "raptor_python_reference"), urdf))
    model = raptor.Model.from_urdf(urdf)
    n = model.nv
    q, v, a, lam = ramp(n, 0.1, 0.15), ramp(n, -0.3, 0.1), ramp(n, 0.5, -0.2), ramp(n, 1.0, -0.3)
    second = raptor.rnea_second_derivatives(model, q, v, a)
    def close(mine, theirs):
        np.testing.assert_allclose(mine, np.array(theirs).reshape(np.shape(mine)), rtol=1e-13,
                                   atol=1e-13)

    close(second["tau"], ref["tau"])
    close(second["dtau_dq"], ref["dtau_dq"])
    close(second["dtau_dv"], ref["dtau_dv"])
    close(second["dtau_da"], ref["dtau_da"])
    close(second["d2tau_dq2"][n - 1], ref["d2tau_dq2_last"])
    weighted = raptor.rnea_weighted_hessian(model, q, v, a, lam)
    close(weighted["H_qq"], ref["H_qq"])
    close(weighted["H_qv"], ref["H_qv"])
    fk = raptor.FrameKinematics(model, ref["frame"])
    fk.compute(q, True, True)
    close(fk.position, ref["position"])
    close(fk.rotation, ref["rotation"])
    close(fk.jacobian_position, ref["jacobian_position"])
    close(fk.hessian_position[2], ref["hessian_position_z"])
    poly = raptor.Polynomial(1.5, 6, n, raptor.Chebyshev, 4)
    z = ramp(poly.varLength, -0.5, 0.03)
    poly.compute(z, True, True)
    close(poly.q[3], ref["poly_q3"])
    close(poly.pq_dd_pz[3], ref["poly_pq_dd_pz3"])
    close(poly.at(z, 0.7)[1], ref["poly_at_q_d"])
    traj = raptor.Polynomial(1.5, 6, n, raptor.Chebyshev, 4)
    torque = raptor.TorqueLimits(raptor.InverseDynamics(model, traj), np.full(n, 30.0))
    torque.compute(z)
    close(torque.g, ref["torque_g"])
    H = torque.weighted_hessian(z, ramp(torque.m, 0.2, 0.01))
    close(H[0], ref["torque_weighted_hessian_row0"])
    zeros, ones = np.zeros(n), np.ones(n)
    families = {
        "Polynomial": raptor.Polynomial(1.5, 6, n, raptor.Chebyshev, 4),
        "BezierCurves": raptor.BezierCurves(1.5, 6, n, raptor.Uniform, 5),
        "BSplineCurves": raptor.BSplineCurves(1.5, 6, n, raptor.Chebyshev, 3, 7),
        "ArmourBezierCurves": raptor.ArmourBezierCurves(1.5, 6, n, raptor.Chebyshev, zeros, ones,
                                                        zeros),
        "FourierCurves": raptor.FourierCurves(1.5, 6, n, raptor.Uniform, 2),
        "FixedFrequencyFourierCurves": raptor.FixedFrequencyFourierCurves(1.5, 6, n,
                                                                          raptor.Uniform, 2, 2.0),
        "TimeScaled": raptor.TimeScaled(raptor.Polynomial(1.0, 6, n, raptor.Chebyshev, 3), 1.5),
    }
    for name, t in families.items():
        t.compute(ramp(t.varLength, 0.2, 0.01))
        close(t.q[2], ref[name + "_q2"])
        close(t.pq_d_pz[2], ref[name + "_pq_d_pz2"])
    dynamics = raptor.InverseDynamics(model, traj)
    effort = raptor.MinimizeTorque(dynamics)
    effort.compute(z, True, True)
    close(effort.f, ref["effort_f"])
    close(effort.grad_f, ref["effort_grad"])
    jerk = raptor.MinimizeJerk(traj)
    jerk.compute(z)
    close(jerk.f, ref["jerk_f"])
    tip = raptor.CollisionSphere(model.frame_names[-1], [0, 0, 0.05], 0.05, "tip")
    box = raptor.BoxObstacle([0.3, 0.1, 0.4], [0.1, 0.2, 0.3])
    collision = raptor.CollisionAvoidance(model, traj, [tip], [box])
    collision.compute(z)
    close(collision.g, ref["collision_g"])
    close(collision.pg_pz, ref["collision_pg_pz"])
    pose = raptor.KinematicsConstraints(model, traj, model.frame_names[-1], [5],
                                        target_position=[0.1, 0.2, 0.5])
    pose.compute(z)
    close(pose.g, ref["pose_g"])


def test_model_accessors_and_options(gen3, panda_mimic):
    assert gen3.nv == gen3.nq == gen3.nb == 7
    assert gen3.joint_names[0] == "joint_1"
    assert gen3.position_lower.shape == (7,)
    assert "end_effector_link" in gen3.frame_names
    assert gen3.frames[gen3.frame_id("end_effector_link")].body == 6
    assert abs(gen3.total_mass - 8.1885) < 1e-3
    assert gen3.with_armature(np.full(7, 0.1)).armature[3] == 0.1
    assert gen3.with_gravity([0, 0, -1.62]).gravity[2] == -1.62
    # The mimic Panda: 8 DOFs on 9 bodies; locking the finger gives the arm alone.
    assert (panda_mimic.nv, panda_mimic.nb) == (8, 9)
    locked = raptor.Model.from_urdf(PANDA_MIMIC, locked_joints={"panda_finger_joint1": 0.02})
    assert locked.nv == 7 and locked.locked_joints["panda_finger_joint2"] == 0.02
    assert "nb = 9" in panda_mimic.summary()


def test_first_derivatives_match_finite_differences(gen3, panda_mimic):
    rng = np.random.default_rng(1)
    for model in (gen3, panda_mimic):
        n = model.nv
        q, v, a = rng.uniform(-1, 1, (3, n))
        tau, dq, dv, da = raptor.rnea_derivatives(model, q, v, a)
        assert relative_error(dq, central_difference(lambda x: raptor.rnea(model, x, v, a), q)) < 1e-7
        assert relative_error(dv, central_difference(lambda x: raptor.rnea(model, q, x, a), v)) < 1e-7
        assert relative_error(da, central_difference(lambda x: raptor.rnea(model, q, v, x), a)) < 1e-7


def test_second_derivatives_match_finite_differences(gen3):
    rng = np.random.default_rng(2)
    q, v, a, lam = rng.uniform(-1, 1, (4, 7))
    w = raptor.rnea_weighted_hessian(gen3, q, v, a, lam)
    grad_q = lambda x: raptor.rnea_weighted_hessian(gen3, x, v, a, lam)["grad_q"]
    grad_v = lambda x: raptor.rnea_weighted_hessian(gen3, q, x, a, lam)["grad_v"]
    assert relative_error(w["H_qq"], central_difference(grad_q, q)) < 1e-6
    assert relative_error(w["H_vv"], central_difference(grad_v, v)) < 1e-6
    # The tensors contract to the weighted Hessian.
    t = raptor.rnea_second_derivatives(gen3, q, v, a)
    np.testing.assert_allclose(np.einsum("j,jkm->km", lam, t["d2tau_dq2"]), w["H_qq"], atol=1e-10)
    # The reusable class gives the same.
    solver = raptor.RneaSecondDerivatives(gen3)
    solver.compute_weighted(q, v, a, lam)
    np.testing.assert_array_equal(solver.weighted["H_qq"], w["H_qq"])


def test_frame_kinematics_derivatives(panda_mimic):
    rng = np.random.default_rng(3)
    q = rng.uniform(-1, 1, 8)
    fk = raptor.FrameKinematics(panda_mimic, "panda_rightfinger", offset_translation=[0, 0, 0.03])

    def position(x):
        fk.compute(x, False)
        return fk.position.copy()

    fk.compute(q, True, True)
    J, H = fk.jacobian_position.copy(), fk.hessian_position.copy()
    assert relative_error(J, central_difference(position, q)) < 1e-7

    def jacobian(x):
        fk.compute(x, True)
        return fk.jacobian_position.copy()

    assert relative_error(H, central_difference(jacobian, q)) < 1e-6  # [r, k, m]


@pytest.mark.parametrize("make", [
    lambda: raptor.Polynomial(1.0, 5, 3, raptor.Chebyshev, 4),
    lambda: raptor.BezierCurves(1.0, 5, 3, raptor.Uniform, 5),
    lambda: raptor.ArmourBezierCurves(1.0, 5, 3, raptor.Chebyshev, np.zeros(3), np.ones(3), np.zeros(3)),
    lambda: raptor.FourierCurves(1.0, 5, 3, raptor.Uniform, 2),
    lambda: raptor.FixedFrequencyFourierCurves(1.0, 5, 3, raptor.Uniform, 2, 3.0),
    lambda: raptor.TimeScaled(raptor.Polynomial(1.0, 5, 3, raptor.Chebyshev, 3), 2.0),
    lambda: raptor.TrajectoryGroup([raptor.Polynomial(1.0, 3, 3, raptor.Uniform, 2),
                                    raptor.Polynomial(1.0, 3, 3, raptor.Uniform, 2)]),
])
def test_every_trajectory_class_matches_finite_differences(make):
    traj = make()
    rng = np.random.default_rng(4)
    z = rng.uniform(0.2, 1.0, traj.varLength)
    if traj.duration_index >= 0:
        z[traj.duration_index] = 1.7
    traj.compute(z, True, True)
    assert traj.q.shape == (traj.N, traj.Nact)
    assert traj.pq_pz.shape == (traj.N, traj.Nact, traj.varLength)
    assert traj.pq_pz_pz.shape == (traj.N, traj.Nact, traj.varLength, traj.varLength)
    J = traj.pq_d_pz.copy()
    H = traj.pq_dd_pz_pz.copy()

    def velocities(x):
        traj.compute(x, False)
        return traj.q_d.copy()

    def acceleration_jacobian(x):
        traj.compute(x, True)
        return traj.pq_dd_pz.copy()

    assert relative_error(J, central_difference(velocities, z)) < 1e-7
    assert relative_error(H, central_difference(acceleration_jacobian, z)) < 1e-6
    # Single-time evaluation at an instance equals the grid.
    traj.compute(z, False)
    q, q_d, q_dd = traj.at(z, traj.tspan[2])
    np.testing.assert_allclose(q, traj.q[2], atol=1e-12)
    np.testing.assert_allclose(q_dd, traj.q_dd[2], atol=1e-10)


def test_a_constraint_block_from_python_matches_finite_differences(gen3):
    traj = raptor.Polynomial(1.0, 4, 7, raptor.Chebyshev, 3)
    dynamics = raptor.InverseDynamics(gen3, traj)
    block = raptor.TorqueLimits(dynamics, np.full(7, 40.0))
    z = np.random.default_rng(5).uniform(-0.5, 0.5, traj.varLength)
    block.compute(z)
    J = block.pg_pz.copy()

    def g(x):
        block.compute(x, False)
        return block.g.copy()

    assert relative_error(J, central_difference(g, z)) < 1e-7
    lam = np.random.default_rng(6).uniform(-1, 1, block.m)
    H = block.weighted_hessian(z, lam)

    def weighted_gradient(x):
        block.compute(x, True)
        return lam @ block.pg_pz

    assert relative_error(H, central_difference(weighted_gradient, z)) < 1e-6
    assert block.row_description(0).startswith("torque of joint_1")


def test_trajectory_squares_from_python():
    traj = raptor.Polynomial(1.0, 4, 2, raptor.Uniform, 2)
    # 3 (q_0(t_3) - 2 q_1(t_3) - 0.5)^2
    cost = raptor.TrajectorySquares("mine", traj, [([(0, 3, 0, 1.0), (0, 3, 1, -2.0)], 0.5, 3.0)])
    z = np.random.default_rng(7).uniform(-1, 1, traj.varLength)
    cost.compute(z)
    traj.compute(z, False)
    assert abs(cost.f - 3.0 * (traj.q[3, 0] - 2 * traj.q[3, 1] - 0.5) ** 2) < 1e-12
    with pytest.raises(raptor.RaptorError, match="each sample is"):
        raptor.TrajectorySquares("bad", traj, [([(0, 3, 0)], 0.0, 1.0)])


def test_bad_inputs_raise_clear_errors(gen3):
    with pytest.raises(raptor.RaptorError, match="q has size 6, expected 7"):
        raptor.rnea(gen3, np.zeros(6), np.zeros(7), np.zeros(7))
    with pytest.raises(ValueError, match="does not exist"):  # RaptorError is a ValueError
        raptor.Model.from_urdf("/no/such/robot.urdf")
    with pytest.raises(raptor.RaptorError, match="unknown frame 'gripper'"):
        raptor.FrameKinematics(gen3, "gripper")
    with pytest.raises(raptor.RaptorError, match="unknown joint 'finger'"):
        raptor.Model.from_urdf(GEN3, locked_joints={"finger": 0.0})
    # Not numbers, or not one-dimensional: a TypeError naming the argument and its shape.
    with pytest.raises(TypeError, match=r"q: expected a 1-D array of numbers, got \['a'"):
        raptor.rnea(gen3, ["a"] * 7, np.zeros(7), np.zeros(7))
    with pytest.raises(TypeError, match=r"v: expected a 1-D array, got shape \(7, 2\)"):
        raptor.rnea_derivatives(gen3, np.zeros(7), np.zeros((7, 2)), np.zeros(7))
    with pytest.raises(TypeError, match=r"lam: expected a 1-D array"):
        raptor.rnea_weighted_hessian(gen3, np.zeros(7), np.zeros(7), np.zeros(7), 1.0)
    with pytest.raises(TypeError, match=r"z: expected a 1-D array, got shape \(2, 14\)"):
        raptor.Polynomial(1.0, 4, 7, raptor.Chebyshev, 3).compute(np.zeros((2, 14)))
    fk = raptor.FrameKinematics(gen3, "end_effector_link")
    with pytest.raises(raptor.RaptorError, match="q has size 3, expected 7"):
        fk.compute([0.0, 1.0, 2.0])
    # Integers are numbers: converted.
    assert raptor.rnea(gen3, np.zeros(7, dtype=int), np.zeros(7), np.zeros(7)).shape == (7,)
    traj = raptor.Polynomial(1.0, 4, 7, raptor.Chebyshev, 3)
    with pytest.raises(raptor.RaptorError, match="no Hessians yet"):
        traj.pq_pz_pz


def test_every_other_block_computes_with_derivatives_that_match_finite_differences(gen3):
    traj = raptor.Polynomial(1.0, 4, 7, raptor.Chebyshev, 3)
    dynamics = raptor.InverseDynamics(gen3, traj)
    lower, upper = -np.ones(7), np.ones(7)
    z = np.random.default_rng(8).uniform(-0.4, 0.4, traj.varLength)
    costs = [
        raptor.MinimizePower(dynamics), raptor.MinimizePathLength(traj),
        raptor.MinimizeInitialVelocity(traj), raptor.MinimizeInitialAcceleration(traj),
        raptor.TargetConfiguration(traj, np.full(7, 0.2), [3]),
        raptor.TargetPose(gen3, traj, "end_effector_link", [3], p_des=[0.3, 0.1, 0.6],
                          R_des=np.eye(3)),
        raptor.ProximityToReference(np.linspace(-0.3, 0.3, traj.varLength),
                                    np.linspace(0.0, 2.0, traj.varLength)),
    ]
    for cost in costs:
        cost.compute(z, True, True)
        gradient, hessian = cost.grad_f.copy(), cost.hess_f.copy()

        def value(x, cost=cost):
            cost.compute(x, False)
            return np.array([cost.f])

        def grad(x, cost=cost):
            cost.compute(x, True)
            return cost.grad_f.copy()

        assert relative_error(gradient, central_difference(value, z)[0]) < 1e-6, cost.name
        assert relative_error(hessian, central_difference(grad, z)) < 1e-6, cost.name
    blocks = [
        raptor.JointLimits(traj, lower, upper), raptor.VelocityLimits(traj, lower, upper),
        raptor.AccelerationLimits(traj, lower, upper),
        raptor.TrajectoryTerminalConstraints(traj, np.zeros(7), np.zeros(7), np.zeros(7)),
        raptor.KinematicsConstraints(gen3, traj, "end_effector_link", [2],
                                     target_rotation=np.eye(3), rotation_tolerance=0.1),
    ]
    for block in blocks:
        block.compute(z)
        block.compute_bounds()
        assert block.g_lb.shape == (block.m,)
        J = block.pg_pz.copy()

        def g(x, block=block):
            block.compute(x, False)
            return block.g.copy()

        assert relative_error(J, central_difference(g, z)) < 1e-6, block.name


def numpy_cylinder_distance(p, center, rotation, radius, half_length):
    """Signed distance to a solid cylinder (axis: the rotation's z), written here from its
    definition: the 2D box distance of (rho, z) to [0, r] x [-h, h]."""
    x = rotation.T @ (np.asarray(p) - center)
    e = np.array([np.hypot(x[0], x[1]) - radius, abs(x[2]) - half_length])
    return np.linalg.norm(np.maximum(e, 0.0)) if e.max() > 0 else e.max()


def test_cylinder_obstacles_and_allowed_pairs(gen3):
    traj = raptor.Polynomial(1.0, 4, 7, raptor.Chebyshev, 3)
    z = ramp(traj.varLength, -0.4, 0.03)
    sphere = raptor.CollisionSphere("bracelet_link", [0, 0, -0.05], 0.05, "wrist")
    rotation = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], dtype=float)  # axis along world -y
    post = raptor.CylinderObstacle([0.3, -0.1, 0.6], 0.08, 0.5, rotation, name="post")
    collision = raptor.CollisionAvoidance(gen3, traj, [sphere], cylinders=[post])
    collision.compute(z)
    traj.compute(z)
    fk = raptor.FrameKinematics(gen3, "bracelet_link")
    for i in range(traj.N):
        fk.compute(traj.q[i])
        centre = fk.position + fk.rotation @ np.array([0, 0, -0.05])
        expected = numpy_cylinder_distance(centre, post.center, post.rotation, 0.08, 0.25) - 0.05
        assert abs(collision.g[i] - expected) < 1e-12
    def rows(x):
        collision.compute(x)
        return np.array(collision.g)
    collision.compute(z)
    jacobian = np.array(collision.pg_pz)
    assert relative_error(jacobian, central_difference(rows, z)) < 1e-6
    # A pair the allowed list names gets no rows.
    allowed = raptor.CollisionAvoidance(gen3, traj, [sphere], cylinders=[post],
                                        allowed_pairs=[("post", "bracelet_link")])
    assert allowed.m == 0
    with pytest.raises(raptor.RaptorError, match="cylinder 0 .post."):
        raptor.CollisionAvoidance(gen3, traj, [sphere],
                                  cylinders=[raptor.CylinderObstacle([0, 0, 0], -1, 0.5, name="post")])
