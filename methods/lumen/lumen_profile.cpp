#include "methods/lumen/lumen_profile.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "methods/lumen/lumen_centring.h"
#include "methods/lumen/ostium_extension.h"
#include "methods/measures/measure.h"

namespace stenomap {
namespace {

using Vec = std::array<double, 3>;

double distance(const Vec& a, const Vec& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Keeps the trees (first branch and its descendants) that pass within 3 mm of a seed.
void keep_seeded(CentrelineTree& tree, const std::vector<Vec>& seeds) {
  if (seeds.empty()) return;
  const size_t n = tree.branches.size();
  std::vector<int> tree_of(n);
  for (size_t b = 0; b < n; ++b) {
    int r = static_cast<int>(b);
    while (tree.branches[r].parent >= 0) r = tree.branches[r].parent;
    tree_of[b] = r;
  }
  std::vector<uint8_t> keep_tree(n, 0);
  for (size_t b = 0; b < n; ++b)
    for (const auto& pt : tree.branches[b].points)
      for (const Vec& s : seeds)
        if (distance(pt.position_mm, s) <= 3.0) keep_tree[tree_of[b]] = 1;
  std::vector<int> new_id(n, -1);
  std::vector<Branch> kept;
  for (size_t b = 0; b < n; ++b)
    if (keep_tree[tree_of[b]]) {
      new_id[b] = static_cast<int>(kept.size());
      kept.push_back(tree.branches[b]);
    }
  for (Branch& b : kept) {
    b.id = new_id[b.id];
    if (b.parent >= 0) b.parent = new_id[b.parent];
  }
  tree.branches = std::move(kept);
}

// The degree over each lesion's lumen and wall: voxels within d_ref / 2 + 0.5 mm of its
// centreline points, tapering by `taper` of the degree from the centreline to that
// radius, so that a lesion's peak (the voxel a segment scorer assigns it by) lies on its
// centreline at its most severe point, not at the rim of a plateau. The voxel nearest to
// each centreline point holds the point's degree itself: the nearest voxel's centre lies
// up to half a voxel's diagonal off the point, and tapered there a lesion listed at
// T_constrict (degree >= T) would hold no voxel above T for the scorers and the renderer.
void paint_lesion(Volume<float>& map, const Branch& b, const BranchProfile& pr, const Lesion& l, double taper) {
  const auto& g = map.geometry();
  for (size_t k = l.first; k <= l.last; ++k) {
    const double degree = pr.degree[k];
    const double r = 0.5 * pr.reference_mm[k] + 0.5;
    const auto c = g.to_index(b.points[k].position_mm);
    int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max<int64_t>(0, static_cast<int64_t>(std::floor(c[a] - r / g.spacing[a])));
      hi[a] = std::min<int64_t>(g.size[a] - 1, static_cast<int64_t>(std::ceil(c[a] + r / g.spacing[a])));
    }
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t x = lo[0]; x <= hi[0]; ++x) {
          const double dx = (x - c[0]) * g.spacing[0], dy = (y - c[1]) * g.spacing[1], dz = (z - c[2]) * g.spacing[2];
          const double d2 = dx * dx + dy * dy + dz * dz;
          if (d2 > r * r) continue;
          float& m = map(x, y, z);
          m = std::max(m, static_cast<float>(degree * (1.0 - taper * std::sqrt(d2) / r)));
        }
    std::array<int64_t, 3> nearest{};
    for (int a = 0; a < 3; ++a) nearest[a] = std::clamp<int64_t>(std::llround(c[a]), 0, g.size[a] - 1);
    float& m = map(nearest[0], nearest[1], nearest[2]);
    m = std::max(m, static_cast<float>(degree));
  }
}

// A branch that runs this far with vessel contrast holds a vessel, whatever its median.
constexpr double kVesselRunMm = 10.0;

// A coronary is a bright tube in darker tissue: branches whose median contrast between
// the centre and the surrounding ring is below `needed` HU (min_contrast_fraction of the
// scan's lumen-tissue contrast: soft tissue just above the threshold, the rims of
// chambers) are dropped,
// unless they run kVesselRunMm with that contrast (local_contrast, as in
// trim_tissue_ends): in a low-contrast scan a root can lie in the myocardium's noise
// and its branch run tens of mm through it before it reaches the vessel, whose tissue
// start trim_tissue_ends then cuts. The dropped branches' children become roots.
void drop_low_contrast(LumenProfileResult& r, double needed) {
  const size_t n = r.tree.branches.size();
  std::vector<int> new_id(n, -1);
  std::vector<Branch> kept;
  std::vector<BranchProfile> kept_profiles;
  auto has_vessel_run = [&](size_t b) {
    const Branch& br = r.tree.branches[b];
    const std::vector<double> local = local_contrast(br, r.profiles[b]);
    double from = -1;
    for (size_t k = 0; k < local.size(); ++k) {
      if (local[k] < needed) {
        from = -1;
        continue;
      }
      if (from < 0) from = br.points[k].arc_mm;
      if (br.points[k].arc_mm - from >= kVesselRunMm) return true;
    }
    return false;
  };
  for (size_t b = 0; b < n; ++b) {
    std::vector<double> c;
    for (const auto& cs : r.profiles[b].sections) c.push_back(cs.centre_hu - cs.background_hu);
    std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
    if (c.empty() || (c[c.size() / 2] < needed && !has_vessel_run(b))) continue;
    new_id[b] = static_cast<int>(kept.size());
    kept.push_back(std::move(r.tree.branches[b]));
    kept_profiles.push_back(std::move(r.profiles[b]));
  }
  for (Branch& b : kept) {
    b.id = new_id[b.id];
    if (b.parent >= 0 && new_id[b.parent] < 0) b.parent = b.parent_point = -1;
    else if (b.parent >= 0) b.parent = new_id[b.parent];
  }
  r.tree.branches = std::move(kept);
  r.profiles = std::move(kept_profiles);
}

}  // namespace

LumenProfileParams LumenProfileParams::from(const ParamSet& s) {
  LumenProfileParams p;
  p.intensity = {s.get_float("tissue_lo_hu"), s.get_float("tissue_hi_hu"), s.get_float("lumen_lo_hu"),
                 s.get_float("threshold_fraction"), s.get_float("calcium_factor")};
  p.mask = {s.get_float("max_diameter_mm"), s.get_float("min_component_mm3"), s.get_float("mask_smooth_mm")};
  p.centrelines = {s.get_float("min_branch_mm"), s.get_float("max_gap_mm"), s.get_float("smooth_mm"),
                   s.get_float("step_mm"), s.get_float("tangent_mm")};
  p.centrelines.bend_bridge_max_deg = s.get_float("bend_bridge_max_deg");
  p.cross_section = {s.get_float("disc_margin_mm"), s.get_float("ring_mm"), s.get_float("sample_mm"),
                     s.get_float("calcium_factor"), s.get_float("calcium_noise_sigmas"), s.get_float("edge_margin_mm"), s.get_float("calcium_rim_mm"),
                     s.get_float("bright_factor"),
                     static_cast<int>(s.get_int("rays")),              s.get_bool("calcium_recentre"),
                     static_cast<int>(s.get_int("calcium_deblur_iterations")), s.get_bool("lumen_level_without_calcium"),
                     s.get_bool("calcium_deblur_3d"),                   s.get_bool("local_half_edge")};
  p.cross_section.plaque_hu = s.get_float("plaque_hu");
  p.cross_section.plaque_ray_fraction = s.get_float("plaque_ray_fraction");
  p.lesions = {s.get_float("reference_window_mm"), s.get_float("healthy_drop"), s.get_float("degree_smooth_mm"),
               s.get_float("run_threshold"),       s.get_float("merge_gap_mm"), s.get_float("min_degree"),
               s.get_float("end_margin_mm"),       s.get_float("T_constrict"),  s.get_float("max_masked_share"),
               s.get_float("psf_sigma_mm"),        static_cast<int>(s.get_int("deblur_iterations"))};
  p.junction_corners = s.get_bool("junction_corners");
  p.lumen_centred_sections = s.get_bool("lumen_centred_sections");
  p.root_to_ostium = s.get_bool("root_to_ostium");
  p.min_contrast_fraction = s.get_float("min_contrast_fraction");
  p.side_bridge_fraction = s.get_float("side_bridge_fraction");
  p.side_bridge_gap_fraction = s.get_float("side_bridge_gap_fraction");
  p.map_taper = s.get_float("map_taper");
  p.junction_margin_mm = s.get_float("junction_margin_mm");
  p.mask_neighbours = s.get_bool("mask_neighbours");
  p.split_junctions = s.get_bool("split_junctions");
  const auto& seeds = s.get_floats("seeds_mm");
  if (seeds.size() % 3 != 0)
    throw usage_error("seeds_mm", fmt::format("expected x,y,z triples in mm, got {} numbers", seeds.size()));
  for (size_t i = 0; i < seeds.size(); i += 3) p.seeds_mm.push_back({seeds[i], seeds[i + 1], seeds[i + 2]});
  return p;
}

ParamSchema lumen_profile_params() {
  return {
      float_param("tissue_lo_hu", -250, -1024, 3071, "HU", "the tissue level is the histogram mode in [tissue_lo_hu, tissue_hi_hu] (epicardial fat)"),
      float_param("tissue_hi_hu", 60, -1024, 3071, "HU", "upper end of the tissue-level search"),
      float_param("lumen_lo_hu", 150, -1024, 3071, "HU", "the lumen level is the histogram mode in [lumen_lo_hu, 1000] (contrast blood)"),
      float_param("threshold_fraction", 0.5, 0.05, 0.95, "", "lumen mask: I >= tissue + fraction (lumen - tissue)"),
      float_param("calcium_factor", 0.15, 0.05, 5, "", "calcium: I >= lumen + factor (lumen - tissue), globally and per cross-section"),
      float_param("max_diameter_mm", 6, 1, 50, "mm", "structures wider than this (aorta, chambers) are not coronaries"),
      float_param("mask_smooth_mm", 0.4, 0, 3, "mm", "Gaussian smoothing before the lumen threshold (noise in soft tissue)"),
      float_param("min_component_mm3", 4, 0, 1e6, "mm^3", "smaller lumen components are noise"),
      float_param("min_branch_mm", 4, 0.5, 100, "mm", "a shorter path (plus the radius where it joins) is a spur, not a branch"),
      float_param("max_gap_mm", 10, 0, 50, "mm", "ends of the lumen mask that point at each other within this are bridged (occlusions)"),
      float_param("side_bridge_fraction", 0.75, 0, 2, "", "a tree cut off at a side branch's origin (no end of its parent points back at it) is bridged to the parent's side within max_gap_mm only when the median CT along its centreline is at least tissue + this (lumen - tissue), and two trees are bridged at a bend (bend_bridge_max_deg) only when both are: noise fragments in the myocardium lie just above the lumen threshold (> 1: no side bridges, no bridges at bends)"),
      float_param("bend_bridge_max_deg", 75, 0, 90, "deg", "ends of two bright trees (side_bridge_fraction) that point past each other by up to this are bridged within max_gap_mm when their gap holds plaque (side_bridge_gap_fraction; the wide structures' blood beside it not counted): a vessel that bends at its stenosis or occlusion (<= 45: only ends that point at each other within 45 degrees, 70 below 3 mm)"),
      float_param("side_bridge_gap_fraction", 0.3, 0, 1, "", "the gap of a side bridge, or of a bridge at a bend, must hold plaque or a residual lumen, not fat: the median, over the bridge's points, of the brightest CT within 1 mm of each is at least tissue + this (lumen - tissue) (diagnostics: stenosed or occluded ostia 0.39-0.65, fat between two vessels that come near 0.12-0.22; the 1 mm peak holds the scan's noise, so a noise-free plaque-only gap reads its plaque alone, 0.24-0.36)"),
      float_param("smooth_mm", 0.6, 0, 5, "mm", "Gaussian smoothing of the centreline along its arc"),
      float_param("step_mm", 0.25, 0.05, 2, "mm", "centreline point spacing"),
      float_param("tangent_mm", 3, 0.05, 10, "mm",
                  "a cross-section's normal is the centreline's chord between the points this far before and after "
                  "(an eccentric lumen shifts the centreline sideways through a lesion; a short chord tilts the section)"),
      float_param("min_contrast_fraction", 0.5, 0, 1, "", "branches whose centre-to-surroundings contrast is below this share of the scan's lumen-tissue contrast are not coronaries, unless they run 10 mm above it (then only their runs through tissue longer than 10 mm, or 14 mm inside a branch, are not measured)"),
      float_param("disc_margin_mm", 1.5, 0.2, 5, "mm", "cross-section disc radius: local radius + margin (holds the blurred lumen)"),
      float_param("ring_mm", 1.0, 0.2, 5, "mm", "width of the background ring outside the disc"),
      float_param("sample_mm", 0.1, 0.02, 1, "mm", "cross-section sampling step"),
      float_param("edge_margin_mm", 0.8, 0.2, 3, "mm", "a ray integrates the blurred lumen up to the lowest background within this beyond its edge (about 2 PSF sigmas)"),
      float_param("calcium_noise_sigmas", 3, 0, 20, "", "calcium is also at least this many noise sigmas (of the ring) above the lumen level"),
      float_param("calcium_rim_mm", 0.8, 0, 3, "mm", "tissue this close to calcium and darker than blood is its blooming, not lumen"),
      int_param("rays", 48, 8, 360, "", "rays per cross-section"),
      int_param("calcium_deblur_iterations", 10, 0, 500, "", "Richardson-Lucy steps deblurring, with the scan's PSF, the CT around a run of calcium sections (calcium_deblur_3d) or else a calcium section's plane image, before their rays are cast (0: not deblurred)"),
      bool_param("lumen_level_without_calcium", true, "the lumen level along a branch from its cross-sections that hold no calcium (a calcified stenosis's core is raised by the calcium's blur)"),
      bool_param("calcium_deblur_3d", true, "the CT around each run of cross-sections holding calcium is deblurred in 3D (Richardson-Lucy, calcium_deblur_iterations steps, the PSF per axis), so the rays' ends are found where neither the calcium's blur nor the wider neighbouring sections' fill the lumen (else each section's plane image is deblurred in 2D, which leaves the blur along the vessel)"),
      bool_param("local_half_edge", true, "once the scan's PSF is known, the sections without calcium are measured again: a ray that ends at an edge and starts above the half level between blood and its own background ends where it first falls below it, and the tail of a disc blurred by the PSF is added beyond (else at the background's lowest point within edge_margin_mm, which lies in the fat beyond a plaque thinner than that, and the plaque between counts in part as lumen)"),
      float_param("plaque_hu", 50, -200, 300, "HU", "non-calcified plaque's level (a prior: fibro-fatty plaque is reported at roughly 30-130 HU), the background of a ray that ends inside plaque_ray_fraction of the local vessel radius: a plaque thinner than the blur does not show its own level, and the fat beyond it would put the half level outside the lumen (a ray keeps its own background when that is brighter, when plaque_hu lies within 0.25 of the contrast below the lumen level, or when the ray starts below the new half level)"),
      float_param("plaque_ray_fraction", 0.7, 0, 1, "", "local half edge: a ray whose half edge lies inside this share of the local vessel radius crosses plaque, and its background is plaque_hu (0: every ray's background is its own lowest point)"),
      bool_param("root_to_ostium", true, "a tree rooted by a wide structure is followed back from its root through the wide structures' 1 mm margin, step_mm at a time along the lumen (each step turned by at most 0.6 of its length towards the centroid of the bright samples within half the vessel's radius in the cross-section it reaches; a root where a child leaves within 2 mm is not extended), until it reaches the structure's cores' reach, leaves the lumen, stops coming nearer to it (a vessel beside a chamber) or has gone 6 mm: an LM that leaves the aorta obliquely loses 4-5 mm of its length to the margin, and a lesion there its proximal half"),
      bool_param("lumen_centred_sections", true, "the PSF pass cuts its sections through the centreline's points moved by the first pass's lumen-centroid offsets (their Gaussian mean over 1 mm of arc; a centroid beyond r_local or outside the lumen not used; a point whose move would leave the lumen stays), each normal the chord of the moved points tangent_mm before and after: a centreline that reaches a vessel from its wall, as a root does through an ostium's funnel, tilts the sections it cuts there, and a tilted section through a short stenosis holds its wider parts"),
      bool_param("junction_corners", true, "a branch that turns at a junction from one vessel into another (of the three arms there its own two are not the most nearly opposite pair: a tree traced from a distal root) and bends there by at least 30 degrees is not measured within 2 mm of the junction where its rays reach the other vessels (with mask_neighbours only): its sections cut the corner's walls and read narrow"),
      bool_param("calcium_recentre", true, "a cross-section holding calcium casts its rays from the lumen's own centre (the sample deepest inside the blood-level band), not from the centreline point"),
      float_param("bright_factor", 0.1, 0.02, 2, "", "smoothed samples above lumen + factor (lumen - background) are calcium blooming or another bright structure, not lumen"),
      float_param("reference_window_mm", 8, 1, 50, "mm", "half window of the robust reference-diameter fit"),
      float_param("healthy_drop", 0.12, 0.05, 0.9, "", "points narrower than (1 - drop) d_ref do not fit the reference"),
      float_param("psf_sigma_mm", -1, -1, 3, "mm", "the scan's PSF sigma: the along-vessel blur undone in the lumen-area profile, and the PSF pass (calcium sections deblurred, local_half_edge); < 0 from the scan's own edges (75-25 % width / 1.349), 0 none of them"),
      int_param("deblur_iterations", 20, 0, 500, "", "Richardson-Lucy steps of the along-vessel deconvolution of the area profile"),
      float_param("degree_smooth_mm", 0.3, 0, 5, "mm", "Gaussian smoothing of the degree along the arc"),
      float_param("end_margin_mm", 1.0, 0, 10, "mm", "no degree at branch ends (the reference is one-sided there)"),
      float_param("run_threshold", 0.25, 0, 1, "", "a lesion extends over the points with degree >= this"),
      float_param("merge_gap_mm", 1.0, 0, 20, "mm", "lesion runs closer than this are one lesion"),
      float_param("min_degree", 0.3, 0, 1, "", "lesions with a lower peak degree are not listed"),
      bool_param("mask_neighbours", true, "rays that run into a parent's or child's lumen are masked, so a side branch is measured up to its origin (else its first parent radius + own radius + disc_margin_mm are not measured)"),
      bool_param("split_junctions", true, "a parent's rays are masked only where they are nearer to a side branch's centreline than to the parent's axis, so the parent is measured through the junction on the side away from the branch (else every ray within the branch's radius + 0.5 mm of its points is masked, and the parent's sections where it leaves go unmeasured)"),
      float_param("junction_margin_mm", 0.5, 0, 10, "mm", "points within this of a section whose rays run into a neighbouring branch's lumen (its blur) do not fit the reference (without mask_neighbours: a parent's points within a side branch's radius + this of where it leaves)"),
      float_param("max_masked_share", 0.5, 0, 1, "", "a cross-section with more of its rays masked is not measured"),
      float_param("map_taper", 0.05, 0, 0.5, "", "the map's value falls by this share of the degree from a lesion's centreline to its wall (its peak lies on the centreline)"),
      float_param("T_constrict", 0.45, 0, 1, "", "a lesion is significant at this degree (chosen on test9); the map's detection threshold"),
      float_list_param("seeds_mm", {}, std::nullopt, std::nullopt, "mm", "optional x,y,z seed points (patient frame): only trees through them"),
  };
}

LumenProfileResult detect_lesions(const Volume<float>& ct, const LumenProfileParams& p) {
  require_finite(ct, "input volume");
  LumenProfileResult r;
  r.map = ct.like<float>(0.f);
  r.model = estimate_intensity_model(ct, p.intensity);
  // A coronary's centre stands this far above its surroundings (min_contrast_fraction).
  const double min_contrast_hu = p.min_contrast_fraction * (r.model.lumen_hu - r.model.tissue_hu);
  if (!r.model.lumen_found) {
    r.notes.push_back(r.model.note);
    return r;
  }
  const CoronaryMask mask = coronary_mask(ct, r.model, p.mask);
  CentrelineParams cp = p.centrelines;
  cp.side_bridge_min_hu = r.model.tissue_hu + p.side_bridge_fraction * (r.model.lumen_hu - r.model.tissue_hu);
  cp.tissue_hu = r.model.tissue_hu;
  cp.lumen_hu = r.model.lumen_hu;
  cp.side_bridge_gap_min_hu = r.model.tissue_hu + p.side_bridge_gap_fraction * (r.model.lumen_hu - r.model.tissue_hu);
  r.tree = extract_centrelines(mask.lumen, mask.to_wide_mm, cp, &ct);
  if (p.root_to_ostium)
    extend_roots_to_ostia(r.tree, ct, mask.to_wide_mm, r.model.threshold_hu, p.centrelines.step_mm,
                          p.centrelines.tangent_mm);
  keep_seeded(r.tree, p.seeds_mm);
  if (r.tree.branches.empty()) {
    r.notes.push_back("no vessel found: no tubular structure narrower than max_diameter_mm");
    return r;
  }
  const size_t nb = r.tree.branches.size();
  r.profiles.resize(nb);
  // Without masks (mask_neighbours false) a side branch's cross-sections hold its
  // parent's lumen until they are clear of it, so its first parent radius + own radius +
  // disc margin are not measured (`excluded`), and the parent's hold the side branch's
  // near where it leaves (the junction zone: the side branch's radius + margin around
  // its origin). With masks, junction_zone below finds the zone from the masked rays.
  auto local_radius = [](const Branch& b, size_t k) {
    double r = 0;
    for (size_t j = k; j < std::min(b.points.size(), k + 20); ++j) r = std::max(r, b.points[j].radius_mm);
    return r;
  };
  std::vector<std::vector<uint8_t>> junction(nb);
  std::vector<double> excluded(nb, 0.0);
  for (size_t b = 0; b < nb; ++b) junction[b].assign(r.tree.branches[b].points.size(), 0);
  for (size_t b = 0; b < nb; ++b) {
    const Branch& br = r.tree.branches[b];
    if (p.mask_neighbours || br.parent < 0 || br.points.empty()) continue;
    const Branch& parent = r.tree.branches[br.parent];
    const double margin = p.cross_section.disc_margin_mm;
    const double child_r = local_radius(br, 0), parent_r = parent.points[br.parent_point].radius_mm;
    excluded[b] = parent_r + child_r + margin;
    const double at = parent.points[br.parent_point].arc_mm, zone = child_r + p.junction_margin_mm;
    for (size_t k = 0; k < parent.points.size(); ++k)
      if (std::abs(parent.points[k].arc_mm - at) <= zone) junction[br.parent][k] = 1;
  }
  // Each branch's cross-sections mask the rays that run into its parent's or its
  // children's lumen.
  std::vector<NeighbourLumen> lumen(nb);
  for (size_t b = 0; b < nb; ++b)
    for (const auto& pt : r.tree.branches[b].points) {
      lumen[b].points_mm.push_back(pt.position_mm);
      lumen[b].radius_mm.push_back(pt.radius_mm);
    }
  std::vector<std::vector<NeighbourLumen>> neighbours(nb);
  if (p.mask_neighbours)
    for (size_t b = 0; b < nb; ++b) {
      const int parent = r.tree.branches[b].parent;
      if (parent < 0) continue;
      neighbours[b].push_back(lumen[parent]);
      neighbours[parent].push_back(lumen[b]);
      neighbours[parent].back().by_nearest_axis = p.split_junctions;
    }
  std::vector<std::vector<CrossSection>> sections(nb);
  tbb::parallel_for(size_t{0}, nb, [&](size_t b) {
    sections[b] = measure_cross_sections(ct, r.tree.branches[b], p.cross_section, neighbours[b]);
  });
  // The along-arc blur to undo: declared, or the scan's own from its edges.
  r.psf_sigma_mm = p.lesions.psf_sigma_mm >= 0
                       ? p.lesions.psf_sigma_mm
                       : psf_sigma_from_sections(sections, min_contrast_hu);
  if (p.lesions.psf_sigma_mm < 0 && r.psf_sigma_mm == 0)
    r.notes.push_back(fmt::format(
        "the scan's PSF was not estimated (fewer than {} coronary sections with an edge): the along-arc deblur and "
        "the PSF pass are off; declare it with --set psf_sigma_mm=SIGMA (mm)",
        kMinPsfSections));
  tbb::parallel_for(size_t{0}, nb, [&](size_t b) {
    const Branch& br = r.tree.branches[b];
    const bool centred = p.lumen_centred_sections && r.psf_sigma_mm > 0;  // no PSF pass without a PSF
    const Branch cut = centred ? lumen_centred_branch(ct, br, sections[b], p.centrelines.tangent_mm) : Branch{};
    remeasure_sections(ct, br, p.cross_section, r.psf_sigma_mm, neighbours[b], sections[b], centred ? &cut : nullptr);
  });
  // With the neighbours' lumens masked, the junction is where they are: the sections
  // whose rays reach one, and the blur beside them.
  if (p.mask_neighbours)
    for (size_t b = 0; b < nb; ++b) junction[b] = junction_zone(r.tree.branches[b], sections[b], p.junction_margin_mm);
  // A branch that turns through a junction into another vessel (TEASAR's path from a
  // distal root) cuts the corner's walls where its rays reach the other arms.
  if (p.junction_corners && p.mask_neighbours)
    for (const auto& [b, at] : turning_junctions(r.tree, kCornerArmMm)) {
      const Branch& br = r.tree.branches[b];
      const double s0 = br.points[at].arc_mm;
      for (size_t k = 0; k < br.points.size(); ++k)
        if (std::abs(br.points[k].arc_mm - s0) <= kCornerArmMm && sections[b][k].masked_share > 0)
          junction[b][k] = kCornerPoint;
    }
  tbb::parallel_for(size_t{0}, nb, [&](size_t b) {
    r.profiles[b] = branch_profile(r.tree.branches[b], std::move(sections[b]), excluded[b], junction[b], p.lesions,
                                   r.psf_sigma_mm);
  });
  // A branch of an anchored tree (its root within kAnchorReachMm of a wide structure)
  // whose last point lies within that of a wide structure too ends at an ostium: the tree
  // was rooted at a chamber and reaches the aorta from the wrong side.
  if (!mask.to_wide_mm.empty()) {
    const Geometry& g = mask.to_wide_mm.geometry();
    auto at_wide = [&](const CentrelinePoint& pt) {
      const auto [x, y, z] = g.nearest_voxel(pt.position_mm);
      return mask.to_wide_mm(x, y, z) < kAnchorReachMm;
    };
    for (size_t b = 0; b < nb; ++b) {
      const Branch& br = r.tree.branches[b];
      size_t root = b;
      for (size_t hops = 0; r.tree.branches[root].parent >= 0 && hops < nb; ++hops)
        root = static_cast<size_t>(r.tree.branches[root].parent);
      const Branch& rb = r.tree.branches[root];
      r.profiles[b].ends_at_wide = !br.points.empty() && !rb.points.empty() && at_wide(rb.points.front()) &&
                                   at_wide(br.points.back());
    }
  }
  drop_low_contrast(r, min_contrast_hu);
  for (size_t b = 0; b < r.tree.branches.size(); ++b)
    trim_tissue_ends(r.tree.branches[b], r.profiles[b], min_contrast_hu);
  for (size_t b = 0; b < r.tree.branches.size(); ++b) {
    for (Lesion& l : find_lesions(r.tree.branches[b], r.profiles[b], p.lesions)) {
      l.id = static_cast<int>(r.lesions.size()) + 1;
      paint_lesion(r.map, r.tree.branches[b], r.profiles[b], l, p.map_taper);
      r.lesions.push_back(l);
    }
  }
  return r;
}

namespace {

class LumenProfileMeasure : public Measure {
 public:
  explicit LumenProfileMeasure(const ParamSet& s) : p_(LumenProfileParams::from(s)) {}
  Volume<float> run(const Volume<float>& image, MeasureContext& ctx) const override {
    LumenProfileParams p = p_;
    p.mask.backend = ctx.backend;
    return detect_lesions(image, p).map;
  }

 private:
  LumenProfileParams p_;
};

}  // namespace

STENOMAP_REGISTER_PLUGIN(lumen_profile,
                         (PluginInfo{PluginKind::Measure, "lumen_profile",
                                     "lumen-profile stenosis detector: centrelines, cross-sectional lumen area, robust "
                                     "reference diameter, degree 1 - d/d_ref on lesion voxels",
                                     lumen_profile_params()}),
                         MeasureFactory([](const ParamSet& p) { return std::make_unique<LumenProfileMeasure>(p); }));

}  // namespace stenomap
