#pragma once
// The lumen in the cross-section orthogonal to the centreline, at every point of a
// branch (docs/lumen-profile.md).
//
// Levels, per point, from a disc of radius r_local + disc_margin_mm (r_local: the 75th
// percentile of the centreline radius over +-4 mm) and a ring of ring_mm outside it:
//   ring level = median of the ring; noise = median over its 8 sectors of 1.4826 MAD;
//   core level = median within min(r_local / 2, 0.3 mm) of the centreline.
// Per branch, along the arc, so that a lesion does not lower its own levels:
//   B(s) = median of the ring levels over +-3 mm (the noise likewise);
//   L(s) = 75th percentile of the core levels over +-6 mm (the lumen level), over the
//          points whose disc holds no calcium (brightest 3 x 3 mean < C, with L(s) of
//          all points) when lumen_level_without_calcium: a calcified stenosis's core
//          is raised above the blood level by the calcium's blur;
//   C(s) = max(L + calcium_factor (L - B), L + calcium_noise_sigmas noise) (calcium).
// The lumen area, by `rays` rays from the centreline point in the plane orthogonal to
// the tangent, sampled every sample_mm (S: the samples smoothed 3 x 3 over ray and
// radius). Walking out along a ray, the first event ends the lumen:
//   - the drop of S below (L + B) / 2: the edge e. The ray integrates up to the lowest
//     point of its background (S over 5 x 5) within edge_margin_mm beyond e, before the
//     blur of a neighbouring structure (a myocardium beyond a layer of fat) rises; that
//     lowest level b is the ray's background: the tissue that touches the lumen (fat,
//     myocardium, or the non-calcified plaque of a stenosis, which is so not lumen);
//   - calcium (S >= C; or, in a section holding calcium, S brighter than blood,
//     L + bright_factor (L - B)): the lumen ends at the steepest rise of S before the
//     calcium's peak (a thin calcification's blurred peak is low, so its half level
//     would lie inside it).
// A = sum over rays and samples up to the ray's end of
//       clamp((I - b) / (L - b), -0.5, 1) * (annulus area of the sample),
// partial-volume aware and unbiased in noise below the upper clip; samples within
// calcium_rim_mm of calcium and darker than blood are not lumen (the blooming's tail in
// the tissue beside it). The calcium area is the bright part (S >= L + bright_factor
// (L - B)) of the rays that reach C.
// In a section holding calcium (calcium_recentre) the rays start from the lumen's own
// centre: the sample (0.1 mm grid within r_local, smoothed 3 x 3) that maximises
// min(distance to a sample >= bright level, distance to a sample below the half level)
// when that depth is >= 0.15 mm; otherwise from the centreline point (a lumen merged
// with its calcium into one blob has its centreline through the calcium).
// Calcium in fewer sections than span 0.75 mm of arc (1-2 at 0.25 mm), not at a branch's
// end, is noise's brightest speck (a calcification is blurred along the vessel too):
// those sections are measured again as sections without calcium (C out of reach).
// Pass 3 (remeasure_sections), with the scan's PSF sigma s, "local half edge"
// (local_half_edge): every section that holds no calcium is measured again, and a ray
// that ends at an edge ends where S first falls below (L + b) / 2, the half level between
// blood and its own background b, before b's lowest point, not at that point; the
// blurred lumen beyond it is added as the tail of a disc blurred by s whose half level
// lies at e, T(e) dtheta (blurred_disc.h; for a wide lumen a straight edge's,
// (e s / sqrt(2 pi) + s^2 / 4) dtheta). A plaque thinner than edge_margin_mm puts b's
// lowest point in the fat beyond it, where the plaque between would count as lumen at
// (P - b) / (L - b); the half level ends the ray nearer the lumen's own edge. A ray that
// starts below the half level (a lumen narrower than the blur) still integrates out to b.
// A ray whose half edge lies inside plaque_ray_fraction of r_local crosses plaque (a
// healthy vessel's rays end near r_local): its background is the plaque's level
// plaque_hu, not the fat beyond a plaque too thin to show its own level under the blur,
// and the ray ends at (L + plaque_hu) / 2 instead, the same tail added (a prior: a plaque
// darker than plaque_hu reads narrower, a brighter one wider). It keeps its own b when
// plaque_hu <= b, when plaque_hu lies within 0.25 (L - B) of L, or when the ray starts
// below (L + plaque_hu) / 2. r_local follows the mask's radius: in the middle of a lesion
// longer than ~6 mm it is the narrowed one, and a centreline far off a healthy lumen's
// centre would give its near side's rays the plaque's level too.
// Pass 3, calcium sections, with the scan's PSF sigma s: the CT around every run of
// consecutive sections holding calcium (a box reaching each section's rays from any
// origin within r_local, and 5 s beyond; a run longer than 6 mm in boxes of up to 6 mm
// of arc) is deblurred in 3D by Richardson-Lucy (calcium_deblur_iterations steps, per
// axis the voxels' own sigma sqrt(s^2 - h^2 / 6), at least s / 2;
// volume_deconvolution.h), when calcium_deblur_3d; else each section's plane, sampled
// every sample_mm to 3 s beyond the rays' reach, is deblurred in 2D
// (section_deconvolution.h), which leaves the blur along the vessel: a short stenosis's
// throat filled from its wider neighbours and from the calcium beyond it. The rays' ends
// (and their origin) are found on the deblurred CT or plane, where the calcium no longer
// spreads over the lumen; the integral above runs over the CT's own samples up to them.
// The edge width, for the scan's PSF (arc_deconvolution.h): per ray that ends at an edge
// and starts at >= 0.9 of the lumen level, the distance from the first fall of
// (S - b) / (L - b) below 0.75 to the next below 0.25; the section's median.
#include <vector>

#include "framework/volume/volume.h"
#include "methods/lumen/centreline_tree.h"

namespace stenomap {

struct CrossSectionParams {
  double disc_margin_mm = 0, ring_mm = 0, sample_mm = 0;
  double calcium_factor = 0, calcium_noise_sigmas = 0, edge_margin_mm = 0, calcium_rim_mm = 0, bright_factor = 0;
  int rays = 0;
  bool calcium_recentre = false;  // a section holding calcium casts its rays from the lumen's own centre
  int calcium_deblur_iterations = 0;  // Richardson-Lucy steps on a calcium section's plane (0: not deblurred)
  bool lumen_level_without_calcium = false;  // L(s) from the sections that hold no calcium
  bool calcium_deblur_3d = false;  // pass 3: the CT around each run of calcium sections deblurred in 3D, not each plane in 2D
  bool local_half_edge = false;  // pass 3, sections without calcium: edge rays end at (L + b) / 2, the PSF's tail added
  // Pass 3, local half edge: a ray ending inside plaque_ray_fraction of r_local has
  // plaque_hu as its background (plaque_ray_fraction 0: every ray its own lowest point).
  double plaque_hu = 0, plaque_ray_fraction = 0;
};

struct CrossSection {
  double area_mm2 = 0;          // lumen area
  double calcium_mm2 = 0;       // samples at or above C
  bool holds_calcium = false;   // a smoothed sample within the edge search reaches C: rays end at edges
  double lumen_hu = 0, background_hu = 0, calcium_hu = 0;
  double noise_hu = 0;          // the ring's robust noise sigma
  double centre_hu = 0;         // the core level at this point
  double disc_radius_mm = 0;
  double masked_share = 0;      // of the rays, run into a neighbouring branch's lumen
  double edge_width_mm = 0;     // median 75 %-25 % width of the rays' edges (0: under half of the rays have one)
  // The centroid of the positive lumen fractions the area integrates, without the rays'
  // blurred-disc tails (patient frame, mm); only when no ray is masked (a masked side
  // would pull it away).
  bool has_centroid = false;
  std::array<double, 3> centroid_mm{};
};

// Another branch's lumen near this one (the parent at a side branch's origin, a child
// where it leaves): a tube of centreline points and radii (mm).
struct NeighbourLumen {
  std::vector<std::array<double, 3>> points_mm;
  std::vector<double> radius_mm;
  // A side branch leaving this one: its first points lie inside this branch's lumen, so
  // a sample is in it only where it is also nearer to one of its points than to this
  // section's axis (the two lumens split at the bisector between their centrelines).
  bool by_nearest_axis = false;
};

// A ray that enters a neighbour's lumen before its edge is masked; the area is that of
// the other rays, scaled to the whole circle (a side branch is measured up to its origin,
// and its parent through the junction, on the side away from the branch).
std::vector<CrossSection> measure_cross_sections(const Volume<float>& ct, const Branch& branch,
                                                 const CrossSectionParams& p,
                                                 const std::vector<NeighbourLumen>& neighbours = {});

// Pass 3, once the scan's PSF sigma is known (arc_deconvolution.h); the levels stay:
// - every section that holds calcium is measured again, its rays cast in the CT around
//   its run of calcium sections deblurred in 3D by Richardson-Lucy with that sigma
//   (volume_deconvolution.h; calcium_deblur_3d), or in its plane image deblurred in 2D
//   (section_deconvolution.h), when calcium_deblur_iterations > 0;
// - every other section is measured again with the local half edge, when local_half_edge.
// `cut` (may be null: the branch's own points): the points the sections are cut at, one
// per branch point (lumen_centring.h); a section that held no calcium in the first pass
// and whose cut there meets some is measured at the branch's own point (only calcium
// found in the first pass is deblurred).
void remeasure_sections(const Volume<float>& ct, const Branch& branch, const CrossSectionParams& p, double psf_sigma_mm,
                        const std::vector<NeighbourLumen>& neighbours, std::vector<CrossSection>& sections,
                        const Branch* cut = nullptr);

// Each point's local vessel radius r_local: the 0.75 quantile of the centreline's radii
// (its distance to the mask's border) within 4 mm of arc, at least 0.5 mm; the rays'
// search reaches r_local + disc_margin_mm.
std::vector<double> local_radii(const Branch& branch);

// A robust statistic of `values` over the points within +-half_window_mm of each
// point's arc; `q` in [0, 1] is the quantile (0.5: running median).
std::vector<double> running_quantile(const std::vector<double>& values, const std::vector<double>& arc_mm,
                                     double half_window_mm, double q, const std::vector<uint8_t>* use = nullptr);

}  // namespace stenomap
