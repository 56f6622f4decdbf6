#include "KktSolver.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>

#include "RaptorError.h"

extern "C" {
// LAPACK (Debian liblapack): Bunch-Kaufman LDL^T of a dense symmetric matrix and its solve.
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work,
             const int* lwork, int* info, std::size_t uplo_length);
void dsytrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda,
             const int* ipiv, double* b, const int* ldb, int* info, std::size_t uplo_length);
}

namespace RAPTOR {

namespace {

enum Role : int { kLeaf = 0, kIndependent = 1, kDense = 2, kUndecided = -1 };

// slot[k] >= 0: the unknown's row in the dense block. Otherwise how it was eliminated:
constexpr int kEliminated = -1;  // 1x1 pivot
constexpr int kPairLeaf = -2;    // the leaf of a 2x2 pivot
constexpr int kPairHead = -3;    // the independent unknown of a 2x2 pivot (aux = its leaf)
constexpr int kWeakLeaf = -4;    // a leaf whose 1x1 pivot failed (decided with its partner)

constexpr int kHeaderInts = 16;
constexpr int kMagic = 0x4b4b5452;       // "RTKK": the integer array holds a factorization
constexpr int kDenseWorkPerColumn = 64;  // dsytrf's blocked workspace (block size)
// The integer array also keeps the adjacency built from the triplets (role and partner copies,
// ptr, adj) across factorizations of one structure: header entries from kAdjacencyValid.
constexpr int kAdjacencyMagic = 0x4a444152;  // "RADJ"
constexpr int kAdjacencyValid = 8, kAdjacencyStamp = 9, kAdjacencyN = 10, kAdjacencyNnz = 11,
              kAdjacencyOff = 12, kAdjacencyIgnored = 13;
// Also structural, with the adjacency: how many diagonal triplets `diagonal` lists (-1: more
// than 2n, not listed), and whether no unknown repeats a dense neighbour (the direct reads of
// the dense neighbours need one triplet each).
constexpr int kAdjacencyDiagonals = 14, kAdjacencyUnique = 15;
// Header entries of a factorization: 0 valid (kMagic), 1 dense order, 2 items, 3 negative
// pivots, 4 n, 5 nnz, 6 the analysis' dense unknowns (dense order = this: nothing deferred).
constexpr int kFactorStaticDense = 6;

/// A number for each analysis (never 0), kept in keep[2n]: an adjacency in an integer array is
/// reused only by factorizations of the analysis that built it.
int next_structure_stamp() {
    static std::atomic<int> counter{0};
    int stamp = 0;
    while (stamp == 0) {
        stamp = ++counter;
    }
    return stamp;
}

/// Rows whose updates of the dense block are one Kronecker product, summed before they are
/// added. A trajectory's constraint row at one instant has the Jacobian g (x) b: one run of
/// consecutive dense slots per joint, each run's values g_r times the same basis values b
/// (the instant's B-spline or polynomial basis). The rows of one instant then update the
/// dense block by sum_k c_k (g_k (x) b)(g_k (x) b)^T = G (x) b b^T with G = sum_k c_k g_k g_k^T:
/// m(m+1)/2 multiply-adds per row instead of d(d+1)/2 (d = m w entries; 28 against 903 for a
/// wrist sphere's row on the degree-5 B-spline), and d(d+1)/2 once per instant. Nothing is
/// assumed: a row joins only when its values are g (x) b to within kKroneckerTolerance of its
/// largest entry, which the next rows of the same instant are (consecutive rows agreeing on
/// w and b join one group; its runs are the union of theirs); a row that does not fit the group
/// starts the next one, and a row not of that form is added alone.
/// Fixed-size, on the stack: factorize allocates nothing.
constexpr int kKroneckerRuns = 16;   // runs (joints) in a group at most
constexpr int kKroneckerWidth = 16;  // run length (basis functions) at most
constexpr double kKroneckerTolerance = 1e-13;

class KroneckerGroup {
  public:
    int rows = 0;  // rows it has taken

    /// Adds coefficient * v v^T for the row with dense slots list[0..d) (ascending) and values
    /// v when it is g (x) b for this group's b, or starts a new group with it (flushing this
    /// one into S first). False: the row is not of that form (S untouched by it).
    bool add(const int* list, const double* v, int d, double coefficient, double* S, long nS,
             double& flops) {
        int row_bases[kKroneckerRuns], m = 0, w = 0;
        if (!runs_of(list, d, row_bases, m, w)) {
            return false;
        }
        if (runs_ > 0 && (w != width_ || !fits(v, m, w) || !merge(row_bases, m, w))) {
            flush(S, nS, flops);
        }
        if (runs_ == 0) {
            start(v, row_bases, m, w);
            if (!fits(v, m, w)) {
                runs_ = 0;
                return false;
            }
        }
        // g_r = v[r w + pivot_] (b[pivot_] is 1); G[map r1][map r2] += c g_r1 g_r2.
        for (int r1 = 0; r1 < m; r1++) {
            const double cg = coefficient * v[r1 * w + pivot_];
            double* row = G_[index_[r1]];
            for (int r2 = r1; r2 < m; r2++) {
                row[index_[r2]] += cg * v[r2 * w + pivot_];
            }
        }
        flops += 0.5 * m * (m + 1.0) + d;
        rows++;
        return true;
    }

    /// S (lower triangle, column-major, order nS) -= G (x) b b^T on the group's slots.
    void flush(double* S, long nS, double& flops) {
        for (int r1 = 0; r1 < runs_; r1++) {
            for (int r2 = r1; r2 < runs_; r2++) {
                const double g = G_[r1][r2];
                if (g == 0.0) {
                    continue;
                }
                for (int c1 = 0; c1 < width_; c1++) {
                    double* column = S + static_cast<long>(bases_[r1] + c1) * nS + bases_[r2];
                    const double gb = g * b_[c1];
                    for (int c2 = r1 == r2 ? c1 : 0; c2 < width_; c2++) {
                        column[c2] -= gb * b_[c2];
                    }
                }
            }
        }
        const double d = static_cast<double>(runs_) * width_;
        flops += 0.5 * d * (d + 1.0);
        runs_ = 0;
    }

  private:
    int runs_ = 0, width_ = 0, pivot_ = 0;
    int bases_[kKroneckerRuns];                 // first slot of each run, ascending
    int index_[kKroneckerRuns];                 // the current row's runs in bases_
    double b_[kKroneckerWidth];                 // b_[pivot_] = 1
    double G_[kKroneckerRuns][kKroneckerRuns];  // upper triangle used

    /// Runs of consecutive slots, all of one length w >= 2, at least two of them.
    static bool runs_of(const int* list, int d, int* bases, int& m, int& w) {
        m = 0;
        w = 0;
        int length = 0;
        for (int t = 0; t <= d; t++) {
            if (t < d && t > 0 && list[t] == list[t - 1] + 1) {
                length++;
                continue;
            }
            if (t > 0) {
                if (length < 2 || length > kKroneckerWidth || (w != 0 && length != w)) {
                    return false;
                }
                w = length;
            }
            if (t < d) {
                if (m == kKroneckerRuns) {
                    return false;
                }
                bases[m++] = list[t];
                length = 1;
            }
        }
        return m >= 2;
    }

    /// b from the row's largest entry's run, normalized at that entry.
    void start(const double* v, const int* row_bases, int m, int w) {
        int at = 0;
        for (int t = 1; t < m * w; t++) {
            if (std::abs(v[t]) > std::abs(v[at])) {
                at = t;
            }
        }
        const int r = at / w;
        pivot_ = at % w;
        for (int c = 0; c < w; c++) {
            b_[c] = v[r * w + c] / v[at];
        }
        b_[pivot_] = 1.0;
        width_ = w;
        runs_ = m;
        for (int i = 0; i < m; i++) {
            bases_[i] = row_bases[i];
            index_[i] = i;
            std::fill(G_[i], G_[i] + kKroneckerRuns, 0.0);
        }
    }

    /// Every run of v is v[pivot] b to within the tolerance of v's largest entry.
    bool fits(const double* v, int m, int w) const {
        double largest = 0.0;
        for (int t = 0; t < m * w; t++) {
            largest = std::max(largest, std::abs(v[t]));
        }
        if (largest == 0.0) {
            return false;
        }
        const double tolerance = kKroneckerTolerance * largest;
        for (int r = 0; r < m; r++) {
            const double g = v[r * w + pivot_];
            for (int c = 0; c < w; c++) {
                if (std::abs(v[r * w + c] - g * b_[c]) > tolerance) {
                    return false;
                }
            }
        }
        return true;
    }

    /// The row's runs into bases_ (index_ says where): a run the group lacks is inserted when
    /// it overlaps none (its G rows and columns zero). False when there is no room.
    bool merge(const int* row_bases, int m, int w) {
        for (int r = 0; r < m; r++) {
            int at = 0;
            while (at < runs_ && bases_[at] < row_bases[r]) {
                at++;
            }
            if (at < runs_ && bases_[at] == row_bases[r]) {
                index_[r] = at;
                continue;
            }
            const bool overlaps = (at > 0 && bases_[at - 1] + w > row_bases[r]) ||
                                  (at < runs_ && row_bases[r] + w > bases_[at]);
            if (overlaps || runs_ == kKroneckerRuns) {
                return false;
            }
            // Shift runs at..runs_-1 up by one (their G rows and columns with them).
            for (int i = runs_; i > at; i--) {
                bases_[i] = bases_[i - 1];
                for (int j = 0; j <= runs_; j++) {
                    G_[i][j] = G_[i - 1][j];
                }
            }
            for (int j = runs_; j > at; j--) {
                for (int i = 0; i <= runs_; i++) {
                    G_[i][j] = G_[i][j - 1];
                }
            }
            for (int j = 0; j <= runs_; j++) {
                G_[at][j] = 0.0;
                G_[j][at] = 0.0;
            }
            bases_[at] = row_bases[r];
            runs_++;
            index_[r] = at;  // the row's earlier runs lie below it: their places stand
        }
        return true;
    }
};

/// Where everything sits in the caller's arrays.
struct Layout {
    // integer
    int* header;
    int* role;       // n: copy of keep's roles (MA27's solve gets no IKEEP)
    int* partner;    // n
    int* ptr;        // n + 1
    int* adj;        // 2 per item: neighbour, triplet index; an unknown's dense neighbours first
    int* dense_end;  // n: where each unknown's dense neighbours end in adj (item index)
    int* diagonal;   // 2n: the triplets on the diagonal (header kAdjacencyDiagonals)
    int* slot;       // n
    int* aux;        // n
    int* owner;      // n: the unknown in each dense row
    int* list;       // n: compact dense rows of one column
    int* ipiv;       // dense_size
    // real
    double* values;  // nnz (the caller's values, kept)
    double* D;       // n: pivots (1x1) or inverse-pivot entries (2x2)
    double* E;       // n: the off-diagonal inverse entry of a 2x2 pivot, at its head
    double* G;       // n: gather by unknown
    double* V;       // n: compact values of one column
    double* S;       // dense_size^2, column-major, lower triangle used
    double* work;    // kDenseWorkPerColumn * dense_size
};

long integer_base(int n, int off_diagonal) {
    return kHeaderInts + (n + 1) + 4L * off_diagonal + 9L * n;
}

long real_base(int n, int nnz) {
    return nnz + 4L * n;
}

Layout layout_of(int n, int nnz, int items, int dense_size, const KktSolver::Memory& m) {
    Layout l;
    l.header = m.integer;
    l.role = l.header + kHeaderInts;
    l.partner = l.role + n;
    l.ptr = l.partner + n;
    l.adj = l.ptr + n + 1;
    l.dense_end = l.adj + 2L * items;
    l.diagonal = l.dense_end + n;
    l.slot = l.diagonal + 2L * n;
    l.aux = l.slot + n;
    l.owner = l.aux + n;
    l.list = l.owner + n;
    l.ipiv = l.list + n;
    l.values = m.real;
    l.D = l.values + nnz;
    l.E = l.D + n;
    l.G = l.E + n;
    l.V = l.G + n;
    l.S = l.V + n;
    l.work = l.S + static_cast<long>(dense_size) * dense_size;
    return l;
}

/// The entries of unknown k's column in the dense block, summed by neighbour (repeated
/// triplets) and ordered by dense row, into L.list (rows) and L.V (values); returns how many.
/// Zeros are left out.
int gather_dense_column(int k, const Layout& L, const double* a) {
    for (int t = L.ptr[k]; t < L.ptr[k + 1]; t++) {
        const int nb = L.adj[2 * t];
        if (L.slot[nb] >= 0) {
            L.G[nb] += a[L.adj[2 * t + 1]];
        }
    }
    int d = 0;
    for (int t = L.ptr[k]; t < L.ptr[k + 1]; t++) {
        const int nb = L.adj[2 * t];
        if (L.slot[nb] >= 0 && L.G[nb] != 0.0) {
            // Insertion by dense row, so that the update walks down each column.
            int at = d++;
            const int row = L.slot[nb];
            while (at > 0 && L.list[at - 1] > row) {
                L.list[at] = L.list[at - 1];
                L.V[at] = L.V[at - 1];
                at--;
            }
            L.list[at] = row;
            L.V[at] = L.G[nb];
            L.G[nb] = 0.0;
        }
    }
    return d;
}

/// The largest dense order the arrays hold.
int dense_capacity(int n, int nnz, int off_diagonal, const KktSolver::Memory& m) {
    const long ints = m.integer_size - integer_base(n, off_diagonal);
    const long reals = m.real_size - real_base(n, nnz);
    if (ints < 0 || reals < kDenseWorkPerColumn) {
        return -1;
    }
    // s^2 + 64 s <= reals
    long s = static_cast<long>(std::sqrt(static_cast<double>(reals) + 1024.0) - 32.0);
    while (s > 0 && s * s + kDenseWorkPerColumn * s > reals) {
        s--;
    }
    while ((s + 1) * (s + 1) + kDenseWorkPerColumn * (s + 1) <= reals) {
        s++;
    }
    return static_cast<int>(std::min<long>({s, ints, static_cast<long>(n)}));
}

bool valid_entry(int i, int j, int n) {
    return i >= 0 && i < n && j >= 0 && j < n;
}

}  // namespace

long KktSolver::required_real(int n, int nnz, int dense_size) {
    return real_base(n, nnz) + static_cast<long>(dense_size) * dense_size +
           kDenseWorkPerColumn * static_cast<long>(std::max(dense_size, 1));
}

long KktSolver::required_integer(int n, int off_diagonal, int dense_size) {
    return integer_base(n, off_diagonal) + std::max(dense_size, 1);
}

int KktSolver::suggested_dense_size(const Statistics& s) {
    const int room = std::min(s.leaves + s.independent, std::max(64, s.dense));
    return s.dense + room;
}

KktSolver::Statistics KktSolver::analyse_structure(int n, int nnz, const int* rows, const int* cols,
                                                   int base, int* keep, int* scratch, int* marks) {
    Statistics st;
    st.n = n;
    st.nnz = nnz;
    int* ptr = scratch;
    int* adj = scratch + n + 1;
    int* role = keep;
    int* partner = keep + n;
    int* degree = keep + 2 * n;
    std::fill(ptr, ptr + n + 1, 0);
    for (int e = 0; e < nnz; e++) {
        const int i = rows[e] - base, j = cols[e] - base;
        if (!valid_entry(i, j, n)) {
            st.ignored_entries++;
        } else if (i != j) {
            ptr[i + 1]++;
            ptr[j + 1]++;
            st.off_diagonal++;
        }
    }
    for (int k = 0; k < n; k++) {
        ptr[k + 1] += ptr[k];
    }
    int* cursor = marks;  // n
    std::copy(ptr, ptr + n, cursor);
    for (int e = 0; e < nnz; e++) {
        const int i = rows[e] - base, j = cols[e] - base;
        if (valid_entry(i, j, n) && i != j) {
            adj[cursor[i]++] = j;
            adj[cursor[j]++] = i;
        }
    }
    // Distinct neighbours (repeated triplets are one entry); the neighbour of a degree-1 node.
    int* stamp = marks;  // reused: n
    std::fill(stamp, stamp + n, -1);
    for (int k = 0; k < n; k++) {
        int distinct = 0;
        partner[k] = -1;
        for (int t = ptr[k]; t < ptr[k + 1]; t++) {
            const int a = adj[t];
            if (stamp[a] != k) {
                stamp[a] = k;
                distinct++;
                partner[k] = a;
            }
        }
        degree[k] = distinct;
    }
    // Leaves: one neighbour, which is not itself a leaf (of a pair, the lower index is).
    for (int k = 0; k < n; k++) {
        const bool leaf = degree[k] == 1 && (degree[partner[k]] != 1 || k < partner[k]);
        role[k] = leaf ? kLeaf : kUndecided;
    }
    // Independent set among the others, greedily by ascending degree without the leaves.
    int* order = marks;  // n
    int candidates = 0;
    std::fill(stamp + n, stamp + 2 * n, 0);  // marks[n..2n): effective degree
    int* effective = marks + n;
    for (int k = 0; k < n; k++) {
        if (role[k] == kLeaf) {
            continue;
        }
        int d = 0;
        for (int t = ptr[k]; t < ptr[k + 1]; t++) {
            d += role[adj[t]] != kLeaf;  // repeated entries counted: a tie-breaker only
        }
        effective[k] = d;
        order[candidates++] = k;
    }
    std::sort(order, order + candidates, [&](int a, int b) {
        return effective[a] != effective[b] ? effective[a] < effective[b] : a < b;
    });
    for (int c = 0; c < candidates; c++) {
        const int k = order[c];
        bool free = true;
        for (int t = ptr[k]; t < ptr[k + 1] && free; t++) {
            free = role[adj[t]] != kIndependent;
        }
        if (free) {
            role[k] = kIndependent;
        }
    }
    int dense = 0;
    for (int k = 0; k < n; k++) {
        if (role[k] == kUndecided) {
            role[k] = kDense;
            partner[k] = dense++;
            st.dense++;
        } else if (role[k] == kIndependent) {
            partner[k] = -1;
            st.independent++;
        } else {
            st.leaves++;
        }
    }
    st.dense_size = st.dense;
    keep[2 * n] = next_structure_stamp();  // the degrees there are no longer needed
    return st;
}

KktSolver::Status KktSolver::factorize_in(int n, int nnz, const int* rows, const int* cols,
                                          int base, const Memory& memory, double u,
                                          double null_tolerance, Statistics* statistics,
                                          long* needed_real, long* needed_integer) {
    const int* role = memory.keep;
    const int* partner = memory.keep + n;
    // The adjacency of the last factorization of this analysis, when the integer array still
    // holds it (Ipopt keeps IW between factorizations; a reallocated array has no valid header:
    // need() clears it before asking for more memory).
    int* header = memory.integer_size >= kHeaderInts ? memory.integer : nullptr;
    const bool cached = header != nullptr && header[kAdjacencyValid] == kAdjacencyMagic &&
                        header[kAdjacencyStamp] == memory.keep[2 * n] && header[kAdjacencyN] == n &&
                        header[kAdjacencyNnz] == nnz;
    int off = 0, ignored = 0;
    if (cached) {
        off = header[kAdjacencyOff];
        ignored = header[kAdjacencyIgnored];
    } else {
        for (int e = 0; e < nnz; e++) {
            const int i = rows[e] - base, j = cols[e] - base;
            if (!valid_entry(i, j, n)) {
                ignored++;
            } else if (i != j) {
                off++;
            }
        }
    }
    const int items = 2 * off;
    const int capacity = dense_capacity(n, nnz, off, memory);
    auto need = [&](int dense_size) {
        if (header != nullptr) {
            header[kAdjacencyValid] = 0;  // the caller may reallocate the arrays
        }
        // Room for a quarter more than this time, so that Ipopt reallocates rarely.
        const int want = std::min(n, dense_size + dense_size / 4 + 16);
        *needed_real = std::max(memory.real_size, required_real(n, nnz, want));
        *needed_integer = std::max(memory.integer_size, required_integer(n, off, want));
        return Status::NeedMoreMemory;
    };
    if (capacity < 0) {
        return need(0);
    }
    Layout L = layout_of(n, nnz, items, 0, memory);  // S and ipiv placed once nS is known
    const double* a = L.values;
    if (!cached) {
        std::copy(role, role + n, L.role);
        std::copy(partner, partner + n, L.partner);
        // Adjacency with the triplet index of each entry, both directions.
        std::fill(L.ptr, L.ptr + n + 1, 0);
        for (int e = 0; e < nnz; e++) {
            const int i = rows[e] - base, j = cols[e] - base;
            if (valid_entry(i, j, n) && i != j) {
                L.ptr[i + 1]++;
                L.ptr[j + 1]++;
            }
        }
        for (int k = 0; k < n; k++) {
            L.ptr[k + 1] += L.ptr[k];
        }
        // Each unknown's dense neighbours first, ordered by their dense row (a row's gather
        // below reads them in place), then the others in triplet order.
        std::copy(L.ptr, L.ptr + n, L.list);  // cursors
        for (const bool dense_pass : {true, false}) {
            for (int e = 0; e < nnz; e++) {
                const int i = rows[e] - base, j = cols[e] - base;
                if (!valid_entry(i, j, n) || i == j) {
                    continue;
                }
                if ((role[j] == kDense) == dense_pass) {
                    int& ci = L.list[i];
                    L.adj[2 * ci] = j;
                    L.adj[2 * ci + 1] = e;
                    ci++;
                }
                if ((role[i] == kDense) == dense_pass) {
                    int& cj = L.list[j];
                    L.adj[2 * cj] = i;
                    L.adj[2 * cj + 1] = e;
                    cj++;
                }
            }
            if (dense_pass) {
                std::copy(L.list, L.list + n, L.dense_end);
            }
        }
        int unique = 1;
        for (int k = 0; k < n; k++) {
            int* first = L.adj + 2L * L.ptr[k];
            const int count = L.dense_end[k] - L.ptr[k];
            for (int t = 1; t < count; t++) {  // insertion by dense row: mostly in order already
                const int node = first[2 * t], entry = first[2 * t + 1];
                int at = t;
                while (at > 0 && partner[first[2 * (at - 1)]] > partner[node]) {
                    first[2 * at] = first[2 * (at - 1)];
                    first[2 * at + 1] = first[2 * (at - 1) + 1];
                    at--;
                }
                first[2 * at] = node;
                first[2 * at + 1] = entry;
            }
            for (int t = 1; t < count; t++) {
                unique &= first[2 * t] != first[2 * (t - 1)];
            }
        }
        int diagonals = 0;
        for (int e = 0; e < nnz && diagonals >= 0; e++) {
            const int i = rows[e] - base;
            if (i == cols[e] - base && i >= 0 && i < n) {
                if (diagonals == 2 * n) {
                    diagonals = -1;
                } else {
                    L.diagonal[diagonals++] = e;
                }
            }
        }
        L.header[kAdjacencyDiagonals] = diagonals;
        L.header[kAdjacencyUnique] = unique;
        L.header[kAdjacencyValid] = kAdjacencyMagic;
        L.header[kAdjacencyStamp] = memory.keep[2 * n];
        L.header[kAdjacencyN] = n;
        L.header[kAdjacencyNnz] = nnz;
        L.header[kAdjacencyOff] = off;
        L.header[kAdjacencyIgnored] = ignored;
    }
    // The gathers' scratch starts at zero (and each gather leaves it so): the caller's array
    // may hold anything.
    std::fill(L.G, L.G + n, 0.0);
    // The diagonal, summed in triplet order (repeated entries add up).
    std::fill(L.D, L.D + n, 0.0);
    const int diagonals = L.header[kAdjacencyDiagonals];
    if (diagonals >= 0) {
        for (int t = 0; t < diagonals; t++) {
            L.D[rows[L.diagonal[t]] - base] += a[L.diagonal[t]];
        }
    } else {
        for (int e = 0; e < nnz; e++) {
            const int i = rows[e] - base;
            if (i == cols[e] - base && i >= 0 && i < n) {
                L.D[i] += a[e];
            }
        }
    }
    const bool unique = L.header[kAdjacencyUnique] != 0;
    auto merged_with_partner = [&](int leaf) {
        double v = 0.0;
        for (int t = L.ptr[leaf]; t < L.ptr[leaf + 1]; t++) {
            v += a[L.adj[2 * t + 1]];
        }
        return v;
    };

    Statistics st = statistics != nullptr ? *statistics : Statistics();
    st.n = n;
    st.nnz = nnz;
    st.ignored_entries = ignored;
    st.deferred = 0;
    st.two_by_two_pivots = 0;
    int negative = 0;
    double flops = 0.0;
    int nS = 0;
    for (int k = 0; k < n; k++) {
        L.aux[k] = -1;
        L.slot[k] = kUndecided;
        if (role[k] == kDense) {
            L.slot[k] = partner[k];
            nS++;
        }
    }
    const int static_dense = nS;
    // 1. Leaves: 1x1 pivots when they pass the threshold test; the others wait for their
    //    partner (a 2x2 pivot) or, next to a dense unknown, go to the dense block.
    for (int l = 0; l < n; l++) {
        if (role[l] != kLeaf) {
            continue;
        }
        const int j = partner[l];
        const double v = merged_with_partner(l), p = L.D[l];
        if (std::abs(p) > null_tolerance && p != 0.0 && std::abs(p) >= u * std::abs(v)) {
            L.slot[l] = kEliminated;
            L.D[j] -= v * v / p;
            negative += p < 0.0;
            flops += 1.0;
        } else if (role[j] == kIndependent) {
            L.slot[l] = kWeakLeaf;
            L.aux[j] = L.aux[j] == -1 ? l : -2;  // -2: more than one
        } else {
            L.slot[l] = nS++;
        }
    }
    // 2. Independent unknowns: their neighbours are dense or their own leaves.
    for (int k = 0; k < n; k++) {
        if (role[k] != kIndependent) {
            continue;
        }
        double cmax = 0.0;
        if (unique) {  // one triplet per dense neighbour: read in place
            for (int t = L.ptr[k]; t < L.dense_end[k]; t++) {
                cmax = std::max(cmax, std::abs(a[L.adj[2 * t + 1]]));
            }
        } else {
            for (int t = L.ptr[k]; t < L.dense_end[k]; t++) {
                L.G[L.adj[2 * t]] += a[L.adj[2 * t + 1]];
            }
            for (int t = L.ptr[k]; t < L.dense_end[k]; t++) {
                cmax = std::max(cmax, std::abs(L.G[L.adj[2 * t]]));
            }
            for (int t = L.ptr[k]; t < L.dense_end[k]; t++) {
                L.G[L.adj[2 * t]] = 0.0;
            }
        }
        const int weak = L.aux[k];
        if (weak == -1) {
            const double p = L.D[k];
            if (std::abs(p) > null_tolerance && p != 0.0 && std::abs(p) >= u * cmax) {
                L.slot[k] = kEliminated;
                negative += p < 0.0;
            } else {
                L.slot[k] = nS++;
            }
        } else if (weak >= 0) {
            const double pl = L.D[weak], pk = L.D[k], v = merged_with_partner(weak);
            const double det = pl * pk - v * v;
            const double scale = std::abs(pl * pk) + v * v;
            bool accept = det != 0.0 && std::abs(det) > 1e-14 * scale;
            double inv_ll = 0.0, inv_lk = 0.0, inv_kk = 0.0;
            if (accept) {
                inv_ll = pk / det;
                inv_lk = -v / det;
                inv_kk = pl / det;
                accept = u * cmax * std::max(std::abs(inv_lk), std::abs(inv_kk)) <= 1.0;
            }
            if (accept) {
                L.slot[weak] = kPairLeaf;
                L.slot[k] = kPairHead;
                L.D[weak] = inv_ll;
                L.E[k] = inv_lk;
                L.D[k] = inv_kk;
                negative += det < 0.0 ? 1 : (pl + pk < 0.0 ? 2 : 0);
                st.two_by_two_pivots++;
                flops += 6.0;
            } else {
                L.slot[weak] = nS++;
                L.slot[k] = nS++;
            }
        } else {
            for (int t = L.ptr[k]; t < L.ptr[k + 1]; t++) {
                const int nb = L.adj[2 * t];
                if (L.slot[nb] == kWeakLeaf) {
                    L.slot[nb] = nS++;
                }
            }
            L.slot[k] = nS++;
        }
    }
    st.deferred = nS - static_dense;
    if (nS > capacity) {
        return need(nS);
    }
    L = layout_of(n, nnz, items, nS, memory);
    for (int k = 0; k < n; k++) {
        if (L.slot[k] >= 0) {
            L.owner[L.slot[k]] = k;
        }
    }
    // 3. The dense block: its own entries, then each eliminated column's update.
    // Nothing deferred: the dense block's unknowns are the analysis' dense ones, in their
    // order, and every other unknown is eliminated (the neighbours' dense prefixes suffice).
    const bool static_block = nS == static_dense;
    double* S = L.S;
    std::fill(S, S + static_cast<long>(nS) * nS, 0.0);
    for (int s = 0; s < nS; s++) {
        const int k = L.owner[s];
        S[s + static_cast<long>(s) * nS] += L.D[k];
        const int end = static_block ? L.dense_end[k] : L.ptr[k + 1];
        for (int t = L.ptr[k]; t < end; t++) {
            const int sa = L.slot[L.adj[2 * t]];
            if (static_block && sa >= s) {
                break;  // the dense neighbours come by dense row
            }
            if (sa >= 0 && sa < s) {
                S[s + static_cast<long>(sa) * nS] += a[L.adj[2 * t + 1]];
            }
        }
    }
    KroneckerGroup kronecker;
    for (int k = 0; k < n; k++) {
        if (role[k] != kIndependent || L.slot[k] >= 0) {
            continue;
        }
        const double coefficient = L.slot[k] == kEliminated ? 1.0 / L.D[k] : L.D[k];
        int d = 0;
        if (static_block && unique) {
            // The dense neighbours in place: by dense row, one triplet each.
            for (int t = L.ptr[k]; t < L.dense_end[k]; t++) {
                const double value = a[L.adj[2 * t + 1]];
                // Zeros left out, as by the gather: a structural zero (the duration's entry
                // in a path row) would break the Kronecker runs.
                if (value != 0.0) {
                    L.list[d] = L.slot[L.adj[2 * t]];
                    L.V[d++] = value;
                }
            }
        } else {
            d = gather_dense_column(k, L, a);
        }
        if (kronecker.add(L.list, L.V, d, coefficient, S, nS, flops)) {
            continue;
        }
        for (int t1 = 0; t1 < d; t1++) {
            double* column = S + static_cast<long>(L.list[t1]) * nS;
            const double w = coefficient * L.V[t1];
            for (int t2 = t1; t2 < d; t2++) {
                column[L.list[t2]] -= w * L.V[t2];
            }
        }
        flops += 0.5 * d * (d + 1.0);
    }
    kronecker.flush(S, nS, flops);
    st.kronecker_rows = kronecker.rows;
    // 4. Bunch-Kaufman on the dense block; its D gives the rest of the inertia.
    bool singular = false;
    if (nS > 0) {
        const int lwork = kDenseWorkPerColumn * nS;
        int info = 0;
        dsytrf_("L", &nS, S, &nS, L.ipiv, L.work, &lwork, &info, 1);
        if (info < 0) {
            throw RaptorError("KktSolver: dsytrf rejected argument " + std::to_string(-info));
        }
        singular = info > 0;
        for (int s = 0; s < nS && !singular; s++) {
            const double d11 = S[s + static_cast<long>(s) * nS];
            if (L.ipiv[s] > 0) {
                singular = std::abs(d11) <= null_tolerance || d11 == 0.0;
                negative += d11 < 0.0;
            } else {
                const double d21 = S[s + 1 + static_cast<long>(s) * nS];
                const double d22 = S[s + 1 + static_cast<long>(s + 1) * nS];
                const double det = d11 * d22 - d21 * d21;
                singular = det == 0.0;
                negative += det < 0.0 ? 1 : (d11 + d22 < 0.0 ? 2 : 0);
                s++;
            }
        }
        flops += static_cast<double>(nS) * nS * nS / 3.0;
    }
    L.header[0] = singular ? 0 : kMagic;
    L.header[1] = nS;
    L.header[2] = items;
    L.header[3] = negative;
    L.header[4] = n;
    L.header[5] = nnz;
    L.header[kFactorStaticDense] = static_dense;
    st.dense_size = nS;
    st.negative_eigenvalues = negative;
    st.flops = flops;
    if (statistics != nullptr) {
        *statistics = st;
    }
    return singular ? Status::Singular : Status::Success;
}

void KktSolver::solve_in(int n, const Memory& memory, double* x, double* work) {
    if (memory.integer[0] != kMagic || memory.integer[4] != n) {
        throw RaptorError("KktSolver::solve: no factorization of this matrix to solve with");
    }
    const int nS = memory.integer[1], items = memory.integer[2], nnz = memory.integer[5];
    const Layout L = layout_of(n, nnz, items, nS, memory);
    // Nothing deferred: an eliminated unknown's dense neighbours are its dense prefix.
    const bool static_block = nS == memory.integer[kFactorStaticDense];
    const int* role = L.role;
    const int* partner = L.partner;
    const double* a = L.values;
    auto partner_value = [&](int leaf) {
        double v = 0.0;
        for (int t = L.ptr[leaf]; t < L.ptr[leaf + 1]; t++) {
            v += a[L.adj[2 * t + 1]];
        }
        return v;
    };
    // Forward: L y = b, in the elimination order (leaves, independent unknowns, dense block).
    for (int l = 0; l < n; l++) {
        if (role[l] == kLeaf && L.slot[l] == kEliminated) {
            x[partner[l]] -= partner_value(l) / L.D[l] * x[l];
        }
    }
    for (int k = 0; k < n; k++) {
        if (role[k] != kIndependent || L.slot[k] >= 0) {
            continue;
        }
        const double t =
            L.slot[k] == kEliminated ? x[k] / L.D[k] : L.E[k] * x[L.aux[k]] + L.D[k] * x[k];
        if (static_block) {
            for (int i = L.ptr[k]; i < L.dense_end[k]; i++) {
                x[L.adj[2 * i]] -= a[L.adj[2 * i + 1]] * t;
            }
            continue;
        }
        for (int i = L.ptr[k]; i < L.ptr[k + 1]; i++) {
            const int nb = L.adj[2 * i];
            if (L.slot[nb] >= 0) {
                x[nb] -= a[L.adj[2 * i + 1]] * t;
            }
        }
    }
    if (nS > 0) {
        for (int s = 0; s < nS; s++) {
            work[s] = x[L.owner[s]];
        }
        const int one = 1;
        int info = 0;
        dsytrs_("L", &nS, &one, L.S, &nS, L.ipiv, work, &nS, &info, 1);
        for (int s = 0; s < nS; s++) {
            x[L.owner[s]] = work[s];
        }
    }
    // Backward: D^-1 and L^T, in reverse order.
    for (int k = 0; k < n; k++) {
        if (role[k] != kIndependent || L.slot[k] >= 0) {
            continue;
        }
        double r = x[k];
        if (static_block) {
            for (int i = L.ptr[k]; i < L.dense_end[k]; i++) {
                r -= a[L.adj[2 * i + 1]] * x[L.adj[2 * i]];
            }
        } else {
            for (int i = L.ptr[k]; i < L.ptr[k + 1]; i++) {
                const int nb = L.adj[2 * i];
                if (L.slot[nb] >= 0) {
                    r -= a[L.adj[2 * i + 1]] * x[nb];
                }
            }
        }
        if (L.slot[k] == kEliminated) {
            x[k] = r / L.D[k];
        } else {
            const int leaf = L.aux[k];
            const double y_leaf = x[leaf];
            x[leaf] = L.D[leaf] * y_leaf + L.E[k] * r;
            x[k] = L.E[k] * y_leaf + L.D[k] * r;
        }
    }
    for (int l = 0; l < n; l++) {
        if (role[l] == kLeaf && L.slot[l] == kEliminated) {
            x[l] = (x[l] - partner_value(l) * x[partner[l]]) / L.D[l];
        }
    }
}

void KktSolver::analyse(int n, const std::vector<int>& rows, const std::vector<int>& cols,
                        int index_base) {
    if (n < 0 || rows.size() != cols.size()) {
        throw RaptorError("KktSolver::analyse: n = " + std::to_string(n) + ", " +
                          std::to_string(rows.size()) + " rows and " + std::to_string(cols.size()) +
                          " columns");
    }
    n_ = n;
    rows_ = rows;
    cols_ = cols;
    index_base_ = index_base;
    keep_.assign(3 * static_cast<size_t>(n), 0);
    std::vector<int> scratch(n + 1 + 2 * rows.size()), marks(2 * static_cast<size_t>(n) + 1);
    statistics_ = analyse_structure(n, static_cast<int>(rows.size()), rows.data(), cols.data(),
                                    index_base, keep_.data(), scratch.data(), marks.data());
    const int off = statistics_.off_diagonal;
    const int dense = suggested_dense_size(statistics_);
    real_.assign(required_real(n, static_cast<int>(rows.size()), dense), 0.0);
    integer_.assign(required_integer(n, off, dense), 0);
    work_.assign(std::max(n, 1), 0.0);  // the dense block's order is at most n
    factorized_ = false;
}

KktSolver::Status KktSolver::factorize(const double* values, double pivot_tolerance,
                                       double null_pivot_tolerance) {
    const int nnz = static_cast<int>(rows_.size());
    for (;;) {
        std::copy(values, values + nnz, real_.begin());
        const Memory memory{keep_.data(), real_.data(), static_cast<long>(real_.size()),
                            integer_.data(), static_cast<long>(integer_.size())};
        long needed_real = 0, needed_integer = 0;
        const Status status =
            factorize_in(n_, nnz, rows_.data(), cols_.data(), index_base_, memory, pivot_tolerance,
                         null_pivot_tolerance, &statistics_, &needed_real, &needed_integer);
        if (status != Status::NeedMoreMemory) {
            factorized_ = status == Status::Success;
            return status;
        }
        real_.resize(needed_real);
        integer_.resize(needed_integer);
    }
}

void KktSolver::solve(double* rhs) {
    if (!factorized_) {
        throw RaptorError("KktSolver::solve: call factorize first (and it must succeed)");
    }
    const Memory memory{keep_.data(), real_.data(), static_cast<long>(real_.size()),
                        integer_.data(), static_cast<long>(integer_.size())};
    solve_in(n_, memory, rhs, work_.data());
}

}  // namespace RAPTOR
