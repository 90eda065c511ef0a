#include "ndacatch/util/check.hpp"

#include <cmath>
#include <stdexcept>

namespace ndacatch::check {

std::string dims(const Eigen::Ref<const Eigen::MatrixXd>& a) {
  return "(" + std::to_string(a.rows()) + " x " + std::to_string(a.cols()) + ")";
}

void finite(const Eigen::Ref<const Eigen::MatrixXd>& a, const char* name) {
  if (!a.allFinite())
    throw std::invalid_argument(std::string(name) + " contains NaN or infinite values");
}

void shape(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::Index rows,
           Eigen::Index cols, const char* name) {
  const bool ok = (rows < 0 || a.rows() == rows) && (cols < 0 || a.cols() == cols);
  if (ok) return;
  const auto want = [](Eigen::Index n) { return n < 0 ? std::string("any") : std::to_string(n); };
  throw std::invalid_argument(std::string(name) + " must be (" + want(rows) + " x " +
                              want(cols) + "), got " + dims(a));
}

void nonempty(const Eigen::Ref<const Eigen::MatrixXd>& a, const char* name) {
  if (a.rows() == 0 || a.cols() == 0)
    throw std::invalid_argument(std::string(name) + " is empty " + dims(a));
}

void tolerance(double rtol, const char* name) {
  if (!std::isfinite(rtol) || rtol <= 0.0 || rtol >= 1.0)
    throw std::invalid_argument(std::string(name) + " must be in (0, 1), got " +
                                std::to_string(rtol));
}

void positive(double x, const char* name) {
  if (!(std::isfinite(x) && x > 0))
    throw std::invalid_argument(std::string(name) + " must be finite and > 0, got " + std::to_string(x));
}

void nonnegative(double x, const char* name) {
  if (!(std::isfinite(x) && x >= 0))
    throw std::invalid_argument(std::string(name) + " must be finite and >= 0, got " + std::to_string(x));
}

}  // namespace ndacatch::check
