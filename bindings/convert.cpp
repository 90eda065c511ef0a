#include "convert.hpp"

#include <cmath>
#include <limits>

namespace ndacatch::py_convert {

Eigen::MatrixXd matrix(const py::handle& obj, const char* name, int ndim, Eigen::Index rows,
                       Eigen::Index cols) {
  const std::string n(name);
  if (obj.is_none()) throw py::type_error(n + " must be an array, got None");
  py::array arr = py::array::ensure(obj);
  if (!arr) throw py::type_error(n + " must be array-like of real numbers");
  const char kind = arr.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(n + " must hold real numbers (float or int), got dtype " +
                         std::string(py::str(arr.dtype())));
  if (arr.ndim() != ndim)
    throw py::value_error(n + " must be " + std::to_string(ndim) + "-D, got " +
                          std::to_string(arr.ndim()) + "-D");
  auto a = py::array_t<double, py::array::forcecast>::ensure(arr);
  if (!a) throw py::type_error(n + " cannot be converted to float64");
  const Eigen::Index r = a.shape(0), c = ndim == 2 ? a.shape(1) : 1;
  const auto want = [](Eigen::Index k) { return k < 0 ? std::string("any") : std::to_string(k); };
  if ((rows >= 0 && r != rows) || (cols >= 0 && ndim == 2 && c != cols)) {
    const std::string got = ndim == 2 ? "(" + std::to_string(r) + ", " + std::to_string(c) + ")"
                                      : "(" + std::to_string(r) + ",)";
    const std::string exp = ndim == 2 ? "(" + want(rows) + ", " + want(cols) + ")"
                                      : "(" + want(rows) + ",)";
    throw py::value_error(n + " must have shape " + exp + ", got " + got);
  }
  Eigen::MatrixXd m(r, c);
  if (ndim == 2) {
    auto u = a.unchecked<2>();
    for (Eigen::Index i = 0; i < r; ++i)
      for (Eigen::Index j = 0; j < c; ++j) m(i, j) = u(i, j);
  } else {
    auto u = a.unchecked<1>();
    for (Eigen::Index i = 0; i < r; ++i) m(i, 0) = u(i);
  }
  if (!m.allFinite()) throw py::value_error(n + " contains NaN or infinite values");
  return m;
}

Eigen::VectorXd vector(const py::handle& obj, const char* name, Eigen::Index n) {
  return matrix(obj, name, 1, n).col(0);
}

namespace {
ContactModel one_model(const py::handle& h) {
  if (py::isinstance<ContactModel>(h)) return h.cast<ContactModel>();
  if (py::isinstance<py::str>(h)) return contact_model_from_name(h.cast<std::string>());
  throw py::type_error("models entries must be ndacatch.ContactModel or a name, got " +
                       std::string(py::str(py::type::of(h).attr("__name__"))));
}
}  // namespace

std::vector<ContactModel> models(const py::handle& obj, Eigen::Index m) {
  if (py::isinstance<ContactModel>(obj) || py::isinstance<py::str>(obj))
    return std::vector<ContactModel>(static_cast<std::size_t>(m), one_model(obj));
  if (!py::isinstance<py::sequence>(obj))
    throw py::type_error("models must be a ContactModel, a name, or a sequence of them");
  std::vector<ContactModel> out;
  for (const auto& h : obj.cast<py::sequence>()) out.push_back(one_model(h));
  if (static_cast<Eigen::Index>(out.size()) != m)
    throw py::value_error("models has " + std::to_string(out.size()) + " entries for " +
                          std::to_string(m) + " contacts");
  return out;
}

double scalar(const py::handle& obj, const char* name) {
  const std::string n(name);
  if (py::isinstance<py::bool_>(obj) || !(py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj)
                                          || py::hasattr(obj, "__float__")))
    throw py::type_error(n + " must be a real number");
  double v;
  try {
    v = obj.cast<double>();  // e.g. a 1-element array has __float__ but does not cast
  } catch (const py::cast_error&) {
    throw py::type_error(n + " must be a real number, got " + std::string(py::str(py::type::of(obj).attr("__name__"))));
  }
  if (!std::isfinite(v)) throw py::value_error(n + " must be finite");
  return v;
}

int integer(const py::handle& obj, const std::string& name) {
  const bool is_int = py::isinstance<py::int_>(obj) ||
                      (py::hasattr(obj, "dtype") && py::hasattr(obj, "__index__") &&
                       std::string(py::str(obj.attr("dtype").attr("kind"))) == "i");
  if (py::isinstance<py::bool_>(obj) || !is_int) throw py::type_error(name + " must be an integer");
  const long long v = PyLong_AsLongLong(py::int_(py::reinterpret_borrow<py::object>(obj)).ptr());
  if (PyErr_Occurred() || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    PyErr_Clear();
    throw py::value_error(name + " is out of range");
  }
  return static_cast<int>(v);
}

bool boolean(const py::handle& obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj)) return obj.cast<bool>();
  if (py::hasattr(obj, "dtype") && std::string(py::str(obj.attr("dtype").attr("kind"))) == "b" &&
      py::len(obj.attr("shape")) == 0)
    return py::bool_(py::reinterpret_borrow<py::object>(obj));
  throw py::type_error(name + " must be a bool");
}

}  // namespace ndacatch::py_convert
