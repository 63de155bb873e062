// Ground truth: labels cover exactly the significant stenoses over their stenosed
// length, insignificant ones are listed with label 0, segments and plaque definitions
// hold, intensities are CCTA-like, and the writer round-trips the frame.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "framework/io/image_io.h"
#include "framework/util/results.h"
#include "phantoms/phantom.h"
#include "tests/phantoms/lumen_measure.h"
#include "tests/support.h"

using namespace stenomap;

TEST_CASE("truth regions cover exactly the significant stenoses and insignificant ones have label 0", "[phantoms][truth]") {
  const auto d = generate_phantoms("three_stenoses", 1, {"obstructions=0.3,0.5,0.45,0.9", "stenosis_length_mm=5"}).front();
  std::map<int, int64_t> voxels;
  std::map<int, Eigen::Vector3d> sums;
  std::map<int, std::pair<double, double>> z_range;
  const auto& g = d.truth.geometry();
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x)
        if (int label = d.truth(x, y, z)) {
          const auto p = g.to_physical({double(x), double(y), double(z)});
          voxels[label]++;
          sums.try_emplace(label, Eigen::Vector3d::Zero()).first->second += Eigen::Vector3d(p[0], p[1], p[2]);
          auto [it, fresh] = z_range.try_emplace(label, p[2], p[2]);
          it->second = {std::min(it->second.first, p[2]), std::max(it->second.second, p[2])};
        }
  CHECK(voxels.size() == 2);  // the 50 % and the 90 % stenosis
  int significant = 0;
  for (const auto& st : d.meta["stenoses"]) {
    const int label = st["label"];
    const bool is_significant = st["obstruction_percent"].get<double>() >= 50;
    CHECK(st["significant"].get<bool>() == is_significant);
    if (!is_significant) {
      CHECK(label == 0);
      continue;
    }
    ++significant;
    REQUIRE(voxels.count(label));
    // The region is centred on the stenosis and spans its length (one slice either way).
    const Eigen::Vector3d centroid = sums[label] / double(voxels[label]);
    CHECK((centroid - test::vec(st["centre_mm"])).norm() < 0.3);
    const double span = z_range[label].second - z_range[label].first;
    CHECK(span == Approx(5.0).margin(2 * g.spacing[2]));
    // It holds lumen and plaque: about the reference cross-section times the length.
    const double r = st["reference_diameter_mm"].get<double>() / 2;
    const double volume = voxels[label] * g.spacing[0] * g.spacing[1] * g.spacing[2];
    CHECK(volume == Approx(3.14159 * r * r * 5.0).epsilon(0.15));
  }
  CHECK(significant == 2);
}

TEST_CASE("calcified plaque is more than half calcium (>= 130 HU), mixed plaque less than half", "[phantoms][truth]") {
  for (double ecc : {0.0, 0.8}) {
    for (const char* plaque : {"calcified", "mixed", "noncalcified"}) {
      const auto d = generate_phantoms("three_stenoses", 1,
                                       {std::string("plaque=") + plaque, "eccentricity=" + std::to_string(ecc), "obstructions=0.7"})
                         .front();
      const auto& st = d.meta["stenoses"][0];
      const double share = st["calcium_fraction"];
      INFO(plaque << " eccentricity " << ecc << ": calcium share " << share);
      CHECK(st["plaque_voxels"].get<int64_t>() > 50);
      if (std::string(plaque) == "calcified") CHECK(share > 0.5);
      if (std::string(plaque) == "mixed") CHECK((share > 0.05 && share < 0.5));
      if (std::string(plaque) == "noncalcified") CHECK(share == 0);
    }
  }
  CHECK(generate_phantoms("three_stenoses", 1).front().meta["tissues"]["calcium_hu"].get<double>() >= 130);
}

TEST_CASE("the coronary tree has CCTA-like intensities and labelled segments", "[phantoms][truth]") {
  const auto d = generate_phantoms("coronary_tree", 1).front();
  std::vector<float> lumen, fat;
  std::set<int> segment_ids;
  int64_t unlabelled = 0;
  for (size_t i = 0; i < d.image.voxels(); ++i) {
    if (d.segments[i]) segment_ids.insert(d.segments[i]);
    unlabelled += d.vessel[i] && !d.segments[i];
  }
  CHECK(unlabelled == 0);
  // The lumen's inner voxels (all six neighbours in the mask), free of partial volume.
  for (int64_t z = 1; z + 1 < d.image.nz(); ++z)
    for (int64_t y = 1; y + 1 < d.image.ny(); ++y)
      for (int64_t x = 1; x + 1 < d.image.nx(); ++x)
        if (d.vessel(x, y, z) && d.vessel(x - 1, y, z) && d.vessel(x + 1, y, z) && d.vessel(x, y - 1, z) &&
            d.vessel(x, y + 1, z) && d.vessel(x, y, z - 1) && d.vessel(x, y, z + 1))
          lumen.push_back(d.image(x, y, z));
  for (int64_t z = 0; z < 10; ++z)  // the bottom corner slab is epicardial fat
    for (int64_t y = 0; y < 10; ++y)
      for (int64_t x = 0; x < 10; ++x) fat.push_back(d.image(x, d.image.ny() - 1 - y, z));
  auto median = [](std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  CHECK(median(lumen) > 350);
  CHECK(median(lumen) < 450);
  CHECK(median(fat) == Approx(-100).margin(15));
  std::set<int> listed;
  for (const auto& s : d.meta["segments"]) listed.insert(s["id"].get<int>());
  CHECK(segment_ids == listed);
  CHECK(listed == std::set<int>{1, 2, 3, 5, 6, 7, 8, 9, 10, 11, 12, 13});
  // Each segment's reference grade is its largest stenosis.
  std::map<int, double> grade;
  for (const auto& st : d.meta["stenoses"])
    grade[st["segment"].get<int>()] = std::max(grade[st["segment"].get<int>()], st["obstruction_percent"].get<double>());
  for (const auto& s : d.meta["segments"]) CHECK(s["reference_grade_percent"].get<double>() == grade[s["id"].get<int>()]);
}

TEST_CASE("spacing, origin and direction round-trip through the writer", "[phantoms][io]") {
  test::TempDir dir;
  auto d = generate_phantoms("three_stenoses", 4, {"spacing_mm=0.31", "slice_mm=0.47", "noise_hu=10"}).front();
  // An oblique frame (a rotation about z) and an origin off zero, on every volume.
  const std::array<double, 9> rotation{0.8, -0.6, 0, 0.6, 0.8, 0, 0, 0, 1};
  for (Geometry* g : {&d.image.geometry(), &d.truth.geometry(), &d.vessel.geometry(), &d.segments.geometry()}) {
    g->direction = rotation;
    g->origin = {-12.5, 30.25, 101.0};
  }
  write_phantom(d, dir.path.string());
  const std::string base = dir / d.name;
  const auto image = read_volume<float>(base + ".mha");
  const auto truth = read_volume<uint8_t>(base + ".truth.mha");
  const auto vessel = read_volume<uint8_t>(base + ".vessel.mha");
  const auto segments = read_volume<uint16_t>(base + ".segments.mha");
  for (const Geometry* g : {&image.geometry(), &truth.geometry(), &vessel.geometry(), &segments.geometry()}) {
    CHECK(g->same_grid(d.image.geometry()));
    CHECK(g->spacing[0] == Approx(0.31));
    CHECK(g->spacing[2] == Approx(0.47));
    CHECK(g->origin[1] == Approx(30.25));
    CHECK(g->direction[1] == Approx(-0.6));
  }
  CHECK(std::equal(image.begin(), image.end(), d.image.begin()));
  CHECK(std::equal(truth.begin(), truth.end(), d.truth.begin()));
  CHECK(std::equal(vessel.begin(), vessel.end(), d.vessel.begin()));
  CHECK(std::equal(segments.begin(), segments.end(), d.segments.begin()));
  const auto meta = read_json(base + ".json");
  CHECK(meta == d.meta);
  CHECK(meta["spacing"][2].get<double>() == Approx(0.47));
  CHECK(meta["generator_version"] == kPhantomGeneratorVersion);
}
