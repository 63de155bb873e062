#pragma once
// The GLSL twins of eigen_measures.h for the GL engine's per-voxel pass
// (methods/hessian/gl_hessian_eigen.h, GlVoxelMeasure): the same formulas, line for
// line, in float. Thresholds and widths are uniforms, set from the same parameter
// structs as the CPU functions (line_measure_glsl, constriction_measure_glsl).
#include "methods/hessian/gl_hessian_eigen.h"
#include "methods/measures/eigen_measures.h"

namespace stenomap {

inline constexpr const char* kEigenMeasuresGlsl = R"(
// eq. 3.4-3.6
float r_blob(float l1, float l2, float l3) {
  float d = sqrt(abs(l2 * l3));
  return d > 0.0 ? abs(l1) / d : 3.402823e38;  // +inf on the CPU: only compared with T_blob
}
float r_sheet(float l2, float l3) { return l3 != 0.0 ? abs(l2) / abs(l3) : 0.0; }
float r_noise(float l1, float l2, float l3) { return sqrt(l1 * l1 + l2 * l2 + l3 * l3); }
)";

// eq. 3.3 (is_line) as a 0/1 voxel measure.
inline GlVoxelMeasure line_measure_glsl(const LineThresholds& t) {
  GlVoxelMeasure m;
  m.glsl = std::string(kEigenMeasuresGlsl) + R"(
uniform float t_blob, t_sheet, t_noise, t_g, published, gradient_test;
float voxel_measure(float l1, float l2, float l3, float g) {
  bool pub = published > 0.5;
  float blob = r_blob(pub ? l1 : min(l1, 0.0), l2, l3);
  bool line = l2 < 0.0 && (!pub || l1 < 0.0) && blob < t_blob && r_sheet(l2, l3) > t_sheet &&
              r_noise(l1, l2, l3) > t_noise && (gradient_test < 0.5 || g < t_g);
  return line ? 1.0 : 0.0;
}
)";
  m.uniforms = {{"t_blob", t.t_blob}, {"t_sheet", t.t_sheet}, {"t_noise", t.t_noise}, {"t_g", t.t_g},
                {"published", t.condition == LineCondition::Published ? 1.f : 0.f}, {"gradient_test", t.gradient_test ? 1.f : 0.f}};
  return m;
}

// eq. 3.7-3.9 (constriction).
inline GlVoxelMeasure constriction_measure_glsl(const ConstrictionParams& p) {
  GlVoxelMeasure m;
  m.glsl = std::string(kEigenMeasuresGlsl) + R"(
uniform float alpha, beta, normalization, t_noise;  // normalization: 0 none, 1 norm, 2 lambda3
float voxel_measure(float l1, float l2, float l3, float g) {
  if (!(l1 > 0.0 && l2 < 0.0) || r_noise(l1, l2, l3) < t_noise) return 0.0;
  float fl_arg = 1.0 - abs(l2) / abs(l3);
  float n = l1;
  if (normalization > 0.5 && normalization < 1.5) n = l1 / r_noise(l1, l2, l3);
  else if (normalization > 1.5) n = l1 / abs(l3);
  float fn_arg = 1.0 - n;
  return exp(-fl_arg * fl_arg / (2.0 * alpha * alpha)) * exp(-fn_arg * fn_arg / (2.0 * beta * beta));
}
)";
  const float normalization = p.normalization == Lambda1Normalization::None ? 0.f : p.normalization == Lambda1Normalization::Norm ? 1.f : 2.f;
  m.uniforms = {{"alpha", p.alpha}, {"beta", p.beta}, {"normalization", normalization}, {"t_noise", p.t_noise}};
  return m;
}

}  // namespace stenomap
