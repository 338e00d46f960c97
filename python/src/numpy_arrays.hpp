#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace birp::python {

// numpy in and out. Python holds samples time-major (n rows of `width` values); the library holds
// them as columns. Any float or integer dtype, any memory order and any strides are accepted (the
// values are copied); other dtypes and shapes raise TypeError/ValueError naming the argument.

// An (n, width) array as the width x n matrix of its rows; min_rows rows at least.
[[nodiscard]] Eigen::MatrixXd columns_from(const pybind11::handle& object, const std::string& name,
                                           Eigen::Index width, Eigen::Index min_rows = 1);
// A (size,) array.
[[nodiscard]] Eigen::VectorXd vector_from(const pybind11::handle& object, const std::string& name,
                                          Eigen::Index size);
// An (n,) array of any length.
[[nodiscard]] Eigen::VectorXd any_vector_from(const pybind11::handle& object,
                                              const std::string& name);

// An (n, 4) array of quaternions, each row x, y, z, w, for exactly n samples (not normalised:
// the library checks their norms).
[[nodiscard]] std::vector<Eigen::Quaterniond> quaternions_from(const pybind11::handle& object,
                                                               const std::string& name,
                                                               Eigen::Index n);

// `value` unless it is NaN or infinite (ValueError naming it): a float argument the library would
// otherwise compare its way past.
[[nodiscard]] double finite_number(double value, const std::string& name);

// The width x n matrix as an (n, width) float64 array, and a vector as a 1-D one.
[[nodiscard]] pybind11::array_t<double> rows_of(const Eigen::MatrixXd& columns);
[[nodiscard]] pybind11::array_t<double> array_of(const Eigen::VectorXd& v);
// Quaternions as an (n, 4) array, each row x, y, z, w.
[[nodiscard]] pybind11::array_t<double> quaternion_rows(const std::vector<Eigen::Quaterniond>& q);

}  // namespace birp::python
