// Conversions between RAPTOR's containers and NumPy arrays, shared by the binding files.
#ifndef RAPTOR_PYTHON_CONVERT_H
#define RAPTOR_PYTHON_CONVERT_H

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <vector>

#include "RAPTOR.h"

namespace RAPTOR {
namespace python {

namespace py = pybind11;
using Array = py::array_t<double>;

/// (count, n): row i is vectors(i).
template <typename Vectors>
Array stack_vectors(const Vectors& vectors, Eigen::Index count, Eigen::Index n) {
    Array out({static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(n)});
    auto view = out.mutable_unchecked<2>();
    for (Eigen::Index i = 0; i < count; i++) {
        for (Eigen::Index j = 0; j < n; j++) {
            view(i, j) = vectors[i](j);
        }
    }
    return out;
}

/// (count, rows, cols): slice i is matrices[i].
template <typename Matrices>
Array stack_matrices(const Matrices& matrices, Eigen::Index count, Eigen::Index rows,
                     Eigen::Index cols) {
    Array out({static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(rows),
               static_cast<py::ssize_t>(cols)});
    auto view = out.mutable_unchecked<3>();
    for (Eigen::Index i = 0; i < count; i++) {
        const MatX& M = matrices[i];
        for (Eigen::Index r = 0; r < rows; r++) {
            for (Eigen::Index c = 0; c < cols; c++) {
                view(i, r, c) = M(r, c);
            }
        }
    }
    return out;
}

inline Array stack(const std::vector<MatX>& matrices) {
    const Eigen::Index n = static_cast<Eigen::Index>(matrices.size());
    return stack_matrices(matrices, n, n > 0 ? matrices[0].rows() : 0,
                          n > 0 ? matrices[0].cols() : 0);
}

/// A 1-D array argument as a VecX. Not numbers, or not one-dimensional, is a TypeError naming
/// the argument and the shape it has (a wrong length is RAPTOR's RaptorError, which names the
/// argument and the expected size).
inline VecX vector_arg(const py::handle& value, const char* name) {
    const auto array = py::array_t<double, py::array::forcecast>::ensure(value);
    if (!array) {
        throw py::type_error(std::string(name) + ": expected a 1-D array of numbers, got " +
                             std::string(py::str(py::repr(value))).substr(0, 80));
    }
    if (array.ndim() != 1) {
        std::string shape = "(";
        for (py::ssize_t k = 0; k < array.ndim(); k++) {
            shape += (k ? ", " : "") + std::to_string(array.shape(k));
        }
        throw py::type_error(std::string(name) + ": expected a 1-D array, got shape " + shape +
                             (array.ndim() == 1 ? ",)" : ")"));
    }
    VecX out(array.shape(0));
    const auto view = array.unchecked<1>();
    for (py::ssize_t i = 0; i < array.shape(0); i++) {
        out(i) = view(i);
    }
    return out;
}

/// A pose from an optional translation (3) and rotation (3 x 3).
inline Transform make_transform(const std::optional<Eigen::Vector3d>& translation,
                                const std::optional<Eigen::Matrix3d>& rotation) {
    Transform X;
    if (translation) {
        X.p = *translation;
    }
    if (rotation) {
        X.R = *rotation;
    }
    return X;
}

/// A Python object with the fields given (types.SimpleNamespace), for results.
inline py::object name_space(const py::dict& fields) {
    return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

void bind_model(py::module_& m);
void bind_trajectories(py::module_& m);
void bind_blocks(py::module_& m);
void bind_problem(py::module_& m);
void bind_planning(py::module_& m);

}  // namespace python
}  // namespace RAPTOR

#endif
