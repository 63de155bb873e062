#pragma once
// Per-voxel measures of the sorted Hessian eigenvalues l1 >= l2 >= l3 (bright tubes:
// l2, l3 < 0), one short function per published formula. All are branch-light inline
// functions so the slab engine and the whole-field path share them.
#include <algorithm>
#include <cmath>

namespace stenomap {

// eq. 3.4: R_blob = |l1| / sqrt(|l2 l3|)
inline float r_blob(float l1, float l2, float l3) {
  const float d = std::sqrt(std::abs(l2 * l3));
  return d > 0.f ? std::abs(l1) / d : INFINITY;
}
// eq. 3.5: R_sheet = |l2| / |l3|
inline float r_sheet(float l2, float l3) { return l3 != 0.f ? std::abs(l2) / std::abs(l3) : 0.f; }
// eq. 3.6: R_noise = sqrt(l1^2 + l2^2 + l3^2)
inline float r_noise(float l1, float l2, float l3) { return std::sqrt(l1 * l1 + l2 * l2 + l3 * l3); }

// The eigenvalue sign condition of the line test (eq. 3.3).
enum class LineCondition {
  Published,     // l3 <= l2 <= l1 < 0, as printed
  CrossSection,  // l3 <= l2 < 0: only the cross-section must be bright-tube-like,
                 // and R_blob counts only a negative l1
};

// The thresholds of eq. 3.3. No defaults here: the declared parameters of the plugins
// (stenosis_map.h, vessel_pass_params) give every value.
struct LineThresholds {
  float t_blob = 0, t_sheet = 0, t_noise = 0, t_g = 0;
  bool gradient_test = false;  // G_l1 < T_G
  LineCondition condition = LineCondition::Published;
};

// eq. 3.3: SM_line = 1 iff the sign condition holds and R_blob < T_blob,
// R_sheet > T_sheet, R_noise > T_noise and (with the gradient test) G_l1 < T_G.
// With the cross-section condition, a positive l1 (an intensity dip along the tube,
// which is what a stenosis is) is not blob-like, so R_blob uses max(-l1, 0).
// (Written as a product of 0/1 factors, which GCC vectorises over voxels; the same
// tests joined by && or & it does not.)
inline float indicator(bool c) { return c ? 1.f : 0.f; }
inline bool is_line(float l1, float l2, float l3, float g, const LineThresholds& t) {
  const bool published = t.condition == LineCondition::Published;
  const float blob = r_blob(published ? l1 : std::min(l1, 0.f), l2, l3);
  return indicator(l2 < 0.f) * indicator(!published || l1 < 0.f) * indicator(blob < t.t_blob) *
             indicator(r_sheet(l2, l3) > t.t_sheet) * indicator(r_noise(l1, l2, l3) > t.t_noise) *
             indicator(!t.gradient_test || g < t.t_g) >
         0.f;
}

// How |l1| enters F_N (eq. 3.9).
enum class Lambda1Normalization {
  None,     // |l1| as printed: only meaningful if the eigenvalues are scaled so l1 ~ 1
  Norm,     // l1 / ||l||, in [0, 1]
  Lambda3,  // l1 / |l3|, can exceed 1
};

// No defaults here either: stenosis_pass_params declares them.
struct ConstrictionParams {
  float alpha = 0, beta = 0;
  Lambda1Normalization normalization = Lambda1Normalization::None;
  float t_noise = 0.f;  // a repair: M = 0 where R_noise < t_noise at the stenosis scale
};

// eq. 3.7-3.9: M = F_L * F_N if l1 > 0 and l3 <= l2 < 0, else 0, with
//   F_L = exp(-(1 - |l2|/|l3|)^2 / (2 alpha^2)),  F_N = exp(-(1 - n(l1))^2 / (2 beta^2)).
inline float constriction(float l1, float l2, float l3, const ConstrictionParams& p) {
  if (!(l1 > 0.f && l2 < 0.f) || r_noise(l1, l2, l3) < p.t_noise) return 0.f;
  const float fl_arg = 1.f - std::abs(l2) / std::abs(l3);
  float n = l1;
  if (p.normalization == Lambda1Normalization::Norm) n = l1 / r_noise(l1, l2, l3);
  else if (p.normalization == Lambda1Normalization::Lambda3) n = l1 / std::abs(l3);
  const float fn_arg = 1.f - n;
  return std::exp(-fl_arg * fl_arg / (2.f * p.alpha * p.alpha)) * std::exp(-fn_arg * fn_arg / (2.f * p.beta * p.beta));
}

// Frangi et al. 1998, bright tubes. With eigenvalues ordered by magnitude
// |a1| <= |a2| <= |a3|: V = 0 if a2 > 0 or a3 > 0, else
//   (1 - exp(-Ra^2 / 2alpha^2)) exp(-Rb^2 / 2beta^2) (1 - exp(-S^2 / 2c^2)),
//   Ra = |a2|/|a3|, Rb = |a1|/sqrt(|a2 a3|), S = sqrt(a1^2 + a2^2 + a3^2).
inline float frangi(float l1, float l2, float l3, float alpha, float beta, float c) {
  float a[3] = {l1, l2, l3};
  // sort by magnitude
  if (std::abs(a[0]) > std::abs(a[1])) std::swap(a[0], a[1]);
  if (std::abs(a[1]) > std::abs(a[2])) std::swap(a[1], a[2]);
  if (std::abs(a[0]) > std::abs(a[1])) std::swap(a[0], a[1]);
  if (a[1] > 0.f || a[2] > 0.f || a[2] == 0.f || a[1] == 0.f) return 0.f;
  const float ra = std::abs(a[1]) / std::abs(a[2]);
  const float rb = std::abs(a[0]) / std::sqrt(std::abs(a[1] * a[2]));
  const float s2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
  return (1.f - std::exp(-ra * ra / (2.f * alpha * alpha))) * std::exp(-rb * rb / (2.f * beta * beta)) *
         (1.f - std::exp(-s2 / (2.f * c * c)));
}

// Sato et al. 1998, bright tubes (alpha1 = 0.5, alpha2 = 2 by default): with
// lc = -l2 > 0 (and l3 <= l2 < 0),
//   S = lc exp(-l1^2 / (2 (alpha1 lc)^2)) if l1 <= 0,  lc exp(-l1^2 / (2 (alpha2 lc)^2)) if l1 > 0.
inline float sato(float l1, float l2, float l3, float alpha1, float alpha2) {
  if (!(l2 < 0.f && l3 < 0.f)) return 0.f;
  const float lc = -l2;
  const float a = l1 <= 0.f ? alpha1 : alpha2;
  return lc * std::exp(-l1 * l1 / (2.f * a * a * lc * lc));
}

// Jerman et al. 2016, bright tubes, with m2 = -l2, m3 = -l3 and the regularised
//   lrho = m3 if m3 > tau*max(m3); tau*max(m3) if 0 < m3 <= tau*max(m3); 0 otherwise:
//   V = 0 if m2 <= 0 or lrho <= 0; 1 if m2 >= lrho/2; else m2^2 (lrho - m2) (3/(m2 + lrho))^3.
inline float jerman(float l2, float l3, float tau_max) {
  const float m2 = -l2, m3 = -l3;
  const float lrho = m3 > tau_max ? m3 : (m3 > 0.f ? tau_max : 0.f);
  if (m2 <= 0.f || lrho <= 0.f) return 0.f;
  if (m2 >= lrho / 2.f) return 1.f;
  const float q = 3.f / (m2 + lrho);
  return m2 * m2 * (lrho - m2) * q * q * q;
}

}  // namespace stenomap
