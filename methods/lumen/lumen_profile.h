#pragma once
// The lumen-profile stenosis detector (docs/lumen-profile.md): volume -> intensity
// model -> coronary mask -> centreline tree -> cross-sectional lumen areas -> reference
// diameters -> degree -> lesions -> a [0,1] map of the lesions (the degree over each
// lesion's lumen and wall), for the `stenosis` TF, the scorers and the renderer.
#include <string>
#include <vector>

#include "framework/registry/parameter.h"
#include "framework/volume/volume.h"
#include "methods/lumen/centreline_tree.h"
#include "methods/lumen/coronary_mask.h"
#include "methods/lumen/cross_section.h"
#include "methods/lumen/intensity_model.h"
#include "methods/lumen/lesions.h"

namespace stenomap {

struct LumenProfileParams {
  IntensityModelParams intensity;
  CoronaryMaskParams mask;
  CentrelineParams centrelines;
  CrossSectionParams cross_section;
  LesionParams lesions;
  double min_contrast_fraction = 0;            // a branch's median centre - ring contrast (or 10 mm above it), of lumen - tissue
  double side_bridge_fraction = 0;             // side bridges and bridges at bends: a tree's median CT, of lumen - tissue above tissue
  double side_bridge_gap_fraction = 0;         // side bridges and bridges at bends: the gap's level (median of its 1 mm peaks), of lumen - tissue above tissue
  bool mask_neighbours = true;                 // rays into a parent's or child's lumen are masked
  bool split_junctions = true;                 // a parent's rays: masked only nearer a side branch's centreline than its own axis
  bool junction_corners = true;                // a branch turning through a junction is not measured at its corner
  bool root_to_ostium = true;                  // anchored roots followed back through the wide margin (ostium_extension.h)
  bool lumen_centred_sections = true;          // the PSF pass cuts its sections about the first pass's lumen centroids
  double map_taper = 0;                        // the map's fall from a lesion's centreline to its wall, of the degree
  // No reference fit within this of a section with masked rays (lesions.h junction_zone;
  // without masks: within a side branch's radius + this of its origin).
  double junction_margin_mm = 0;
  std::vector<std::array<double, 3>> seeds_mm;  // keep only trees within 3 mm of one

  static LumenProfileParams from(const ParamSet& p);
};

struct LumenProfileResult {
  IntensityModel model;
  CentrelineTree tree;
  std::vector<BranchProfile> profiles;  // one per branch
  double psf_sigma_mm = 0;              // the along-arc blur undone (declared or estimated)
  std::vector<Lesion> lesions;
  Volume<float> map;                    // [0,1]: the degree on lesion voxels
  std::vector<std::string> notes;       // e.g. "no vessel found"
};

LumenProfileResult detect_lesions(const Volume<float>& ct, const LumenProfileParams& p);

ParamSchema lumen_profile_params();

}  // namespace stenomap
