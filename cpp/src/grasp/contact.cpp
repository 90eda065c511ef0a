#include "ndacatch/grasp/contact.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace ndacatch {

int contact_rows(ContactModel model, bool planar) {
  switch (model) {
    case ContactModel::Frictionless: return 1;
    case ContactModel::HardFinger: return planar ? 2 : 3;
    case ContactModel::SoftFinger: return planar ? 3 : 4;
  }
  throw std::invalid_argument("unknown contact model " + std::to_string(static_cast<int>(model)));
}

ContactModel contact_model_from_name(const std::string& name) {
  std::string s(name);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  if (s == "frictionless") return ContactModel::Frictionless;
  if (s == "hard_finger") return ContactModel::HardFinger;
  if (s == "soft_finger") return ContactModel::SoftFinger;
  throw std::invalid_argument("unknown contact model '" + name +
                              "' (expected frictionless, hard_finger or soft_finger)");
}

std::string contact_model_name(ContactModel model) {
  switch (model) {
    case ContactModel::Frictionless: return "frictionless";
    case ContactModel::HardFinger: return "hard_finger";
    case ContactModel::SoftFinger: return "soft_finger";
  }
  throw std::invalid_argument("unknown contact model " + std::to_string(static_cast<int>(model)));
}

Eigen::Matrix3d contact_frame(const Eigen::Vector3d& normal) {
  if (!normal.allFinite()) throw std::invalid_argument("normal contains NaN or infinite values");
  // stableNorm: the plain norm of (7.7e153, 7.7e153, 7.7e153) overflows to inf and the
  // frame came out all zeros.
  const double len = normal.stableNorm();
  if (!(len > 1e-12)) throw std::invalid_argument("normal has zero length");
  const Eigen::Vector3d x = normal / len;
  // Seed the tangent from the world axis least aligned with the normal, so
  // the cross product is never ill-conditioned.
  Eigen::Index k;
  x.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d a = Eigen::Vector3d::Unit(k);
  const Eigen::Vector3d y = a.cross(x).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);
  return R;
}

}  // namespace ndacatch
