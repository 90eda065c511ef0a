// Input validation shared by every public function: each failure throws
// std::invalid_argument naming the argument (Python sees ValueError).
#pragma once

#include <Eigen/Core>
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

// Throws "<name> must be finite and > 0, got <x>" unless x is.
void positive(double x, const char* name);

// Throws "<name> must be finite and >= 0, got <x>" unless x is.
void nonnegative(double x, const char* name);

}  // namespace ndacatch::check
