// Blocks written in Python: a C++ Constraints / Costs that calls the Python object's methods.
#ifndef RAPTOR_PYTHON_BIND_BLOCKS_H
#define RAPTOR_PYTHON_BIND_BLOCKS_H

#include <exception>

#include "Convert.h"

namespace RAPTOR {
namespace python {

/// The first Python exception raised by a Python block on this thread since the last take:
/// solve() stops Ipopt at its next iteration when one is pending and re-raises it.
void record_python_error();
std::exception_ptr take_python_error();
bool python_error_pending();

/// Rows from a Python object with value(z) -> (m,), jacobian(z) -> (m, L),
/// hessian(z, lam) -> (L, L) (the lam-weighted sum of the rows' Hessians) and
/// bounds() -> (lower, upper). Its Jacobian pattern is dense unless `pattern` lists the
/// (row, column) nonzeros. Slower than a C++ block: every call crosses into Python.
class PythonConstraint : public Constraints {
  public:
    /// self: the Python object, borrowed: the Python side (raptor.Constraint) owns this block
    /// and the problem keeps both alive.
    PythonConstraint(py::handle self, std::string name, int m, int varLength,
                     const std::vector<std::pair<int, int>>& pattern);
    void weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) override;
    /// The Python object's on_grid(grid) (a raptor.Regrid, valid during the call) when it has
    /// one: a new raptor.Constraint or a C++ block; None or no method: nullptr (not verified).
    std::shared_ptr<Constraints> on_grid(Regrid& grid) const override;
    /// The Python object's row_instance(k) / row_description(k) when it has them (where the
    /// fine-grid check places a failing row in time, what it says of it), else the base's.
    int row_instance(int k) const override;
    std::string row_description(int k) const override;

    /// Owns the Python object of a block made by on_grid (nobody else does).
    std::shared_ptr<py::object> owner;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;
    void fill_bounds() override;

  private:
    py::handle self_;
};

/// A cost from a Python object with value(z) -> float, gradient(z) -> (L,), hessian(z) -> (L, L).
class PythonCost : public Costs {
  public:
    PythonCost(py::handle self, std::string name, int varLength);
    /// As PythonConstraint::on_grid (a repair keeps the cost as it is without it).
    std::shared_ptr<Costs> on_grid(Regrid& grid) const override;

    std::shared_ptr<py::object> owner;

  protected:
    void evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) override;

  private:
    py::handle self_;
};

}  // namespace python
}  // namespace RAPTOR

#endif
