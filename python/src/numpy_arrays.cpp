#include "numpy_arrays.hpp"

#include <cmath>
#include <pybind11/stl.h>

namespace birp::python {

namespace py = pybind11;

namespace {

using DoubleArray = py::array_t<double, py::array::forcecast>;

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    text.append(i == 0 ? "" : ", ").append(std::to_string(a.shape(i)));
  return text.append(a.ndim() == 1 ? ",)" : ")");
}

// Numbers only: a complex, string or object array would lose or invent values in a cast.
DoubleArray numbers(const py::handle& object, const std::string& name) {
  if (py::isinstance<py::array>(object)) {
    const char kind = py::reinterpret_borrow<py::array>(object).dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
      throw py::type_error(name + ": expected real numbers, got an array of dtype kind '" +
                           std::string(1, kind) + "'");
    }
  }
  DoubleArray a = DoubleArray::ensure(object);
  if (!a) {
    PyErr_Clear();
    throw py::type_error(name + ": expected an array of numbers");
  }
  return a;
}

}  // namespace

Eigen::MatrixXd columns_from(const py::handle& object, const std::string& name, Eigen::Index width,
                             Eigen::Index min_rows) {
  const DoubleArray a = numbers(object, name);
  if (a.ndim() != 2 || a.shape(1) != width || a.shape(0) < min_rows) {
    throw py::value_error(name + ": expected shape (n, " + std::to_string(width) +
                          ") with n >= " + std::to_string(min_rows) + ", got " + shape_text(a));
  }
  const auto view = a.unchecked<2>();
  Eigen::MatrixXd out(width, a.shape(0));
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < width; ++j)
      out(j, i) = view(i, j);
  return out;
}

std::vector<Eigen::Quaterniond> quaternions_from(const py::handle& object, const std::string& name,
                                                 Eigen::Index n) {
  const Eigen::MatrixXd q = columns_from(object, name, 4);
  if (q.cols() != n) {
    throw py::value_error(name + ": " + std::to_string(q.cols()) + " quaternions for " +
                          std::to_string(n) + " samples");
  }
  std::vector<Eigen::Quaterniond> out;
  out.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    out.emplace_back(q(3, i), q(0, i), q(1, i), q(2, i));
  return out;
}

Eigen::VectorXd any_vector_from(const py::handle& object, const std::string& name) {
  const DoubleArray a = numbers(object, name);
  if (a.ndim() != 1) {
    throw py::value_error(name + ": expected a 1-D array, got shape " + shape_text(a));
  }
  const auto view = a.unchecked<1>();
  Eigen::VectorXd out(a.shape(0));
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    out[i] = view(i);
  return out;
}

Eigen::VectorXd vector_from(const py::handle& object, const std::string& name, Eigen::Index size) {
  Eigen::VectorXd v = any_vector_from(object, name);
  if (v.size() != size) {
    throw py::value_error(name + ": expected shape (" + std::to_string(size) + ",), got (" +
                          std::to_string(v.size()) + ",)");
  }
  return v;
}

double finite_number(double value, const std::string& name) {
  if (!std::isfinite(value)) throw py::value_error(name + " must be a finite number");
  return value;
}

py::array_t<double> rows_of(const Eigen::MatrixXd& columns) {
  py::array_t<double> out({columns.cols(), columns.rows()});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < columns.cols(); ++i)
    for (Eigen::Index j = 0; j < columns.rows(); ++j)
      view(i, j) = columns(j, i);
  return out;
}

py::array_t<double> array_of(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> quaternion_rows(const std::vector<Eigen::Quaterniond>& q) {
  Eigen::MatrixXd columns(4, static_cast<Eigen::Index>(q.size()));
  for (std::size_t i = 0; i < q.size(); ++i)
    columns.col(static_cast<Eigen::Index>(i)) = q[i].coeffs();  // x, y, z, w
  return rows_of(columns);
}

}  // namespace birp::python
