#include "eval/region_truth.h"

#include <algorithm>
#include <map>

#include "eval/physical_ball.h"
#include "framework/util/error.h"

namespace stenomap::eval {

using Span = RegionTruth::Span;

TruthRegionMode truth_region_mode_from_string(const std::string& s) {
  if (s == "labels") return TruthRegionMode::Labels;
  if (s == "components") return TruthRegionMode::Components;
  throw usage_error("truth_regions", "expected labels or components, got '" + s + "'");
}

const char* to_string(TruthRegionMode m) { return m == TruthRegionMode::Labels ? "labels" : "components"; }

namespace {

struct RegionVoxels {
  int label = 0;
  std::vector<Span> spans;  // raster order
};

// The voxels of each region, grouped by label value or by connected component.
std::vector<RegionVoxels> group_regions(const Volume<uint8_t>& truth, TruthRegionMode mode, Connectivity c) {
  Components comps = label_components(extract_runs(truth, [](uint8_t v) -> uint16_t { return v; }), c);
  const RunImage& r = comps.runs;
  std::map<uint32_t, RegionVoxels> groups;  // key: label value or component
  for (int64_t row = 0; row + 1 < static_cast<int64_t>(r.row_start.size()); ++row)
    for (uint64_t i = r.row_start[row]; i < r.row_start[row + 1]; ++i) {
      const Run& run = r.runs[i];
      const uint32_t key = mode == TruthRegionMode::Labels ? run.value : comps.run_component[i];
      RegionVoxels& g = groups[key];
      g.label = run.value;
      g.spans.push_back({row, run.x_begin, run.x_end});
    }
  std::vector<RegionVoxels> out;
  for (auto& [_, g] : groups) out.push_back(std::move(g));
  return out;
}

TruthRegion describe(const RegionVoxels& v, const Geometry& g) {
  TruthRegion t;
  t.label = v.label;
  double sx = 0, sy = 0, sz = 0;
  for (const Span& s : v.spans) {
    const double n = s.x_end - s.x_begin;
    t.size += s.x_end - s.x_begin;
    sx += (s.x_begin + s.x_end - 1) * n / 2;
    sy += static_cast<double>(s.row % g.size[1]) * n;
    sz += static_cast<double>(s.row / g.size[1]) * n;
  }
  t.centre_voxel = {sx / t.size, sy / t.size, sz / t.size};
  t.centre_mm = g.to_physical(t.centre_voxel);
  return t;
}

// A voxel mask over a box of the volume (the region's bounding box grown by the ball).
class BoxMask {
 public:
  BoxMask(const std::vector<Span>& spans, const Geometry& g, const std::array<int64_t, 3>& grow) {
    lo_ = {g.size[0], g.size[1], g.size[2]};
    hi_ = {-1, -1, -1};
    for (const Span& s : spans) {
      const std::array<int64_t, 3> a{s.x_begin, s.row % g.size[1], s.row / g.size[1]};
      for (int k = 0; k < 3; ++k) {
        lo_[k] = std::min(lo_[k], a[k]);
        hi_[k] = std::max(hi_[k], k == 0 ? int64_t{s.x_end - 1} : a[k]);
      }
    }
    for (int k = 0; k < 3; ++k) {
      lo_[k] = std::max<int64_t>(0, lo_[k] - grow[k]);
      hi_[k] = std::min<int64_t>(g.size[k] - 1, hi_[k] + grow[k]);
      n_[k] = hi_[k] - lo_[k] + 1;
    }
    bits_.assign(static_cast<size_t>(n_[0] * n_[1] * n_[2]), 0);
    ny_ = g.size[1];
  }
  bool inside(int64_t x, int64_t y, int64_t z) const {
    return x >= lo_[0] && y >= lo_[1] && z >= lo_[2] && x <= hi_[0] && y <= hi_[1] && z <= hi_[2];
  }
  uint8_t& at(int64_t x, int64_t y, int64_t z) {
    return bits_[static_cast<size_t>((x - lo_[0]) + n_[0] * ((y - lo_[1]) + n_[1] * (z - lo_[2])))];
  }
  // The set voxels (value != 0) as row spans in raster order.
  std::vector<Span> spans() {
    std::vector<Span> out;
    for (int64_t z = lo_[2]; z <= hi_[2]; ++z)
      for (int64_t y = lo_[1]; y <= hi_[1]; ++y)
        for (int64_t x = lo_[0]; x <= hi_[0];) {
          if (!at(x, y, z)) {
            ++x;
            continue;
          }
          const int64_t b = x;
          while (x <= hi_[0] && at(x, y, z)) ++x;
          out.push_back({y + ny_ * z, static_cast<int32_t>(b), static_cast<int32_t>(x)});
        }
    return out;
  }

 private:
  std::array<int64_t, 3> lo_{}, hi_{}, n_{};
  int64_t ny_ = 0;
  std::vector<uint8_t> bits_;
};

// The region dilated by `ball`: the region itself plus the ball stamped at each
// boundary voxel (a voxel with a 6-neighbour inside the volume but outside the region).
std::vector<Span> dilate(const std::vector<Span>& spans, const Geometry& g, const std::vector<BallOffset>& ball) {
  std::array<int64_t, 3> grow{0, 0, 0};
  for (const BallOffset& o : ball) grow = {std::max(grow[0], o.dx), std::max(grow[1], o.dy), std::max(grow[2], o.dz)};
  BoxMask mask(spans, g, grow);
  constexpr uint8_t kRegion = 1, kReached = 2;
  for (const Span& s : spans)
    for (int64_t x = s.x_begin; x < s.x_end; ++x) mask.at(x, s.row % g.size[1], s.row / g.size[1]) = kRegion;
  auto outside_region = [&](int64_t x, int64_t y, int64_t z) {
    if (x < 0 || y < 0 || z < 0 || x >= g.size[0] || y >= g.size[1] || z >= g.size[2]) return false;
    // The box holds the region, but not always its 6-neighbours: where the ball does not
    // reach along an axis (a tolerance below that axis's spacing), the box is not grown
    // along it (found by ASan: a read past the box).
    if (!mask.inside(x, y, z)) return true;
    return mask.at(x, y, z) != kRegion;
  };
  for (const Span& s : spans) {
    const int64_t y = s.row % g.size[1], z = s.row / g.size[1];
    for (int64_t x = s.x_begin; x < s.x_end; ++x) {
      const bool boundary = outside_region(x - 1, y, z) || outside_region(x + 1, y, z) || outside_region(x, y - 1, z) ||
                            outside_region(x, y + 1, z) || outside_region(x, y, z - 1) || outside_region(x, y, z + 1);
      if (!boundary) continue;
      for (const BallOffset& o : ball)
        if (mask.inside(x + o.dx, y + o.dy, z + o.dz)) {
          uint8_t& m = mask.at(x + o.dx, y + o.dy, z + o.dz);
          if (m != kRegion) m = kReached;
        }
    }
  }
  return mask.spans();
}

}  // namespace

RegionTruth::RegionTruth(const Volume<uint8_t>& truth, double tolerance_mm, TruthRegionMode mode, Connectivity c)
    : geometry_(truth.geometry()), tolerance_mm_(tolerance_mm), mode_(mode) {
  if (!(tolerance_mm >= 0)) throw usage_error("tolerance_mm", "must be >= 0");
  const std::vector<BallOffset> ball = physical_ball(tolerance_mm, geometry_.spacing);
  for (RegionVoxels& v : group_regions(truth, mode, c)) {
    regions_.push_back(describe(v, geometry_));
    reach_.push_back(ball.size() == 1 ? std::move(v.spans) : dilate(v.spans, geometry_, ball));
  }
}

std::vector<int> RegionTruth::touching(size_t k, const Detection& d) const {
  std::vector<int> hits;
  const RunImage& r = d.components.runs;
  for (const Span& s : reach_[k]) {
    auto first = r.runs.begin() + static_cast<int64_t>(r.row_start[s.row]);
    auto last = r.runs.begin() + static_cast<int64_t>(r.row_start[s.row + 1]);
    auto it = std::upper_bound(first, last, s.x_begin, [](int32_t v, const Run& run) { return v < run.x_end; });
    for (; it != last && it->x_begin < s.x_end; ++it) {
      const int region = d.region_of_component[d.components.run_component[static_cast<size_t>(it - r.runs.begin())]];
      if (region >= 0) hits.push_back(region);
    }
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  return hits;
}

}  // namespace stenomap::eval
