#include "ndacatch/grasp/jacobian.hpp"

#include <stdexcept>
#include <string>

#include "ndacatch/util/check.hpp"

namespace ndacatch {

Eigen::MatrixXd hand_jacobian(const std::vector<Eigen::MatrixXd>& finger_jacobians) {
  if (finger_jacobians.empty()) throw std::invalid_argument("finger_jacobians is empty");
  Eigen::Index rows = 0, cols = 0;
  for (std::size_t i = 0; i < finger_jacobians.size(); ++i) {
    const std::string name = "finger_jacobians[" + std::to_string(i) + "]";
    check::finite(finger_jacobians[i], name.c_str());
    rows += finger_jacobians[i].rows();
    cols += finger_jacobians[i].cols();
  }
  if (rows == 0 || cols == 0) throw std::invalid_argument("finger_jacobians are all empty");
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows, cols);
  Eigen::Index r = 0, c = 0;
  for (const auto& Ji : finger_jacobians) {
    J.block(r, c, Ji.rows(), Ji.cols()) = Ji;
    r += Ji.rows();
    c += Ji.cols();
  }
  return J;
}

Eigen::MatrixXd arm_hand_jacobian(const Eigen::Ref<const Eigen::MatrixXd>& J_hand,
                                  const Eigen::Ref<const Eigen::MatrixXd>& J_arm) {
  check::nonempty(J_hand, "J_hand");
  check::nonempty(J_arm, "J_arm");
  check::shape(J_arm, J_hand.rows(), -1, "J_arm");
  check::finite(J_hand, "J_hand");
  check::finite(J_arm, "J_arm");
  Eigen::MatrixXd J(J_hand.rows(), J_hand.cols() + J_arm.cols());
  J << J_hand, J_arm;
  return J;
}

Eigen::MatrixXd contact_jacobian(const Eigen::Matrix3d& R,
                                 const Eigen::Ref<const Eigen::MatrixXd>& Jp,
                                 const Eigen::Ref<const Eigen::MatrixXd>& Jw, int rows) {
  check::shape(Jp, 3, -1, "Jp");
  check::shape(Jw, 3, Jp.cols(), "Jw");
  if (rows != 1 && rows != 3 && rows != 4)
    throw std::invalid_argument("rows must be 1, 3 or 4, got " + std::to_string(rows));
  Eigen::MatrixXd Ji(rows, Jp.cols());
  const Eigen::MatrixXd lin = R.transpose() * Jp;
  Ji.topRows(std::min(rows, 3)) = lin.topRows(std::min(rows, 3));
  if (rows == 4) Ji.row(3) = R.col(0).transpose() * Jw;
  return Ji;
}

}  // namespace ndacatch
