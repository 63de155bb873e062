#pragma once
// Running central moments (n, mean, M2, M3, M4) of a sample, with the exact merge of
// two samples (Pébay 2008, "Formulas for robust, one-pass parallel computation of
// covariances and arbitrary-order statistical moments"). The adaptive growing of §4.2
// keeps these for the sphere and merges each accepted hull into it.
#include <cstdint>

namespace stenomap::texture {

struct RunningMoments {
  double n = 0, mean = 0, m2 = 0, m3 = 0, m4 = 0;  // m_k = sum (x - mean)^k

  void add(double x);
  double variance() const { return n > 1 ? m2 / (n - 1) : 0.0; }  // sample variance
  double population_variance() const { return n > 0 ? m2 / n : 0.0; }
  double skewness() const;  // m3/n / (m2/n)^(3/2); 0 for a constant sample
  double kurtosis() const;  // m4/n / (m2/n)^2 (not excess); 3 for a constant sample
};

// The moments of the union of two disjoint samples (Pébay 2008, eqs. 2.1-2.4).
RunningMoments merge(const RunningMoments& a, const RunningMoments& b);

// Moments from power sums of x - shift (s_k = sum (x - shift)^k), the fast way to
// accumulate a hull: shifting by a nearby value keeps the sums well conditioned.
RunningMoments moments_from_power_sums(double n, double shift, double s1, double s2, double s3, double s4);

}  // namespace stenomap::texture
