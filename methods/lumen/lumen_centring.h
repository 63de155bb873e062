#pragma once
// The PSF pass's sections cut about the lumen (lumen_centred_sections, docs/lumen-profile.md).
// A centreline that reaches a vessel from its wall, as a tree's root does through an
// ostium's funnel, runs obliquely for a few mm, and its chords tilt the sections there;
// a tilted section through a short stenosis holds its wider parts. The first pass gives
// each section's lumen centroid (CrossSection::centroid_mm); the sections of the PSF pass
// are cut through the points moved by those offsets.
#include <vector>

#include "framework/volume/volume.h"
#include "methods/lumen/centreline_tree.h"
#include "methods/lumen/cross_section.h"

namespace stenomap {

// The points to cut a branch's sections at: each point moved by the Gaussian mean
// (sigma 1 mm of arc, truncated at 3 sigmas) of its neighbours' centroid offsets, the
// normals the chord of the moved points, tangent_mm before and after each
// (centreline_tree.h chord_tangents). A centroid is not used farther than the local radius
// r_local from its point (cross_section.h local_radii) or outside the lumen: the CT there
// under its section's half level (L + B) / 2, or at its calcium level. A point whose own
// section has none (masked rays at a junction) moves by its neighbours'; a point stays
// where it is when the move would take it out of the lumen. The points keep their arc and
// radius: one per branch point, for remeasure_sections(..., cut). (Keeping the points of
// masked sections where they were, so that the junction's masks, made from the
// neighbours' unmoved points, meet them as before, gave test9 99.2 % at 0.16 false
// lesions per volume against 100 % at 0.14: docs/lumen-profile.md.)
Branch lumen_centred_branch(const Volume<float>& ct, const Branch& branch, const std::vector<CrossSection>& sections,
                            double tangent_mm);

}  // namespace stenomap
