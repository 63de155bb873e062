#pragma once
// From a branch's lumen profile to its lesions.
//
// Reference (healthy) diameter, robust to the lesions it must find and to tapering:
//   d_ref^0 = 75th percentile of d over +-reference_window_mm; then, three times, the points
//   with d >= (1 - healthy_drop) d_ref are "healthy" and d_ref(s) is the local linear
//   least-squares fit of d against arc over the healthy points of the window, not
//   extrapolated beyond them (a point with healthy points on one side only, as in a
//   lesion at a branch's end, takes the fit's value at the nearest one).
// Area: the ray integral of each cross-section, with the along-arc blur undone
// (arc_deconvolution.h); d = 2 sqrt(A / pi).
// Degree per point: the % diameter stenosis g = 1 - d / d_ref (clamped to [0, 1],
// Gaussian-smoothed over degree_smooth_mm), and the % area stenosis 1 - A / A_ref.
// Lesions: runs of g >= run_threshold merged over gaps shorter than merge_gap_mm whose
// peak reaches min_degree. Each has its extent and centre (the point of minimal
// diameter) in the patient frame, MLD, MLA, reference diameter, degree, a plaque class
// from the calcium area in its cross-sections (calcified >= 0.3 of the plaque area, mixed
// >= 0.05: the calcium region of a blurred image is about half the true one), and a confidence Phi((g - T) / sigma_g)
// with sigma_g the branch's healthy scatter of g.
#include <array>
#include <string>
#include <vector>

#include "methods/lumen/centreline_tree.h"
#include "methods/lumen/cross_section.h"

namespace stenomap {

struct LesionParams {
  double reference_window_mm = 0, healthy_drop = 0, degree_smooth_mm = 0;
  double run_threshold = 0, merge_gap_mm = 0, min_degree = 0, end_margin_mm = 0;
  double significant_degree = 0;  // T_constrict: a lesion at or above it is significant
  double max_masked_share = 0;    // a section with more of its rays in a neighbour's lumen is not measured
  double psf_sigma_mm = 0;        // < 0: from the scan's edges; 0: the area profile is not deconvolved
  int deblur_iterations = 0;      // Richardson-Lucy steps along the arc (arc_deconvolution.h)
};

// A branch's profile: per point of the branch.
struct BranchProfile {
  std::vector<CrossSection> sections;
  std::vector<double> lumen_area_mm2;        // A: the ray integral (cross_section.h), deconvolved along the arc
  std::vector<double> diameter_mm;           // d = 2 sqrt(A / pi)
  std::vector<double> reference_mm, degree, area_degree;
  std::vector<uint8_t> measurable;  // 0 at the branch ends, inside a parent's lumen, at masked sections and in tissue runs
  // The branch's last point, and its tree's root, lie within kAnchorReachMm of a wide
  // structure: the tree was rooted at one (a chamber) and reaches the other (the aorta's
  // ostium) from the wrong side, so a run at this end is an ostial lesion, not the
  // vessel's distal end.
  bool ends_at_wide = false;
};

struct Lesion {
  int id = 0, branch = 0;
  size_t first = 0, last = 0, centre = 0;  // point indices on the branch
  std::array<double, 3> start_mm{}, end_mm{}, centre_mm{};
  double start_arc_mm = 0, end_arc_mm = 0, centre_arc_mm = 0, length_mm = 0;
  double mld_mm = 0, mla_mm2 = 0, reference_diameter_mm = 0;
  double degree = 0, area_degree = 0;  // fractions
  std::string plaque;                  // calcified, mixed, noncalcified
  double calcium_fraction = 0, confidence = 0;
  bool significant = false;
};

// A branch's junction zone: its points within `margin_mm` of a section whose rays run
// into a neighbouring branch's lumen (masked_share > 0), where a side branch leaves or
// the branch itself starts inside its parent. Their area comes from fewer rays, scaled
// to the whole circle, and the lumen beside them holds the neighbour's blur: they do
// not fit the reference. (A zone of the side branch's radius + margin around its
// origin, the radius taken over the branch's first points inside the parent's lumen,
// covered 3-6 mm of a short LM's healthy sections where no ray reached the branch:
// test9_02.)
// A junction mark of its own: a point at a turning junction's corner
// (centreline_tree.h, turning_junctions), not measured at all.
inline constexpr uint8_t kCornerPoint = 2;
// Arms of kCornerArmMm decide whether a branch turns at a junction, and its points within
// that of the junction are its corner.
inline constexpr double kCornerArmMm = 2.0;
std::vector<uint8_t> junction_zone(const Branch& b, const std::vector<CrossSection>& sections, double margin_mm);

// `excluded_start_mm`: the branch's first mm lie inside (or next to) its parent's lumen;
// `junction`: per point, 1 where it does not fit the reference (junction_zone; without
// masks, a side branch's radius + margin around where it leaves), kCornerPoint where it is
// not measured at all (a turning junction's corner);
// `psf_sigma_mm`: the along-arc blur to undo (0: none).
BranchProfile branch_profile(const Branch& b, std::vector<CrossSection> sections, double excluded_start_mm,
                             const std::vector<uint8_t>& junction, const LesionParams& p, double psf_sigma_mm);

// Fewest coronary sections with an edge from which the scan's PSF is read.
constexpr size_t kMinPsfSections = 20;

// The scan's PSF sigma from the 75 %-25 % edge widths of its cross-sections (their
// median; 0 when fewer than kMinPsfSections sections have one). Only sections whose centre stands at
// least `min_contrast_hu` above their background count: the tree holds the noise's
// fragments in tissue too (dropped later as not coronaries), and their "edges" are the
// noise's own, a fraction of the PSF's width.
double psf_sigma_from_sections(const std::vector<std::vector<CrossSection>>& sections, double min_contrast_hu);

// Per point of a branch, its centre-to-background contrast (HU), the running median over
// +-1 mm of its sections' centre_hu - background_hu (min(points, sections) values).
std::vector<double> local_contrast(const Branch& b, const BranchProfile& profile);

// Runs of a branch through tissue, not vessel, are not measured (contrast: the centre-to-
// background contrast, median over +-1 mm, against `min_contrast_hu`):
//   - after its last point with that contrast (a bridge past the vessel's end);
//   - before that point, a run without it that starts the branch and is longer than the
//     longest lesion (10 mm: a root traced in from a low-contrast scan's myocardium and
//     bridged to the vessel; an ostial stenosis's narrow start and a side branch's start
//     in its parent's lumen are shorter), or one inside the branch longer than 14 mm (an
//     occlusion of up to 10 mm with its blurred ends stays measured), each with the 2 mm
//     on either side where the path crosses the vessel's wall.
void trim_tissue_ends(const Branch& b, BranchProfile& profile, double min_contrast_hu);

// A run with no healthy measured point after it is where the vessel ends (its distal
// taper or cap), not a lesion: a stenosis has vessel beyond it. A run at the start is kept
// (ostial lesions), and so is one at the end of a branch that ends at a wide structure
// (BranchProfile::ends_at_wide).
std::vector<Lesion> find_lesions(const Branch& b, const BranchProfile& profile, const LesionParams& p);

}  // namespace stenomap
