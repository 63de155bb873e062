#pragma once
// Coronary centrelines as a tree of branches, from a lumen mask (coronary_mask.h).
//
// Per 26-connected component, TEASAR skeletonisation (Sato et al. 2000):
//   - D = distance to the mask border (mm); the root is the voxel nearest to a wide
//     structure (the ostium at the aorta) when one lies within 3 mm, otherwise an end of
//     the component's longest geodesic path;
//   - Dijkstra from the root twice: geodesic length (mm), and a centred cost
//     step / D^2 whose parent pointers give paths along the middle of the lumen;
//   - repeatedly, the uncovered voxel farthest from the root (geodesic) is traced back
//     along the centred paths to the tree; a path shorter than min_branch_mm plus the
//     radius where it joins is a spur and only covers; every path covers the voxels
//     within 1.5 D + 0.5 mm of it.
// Gaps: a severe stenosis or an occlusion cuts the mask in two. An end of one
// component is bridged to an end of another when they lie within max_gap_mm and both
// ends point at each other within 45 degrees (70 below 3 mm, where a ragged end's
// direction is poorly defined), or, with the CT, within bend_bridge_max_deg when both
// components are bright along their centrelines (median CT >= side_bridge_min_hu) and
// the gap holds plaque, not fat (as for side bridges, below, but without the voxels on
// and in wide structures, whose blood beside an ostium is not plaque: a vessel that bends
// at its stenosis or occlusion); these bridges come after all the plain ones. With the CT, a bridge runs along the cheapest path through
// the gap, each step costing its length / (0.05 + f)^2 with f the local CT between the
// tissue and lumen levels, within max(1.5 mm, a quarter of the gap) of the chord. A stenosis at a side branch's origin cuts the branch
// off its parent's side, where no end points back: an end of a tree that is not rooted
// at a wide structure, whose centreline's median CT is at least side_bridge_min_hu, is
// bridged to the nearest centreline voxel of a larger tree whose lumen surface lies
// within max_gap_mm in the end's cone, when the end also faces that tree where it is
// nearest (within 70 degrees: not a vessel that runs alongside it) and the gap between
// holds plaque, not fat (the median, over the bridge's points outside the mask, of the
// brightest CT outside the mask within 1 mm of each at least side_bridge_gap_min_hu);
// a side bridge, and the merged tree keeps the larger one's root. Bridges are drawn into the mask and the trees are traced again, so the
// centreline runs straight through the gap.
// Each branch is smoothed along its arc (Gaussian, smooth_mm) and resampled every
// step_mm; a point's tangent is the chord between the points tangent_mm before and after
// it (a cross-section's normal: an eccentric lumen shifts the centreline sideways over a
// lesion's length, and a shorter chord tilts the section through the lesion).
#include <array>
#include <limits>
#include <utility>
#include <vector>

#include "framework/volume/volume.h"

namespace stenomap {

struct CentrelineParams {
  double min_branch_mm = 0, max_gap_mm = 0, smooth_mm = 0, step_mm = 0, tangent_mm = 0;
  // Side bridges, and bridges at bends, only for trees this bright along their centreline
  // (HU; needs the CT), through a gap whose level (the median of the brightest CT within
  // 1 mm of each of the bridge's points) is at least side_bridge_gap_min_hu.
  double side_bridge_min_hu = std::numeric_limits<double>::infinity();
  double side_bridge_gap_min_hu = -std::numeric_limits<double>::infinity();
  // Bridges at bends: ends of two such trees that point past each other by up to this
  // (degrees; <= 45: none beyond the plain rule).
  double bend_bridge_max_deg = 0;
  // The scan's tissue and lumen levels (HU): with the CT, a bridge follows the brightest
  // path through its gap (the plaque and what is left of the lumen), not the chord.
  double tissue_hu = 0, lumen_hu = 0;
};

struct CentrelinePoint {
  std::array<double, 3> position_mm{};  // patient frame (the image's physical space)
  std::array<double, 3> tangent{};      // unit, towards the branch's end
  double radius_mm = 0;                 // distance to the mask border
  double arc_mm = 0;                    // from the branch's start
};

struct Branch {
  int id = 0;
  int parent = -1;         // -1 for a tree's first branch (from its root)
  int parent_point = -1;   // the parent's point where this branch leaves it
  bool bridged = false;    // runs through a gap of the mask
  std::vector<CentrelinePoint> points;
  double length_mm() const { return points.empty() ? 0.0 : points.back().arc_mm; }
};

// A tree is rooted at (anchored to) a wide structure within this distance of its lumen.
inline constexpr double kAnchorReachMm = 3.0;

struct CentrelineTree {
  std::vector<Branch> branches;
  int bridges = 0;
};

// Each point's tangent: the unit chord between the points `tangent_half_mm` of arc
// before and after it (one-sided at the ends; the points evenly spaced along the arc).
void chord_tangents(std::vector<CentrelinePoint>& points, double tangent_half_mm);

// `to_wide_mm` (may be empty): signed distance to the structures the coronaries leave
// (aorta; coronary_mask.h), for the roots. `ct` (may be null: no side bridges): the scan in HU.
CentrelineTree extract_centrelines(const Volume<uint8_t>& lumen, const Volume<float>& to_wide_mm,
                                   const CentrelineParams& p, const Volume<float>* ct = nullptr);

// Junctions where a branch turns from one vessel into another: at a child's origin (the
// branch's point J nearest to the child's first point), of the three arms (unit chords
// from J to the branch's farthest points within arm_mm of arc before and after it, and
// from the child's first point to its farthest within arm_mm; each at least arm_mm / 2
// long, else J is not decided) the branch's own two are not the most nearly opposite
// pair, and the branch bends there by at least 30 degrees (a tree traced from a distal
// root runs from one vessel into another through a bifurcation, and the straight
// continuation is the child). Per turning junction: the branch and J's point.
std::vector<std::pair<size_t, size_t>> turning_junctions(const CentrelineTree& tree, double arm_mm);

}  // namespace stenomap
