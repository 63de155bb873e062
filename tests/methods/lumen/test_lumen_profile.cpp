// The lumen-profile detector on phantoms with known geometry.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/registry/registry.h"
#include "framework/volume/hu_check.h"
#include "framework/render/cpr.h"
#include "methods/lumen/intensity_model.h"
#include "methods/lumen/lesion_files.h"
#include "methods/lumen/lumen_profile.h"
#include "phantoms/phantom.h"
#include "tests/support.h"

using namespace stenomap;

namespace {

LumenProfileParams defaults(std::vector<std::string> set = {}) {
  return LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", set));
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

}  // namespace

TEST_CASE("three straight tubes: one lesion per stenosis, at its centre, ordered by degree, with the reference diameter",
          "[lumen]") {
  // Figure 3.5's tubes (3.5 mm, 50/70/90 %, 6 mm cosine stenoses, PSF 0.4 mm) with
  // CT-like noise, in fat. Along-vessel blur fills the throat: with the PSF alone a 90 %
  // cosine stenosis of 6 mm reads 85 % (E[u^2] over the PSF), and near occlusion 1 % of
  // the reference area moves the degree by ~4 points, so the degree is held to 0.2 here
  // (docs/lumen-profile.md, "Known limits").
  const PhantomDataset d =
      generate_phantoms("three_stenoses", 1, {"length_mm=40", "noise_hu=20", "background_hu=-100"}).front();
  const LumenProfileParams p = defaults();
  const LumenProfileResult r = detect_lesions(d.image, p);
  REQUIRE(r.tree.branches.size() == 3);
  REQUIRE(r.lesions.size() == 3);
  std::vector<double> found;
  for (const auto& s : d.meta["stenoses"]) {
    const std::array<double, 3> c{s["centre_mm"][0], s["centre_mm"][1], s["centre_mm"][2]};
    const Lesion* best = nullptr;
    for (const Lesion& l : r.lesions)
      if (!best || distance(l.centre_mm, c) < distance(best->centre_mm, c)) best = &l;
    const double truth = s["obstruction_percent"].get<double>() / 100.0;
    INFO("stenosis " << truth << " found " << best->degree << " at " << distance(best->centre_mm, c) << " mm");
    CHECK(distance(best->centre_mm, c) < 1.5);
    CHECK(std::abs(best->degree - truth) < 0.2);
    CHECK(best->reference_diameter_mm == Approx(3.5).epsilon(0.12));
    CHECK(best->plaque == "noncalcified");
    if (truth >= 0.7) CHECK(best->significant);
    found.push_back(best->degree);
  }
  REQUIRE(found.size() == 3);
  CHECK(found[0] < found[1]);
  CHECK(found[1] < found[2]);
  // The PSF read from the tubes' edges: the 0.4 mm blur with the 0.35 mm voxel's box and
  // the linear interpolation's tent (sqrt(0.4^2 + 0.35^2 / 4) = 0.437 mm).
  CHECK(r.psf_sigma_mm == Approx(0.437).epsilon(0.1));
  // Without the along-arc deblur the degrees read lower, and further from the truth.
  LumenProfileParams plain = p;
  plain.lesions.psf_sigma_mm = 0;
  const LumenProfileResult r0 = detect_lesions(d.image, plain);
  REQUIRE(r0.lesions.size() == 3);
  double err = 0, err0 = 0;
  for (const auto& s : d.meta["stenoses"]) {
    const std::array<double, 3> c{s["centre_mm"][0], s["centre_mm"][1], s["centre_mm"][2]};
    const double truth = s["obstruction_percent"].get<double>() / 100.0;
    auto nearest = [&](const LumenProfileResult& x) {
      const Lesion* best = nullptr;
      for (const Lesion& l : x.lesions)
        if (!best || distance(l.centre_mm, c) < distance(best->centre_mm, c)) best = &l;
      return best->degree;
    };
    INFO("stenosis " << truth << ": " << nearest(r) << " deblurred, " << nearest(r0) << " not");
    CHECK(nearest(r) >= nearest(r0) - 0.02);
    err += std::abs(nearest(r) - truth), err0 += std::abs(nearest(r0) - truth);
  }
  CHECK(err < err0);
}

TEST_CASE("the lesion map holds the degree on the lesions only and its threshold finds the severe ones", "[lumen]") {
  const PhantomDataset d = generate_phantoms("three_stenoses", 1, {"length_mm=40", "background_hu=-100"}).front();
  const LumenProfileParams p = defaults();
  const LumenProfileResult r = detect_lesions(d.image, p);
  const float T = static_cast<float>(p.lesions.significant_degree);
  float peak = 0;
  size_t outside = 0, above = 0;
  for (size_t i = 0; i < r.map.voxels(); ++i) {
    peak = std::max(peak, r.map[i]);
    if (r.map[i] >= T) {
      ++above;
      outside += d.truth[i] == 0;
    }
  }
  CHECK(peak <= 1.0f);
  REQUIRE(above > 0);
  CHECK(double(outside) / above < 0.5);  // mostly on the truth regions (lumen and plaque of the stenosis)
  // Labels 1..3 are the 50, 70 and 90 % stenoses: each carries a lesion; 70 and 90 % reach T.
  for (int label = 1; label <= 3; ++label) {
    float best = 0;
    for (size_t i = 0; i < r.map.voxels(); ++i)
      if (d.truth[i] == label) best = std::max(best, r.map[i]);
    INFO("label " << label << " map peak " << best);
    CHECK(best >= 0.3f);
    if (label >= 2) CHECK(best >= T);
  }
}

TEST_CASE("the map's peak voxel lies on the lesion's centreline, at its degree", "[lumen]") {
  // A segment scorer assigns a region to the segment of its peak voxel: the peak must lie
  // in the lumen at the lesion's most severe point, not at the rim of a plateau.
  const PhantomDataset d = generate_phantoms("three_stenoses", 1, {"length_mm=40", "background_hu=-100"}).front();
  const LumenProfileResult r = detect_lesions(d.image, defaults());
  REQUIRE(!r.lesions.empty());
  const Lesion& worst = *std::max_element(r.lesions.begin(), r.lesions.end(),
                                          [](const Lesion& a, const Lesion& b) { return a.degree < b.degree; });
  size_t at = 0;
  for (size_t i = 0; i < r.map.voxels(); ++i)
    if (r.map[i] > r.map[at]) at = i;
  const auto& g = r.map.geometry();
  const int64_t x = at % g.size[0], y = (at / g.size[0]) % g.size[1], z = at / (g.size[0] * g.size[1]);
  const auto peak_mm = g.to_physical({double(x), double(y), double(z)});
  CHECK(distance(peak_mm, worst.centre_mm) <= 1.0);
  CHECK(r.map[at] == Approx(worst.degree).margin(0.02));
  CHECK(d.truth[at] > 0);
}

TEST_CASE("every lesion's map holds its degree itself: a lesion listed at T_constrict is above it for the scorers", "[lumen]") {
  // The map tapers from the centreline, and no voxel's centre lies on it: the voxel
  // nearest each centreline point holds the point's degree (before: 0.993-1.000 of it on
  // calcified_lm8, so a lesion of 45.2 % held no voxel above 0.45).
  const PhantomDataset d = generate_phantoms("three_stenoses", 1, {"length_mm=40", "background_hu=-100"}).front();
  const LumenProfileResult r = detect_lesions(d.image, defaults());
  REQUIRE(r.lesions.size() >= 2);
  const auto& g = r.map.geometry();
  for (const Lesion& l : r.lesions) {
    const auto c = g.to_index(l.centre_mm);
    float peak = 0;
    for (int64_t z = std::max<int64_t>(0, std::llround(c[2]) - 6); z <= std::min<int64_t>(g.size[2] - 1, std::llround(c[2]) + 6); ++z)
      for (int64_t y = std::max<int64_t>(0, std::llround(c[1]) - 6); y <= std::min<int64_t>(g.size[1] - 1, std::llround(c[1]) + 6); ++y)
        for (int64_t x = std::max<int64_t>(0, std::llround(c[0]) - 6); x <= std::min<int64_t>(g.size[0] - 1, std::llround(c[0]) + 6); ++x)
          peak = std::max(peak, r.map(x, y, z));
    CAPTURE(l.degree, peak);
    CHECK(peak == Approx(l.degree).epsilon(1e-6));
  }
}

TEST_CASE("in the straightened CPR the narrowest row lies within 1 mm of the stenosis's arc", "[lumen][cpr]") {
  const PhantomDataset d = generate_phantoms("three_stenoses", 1, {"length_mm=40", "background_hu=-100"}).front();
  const LumenProfileResult r = detect_lesions(d.image, defaults());
  REQUIRE(!r.lesions.empty());
  for (const Lesion& l : r.lesions) {
    if (!l.significant) continue;
    const Branch& b = r.tree.branches[l.branch];
    std::vector<std::array<double, 3>> points;
    for (const auto& p : b.points) points.push_back(p.position_mm);
    render::CprOptions o;
    o.pixel_mm = 0.2;
    o.half_width_mm = 3;
    o.window = 600;  // grey 0.5 at 100 HU: half way between tissue (-100) and blood
    o.level = 100;
    const render::Image cpr = render::render_straightened_cpr(d.image, render::CprPath(points), o);
    // The truth: the arc of the branch point nearest the phantom's stenosis centre.
    double truth_arc = 0, nearest = 1e9;
    for (const auto& s : d.meta["stenoses"]) {
      std::array<double, 3> c{s["centre_mm"][0].get<double>(), s["centre_mm"][1].get<double>(), s["centre_mm"][2].get<double>()};
      for (const auto& p : b.points)
        if (distance(p.position_mm, c) < nearest) nearest = distance(p.position_mm, c), truth_arc = p.arc_mm;
    }
    int narrowest = -1, least = 1 << 30;
    for (int row = 0; row < cpr.height; ++row) {
      if (std::abs(row * o.pixel_mm - truth_arc) > 5) continue;
      int bright = 0;
      for (int x = 0; x < cpr.width; ++x) bright += cpr.pixel(x, row)[0] > 128;
      if (bright < least) least = bright, narrowest = row;
    }
    CAPTURE(l.id, l.degree, truth_arc, l.centre);
    CHECK(std::abs(narrowest * o.pixel_mm - truth_arc) <= 1.0);
    CHECK(std::abs(b.points[l.centre].arc_mm - truth_arc) <= 1.0);
  }
}

TEST_CASE("a calcified 70 % stenosis is found, significant, and classed calcified", "[lumen]") {
  const PhantomDataset calcified = generate_phantoms("three_stenoses", 1,
      {"length_mm=40", "background_hu=-100", "noise_hu=20", "plaque=calcified", "obstructions=0.7"}).front();
  const LumenProfileResult r = detect_lesions(calcified.image, defaults());
  REQUIRE(r.lesions.size() == 1);
  CHECK(r.lesions[0].significant);
  CHECK(r.lesions[0].plaque == "calcified");
}

TEST_CASE("the lesions do not depend on how the scan's axes are stored: x and y flipped (LPS) read the same", "[lumen]") {
  // The same voxels in the same physical places, stored with the i and j axes reversed
  // (direction diag(-1, -1, 1), as a DICOM series in LPS often is): the centrelines,
  // cross-sections and the calcium's 3D region all work in the patient frame.
  const PhantomDataset d = generate_phantoms("three_stenoses", 1,
      {"length_mm=40", "background_hu=-100", "noise_hu=20", "plaque=calcified", "obstructions=0.5,0.7"}).front();
  const Volume<float>& a = d.image;
  Geometry g = a.geometry();
  g.direction = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
  g.origin = a.geometry().to_physical({double(a.nx() - 1), double(a.ny() - 1), 0});
  Volume<float> flipped(g);
  for (int64_t z = 0; z < a.nz(); ++z)
    for (int64_t y = 0; y < a.ny(); ++y)
      for (int64_t x = 0; x < a.nx(); ++x) flipped(a.nx() - 1 - x, a.ny() - 1 - y, z) = a(x, y, z);
  REQUIRE(distance(flipped.geometry().to_physical({0, 0, 0}), a.geometry().to_physical({double(a.nx() - 1), double(a.ny() - 1), 0})) < 1e-9);
  const LumenProfileResult r = detect_lesions(a, defaults()), f = detect_lesions(flipped, defaults());
  REQUIRE(r.lesions.size() == 2);
  REQUIRE(f.lesions.size() == r.lesions.size());
  for (size_t k = 0; k < r.lesions.size(); ++k) {
    CAPTURE(k, r.lesions[k].degree, f.lesions[k].degree);
    CHECK(distance(f.lesions[k].centre_mm, r.lesions[k].centre_mm) < 0.5);
    CHECK(f.lesions[k].degree == Approx(r.lesions[k].degree).margin(0.02));
    CHECK(f.lesions[k].mld_mm == Approx(r.lesions[k].mld_mm).margin(0.05));
    CHECK(f.lesions[k].plaque == r.lesions[k].plaque);
  }
}

TEST_CASE("no vessel: an empty lesion list and a note, not an error", "[lumen][bad-input]") {
  Geometry g;
  g.size = {40, 40, 30};
  g.spacing = {0.4, 0.4, 0.5};
  Volume<float> fat(g, -100.f);
  for (size_t i = 0; i < fat.voxels(); ++i) fat[i] += static_cast<float>(static_cast<int>(i * 2654435761u % 61) - 30);
  const LumenProfileResult r = detect_lesions(fat, defaults());
  CHECK(r.lesions.empty());
  CHECK(r.tree.branches.empty());
  REQUIRE(!r.notes.empty());
  CHECK(lesions_document(r)["lesions"].empty());
}

TEST_CASE("a scan too small to read its PSF from gets a note naming the parameter; a declared PSF needs none",
          "[lumen][bad-input]") {
  // One 5 mm tube: its ~24 sections, less those near its ends, are fewer than the PSF needs.
  const PhantomDataset d = generate_phantoms("three_stenoses", 1,
                                             {"length_mm=5", "stenosis_length_mm=1", "diameter_mm=1.5",
                                              "background_hu=-100", "obstructions=0.5"})
                               .front();
  const LumenProfileResult r = detect_lesions(d.image, defaults());
  REQUIRE(r.tree.branches.size() == 1);
  CHECK(r.psf_sigma_mm == 0);
  REQUIRE(r.notes.size() == 1);
  CHECK_THAT(r.notes[0], Catch::Contains("PSF") && Catch::Contains("psf_sigma_mm"));
  const LumenProfileResult declared = detect_lesions(d.image, defaults({"psf_sigma_mm=0.4"}));
  CHECK(declared.psf_sigma_mm == Approx(0.4));
  CHECK(declared.notes.empty());
  // The three 30 mm tubes have edges enough.
  const PhantomDataset three = generate_phantoms("three_stenoses", 1, {"background_hu=-100"}).front();
  const LumenProfileResult full = detect_lesions(three.image, defaults());
  CHECK(full.psf_sigma_mm > 0.3);
  CHECK(full.notes.empty());
}

TEST_CASE("NaN voxels are a clean error; a volume not in HU gets a warning naming the fix", "[lumen][bad-input]") {
  const PhantomDataset d = generate_phantoms("three_stenoses", 1, {"length_mm=20", "background_hu=-100"}).front();
  Volume<float> bad = d.image.clone();
  bad[bad.voxels() / 2] = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(detect_lesions(bad, defaults()), Catch::Contains("NaN") || Catch::Contains("finite"));
  CHECK(hu_warning(d.image).empty());
  Volume<float> shifted = d.image.clone();
  for (float& v : shifted) v += 1024.f;
  CHECK_THAT(hu_warning(shifted), Catch::Contains("HU") && Catch::Contains("1024"));
}

TEST_CASE("seed points keep only the trees through them", "[lumen]") {
  const PhantomDataset d = generate_phantoms("three_stenoses", 1, {"length_mm=40", "background_hu=-100"}).front();
  const LumenProfileResult all = detect_lesions(d.image, defaults());
  REQUIRE(all.tree.branches.size() == 3);
  const auto& p = all.tree.branches[1].points[all.tree.branches[1].points.size() / 2].position_mm;
  const LumenProfileResult one = detect_lesions(d.image, defaults({fmt::format("seeds_mm={},{},{}", p[0], p[1], p[2])}));
  REQUIRE(one.tree.branches.size() == 1);
  CHECK(one.lesions.size() == 1);
  CHECK(distance(one.tree.branches[0].points[one.tree.branches[0].points.size() / 2].position_mm, p) < 1.0);
}

TEST_CASE("files: CSV rows per lesion and per centreline point, a Slicer curve per branch", "[lumen]") {
  const PhantomDataset d = generate_phantoms("three_stenoses", 1, {"length_mm=30", "background_hu=-100"}).front();
  const LumenProfileResult r = detect_lesions(d.image, defaults());
  const std::string csv = lesions_csv(r);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == static_cast<long>(r.lesions.size()) + 1);
  size_t points = 0;
  for (const auto& b : r.tree.branches) points += b.points.size();
  const std::string cl = centrelines_csv(r);
  CHECK(std::count(cl.begin(), cl.end(), '\n') == static_cast<long>(points) + 1);
  const auto mk = slicer_markups(r.tree);
  REQUIRE(mk["markups"].size() == r.tree.branches.size());
  CHECK(mk["markups"][0]["type"] == "Curve");
  CHECK(mk["markups"][0]["coordinateSystem"] == "LPS");
  CHECK(mk["markups"][0]["controlPoints"].size() == r.tree.branches[0].points.size());
}

TEST_CASE("a narrowing with no vessel after it is the vessel's end; a tail through tissue is not measured", "[lumen]") {
  const LesionParams p = defaults().lesions;
  Branch b;
  const size_t n = 200;  // 50 mm at 0.25 mm
  for (size_t k = 0; k < n; ++k) b.points.push_back({{0, 0, 0.25 * double(k)}, {0, 0, 1}, 1.5, 0.25 * double(k)});
  auto profile = [&](double from_mm, double to_mm) {
    BranchProfile pr;
    pr.sections.resize(n);
    for (auto& cs : pr.sections) cs.centre_hu = 400, cs.background_hu = -100;
    pr.measurable.assign(n, 1);
    pr.reference_mm.assign(n, 3.0);
    pr.diameter_mm.assign(n, 3.0);
    pr.lumen_area_mm2.assign(n, 7.07);
    pr.degree.assign(n, 0.0);
    pr.area_degree.assign(n, 0.0);
    for (size_t k = 0; k < n; ++k)
      if (b.points[k].arc_mm >= from_mm && b.points[k].arc_mm <= to_mm) pr.degree[k] = 0.7, pr.diameter_mm[k] = 0.9;
    return pr;
  };
  CHECK(find_lesions(b, profile(20, 25), p).size() == 1);  // vessel on both sides: a lesion
  CHECK(find_lesions(b, profile(45, 50), p).empty());      // the branch ends narrow: its end
  CHECK(find_lesions(b, profile(0, 5), p).size() == 1);    // at the start: an ostial lesion, kept
  // A path that leaves the vessel at 40 mm and runs on through tissue (contrast 40 HU):
  // the tail is not measured, and a narrowing at the vessel's end is no lesion.
  BranchProfile pr = profile(38, 41);
  for (size_t k = 0; k < n; ++k)
    if (b.points[k].arc_mm > 41) pr.sections[k].centre_hu = 60, pr.sections[k].background_hu = 20;
  CHECK(find_lesions(b, pr, p).size() == 1);  // the noise in the tail passes for vessel
  trim_tissue_ends(b, pr, 250);
  for (size_t k = 0; k < n; ++k)
    if (b.points[k].arc_mm > 42) CHECK_FALSE(pr.measurable[k]);
  CHECK(pr.measurable[100]);
  CHECK(find_lesions(b, pr, p).empty());
  // A root traced in through a myocardium (centre 110 HU over -90: a contrast of 200, under
  // 250) for its first 14 mm, bridged to the vessel: that start, and the 2 mm where the
  // path crosses the vessel's wall, are not measured, and its "narrowing" is no lesion. A
  // low-contrast start no longer than the longest lesion (10 mm) may be an ostial stenosis
  // and is kept; so is a side branch's start in its parent's lumen (a few mm), but not 14
  // mm of tissue before a side branch.
  auto myocardium_start = [&](double to_mm) {
    BranchProfile q = profile(0, to_mm - 0.5);
    for (size_t k = 0; k < n; ++k)
      if (b.points[k].arc_mm < to_mm) q.sections[k].centre_hu = 110, q.sections[k].background_hu = -90;
    return q;
  };
  pr = myocardium_start(14);
  CHECK(find_lesions(b, pr, p).size() == 1);
  trim_tissue_ends(b, pr, 250);
  for (size_t k = 0; k < n; ++k)
    if (b.points[k].arc_mm < 15.5) CHECK_FALSE(pr.measurable[k]);
  CHECK(pr.measurable[70]);  // 17.5 mm
  CHECK(find_lesions(b, pr, p).empty());
  pr = myocardium_start(6);
  trim_tissue_ends(b, pr, 250);
  CHECK(pr.measurable[0]);
  CHECK(find_lesions(b, pr, p).size() == 1);
  b.parent = 0;
  pr = myocardium_start(3);
  trim_tissue_ends(b, pr, 250);
  CHECK(pr.measurable[0]);
  CHECK(find_lesions(b, pr, p).size() == 1);
  pr = myocardium_start(14);
  trim_tissue_ends(b, pr, 250);
  CHECK_FALSE(pr.measurable[0]);
  CHECK(find_lesions(b, pr, p).empty());
  // 20 mm of tissue inside a branch (a path that leaves the vessel and comes back, as
  // through a low-contrast scan's myocardium): it and 2 mm on either side are not
  // measured; the vessel before and after is.
  b.parent = -1;
  pr = profile(30, 30.5);
  for (size_t k = 0; k < n; ++k)
    if (b.points[k].arc_mm >= 15 && b.points[k].arc_mm <= 35) pr.sections[k].centre_hu = 110, pr.sections[k].background_hu = -90;
  trim_tissue_ends(b, pr, 250);
  for (size_t k = 0; k < n; ++k) {
    const double s = b.points[k].arc_mm;
    INFO("arc " << s);
    if (s >= 14 && s <= 36) CHECK_FALSE(pr.measurable[k]);
    if (s < 12 || s > 38) CHECK(pr.measurable[k]);
  }
  CHECK(find_lesions(b, pr, p).empty());
}

TEST_CASE("with the GL backend the mask's smoothing runs on the GPU and the lesions are the same", "[lumen][gl]") {
  const PhantomDataset d = generate_phantoms("three_stenoses", 1, {"length_mm=40", "noise_hu=20", "background_hu=-100"}).front();
  LumenProfileParams p = LumenProfileParams::from(Registry::instance().resolve(PluginKind::Measure, "lumen_profile", {}));
  const LumenProfileResult cpu = detect_lesions(d.image, p);
  p.mask.backend = ComputeBackend::Gl;
  const LumenProfileResult gl = detect_lesions(d.image, p);
  REQUIRE(cpu.lesions.size() == 3);
  REQUIRE(gl.lesions.size() == cpu.lesions.size());
  for (size_t i = 0; i < cpu.lesions.size(); ++i) {
    CHECK(gl.lesions[i].degree == Approx(cpu.lesions[i].degree).margin(1e-3));
    CHECK(gl.lesions[i].length_mm == Approx(cpu.lesions[i].length_mm).margin(1e-3));
  }
  double diff = 0;
  for (size_t i = 0; i < cpu.map.voxels(); ++i) diff = std::max(diff, double(std::abs(cpu.map[i] - gl.map[i])));
  CHECK(diff < 1e-3);
}

TEST_CASE("a low-contrast scan whose RCA tree is rooted in the myocardium's noise: the RCA is kept and its stenoses found",
          "[lumen]") {
  // test9_08 drawn with seed 7 (313 HU blood): the tree's root lies in the myocardium,
  // whose noise passes the lumen threshold, and its first branch runs ~60 mm through it
  // before ~50 mm of RCA. By its median contrast the branch was dropped with both
  // stenoses; its vessel run keeps it, and the tissue before it is not measured.
  PhantomDataset d;
  for (const PhantomSource& s : list_phantoms("test9", 7))
    if (s.name == "test9_08") d = s.generate();
  REQUIRE(d.name == "test9_08");
  const LumenProfileResult r = detect_lesions(d.image, defaults());
  REQUIRE(d.meta["stenoses"].size() == 2);
  for (const auto& st : d.meta["stenoses"]) {
    const auto c = st["centre_mm"].get<std::array<double, 3>>();
    double nearest = std::numeric_limits<double>::infinity();
    for (const Lesion& l : r.lesions)
      if (l.significant) nearest = std::min(nearest, distance(l.centre_mm, c));
    INFO(st.dump());
    CHECK(nearest < 0.5 * st["length_mm"].get<double>() + 2.0);
  }
}

TEST_CASE("a branch that reaches a wide structure, in a tree rooted at one, ends at an ostium; one that ends in fat does not",
          "[lumen]") {
  // An aorta (radius 6 mm) and a chamber (radius 5 mm) 24 mm apart, both wider than
  // max_diameter_mm; one vessel joins them (its tree is rooted at one of them and its
  // branch ends at the other: a run there is an ostial lesion, not the vessel's end), a
  // second leaves the aorta and ends in fat.
  const test::TempDir dir;
  const std::string spec = dir / "ostial_ends.yaml";
  test::write_file(spec,
                   "name: ostial_ends\nsize: [120, 90, 70]\nspacing: [0.4, 0.4, 0.4]\nbackground_hu: -100\n"
                   "imaging: {noise_hu: 10, blur_mm: 0.4}\n"
                   "tubes:\n  - {name: aorta, centreline: {type: straight, from: [6, 18, -5], to: [6, 18, 40]}, radius_mm: 6, "
                   "lumen_hu: 420}\n"
                   "blobs:\n  - {name: chamber, centre: [42, 18, 14], radius_mm: 5, hu: 400}\n"
                   "vessels:\n"
                   "  - {name: LAD, centreline: {type: straight, from: [11.5, 18, 14], to: [37.5, 18, 14]}, radius_mm: 1.5, "
                   "lumen_hu: 410}\n"
                   "  - {name: LCX, centreline: {type: straight, from: [11.5, 18, 24], to: [36, 26, 24]}, radius_mm: 1.5, "
                   "lumen_hu: 410}\n");
  const auto data = generate_phantoms(spec, 1);
  REQUIRE(data.size() == 1);
  const LumenProfileResult r = detect_lesions(data[0].image, defaults());
  const std::array<double, 3> fat_end{36, 26, 24};
  int joining = 0, in_fat = 0;
  for (size_t b = 0; b < r.tree.branches.size(); ++b) {
    const auto& pts = r.tree.branches[b].points;
    REQUIRE(!pts.empty());
    const auto& last = pts.back().position_mm;
    INFO("branch " << b << " ends at " << last[0] << ", " << last[1] << ", " << last[2]);
    if (distance(last, fat_end) < 3) {
      ++in_fat;
      CHECK_FALSE(r.profiles[b].ends_at_wide);
    } else if (std::abs(last[1] - 18) < 2 && std::abs(last[2] - 14) < 2) {
      ++joining;
      CHECK(r.profiles[b].ends_at_wide);
    }
  }
  CHECK(joining == 1);
  CHECK(in_fat == 1);
}
