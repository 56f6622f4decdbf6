#ifndef RAPTOR_CERTIFY_LIMITS_H
#define RAPTOR_CERTIFY_LIMITS_H

#include <ostream>
#include <string>
#include <vector>

#include "PolynomialPieces.h"
#include "TrajectoryLimits.h"

namespace RAPTOR {

/// What certification says about a family of rows for every t in [0, T].
///   Certified: the bounds hold at every t (proven: every number below is a rigorous bound).
///   Violated:  a time where the value is outside a bound, whatever the rounding.
///   Undecided: the enclosures were still too loose after the allowed subdivision (the value
///              is within rounding of a bound there), or there is no method for the block.
enum class Verdict { Certified, Violated, Undecided };
std::string to_string(Verdict verdict);
inline std::ostream& operator<<(std::ostream& out, Verdict verdict) {
    return out << to_string(verdict);
}

struct CertifySettings {
    /// A sub-interval narrower than T / 2^max_depth is not split again (undecided if it still
    /// straddles a bound).
    int max_depth = 40;
    /// At most this many sub-intervals per joint and quantity (each step counts one).
    int max_subintervals = 100000;
    /// The extremes (maximum, minimum) are refined until their enclosures are this narrow, in
    /// the quantity's units (rad, rad/s, rad/s^2; or m for lengths) or the budget is spent.
    double extremum_tolerance = 1e-9;
    /// m: the smallest clearance (certify_collisions) is refined until its enclosure is this
    /// narrow, or the budget is spent (0.5 mm: the certified clearance within 1 mm of the true).
    double clearance_tolerance = 5e-4;
    /// The smallest torque margin (certify_torques) is refined until its enclosure is
    /// max(torque_tolerance, torque_relative_tolerance x the margin) wide (N m, or N), or the
    /// budget is spent: a margin of 44 N m to 0.22 N m, one riding its limit to 0.01 N m.
    double torque_tolerance = 1e-2;
    double torque_relative_tolerance = 5e-3;
};

/// One joint's quantity (position, velocity or acceleration) over [0, T].
struct JointCertificate {
    int joint = -1;
    Verdict verdict = Verdict::Undecided;
    /// Enclosures of max_t x(t) and min_t x(t): lo of maximum (hi of minimum) is a value the
    /// trajectory attains, hi of maximum (lo of minimum) a rigorous bound.
    Interval maximum, minimum;
    /// Violated: a time where x(t) is certainly outside, an enclosure of x there, the bound.
    double time = 0.0;
    Interval value;
    double bound = 0.0;
    /// Undecided: the first time interval that stayed undecided, and by how much the enclosure
    /// there may break the bound (>= 0; what a repair tightens by).
    double from = 0.0, to = 0.0;
    double shortfall = 0.0;
    /// Rigorous: x stays at least margin inside both bounds for every t (certified: >= 0).
    double margin = 0.0;
    /// The same distance at attained values: the true margin lies in [margin, margin_attained].
    double margin_attained = 0.0;
    int subintervals = 0;
};

/// A block's family of rows (one quantity, every bounded joint) for every t.
struct FamilyCertificate {
    std::string block;   // the block's name ("VelocityLimits", "CollisionAvoidance", ...)
    std::string family;  // "position", "velocity", "acceleration", ...
    Verdict verdict = Verdict::Undecided;
    /// Violated / undecided: the joint's certificate that decided it; certified: the joint
    /// with the smallest margin.
    JointCertificate worst;
    std::string joint_name;                // of `worst`
    std::vector<JointCertificate> joints;  // every bounded joint
    /// Undecided without an attempt: why ("no interval method for TorqueLimits yet").
    std::string reason;
    int subintervals = 0;
    /// One line: "VelocityLimits velocity: certified for all t, margin >= 0.12 (joint_3)".
    std::string describe() const;
};

/// Certifies lower <= x_j(t) <= upper (x = q, q_d or q_dd by quantity) for every t in [0, T]
/// and every joint with a finite bound, from the trajectory's exact polynomial pieces
/// (polynomial_pieces): each sub-interval's Bernstein coefficients enclose x there (convex hull);
/// a sub-interval whose hull straddles a bound is split in two (de Casteljau) until it is
/// within the bounds, or one of its end values is certainly outside (violated), or it is
/// narrower than T / 2^max_depth (undecided). The extremes are then refined by best-first
/// branch and bound to extremum_tolerance. A class without polynomial pieces is Undecided with
/// the reason. lower/upper: dim Nact (RaptorError otherwise, or when lower > upper).
FamilyCertificate certify_limits(const Trajectories& traj, const Eigen::VectorXd& z,
                                 LimitedQuantity quantity, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper, const CertifySettings& settings = {},
                                 const std::vector<std::string>& joint_names = {},
                                 const std::string& block = "limits");

/// One joint: the same on given pieces (x itself, already differentiated as needed).
JointCertificate certify_bounds(const std::vector<BernsteinPiece>& pieces, double lower,
                                double upper, const CertifySettings& settings);

}  // namespace RAPTOR

#endif
