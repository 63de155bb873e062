#pragma once
// The two tests of a growing step (§4.2, Figure 4.2): Jarque-Bera normality of the
// hull and Welch's t-test of the hull against the sphere. Critical values are
// precomputed once per significance level, so a test is a few flops.
#include <array>
#include <vector>

#include "methods/texture/running_moments.h"

namespace stenomap::texture {

// Jarque-Bera [70]: JB = n/6 (S^2 + (K - 3)^2 / 4), chi-squared with 2 degrees of
// freedom under normality, so P(JB > x) = exp(-x/2): normal at level alpha unless
// JB > -2 ln(alpha). A constant sample counts as normal.
class JarqueBeraTest {
 public:
  explicit JarqueBeraTest(double alpha);
  static double statistic(const RunningMoments& m);
  bool normal(const RunningMoments& m) const { return statistic(m) <= critical_; }
  double critical() const { return critical_; }

 private:
  double critical_;
};

// Welch's t-test [71]: t = (mu_a - mu_b) / sqrt(s_a^2/n_a + s_b^2/n_b) with
// nu = (s_a^2/n_a + s_b^2/n_b)^2 / ((s_a^2/n_a)^2/(n_a-1) + (s_b^2/n_b)^2/(n_b-1));
// the means are equal at level alpha (two-sided) unless |t| > t_{1-alpha/2, nu}.
// The critical value is tabulated for integer nu (rounded down, the conservative side).
// Two constant samples are the same material exactly when their means are equal.
class WelchTest {
 public:
  explicit WelchTest(double alpha);
  bool same_mean(const RunningMoments& a, const RunningMoments& b) const;
  double critical(double nu) const;

 private:
  std::vector<double> critical_;  // index: floor(nu), 1..size-1
};

}  // namespace stenomap::texture
