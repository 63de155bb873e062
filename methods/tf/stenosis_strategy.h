#pragma once
// stenosis: stenosis-based classification, eqs. (3.12)-(3.14), driven by the stenosis
// map S_map in [0,1] sampled trilinearly alongside the intensity:
//   c     = C_constrict if S_map > T_constrict, else TF_c(f)       (3.12)
//   alpha = TF_alpha(f) * m,  m = delta + (1 - delta) * S_map       (3.13), (3.14)
#include <array>

#include "framework/render/transfer_function.h"
#include "framework/util/conventions.h"

namespace stenomap::tf {

struct StenosisClassification {
  float delta = 1.0f, t_constrict = float(kDefaultTConstrict);
  std::array<float, 3> constrict_color{0, 0, 1};

  render::Rgba operator()(render::Rgba tf, float s_map) const;
};

}  // namespace stenomap::tf
