#pragma once
// The stenosis map (dissertation §3.3 and §3.5): two passes of localized structure
// analysis.
//   1. Tube detection at sigma_vessel (d/4 of the vessel diameter, window 13): the line
//      similarity of eq. 3.3-3.6 gives a line mask; dilated by `search_dilation`
//      voxels it is the search space.
//   2. Constriction at sigma_stenosis (d/4 of the 50 % lumen, window 9), optionally
//      after calcium suppression: eq. 3.7-3.9 inside the search space -> a [0,1] map.
// The published form and the repairs are all parameters (docs/method-notes.md).
#include <memory>
#include <vector>

#include "methods/hessian/eigen_cache.h"
#include "methods/measures/eigen_measures.h"
#include "methods/measures/preprocessing.h"

namespace stenomap {

// The parameter structs hold no defaults of their own: every value comes from the
// declarations below (vessel_pass_params, stenosis_pass_params) through from().
struct VesselPass {
  double sigma_mm = 0;
  int window = 0;
  LineThresholds line;
  int search_dilation = 0;
  int64_t min_component = 0;  // line-mask components below this size are dropped

  // vessel_diameter_mm gives sigma_mm = d / 4 when sigma_vessel_mm is 0.
  static VesselPass from(const ParamSet& p);
};

struct StenosisPass {
  double sigma_mm = 0;
  int window = 0;
  std::vector<double> scales;  // multiples of sigma_mm (and the window); maximum over them
  ConstrictionParams constriction;

  // vessel_diameter_mm gives sigma_mm = d / 8 when sigma_stenosis_mm is 0.
  static StenosisPass from(const ParamSet& p);
};

// Which passes a plugin declares (and so which are parsed): line_similarity the tube
// pass, constriction the constriction pass, stenosis_map both.
enum class MapPasses { Vessel, Stenosis, Both };

struct StenosisMapParams {
  Preprocessing pre;  // normalisation for both passes; calcium suppression for pass 2
  bool scale_normalized = false;
  VesselPass vessel;
  StenosisPass stenosis;

  static StenosisMapParams from(const ParamSet& p, MapPasses passes);
  HessianOptions vessel_hessian() const;                  // with the gradient when the line test uses it
  HessianOptions stenosis_hessian(double k = 1.0) const;  // at k times sigma_stenosis, window scaled
};

struct StenosisMapResult {
  Volume<float> map;              // [0,1]
  Volume<uint8_t> line_mask;      // eq. 3.3
  Volume<uint8_t> search_space;   // line mask dilated
};

// With a cache, eigen fields are taken from (and left in) it; without, the passes
// stream through slabs and keep ~6 bytes per voxel beyond the input.
StenosisMapResult compute_stenosis_map(const Volume<float>& image, const StenosisMapParams& params,
                                       EigenFieldCache* cache = nullptr, ComputeBackend backend = ComputeBackend::Cpu);

// Declared parameters, shared by the stenosis_map, line_similarity and constriction
// plugins. `published` selects the literal defaults of the dissertation.
ParamSchema vessel_pass_params(bool published);
ParamSchema stenosis_pass_params(bool published);
ParamSchema stenosis_map_params(bool published);

}  // namespace stenomap
