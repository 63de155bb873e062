#include "framework/volume/run_labelling.h"

#include <algorithm>
#include <numeric>

namespace stenomap {

namespace {

// Union-find over run indices; the root of a set is its smallest run index, so the
// numbering of components follows the raster order of their first run.
class DisjointRuns {
 public:
  explicit DisjointRuns(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), uint32_t{0}); }
  uint32_t find(uint32_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent_[b] = a;
    else if (b < a) parent_[a] = b;
  }

 private:
  std::vector<uint32_t> parent_;
};

// Joins every run of row `cur` to the runs of row `nb` of the same class whose x range
// overlaps, widened by `slack` voxels (1 where a diagonal step in x is allowed).
void join_rows(const RunImage& r, int64_t cur, int64_t nb, int32_t slack, DisjointRuns& sets) {
  uint64_t j = r.row_start[nb];
  const uint64_t nb_end = r.row_start[nb + 1];
  for (uint64_t i = r.row_start[cur]; i < r.row_start[cur + 1]; ++i) {
    const Run& a = r.runs[i];
    while (j < nb_end && r.runs[j].x_end + slack <= a.x_begin) ++j;
    for (uint64_t k = j; k < nb_end && r.runs[k].x_begin < a.x_end + slack; ++k)
      if (r.runs[k].value == a.value) sets.unite(static_cast<uint32_t>(i), static_cast<uint32_t>(k));
  }
}

}  // namespace

Components label_components(RunImage runs, Connectivity c) {
  const int64_t ny = runs.size[1], nz = runs.size[2];
  DisjointRuns sets(runs.runs.size());
  const int32_t in_plane_slack = c == Connectivity::Face ? 0 : 1;  // (y-1, z) and (y, z-1)
  const int32_t diagonal_slack = c == Connectivity::Vertex ? 1 : 0;  // (y-1, z-1) and (y+1, z-1)
  for (int64_t z = 0; z < nz; ++z)
    for (int64_t y = 0; y < ny; ++y) {
      const int64_t cur = runs.row(y, z);
      if (runs.row_start[cur] == runs.row_start[cur + 1]) continue;
      if (y > 0) join_rows(runs, cur, runs.row(y - 1, z), in_plane_slack, sets);
      if (z > 0) join_rows(runs, cur, runs.row(y, z - 1), in_plane_slack, sets);
      if (c == Connectivity::Face || z == 0) continue;
      if (y > 0) join_rows(runs, cur, runs.row(y - 1, z - 1), diagonal_slack, sets);
      if (y + 1 < ny) join_rows(runs, cur, runs.row(y + 1, z - 1), diagonal_slack, sets);
    }

  Components out;
  out.run_component.resize(runs.runs.size());
  for (uint32_t i = 0; i < runs.runs.size(); ++i) {
    const uint32_t root = sets.find(i);
    if (root == i) {
      out.run_component[i] = static_cast<uint32_t>(out.sizes.size());
      out.sizes.push_back(0);
    } else {
      out.run_component[i] = out.run_component[root];  // root < i: already numbered
    }
    out.sizes[out.run_component[i]] += runs.runs[i].x_end - runs.runs[i].x_begin;
  }
  out.runs = std::move(runs);
  return out;
}

std::optional<uint32_t> Components::component_at(int64_t x, int64_t y, int64_t z) const {
  const int64_t row = runs.row(y, z);
  auto first = runs.runs.begin() + static_cast<int64_t>(runs.row_start[row]);
  auto last = runs.runs.begin() + static_cast<int64_t>(runs.row_start[row + 1]);
  auto it = std::upper_bound(first, last, x, [](int64_t v, const Run& r) { return v < r.x_end; });
  if (it == last || it->x_begin > x) return std::nullopt;
  return run_component[static_cast<size_t>(it - runs.runs.begin())];
}

Volume<uint32_t> Components::label_volume(const Geometry& g) const {
  Volume<uint32_t> labels(g, 0u);
  const int64_t ny = runs.size[1], nz = runs.size[2];
  for (int64_t z = 0; z < nz; ++z)
    for (int64_t y = 0; y < ny; ++y) {
      const int64_t row = runs.row(y, z);
      for (uint64_t i = runs.row_start[row]; i < runs.row_start[row + 1]; ++i)
        std::fill(&labels(runs.runs[i].x_begin, y, z), &labels(0, y, z) + runs.runs[i].x_end, run_component[i] + 1);
    }
  return labels;
}

}  // namespace stenomap
