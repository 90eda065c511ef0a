// Input validation shared by every public function: each failure throws
// std::invalid_argument naming the argument (Python sees ValueError).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

namespace ndacatch::check {

// Throws unless every entry is finite.
void finite(const Eigen::Ref<const Eigen::MatrixXd>& a, const char* name);

// Throws unless `a` has `rows` rows (-1: any) and `cols` columns (-1: any).
void shape(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::Index rows,
           Eigen::Index cols, const char* name);

// Throws unless `a` has at least one row and one column.
void nonempty(const Eigen::Ref<const Eigen::MatrixXd>& a, const char* name);

// "(r x c)", for messages.
std::string dims(const Eigen::Ref<const Eigen::MatrixXd>& a);

// Throws unless rtol is finite and in (0, 1).
void tolerance(double rtol, const char* name);

// Named scalar and 3-vector checks, each throwing "<name> must be ...". The
// name is a string, or any object whose str() builds it: built only on
// failure, for checks that run every frame.
[[noreturn]] void fail(const std::string& name, const std::string& what);
inline std::string name_of(const std::string& name) { return name; }
inline std::string name_of(const char* name) { return name; }
template <class Name>
auto name_of(const Name& name) -> decltype(name.str()) { return name.str(); }

// A bound as messages print it: 0.005, 10, 1e+04.
std::string bound(double x);

template <class Name>
void number(double x, const Name& name) {  // finite
  if (!std::isfinite(x)) fail(name_of(name), "must be finite");
}
template <class Name>
void positive(double x, const Name& name) {  // finite and > 0
  if (!(std::isfinite(x) && x > 0)) fail(name_of(name), "must be finite and > 0, got " + std::to_string(x));
}
template <class Name>
void nonnegative(double x, const Name& name) {  // finite and >= 0
  if (!(std::isfinite(x) && x >= 0)) fail(name_of(name), "must be finite and >= 0, got " + std::to_string(x));
}
template <class Name>
void in_closed(double x, double lo, double hi, const Name& name, const std::string& unit = "") {  // [lo, hi]
  if (!(x >= lo && x <= hi)) fail(name_of(name), "must be in [" + bound(lo) + ", " + bound(hi) + "]" + unit);
}
template <class Name>
void in_open_closed(double x, double lo, double hi, const Name& name, const std::string& unit = "") {  // (lo, hi]
  if (!(x > lo && x <= hi)) fail(name_of(name), "must be in (" + bound(lo) + ", " + bound(hi) + "]" + unit);
}
template <class Name>
void finite3(const Eigen::Vector3d& v, const Name& name) {
  if (!v.allFinite()) fail(name_of(name), "contains NaN or infinite values");
}
// Finite, with a norm of at most `max` (unit: " m", " m/s", ...).
template <class Name>
void magnitude_at_most(const Eigen::Vector3d& v, double max, const Name& name, const std::string& unit) {
  finite3(v, name);
  if (!(v.norm() <= max)) fail(name_of(name), "must be at most " + bound(max) + unit + " in magnitude");
}

}  // namespace ndacatch::check
