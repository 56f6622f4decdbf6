#ifndef RAPTOR_TRAJECTORIES_H
#define RAPTOR_TRAJECTORIES_H

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "EvaluationCache.h"
#include "Utils.h"

namespace RAPTOR {

/// How the N time instances are spread over [0, T].
/// Uniform:   t_i = i T / (N - 1)  (N = 1 gives t_0 = 0).
/// Chebyshev: t_0 = 0, t_{N-1} = T, interior t_i = T/2 (1 + cos(pi (2(N-i)-3) / (2(N-2)))),
///            the N-2 Chebyshev nodes of [0, T] in increasing order (needs N >= 2).
enum TimeDiscretization { Uniform, Chebyshev };

/// Largest number of basis functions per joint (polynomial or Bezier degree + 1): basis values
/// live on the stack, so evaluation never allocates.
constexpr int kMaxBasisSize = 32;
using BasisVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBasisSize, 1>;

/// Throws unless 0 <= degree < kMaxBasisSize; `who` names the class in the message.
void check_degree(const std::string& who, int degree);

/// The indices first, first + 1, ..., first + count - 1.
std::vector<int> z_range(int first, int count);

/// The time grid of a discretization; throws RaptorError for T <= 0 or a bad N.
Eigen::VectorXd make_time_grid(double T, int N, TimeDiscretization discretization);

/// Base class of every trajectory: maps the decision vector z (varLength values) to joint
/// positions, velocities and accelerations of Nact joints at the N instances tspan(0..N-1).
///
/// Results, filled by compute() and read directly (KISS, as the coding manual asks):
///   q(i), q_d(i), q_dd(i)             VecX, dim Nact: joint values at time tspan(i)
///   pq_pz(i), pq_d_pz(i), pq_dd_pz(i) MatX, Nact x varLength: their Jacobians w.r.t. z
///   pq_pz_pz(j, i), ...               MatX, varLength x varLength: Hessian of joint j at
///                                     instance i (arrays of Nact x N; allocated on the first
///                                     call that asks for Hessians, zero for classes whose
///                                     hessian_is_zero())
class Trajectories {
  public:
    using VecX = Eigen::VectorXd;
    using MatX = Eigen::MatrixXd;

    /// Any increasing time grid; T is its last time.
    Trajectories(int varLength, const VecX& tspan, int Nact);
    /// A grid of N instances over [0, T].
    Trajectories(int varLength, double T, int N, int Nact, TimeDiscretization discretization);
    virtual ~Trajectories() = default;

    /// Fills the results at every instance of tspan. A second call with the same z does no
    /// work unless it asks for more (derivatives, then Hessians) than the last one computed.
    /// compute_hessian implies compute_derivatives. Throws RaptorError when z has the wrong
    /// size or holds NaN or infinity.
    void compute(const VecX& z, bool compute_derivatives = true, bool compute_hessian = false);

    /// Evaluates at one time t (for a tracking controller), without touching the results above.
    /// Agrees with compute() at the grid times. q, q_d, q_dd are resized to Nact.
    void compute(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd) const;

    /// The class name, used in error messages.
    virtual std::string name() const = 0;
    /// True when q, q_d, q_dd are affine in z: every Hessian is identically zero.
    virtual bool hessian_is_zero() const = 0;
    /// True when q alone is affine in z (its Hessians pq_pz_pz are zero) even if q_d, q_dd are
    /// not: TimeScaled around a linear path. Blocks that read only q (kinematics, collision
    /// avoidance, position limits) skip the trajectory's Hessians then.
    virtual bool position_hessian_is_zero() const { return hessian_is_zero(); }
    /// The entries of z that joint j's q, q_d, q_dd can depend on, at any time, in increasing
    /// order: the structural nonzeros of row j of every Jacobian. Derived from the class's
    /// layout, never from values; constraints build their sparsity patterns from it.
    virtual std::vector<int> joint_dependencies(int j) const;
    /// The entries of z that joint j's q, q_d, q_dd can depend on at instance i (0 .. N-1), in
    /// increasing order: a subset of joint_dependencies(j), all of it by default. A class with
    /// local support narrows it (BSplineCurves: degree + 1 control points per joint at any
    /// time). Derived from the layout and the grid, never from values; blocks evaluated at one
    /// instance declare their rows' patterns from it, and chain_rule and hessian_chain_rule
    /// skip the rest. Read after set_grid, so a regridded copy answers for its own instants.
    virtual std::vector<int> instance_dependencies(int i, int j) const;
    /// The entry of z that is the duration T when T is a decision variable (TimeScaled), -1
    /// when T is fixed. Blocks whose values depend on T other than through q, q_d, q_dd (a time
    /// step fixed at construction) check it.
    virtual int duration_index() const { return -1; }

    /// The same trajectory (class, joints, parameters and span [0, T]; the same z means the same
    /// motion) sampled at other instants: tspan increasing, within [0, T] (a TimeScaled
    /// trajectory: real times within [0, T] of its last compute). What Optimizer::solve uses to
    /// verify a solution between the instances and to refine the grid (Regrid). nullptr when the
    /// class cannot: the default, for a user class that does not override it; every library
    /// class does, and so may a user class (its counterpart's results are recomputed on the new
    /// instants; nothing of this object's results or caches is shared).
    virtual std::shared_ptr<Trajectories> on_grid(const VecX& tspan) const;

    /// Chain rule through instance i with the block structure of the Jacobians:
    ///   out = dy_dq pq_pz(i) + dy_dv pq_d_pz(i) + dy_da pq_dd_pz(i)   (rows x varLength),
    /// where column m of each dy_* (rows x Nact) meets only joint_dependencies(m): rows x nnz
    /// work instead of the dense rows x Nact x varLength. dy_dv and dy_da may be null (zero).
    /// out must have the right size; compute() with derivatives must have run.
    void chain_rule(int i, const MatX& dy_dq, const MatX* dy_dv, const MatX* dy_da,
                    MatX& out) const;
    /// One row of chain_rule in q alone, added into row `row` of out (varLength columns):
    /// out(row, :) += dy_dq^T pq_pz(i) for dy_dq of dim Nact, touching only instance i's
    /// dependencies (a block with one scalar row per instance: no rows x varLength product).
    void chain_rule_add_row(int i, const VecX& dy_dq, MatX& out, int row) const;
    /// out = P^T Hx P (varLength x varLength) for a symmetric Hx (a Hessian: only the
    /// blocks of joint pairs m1 <= m2 are read) in x = q (Nact x Nact) or
    /// x = (q, q_d, q_dd) (3 Nact x 3 Nact), P the matching stack of instance i's Jacobians,
    /// with the same block structure. scratch: any matrix, a per-thread workspace (resized to
    /// 3 x (sum of the joints' dependency counts + the largest); no allocation once sized).
    void hessian_chain_rule(int i, const MatX& Hx, MatX& out, MatX& scratch) const;
    /// out += P^T Hx P, the same product added: it touches only the entries of instance i's
    /// dependencies (instance_dependencies), so a caller that reads only those need not zero
    /// the rest (a varLength x varLength out per instance).
    void add_hessian_chain_rule(int i, const MatX& Hx, MatX& out, MatX& scratch) const;
    /// A scratch matrix of the size hessian_chain_rule needs, for constructors to allocate.
    MatX hessian_chain_rule_scratch() const;

    double T = 0;
    int N = 0;
    int Nact = 0;
    VecX tspan;
    int varLength = 0;

    Eigen::Array<VecX, 1, Eigen::Dynamic> q, q_d, q_dd;
    Eigen::Array<MatX, 1, Eigen::Dynamic> pq_pz, pq_d_pz, pq_dd_pz;
    Eigen::Array<MatX, Eigen::Dynamic, Eigen::Dynamic> pq_pz_pz, pq_d_pz_pz, pq_dd_pz_pz;

  protected:
    /// For TrajectoryGroup: allow_repeated_times lets tspan repeat a time where two members
    /// meet (non-decreasing instead of increasing).
    Trajectories(int varLength, const VecX& tspan, int Nact, bool allow_repeated_times);

    /// Per-instant hook: q, q_d, q_dd (dim Nact) at time t; when the pointers are non-null,
    /// also the Jacobian rows (Nact x varLength; entries outside the class's structure are
    /// zero on entry and must stay so) and, when hq is non-null, the Nact Hessians of q, q_d
    /// and q_dd (hq[j], hq_d[j], hq_dd[j], varLength x varLength each).
    virtual void evaluate(const VecX& z, double t, VecX& q, VecX& q_d, VecX& q_dd, MatX* pq,
                          MatX* pq_d, MatX* pq_dd, MatX* hq, MatX* hq_d, MatX* hq_dd) const = 0;

    /// Fills every instance; the default calls evaluate() at each tspan(i).
    virtual void compute_grid(const VecX& z, bool compute_derivatives, bool compute_hessian);

    /// Throws unless z has size varLength and finite entries.
    void check_decision_vector(const VecX& z, const char* caller) const;

    /// Moves this trajectory to the instants tspan, keeping its span T (RaptorError unless tspan
    /// is increasing within [0, T]); results are reallocated and the cache emptied.
    void set_grid(const VecX& tspan);
    /// on_grid for a class whose only grid-dependent state is the base's: a copy of self (of its
    /// own class C) moved to tspan.
    template <class C>
    static std::shared_ptr<Trajectories> copy_on_grid(const C& self, const VecX& tspan) {
        std::shared_ptr<C> copy = std::make_shared<C>(self);
        copy->set_grid(tspan);
        return copy;
    }

  private:
    void allocate(int varLength, int Nact);
    void allocate_hessians();

    EvaluationCache cache_;
    bool hessians_allocated_ = false;
    /// joint_dependencies(j) for every joint, filled on the first compute() (the virtual call
    /// cannot run in the constructor).
    std::vector<std::vector<int>> dependencies_;
    std::vector<int> dependency_offsets_;  // running sums of their sizes (Nact + 1 entries)
    int max_dependencies_ = 0;
    /// instance_dependencies(i, j) at index i * Nact + j, with the running sums of their sizes
    /// per instance at i * (Nact + 1) + j; filled with dependencies_, cleared by set_grid.
    std::vector<std::vector<int>> instance_dependencies_;
    std::vector<int> instance_offsets_;
};

/// Throws RaptorError "<who>: ..." unless traj is non-null and moves nv joints (a kinematics or
/// dynamics class built on a trajectory of model `model_name`).
void check_trajectory_joints(const std::string& who, const Trajectories* traj, int nv,
                             const std::string& model_name);

}  // namespace RAPTOR

#endif
