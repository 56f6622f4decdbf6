"""Plan the Kinova Gen3 around a box from Python and plot its torques (python/README.md)."""
import sys
import numpy as np
import raptor

model = raptor.Model.from_urdf(raptor.kinova.urdf)
q0, goal = np.array([0, 0.8, 0, 1.5, 0, 0.8, 0]), np.array([0.9, 0.8, 0, 1.5, 0, 0.8, 0])
box = raptor.BoxObstacle(center=[0.42, -0.2, 0.15], half_sizes=[0.12, 0.03, 0.2], name="wall")
traj = raptor.Polynomial(1.0, 16, 7, raptor.Chebyshev, 7)
dynamics = raptor.InverseDynamics(model, traj)
problem = raptor.Problem()
problem.set_trajectory(traj)
problem.add_constraint(raptor.TorqueLimits(dynamics, raptor.kinova.torque_limits))
problem.add_constraint(raptor.VelocityLimits(traj, -model.velocity_limits, model.velocity_limits))
problem.add_constraint(raptor.CollisionAvoidance(model, traj, raptor.kinova.collision_spheres(), [box], safety_margin=0.03))
problem.add_constraint(raptor.TrajectoryInitialConstraints(traj, q0, np.zeros(7), np.zeros(7)))
problem.add_constraint(raptor.TrajectoryTerminalConstraints(traj, goal, np.zeros(7), np.zeros(7)))
problem.add_cost(raptor.MinimizeJerk(traj), 1e-4)
problem.initial_guess = np.zeros(traj.varLength)
result = problem.solve()
print(f"{result.status}: {result.iterations} iterations, objective {result.objective:.6g}, worst violation {result.max_violation:.2g}")
check = result.fine_grid  # every solve is verified on 1000 samples and repaired where it fails
print(f"fine grid ({check.samples} samples): {'clean' if check.ok else 'VIOLATED'}, {result.repair_rounds} repair rounds, {result.grid_size} instances")
traj.compute(result.solution, False)
dynamics.compute(result.solution, False)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.plot(traj.tspan, dynamics.tau, marker="o")
    plt.xlabel("t (s)"), plt.ylabel("torque (N m)"), plt.legend(model.joint_names)
    plt.savefig(sys.argv[1] if len(sys.argv) > 1 else "kinova_torques.png")
except ImportError:
    print("matplotlib is not installed: no plot (apt-get install python3-matplotlib)")
sys.exit(0 if result.success and check.ok else 1)
