#include "methods/texture/running_moments.h"

#include <cmath>

namespace stenomap::texture {

void RunningMoments::add(double x) {
  RunningMoments one;
  one.n = 1;
  one.mean = x;
  *this = merge(*this, one);
}

double RunningMoments::skewness() const {
  double var = population_variance();
  if (var <= 0) return 0.0;
  return (m3 / n) / std::pow(var, 1.5);
}

double RunningMoments::kurtosis() const {
  double var = population_variance();
  if (var <= 0) return 3.0;
  return (m4 / n) / (var * var);
}

// With d = mean_b - mean_a and n = n_a + n_b:
//   M2 = M2a + M2b + d^2 na nb / n
//   M3 = M3a + M3b + d^3 na nb (na - nb) / n^2 + 3 d (na M2b - nb M2a) / n
//   M4 = M4a + M4b + d^4 na nb (na^2 - na nb + nb^2) / n^3
//        + 6 d^2 (na^2 M2b + nb^2 M2a) / n^2 + 4 d (na M3b - nb M3a) / n
RunningMoments merge(const RunningMoments& a, const RunningMoments& b) {
  if (a.n == 0) return b;
  if (b.n == 0) return a;
  RunningMoments r;
  double na = a.n, nb = b.n, n = na + nb;
  double d = b.mean - a.mean, d2 = d * d;
  r.n = n;
  r.mean = a.mean + d * nb / n;
  r.m2 = a.m2 + b.m2 + d2 * na * nb / n;
  r.m3 = a.m3 + b.m3 + d2 * d * na * nb * (na - nb) / (n * n) + 3 * d * (na * b.m2 - nb * a.m2) / n;
  r.m4 = a.m4 + b.m4 + d2 * d2 * na * nb * (na * na - na * nb + nb * nb) / (n * n * n) +
         6 * d2 * (na * na * b.m2 + nb * nb * a.m2) / (n * n) + 4 * d * (na * b.m3 - nb * a.m3) / n;
  return r;
}

// Central moments from raw moments about `shift`: with mu = s1/n (the mean offset),
//   M2 = s2 - n mu^2, M3 = s3 - 3 mu s2 + 2 n mu^3, M4 = s4 - 4 mu s3 + 6 mu^2 s2 - 3 n mu^4.
RunningMoments moments_from_power_sums(double n, double shift, double s1, double s2, double s3, double s4) {
  RunningMoments r;
  if (n <= 0) return r;
  double mu = s1 / n, mu2 = mu * mu;
  r.n = n;
  r.mean = shift + mu;
  r.m2 = std::max(0.0, s2 - n * mu2);
  r.m3 = s3 - 3 * mu * s2 + 2 * n * mu2 * mu;
  r.m4 = std::max(0.0, s4 - 4 * mu * s3 + 6 * mu2 * s2 - 3 * n * mu2 * mu2);
  return r;
}

}  // namespace stenomap::texture
