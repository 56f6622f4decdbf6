#ifndef RAPTOR_TIME_SUBDIVISION_H
#define RAPTOR_TIME_SUBDIVISION_H

#include <functional>
#include <string>
#include <vector>

#include "CertifyLimits.h"

namespace RAPTOR {

/// Margins of `items` on a time sub-interval, >= 0 where the item holds: `joints` are every
/// joint's q piece on the sub-interval (their derivative() pieces give q_d, q_dd there); where
/// = 0 or 1 asks for the values at its start or end (the pieces' first or last coefficients),
/// 2 for enclosures over the whole sub-interval (the hulls). margins[k] is items[k]'s.
using MarginBounds =
    std::function<void(const std::vector<BernsteinPiece>& joints, int where,
                       const std::vector<int>& items, std::vector<Interval>& margins)>;

/// A piece's values: where 0 its first coefficient (the value at its start), 1 its last (at
/// its end), 2 the hull of all (every value on it).
Interval piece_values(const BernsteinPiece& piece, int where);

/// Whether a trajectory's pieces can be subdivided in time all joints at once: "" when they can,
/// else the reason (no polynomial form, a joint count other than nv, pieces that do not share
/// their breakpoints).
std::string time_subdivision_problem(const PolynomialPieces& pieces, int nv);

/// The subdivision certify_collisions and certify_torques share, over items 0 .. count - 1
/// (pairs, joints): the verdict left to right (an item certified on a sub-interval is not looked
/// at again in its halves; a margin certainly < 0 at a sub-interval's end is a violation; a
/// sub-interval narrower than T / 2^max_depth that still fails is undecided), then, when
/// certified, the smallest margin refined best first until its enclosure is max(`tolerance`,
/// `relative_tolerance` x the margin) wide.
/// Fills f.verdict, f.subintervals and f.worst (joint = the item; margin, margin_attained; on a
/// violation time, value = the margin there, bound 0; undecided: from, to).
void certify_over_time(const PolynomialPieces& pieces, int count, const MarginBounds& margins,
                       const CertifySettings& settings, double tolerance, double relative_tolerance,
                       FamilyCertificate& f);

}  // namespace RAPTOR

#endif
