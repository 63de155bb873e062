#include "methods/texture/similarity_tests.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace stenomap::texture {

namespace {
constexpr int kTabulatedDegrees = 2048;  // beyond this t is the normal quantile to 1e-4
}

JarqueBeraTest::JarqueBeraTest(double alpha) : critical_(-2.0 * std::log(alpha)) {}

double JarqueBeraTest::statistic(const RunningMoments& m) {
  if (m.population_variance() <= 0) return 0.0;
  double s = m.skewness(), k = m.kurtosis() - 3.0;
  return m.n / 6.0 * (s * s + k * k / 4.0);
}

WelchTest::WelchTest(double alpha) : critical_(kTabulatedDegrees + 1, 0.0) {
  for (int nu = 1; nu <= kTabulatedDegrees; ++nu)
    critical_[nu] = boost::math::quantile(boost::math::students_t(nu), 1.0 - alpha / 2.0);
  critical_[0] = critical_[1];
}

double WelchTest::critical(double nu) const {
  int i = static_cast<int>(std::clamp(std::floor(nu), 1.0, double(kTabulatedDegrees)));
  return critical_[i];
}

bool WelchTest::same_mean(const RunningMoments& a, const RunningMoments& b) const {
  double va = a.variance() / a.n, vb = b.variance() / b.n, v = va + vb;
  double diff = std::abs(a.mean - b.mean);
  if (v <= 1e-12 * (1.0 + a.mean * a.mean + b.mean * b.mean)) return diff <= 1e-9 * (1.0 + std::abs(a.mean));
  double t = diff / std::sqrt(v);
  double denom = (a.n > 1 ? va * va / (a.n - 1) : 0.0) + (b.n > 1 ? vb * vb / (b.n - 1) : 0.0);
  double nu = denom > 0 ? v * v / denom : 1.0;
  return t <= critical(nu);
}

}  // namespace stenomap::texture
