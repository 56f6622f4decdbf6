#include "TimeSubdivision.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace RAPTOR {

namespace {

constexpr double kNoMargin = std::numeric_limits<double>::infinity();

struct TimeNode {
    std::vector<BernsteinPiece> joints;  // each joint's q piece on this sub-interval
    int depth = 0;
    std::vector<int> items;  // still to decide (verdict) or to refine (margin)
    double key = 0.0;        // the smallest margin bound over `items` (refinement)
    bool operator<(const TimeNode& other) const { return key > other.key; }  // min-heap
};

Interval start_of(const TimeNode& node) {
    return node.joints[0].start;
}
Interval end_of(const TimeNode& node) {
    return node.joints[0].start + node.joints[0].length;
}

void split(const TimeNode& node, TimeNode& left, TimeNode& right) {
    const size_t nv = node.joints.size();
    left.joints.resize(nv);
    right.joints.resize(nv);
    for (size_t j = 0; j < nv; j++) {
        node.joints[j].split(left.joints[j], right.joints[j]);
    }
    left.depth = right.depth = node.depth + 1;
    left.items = right.items = node.items;
}

}  // namespace

Interval piece_values(const BernsteinPiece& piece, int where) {
    const std::vector<Interval>& c = piece.coefficients;
    if (where == 0) {
        return c.front();
    }
    if (where == 1) {
        return c.back();
    }
    Interval h = c.front();
    for (const Interval& x : c) {
        h = hull(h, x);
    }
    return h;
}

std::string time_subdivision_problem(const PolynomialPieces& pieces, int nv) {
    if (!pieces.unsupported.empty()) {
        return pieces.unsupported;
    }
    if (static_cast<int>(pieces.joints.size()) != nv) {
        return "the trajectory has " + std::to_string(pieces.joints.size()) +
               " joints, the model " + std::to_string(nv);
    }
    for (int j = 1; j < nv; j++) {
        if (pieces.joints[j].size() != pieces.joints[0].size()) {
            return "the joints' polynomial pieces do not share their breakpoints";
        }
    }
    return "";
}

void certify_over_time(const PolynomialPieces& pieces, int count, const MarginBounds& margins,
                       const CertifySettings& settings, double tolerance, double relative_tolerance,
                       FamilyCertificate& f) {
    f.verdict = Verdict::Certified;
    if (count == 0) {
        return;
    }
    const size_t piece_count = pieces.joints[0].size();
    std::vector<int> all(count);
    for (int k = 0; k < count; k++) {
        all[k] = k;
    }
    auto root = [&](size_t piece) {
        TimeNode node;
        for (const auto& joint : pieces.joints) {
            node.joints.push_back(joint[piece]);
        }
        node.items = all;
        return node;
    };
    auto evaluate = [&](const TimeNode& node, int where, std::vector<Interval>& out) {
        margins(node.joints, where, node.items, out);
    };

    // The verdict, left to right.
    std::vector<TimeNode> stack;
    for (size_t piece = piece_count; piece-- > 0;) {
        stack.push_back(root(piece));
    }
    std::vector<Interval> value, at_end;
    bool violated = false, undecided = false;
    while (!stack.empty() && !violated) {
        TimeNode node = std::move(stack.back());
        stack.pop_back();
        f.subintervals++;
        evaluate(node, 2, value);
        std::vector<int> failing;
        double shortfall = 0.0;  // the most any failing item's enclosure may fall below 0
        for (size_t k = 0; k < node.items.size(); k++) {
            if (value[k].lo < 0.0) {
                failing.push_back(node.items[k]);
                shortfall = std::max(shortfall, -value[k].lo);
            }
        }
        if (failing.empty()) {
            continue;
        }
        node.items = failing;
        for (int where = 0; where < 2 && !violated; where++) {
            evaluate(node, where, at_end);
            for (size_t k = 0; k < node.items.size(); k++) {
                if (at_end[k].hi < 0.0) {
                    violated = true;
                    f.worst.joint = node.items[k];
                    f.worst.verdict = Verdict::Violated;
                    f.worst.time = (where == 0 ? start_of(node) : end_of(node)).mid();
                    f.worst.value = at_end[k];
                    f.worst.bound = 0.0;
                    f.worst.margin = at_end[k].lo;
                    f.worst.margin_attained = at_end[k].hi;
                    break;
                }
            }
        }
        if (violated) {
            break;
        }
        if (node.depth >= settings.max_depth || f.subintervals >= settings.max_subintervals) {
            if (!undecided) {
                undecided = true;
                f.worst.joint = node.items[0];
                f.worst.verdict = Verdict::Undecided;
                f.worst.from = start_of(node).lo;
                f.worst.to = end_of(node).hi;
                f.worst.shortfall = shortfall;
            }
            continue;
        }
        TimeNode left, right;
        split(node, left, right);
        stack.push_back(std::move(right));
        stack.push_back(std::move(left));
    }
    f.verdict = violated ? Verdict::Violated : undecided ? Verdict::Undecided : Verdict::Certified;
    if (f.verdict != Verdict::Certified) {
        return;
    }

    // The smallest margin, refined best first: [rigorous bound, attained value].
    std::priority_queue<TimeNode> queue;
    double attained = kNoMargin;
    int attained_item = 0;
    auto attain = [&](const TimeNode& node, int where) {
        evaluate(node, where, at_end);
        for (size_t k = 0; k < node.items.size(); k++) {
            if (at_end[k].hi < attained) {
                attained = at_end[k].hi;
                attained_item = node.items[k];
            }
        }
    };
    for (size_t piece = 0; piece < piece_count; piece++) {
        TimeNode node = root(piece);
        evaluate(node, 2, value);
        node.key = kNoMargin;
        for (const Interval& v : value) {
            node.key = std::min(node.key, v.lo);
        }
        // Each node's ends are evaluated once: a root's here, a half's as its parent's midpoint.
        attain(node, 0);
        attain(node, 1);
        queue.push(std::move(node));
    }
    for (int budget = settings.max_subintervals; !queue.empty(); budget--) {
        const TimeNode& top = queue.top();
        const double wide_enough = std::max(tolerance, relative_tolerance * attained);
        if (attained - top.key <= wide_enough || top.depth >= settings.max_depth || budget <= 0) {
            break;
        }
        TimeNode node = top;
        queue.pop();
        f.subintervals++;
        TimeNode halves[2];
        split(node, halves[0], halves[1]);
        attain(halves[0], 1);  // the midpoint
        for (TimeNode& half : halves) {
            evaluate(half, 2, value);
            std::vector<int> kept;
            half.key = kNoMargin;
            for (size_t k = 0; k < half.items.size(); k++) {
                if (value[k].lo < attained) {  // others cannot hold the minimum below attained
                    kept.push_back(half.items[k]);
                    half.key = std::min(half.key, value[k].lo);
                }
            }
            if (!kept.empty()) {
                half.items = std::move(kept);
                queue.push(std::move(half));
            }
        }
    }
    const double lower = queue.empty() ? attained : std::min(attained, queue.top().key);
    f.worst.joint = attained_item;
    f.worst.verdict = Verdict::Certified;
    f.worst.margin = std::max(lower, 0.0);  // certified above: no margin is below 0
    f.worst.margin_attained = attained;
}

}  // namespace RAPTOR
