#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <random>

#include "methods/hessian/symmetric_eigen3.h"

using namespace stenomap;

namespace {
// The iterative peer: Eigen's QL-based SelfAdjointEigenSolver, sorted descending.
std::array<double, 3> iterative(const Eigen::Matrix3d& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m, Eigen::EigenvaluesOnly);
  auto v = es.eigenvalues();
  return {v[2], v[1], v[0]};
}
void check_against_peer(const Eigen::Matrix3d& m) {
  auto a = symmetric_eigenvalues(m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(0, 2), m(1, 2));
  auto b = iterative(m);
  const double scale = std::max(1e-300, m.norm());
  INFO(m);
  CHECK(a[0] >= a[1]);
  CHECK(a[1] >= a[2]);
  // The trigonometric method loses ~sqrt(eps) relative accuracy at exactly repeated
  // roots (acos near +-1); 1e-7 is below the float32 resolution the fields are stored in.
  for (int i = 0; i < 3; ++i) CHECK(std::abs(a[i] - b[i]) <= 1e-7 * scale);
}
Eigen::Matrix3d rotated(const Eigen::Vector3d& eig, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Matrix3d q = Eigen::Matrix3d::NullaryExpr([&](Eigen::Index, Eigen::Index) { return n(rng); });
  Eigen::HouseholderQR<Eigen::Matrix3d> qr(q);
  Eigen::Matrix3d r = qr.householderQ();
  return r * eig.asDiagonal() * r.transpose();
}
}  // namespace

TEST_CASE("analytic eigenvalues agree with an iterative solver on random symmetric matrices", "[hessian][eigen]") {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n(0, 1);
  for (int i = 0; i < 2000; ++i) {
    Eigen::Matrix3d a = Eigen::Matrix3d::NullaryExpr([&](Eigen::Index, Eigen::Index) { return n(rng); });
    check_against_peer(a + a.transpose());
  }
}

TEST_CASE("analytic eigenvalues stay accurate for repeated and near-repeated roots", "[hessian][eigen]") {
  std::mt19937_64 rng(7);
  for (double eps : {0.0, 1e-12, 1e-8, 1e-5, 1e-3}) {
    INFO("eps " << eps);
    check_against_peer(rotated({-1.0, -1.0 + eps, 0.5}, rng));  // l2 ~ l3: a perfect tube
    check_against_peer(rotated({0.3, 0.3 + eps, 0.3 - eps}, rng));  // triple root: a blob
    check_against_peer(rotated({1e-4, -2.0, -2.0 - eps}, rng));
  }
  auto z = symmetric_eigenvalues(0, 0, 0, 0, 0, 0);
  for (double l : z) CHECK(std::abs(l) < 1e-100);
  auto d = symmetric_eigenvalues(3, -1, 2, 0, 0, 0);
  CHECK(d[0] == Approx(3));
  CHECK(d[1] == Approx(2));
  CHECK(d[2] == Approx(-1));
}
