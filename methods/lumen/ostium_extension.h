#pragma once
// A tree's root carried back through the wide structures' margin towards the ostium.
//
// The coronary mask drops every voxel within max_diameter_mm / 2 + kWideMarginMm of a
// wide structure's core (coronary_mask.h): the aorta's wall and its blurred crust, but
// also the first millimetres of a vessel that leaves it. An LM that leaves the aorta
// obliquely runs beside its wall and loses 4-5 mm of its length, so a tree's root can
// start inside an ostial lesion (docs/lumen-profile.md, "Known limits", ostial lesions).
// From the first point of a tree rooted within kAnchorReachMm of a wide structure, the
// centreline is followed back step_mm at a time: each step continues the root's
// direction (its chord over the first 2 mm, then a running mean of the steps),
// turned by at most 0.6 of a step towards the centroid of the bright samples in the
// cross-section it reaches (CT >= threshold_hu within half the vessel's radius by the
// root, r_local of cross_section.h: the lumen's core, away from the wall where the aorta
// enters the disc; the root's own radius is the depth of its cut face). The new points
// take that vessel radius. A root where a child leaves within 2 mm (a junction) is not
// extended. It stops
//   - within the wide structure's cores' reach (to_wide_mm <= -kWideMarginMm): the
//     structure itself;
//   - where the point's CT falls below threshold_hu, or no bright sample lies near it;
//   - where a step comes nearer to the wide structure by less than a tenth of a step
//     (a vessel that runs beside a chamber rather than leaving it);
//   - after kMaxExtensionMm of arc.
#include <cstddef>
#include <vector>

#include "framework/volume/volume.h"
#include "methods/lumen/centreline_tree.h"

namespace stenomap {

inline constexpr double kMaxExtensionMm = 6.0;

// `to_wide_mm`: coronary_mask.h's signed distance to the wide structures (empty: nothing
// is done). Returns the points prepended to each branch (0 but for anchored roots);
// every branch's arc_mm starts at 0 again, and children's parent_point follow.
std::vector<size_t> extend_roots_to_ostia(CentrelineTree& tree, const Volume<float>& ct,
                                          const Volume<float>& to_wide_mm, double threshold_hu, double step_mm,
                                          double tangent_mm);

}  // namespace stenomap
