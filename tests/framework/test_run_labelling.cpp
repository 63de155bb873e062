// The run-based labeller against exhaustive neighbour checks and a flood-fill peer.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <map>
#include <queue>
#include <random>

#include "framework/volume/run_labelling.h"
#include "tests/eval/hand_built.h"

using namespace stenomap;


namespace {

Components label_mask(const Volume<uint8_t>& mask, Connectivity c) {
  return label_components(extract_runs(mask, [](uint8_t v) -> uint16_t { return v; }), c);
}

bool neighbours(int dx, int dy, int dz, Connectivity c) {
  const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
  return nonzero >= 1 && nonzero <= (c == Connectivity::Face ? 1 : c == Connectivity::Edge ? 2 : 3);
}

// Flood fill with an explicit neighbour list: the obvious, slow labelling. Voxels
// join when they are neighbours and have the same non-zero value.
Volume<uint32_t> flood_fill(const Volume<uint8_t>& v, Connectivity c) {
  Volume<uint32_t> labels = v.like<uint32_t>(0u);
  uint32_t next = 0;
  for (int64_t z = 0; z < v.nz(); ++z)
    for (int64_t y = 0; y < v.ny(); ++y)
      for (int64_t x = 0; x < v.nx(); ++x) {
        if (!v(x, y, z) || labels(x, y, z)) continue;
        labels(x, y, z) = ++next;
        std::queue<std::array<int64_t, 3>> todo;
        todo.push({x, y, z});
        while (!todo.empty()) {
          auto [px, py, pz] = todo.front();
          todo.pop();
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const int64_t qx = px + dx, qy = py + dy, qz = pz + dz;
                if (!neighbours(dx, dy, dz, c) || !v.inside(qx, qy, qz)) continue;
                if (v(qx, qy, qz) != v(px, py, pz) || labels(qx, qy, qz)) continue;
                labels(qx, qy, qz) = next;
                todo.push({qx, qy, qz});
              }
        }
      }
  return labels;
}

// Flood fill numbers components in raster order of their first voxel, as the labeller
// does, so the two label volumes must be identical (component + 1 = flood label).
void require_same_labels(const Volume<uint32_t>& a, const Volume<uint32_t>& b) {
  size_t differ = 0;
  for (size_t i = 0; i < a.voxels(); ++i) differ += a[i] != b[i];
  REQUIRE(differ == 0);
}

Volume<uint8_t> random_classes(Geometry g, double density, int classes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> cls(1, classes);
  Volume<uint8_t> v(g, 0);
  for (auto& x : v) x = u(rng) < density ? static_cast<uint8_t>(cls(rng)) : 0;
  return v;
}

}  // namespace

TEST_CASE("two voxels at each of the 26 offsets are one component exactly when the connectivity joins them",
          "[eval][labelling]") {
  for (Connectivity c : {Connectivity::Face, Connectivity::Edge, Connectivity::Vertex})
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy && !dz) continue;
          Volume<uint8_t> v(test::grid(3, 3, 3), 0);
          v(1, 1, 1) = 1;
          v(1 + dx, 1 + dy, 1 + dz) = 1;
          INFO("connectivity " << to_int(c) << " offset " << dx << " " << dy << " " << dz);
          CHECK(label_mask(v, c).count() == (neighbours(dx, dy, dz, c) ? 1u : 2u));
        }
}

TEST_CASE("a staircase of diagonal steps is four pieces at 6, joins edge steps at 18 and everything at 26",
          "[eval][labelling]") {
  Volume<uint8_t> v(test::grid(8, 8, 8), 0);
  v(1, 1, 1) = v(2, 2, 1) = 1;  // edge step (x, y)
  v(3, 3, 2) = 1;               // corner step from (2, 2, 1)
  v(3, 4, 3) = 1;               // edge step (y, z)
  CHECK(label_mask(v, Connectivity::Face).count() == 4);
  CHECK(label_mask(v, Connectivity::Edge).count() == 2);
  CHECK(label_mask(v, Connectivity::Vertex).count() == 1);
}

TEST_CASE("a U shape whose arms meet only at the bottom is one component with the size of all its voxels",
          "[eval][labelling]") {
  Volume<uint8_t> v(test::grid(9, 9, 3), 0);
  test::fill_box<uint8_t>(v, {1, 1, 1}, {1, 7, 1}, 1);  // left arm
  test::fill_box<uint8_t>(v, {7, 1, 1}, {7, 7, 1}, 1);  // right arm
  test::fill_box<uint8_t>(v, {1, 7, 1}, {7, 7, 1}, 1);  // bottom, seen last in raster order
  Components c = label_mask(v, Connectivity::Face);
  REQUIRE(c.count() == 1);
  CHECK(c.sizes[0] == 7 + 7 + 5);
}

TEST_CASE("runs of different classes never join, even when they touch", "[eval][labelling]") {
  Volume<uint8_t> v(test::grid(6, 1, 1), 0);
  v(0, 0, 0) = v(1, 0, 0) = 1;
  v(2, 0, 0) = v(3, 0, 0) = 2;
  Components c = label_mask(v, Connectivity::Vertex);
  REQUIRE(c.count() == 2);
  CHECK(c.sizes == std::vector<int64_t>{2, 2});
}

TEST_CASE("an empty volume has no components and component_at finds none", "[eval][labelling]") {
  Volume<uint8_t> v(test::grid(4, 3, 2), 0);
  Components c = label_mask(v, Connectivity::Vertex);
  CHECK(c.count() == 0);
  CHECK_FALSE(c.component_at(2, 1, 1).has_value());
}

TEST_CASE("on random volumes the labeller equals a flood fill for 6, 18 and 26 connectivity", "[eval][labelling]") {
  const Geometry g = test::grid(23, 17, 11);
  for (double density : {0.1, 0.3, 0.5, 0.7})
    for (int classes : {1, 3})
      for (Connectivity c : {Connectivity::Face, Connectivity::Edge, Connectivity::Vertex}) {
        INFO("density " << density << " classes " << classes << " connectivity " << to_int(c));
        Volume<uint8_t> v = random_classes(g, density, classes, static_cast<unsigned>(density * 100 + classes));
        Components comps = label_mask(v, c);
        Volume<uint32_t> ours = comps.label_volume(g);
        require_same_labels(ours, flood_fill(v, c));
        size_t mismatched_lookups = 0;
        for (int64_t z = 0; z < g.size[2]; ++z)
          for (int64_t y = 0; y < g.size[1]; ++y)
            for (int64_t x = 0; x < g.size[0]; ++x) {
              auto at = comps.component_at(x, y, z);
              mismatched_lookups += (at ? *at + 1 : 0u) != ours(x, y, z);
            }
        CHECK(mismatched_lookups == 0);
      }
}
