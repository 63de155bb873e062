#include "methods/lumen/centreline_tree.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <queue>
#include <stdexcept>
#include <utility>

#include "framework/volume/distance_transform.h"
#include "methods/lumen/coronary_mask.h"

namespace stenomap {

namespace {

using Vec = std::array<double, 3>;
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

// One component's voxels with a local index, and its 26-neighbour steps in mm.
struct Component {
  const Geometry* grid;
  std::vector<size_t> voxels;
  std::vector<int32_t>* local;  // grid-sized: local index or -1

  std::array<int64_t, 3> xyz(size_t i) const {
    const int64_t nx = grid->size[0], ny = grid->size[1];
    return {static_cast<int64_t>(i % nx), static_cast<int64_t>((i / nx) % ny), static_cast<int64_t>(i / (nx * ny))};
  }
  template <class F>
  void neighbours(int32_t v, F&& f) const {
    const auto [x, y, z] = xyz(voxels[v]);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy && !dz) continue;
          const int64_t X = x + dx, Y = y + dy, Z = z + dz;
          if (X < 0 || Y < 0 || Z < 0 || X >= grid->size[0] || Y >= grid->size[1] || Z >= grid->size[2]) continue;
          const int32_t w = (*local)[X + grid->size[0] * (Y + grid->size[1] * Z)];
          if (w < 0) continue;
          const double sx = dx * grid->spacing[0], sy = dy * grid->spacing[1], sz = dz * grid->spacing[2];
          f(w, std::sqrt(sx * sx + sy * sy + sz * sz));
        }
  }
};

// Dijkstra from `source` over a graph of `n` nodes whose `neighbours(v, f)` calls f(w, l)
// for each step of length l (mm) from v to w; the cost of that step is l * weight[w].
// With a `target`, it stops once the target's distance is final.
template <class Graph>
void dijkstra(const Graph& c, size_t n, int32_t source, const std::vector<double>& weight, std::vector<double>& dist,
              std::vector<int32_t>* parent, int32_t target = -1) {
  dist.assign(n, kInf);
  if (parent) parent->assign(n, -1);
  using Item = std::pair<double, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[source] = 0;
  queue.push({0, source});
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (v == target) break;
    c.neighbours(v, [&](int32_t w, double l) {
      const double nd = d + l * weight[w];
      if (nd < dist[w]) {
        dist[w] = nd;
        if (parent) (*parent)[w] = v;
        queue.push({nd, w});
      }
    });
  }
}

// A traced path of voxel indices (local), from its start (root or junction) to its end.
struct RawBranch {
  std::vector<int32_t> path;
  int parent = -1, parent_point = -1;
};

std::vector<RawBranch> teasar(const Component& c, const std::vector<double>& depth, int32_t root,
                              double min_branch_mm) {
  const size_t n = c.voxels.size();
  std::vector<double> ones(n, 1.0), centred(n), geodesic, cost;
  for (size_t v = 0; v < n; ++v) centred[v] = 1.0 / std::max(depth[v] * depth[v], 1e-3);
  std::vector<int32_t> parent;
  dijkstra(c, n, root, ones, geodesic, nullptr);
  dijkstra(c, n, root, centred, cost, &parent);

  std::vector<uint8_t> covered(n, 0);
  std::vector<int32_t> on_branch(n, -1), on_point(n, -1);
  std::vector<RawBranch> out;
  const auto& sp = c.grid->spacing;
  auto cover = [&](int32_t v) {
    const double r = 1.5 * depth[v] + 0.5;
    const auto [x, y, z] = c.xyz(c.voxels[v]);
    const int64_t rx = std::ceil(r / sp[0]), ry = std::ceil(r / sp[1]), rz = std::ceil(r / sp[2]);
    for (int64_t Z = std::max<int64_t>(0, z - rz); Z <= std::min(c.grid->size[2] - 1, z + rz); ++Z)
      for (int64_t Y = std::max<int64_t>(0, y - ry); Y <= std::min(c.grid->size[1] - 1, y + ry); ++Y)
        for (int64_t X = std::max<int64_t>(0, x - rx); X <= std::min(c.grid->size[0] - 1, x + rx); ++X) {
          const double ddx = (X - x) * sp[0], ddy = (Y - y) * sp[1], ddz = (Z - z) * sp[2];
          if (ddx * ddx + ddy * ddy + ddz * ddz > r * r) continue;
          const size_t gi = X + c.grid->size[0] * (Y + c.grid->size[1] * Z);
          const int32_t w = (*c.local)[gi];
          if (w >= 0 && static_cast<size_t>(w) < n && c.voxels[w] == gi) covered[w] = 1;  // this component's
        }
  };
  for (int guard = 0; guard < 4096; ++guard) {
    int32_t target = -1;
    for (size_t v = 0; v < n; ++v)
      if (!covered[v] && std::isfinite(geodesic[v]) && (target < 0 || geodesic[v] > geodesic[target])) target = v;
    if (target < 0) break;
    std::vector<int32_t> path;
    int32_t v = target;
    while (v >= 0 && on_branch[v] < 0) {
      path.push_back(v);
      if (v == root) break;
      v = parent[v];
    }
    const bool joins = v >= 0 && on_branch[v] >= 0;
    if (joins) path.push_back(v);
    std::reverse(path.begin(), path.end());  // start (junction or root) -> end
    double length = 0;
    for (size_t k = 1; k < path.size(); ++k) length += std::abs(geodesic[path[k]] - geodesic[path[k - 1]]);
    const double join_radius = joins ? depth[path.front()] : 0.0;
    for (int32_t w : path) cover(w);
    covered[target] = 1;
    if (out.empty() ? path.size() < 2 : length < min_branch_mm + join_radius) continue;  // a spur
    RawBranch b;
    b.path = path;
    if (joins) {
      b.parent = on_branch[path.front()];
      b.parent_point = on_point[path.front()];
    }
    const int id = static_cast<int>(out.size());
    for (size_t k = joins ? 1 : 0; k < path.size(); ++k) {
      on_branch[path[k]] = id;
      on_point[path[k]] = static_cast<int>(k);
    }
    out.push_back(std::move(b));
  }
  return out;
}

// Gaussian smoothing of a polyline along its arc (sigma in mm), ends kept, then
// resampling every `step` mm; the tangent at a point is the chord between the points
// `tangent_half` mm before and after it (one-sided at the ends).
std::vector<CentrelinePoint> smooth_and_resample(const std::vector<Vec>& raw, double sigma, double step,
                                                 double tangent_half) {
  const size_t n = raw.size();
  std::vector<double> arc(n, 0.0);
  for (size_t k = 1; k < n; ++k) arc[k] = arc[k - 1] + norm(sub(raw[k], raw[k - 1]));
  std::vector<Vec> smooth(n);
  for (size_t k = 0; k < n; ++k) {
    // The window shrinks near the ends so they stay where they are.
    const double s = std::min({sigma, arc[k] / 2, (arc[n - 1] - arc[k]) / 2});
    if (s <= 1e-6) {
      smooth[k] = raw[k];
      continue;
    }
    Vec acc{0, 0, 0};
    double wsum = 0;
    for (size_t j = 0; j < n; ++j) {
      const double d = arc[j] - arc[k];
      if (std::abs(d) > 3 * s) continue;
      const double w = std::exp(-0.5 * d * d / (s * s));
      for (int a = 0; a < 3; ++a) acc[a] += w * raw[j][a];
      wsum += w;
    }
    for (int a = 0; a < 3; ++a) smooth[k][a] = acc[a] / wsum;
  }
  std::vector<double> sarc(n, 0.0);
  for (size_t k = 1; k < n; ++k) sarc[k] = sarc[k - 1] + norm(sub(smooth[k], smooth[k - 1]));
  std::vector<CentrelinePoint> out;
  const double total = sarc[n - 1];
  const int m = std::max(1, static_cast<int>(std::round(total / step)));
  size_t j = 0;
  for (int i = 0; i <= m; ++i) {
    const double s = total * i / m;
    while (j + 2 < n && sarc[j + 1] < s) ++j;
    const double seg = sarc[j + 1] - sarc[j];
    const double t = seg > 0 ? std::clamp((s - sarc[j]) / seg, 0.0, 1.0) : 0.0;
    CentrelinePoint p;
    for (int a = 0; a < 3; ++a) p.position_mm[a] = smooth[j][a] + t * (smooth[j + 1][a] - smooth[j][a]);
    p.arc_mm = s;
    out.push_back(p);
  }
  chord_tangents(out, tangent_half);
  return out;
}

struct Traced {
  std::vector<RawBranch> branches;
  std::vector<size_t> voxels;  // the component's
  size_t root = 0;             // the root's voxel (grid index)
  bool anchored = false;       // rooted at a wide structure (the aorta)
};

// `preferred_roots` (grid indices): a component without a wide structure within 3 mm is
// rooted at the first of them it holds, else at an end of its longest path.
std::vector<Traced> trace_all(const Volume<uint8_t>& lumen, const Volume<float>& depth_mm,
                              const Volume<float>& to_wide, const CentrelineParams& p,
                              const std::vector<size_t>& preferred_roots = {}) {
  const auto comps = connected_components(lumen);
  std::vector<Traced> out(comps.size());
  // One grid of local indices for all components: they are disjoint, and a mask
  // neighbour of a component's voxel is in the same component.
  std::vector<int32_t> local(lumen.voxels(), -1);
  for (const auto& comp : comps)
    for (size_t v = 0; v < comp.size(); ++v) local[comp[v]] = static_cast<int32_t>(v);
  tbb::parallel_for(size_t{0}, comps.size(), [&](size_t ci) {
    Component c{&lumen.geometry(), comps[ci], &local};
    std::vector<double> depth(c.voxels.size());
    for (size_t v = 0; v < c.voxels.size(); ++v) depth[v] = depth_mm[c.voxels[v]];
    // Root: nearest to a wide structure (within 3 mm), else an end of the longest path.
    int32_t root = -1;
    if (!to_wide.empty()) {
      double best = kAnchorReachMm;
      for (size_t v = 0; v < c.voxels.size(); ++v) {
        // Ties at 0 (a bridge drawn through the wide margin) go to the first voxel.
        const double w = std::max(0.0f, to_wide[c.voxels[v]]);
        if (w < best) best = w, root = static_cast<int32_t>(v);
      }
    }
    out[ci].anchored = root >= 0;
    for (size_t i = 0; root < 0 && i < preferred_roots.size(); ++i) {
      const int32_t w = local[preferred_roots[i]];
      if (w >= 0 && static_cast<size_t>(w) < c.voxels.size() && c.voxels[w] == preferred_roots[i]) root = w;
    }
    if (root < 0) {
      std::vector<double> ones(c.voxels.size(), 1.0), g;
      const int32_t deepest = static_cast<int32_t>(std::max_element(depth.begin(), depth.end()) - depth.begin());
      dijkstra(c, c.voxels.size(), deepest, ones, g, nullptr);
      root = static_cast<int32_t>(std::max_element(g.begin(), g.end(),
                                                   [](double a, double b) {
                                                     return (std::isfinite(a) ? a : -1) < (std::isfinite(b) ? b : -1);
                                                   }) -
                                  g.begin());
    }
    out[ci].branches = teasar(c, depth, root, p.min_branch_mm);
    out[ci].voxels = comps[ci];
    out[ci].root = comps[ci][root];
  });
  return out;
}

Vec physical(const Geometry& g, size_t i) {
  const int64_t nx = g.size[0], ny = g.size[1];
  return g.to_physical({double(i % nx), double((i / nx) % ny), double(i / (nx * ny))});
}

// An end of a traced tree and the direction it points out of its component.
struct End {
  size_t component;
  Vec at, out;
};

std::vector<End> tree_ends(const Traced& t, size_t ci, const Geometry& g) {
  std::vector<End> ends;
  auto end_of = [&](const std::vector<int32_t>& path, bool last) {
    if (path.size() < 3) return;
    const size_t n = path.size();
    const Vec a = physical(g, t.voxels[path[last ? n - 1 : 0]]);
    // The direction over the last ~2 mm of the path.
    Vec b = a;
    double l = 0;
    for (size_t k = 1; k < n && l < 2.0; ++k) {
      b = physical(g, t.voxels[path[last ? n - 1 - k : k]]);
      l = norm(sub(a, b));
    }
    Vec d = sub(a, b);
    const double nd = norm(d);
    if (nd <= 0) return;
    ends.push_back({ci, a, {d[0] / nd, d[1] / nd, d[2] / nd}});
  };
  for (size_t b = 0; b < t.branches.size(); ++b) {
    end_of(t.branches[b].path, true);
    if (b == 0) end_of(t.branches[b].path, false);
  }
  return ends;
}

// The voxels of the segment a-b, one voxel thick (26-connected), from a to b.
std::vector<std::array<int64_t, 3>> chord_voxels(const Geometry& g, const Vec& a, const Vec& b) {
  const auto ia = g.to_index(a), ib = g.to_index(b);
  double len = 0;
  for (int k = 0; k < 3; ++k) len = std::max(len, std::abs(ib[k] - ia[k]));
  const int steps = static_cast<int>(std::ceil(len * 2)) + 1;
  std::vector<std::array<int64_t, 3>> out;
  for (int s = 0; s <= steps; ++s) {
    const double t = double(s) / steps;
    out.push_back({std::llround(ia[0] + t * (ib[0] - ia[0])), std::llround(ia[1] + t * (ib[1] - ia[1])),
                   std::llround(ia[2] + t * (ib[2] - ia[2]))});
  }
  return out;
}

// A box of voxels for the bridges' Dijkstra; those outside the corridor have infinite
// weight and are never entered.
struct Corridor {
  const Geometry* grid;
  int64_t lo[3], n[3];
  const std::vector<double>* weight;
  size_t size() const { return static_cast<size_t>(n[0] * n[1] * n[2]); }
  int32_t at(int64_t x, int64_t y, int64_t z) const {
    return static_cast<int32_t>((x - lo[0]) + n[0] * ((y - lo[1]) + n[1] * (z - lo[2])));
  }
  std::array<int64_t, 3> xyz(int32_t v) const { return {lo[0] + v % n[0], lo[1] + (v / n[0]) % n[1], lo[2] + v / (n[0] * n[1])}; }
  template <class F>
  void neighbours(int32_t v, F&& f) const {
    const auto [x, y, z] = xyz(v);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy && !dz) continue;
          const int64_t X = x + dx, Y = y + dy, Z = z + dz;
          if (X < lo[0] || Y < lo[1] || Z < lo[2] || X >= lo[0] + n[0] || Y >= lo[1] + n[1] || Z >= lo[2] + n[2]) continue;
          const int32_t w = at(X, Y, Z);
          if (!std::isfinite((*weight)[w])) continue;
          const double sx = dx * grid->spacing[0], sy = dy * grid->spacing[1], sz = dz * grid->spacing[2];
          f(w, std::sqrt(sx * sx + sy * sy + sz * sz));
        }
  }
};

// The bridge from a to b (voxel indices, 26-connected): with the CT, the cheapest path
// within a corridor of max(1.5 mm, a quarter of |ab|) around the chord, a step of length l
// into voxel v costing l / (0.05 + f(v))^2, f the 3 x 3 x 3 mean of the CT between the
// tissue (0) and lumen (1) levels, clamped to [0, 1]: it runs through the occluded or
// stenosed vessel's plaque and residual lumen, which bend away from the chord, not
// through fat. Without the CT, the chord.
std::vector<std::array<int64_t, 3>> bridge_voxels(const Geometry& g, const Volume<float>* ct, double tissue_hu,
                                                  double lumen_hu, const Vec& a, const Vec& b) {
  if (!ct || !(lumen_hu > tissue_hu)) return chord_voxels(g, a, b);
  const double chord = norm(sub(b, a)), margin = std::max(1.5, 0.25 * chord);
  const auto ia = g.to_index(a), ib = g.to_index(b);
  int64_t lo[3], n[3];
  for (int k = 0; k < 3; ++k) {
    const double r = margin / g.spacing[k] + 1;
    lo[k] = std::max<int64_t>(0, static_cast<int64_t>(std::floor(std::min(ia[k], ib[k]) - r)));
    const int64_t hi = std::min<int64_t>(g.size[k] - 1, static_cast<int64_t>(std::ceil(std::max(ia[k], ib[k]) + r)));
    n[k] = hi - lo[k] + 1;
    if (n[k] <= 0) return chord_voxels(g, a, b);
  }
  std::vector<double> weight;
  const Corridor box{&g, {lo[0], lo[1], lo[2]}, {n[0], n[1], n[2]}, &weight};
  weight.assign(box.size(), kInf);
  const Vec ab = sub(b, a);
  for (int64_t z = lo[2]; z < lo[2] + n[2]; ++z)
    for (int64_t y = lo[1]; y < lo[1] + n[1]; ++y)
      for (int64_t x = lo[0]; x < lo[0] + n[0]; ++x) {
        const Vec p = g.to_physical({double(x), double(y), double(z)}), ap = sub(p, a);
        const double t = std::clamp(dot(ap, ab) / std::max(dot(ab, ab), 1e-9), 0.0, 1.0);
        if (norm(sub(ap, {t * ab[0], t * ab[1], t * ab[2]})) > margin) continue;
        double acc = 0;
        int count = 0;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              if (ct->inside(x + dx, y + dy, z + dz)) acc += (*ct)(x + dx, y + dy, z + dz), ++count;
        const double f = std::clamp((acc / std::max(count, 1) - tissue_hu) / (lumen_hu - tissue_hu), 0.0, 1.0);
        weight[box.at(x, y, z)] = 1.0 / ((0.05 + f) * (0.05 + f));
      }
  auto node = [&](const std::array<double, 3>& i) {
    int64_t v[3];
    for (int k = 0; k < 3; ++k) v[k] = std::clamp<int64_t>(std::llround(i[k]), lo[k], lo[k] + n[k] - 1);
    return box.at(v[0], v[1], v[2]);
  };
  const int32_t source = node(ia), target = node(ib);
  if (!std::isfinite(weight[source]) || !std::isfinite(weight[target])) return chord_voxels(g, a, b);
  std::vector<double> dist;
  std::vector<int32_t> from;
  dijkstra(box, box.size(), source, weight, dist, &from, target);
  if (!std::isfinite(dist[target])) return chord_voxels(g, a, b);
  std::vector<std::array<int64_t, 3>> out;
  for (int32_t v = target; v >= 0; v = from[v]) out.push_back(box.xyz(v));
  std::reverse(out.begin(), out.end());
  return out;
}

// Draws a bridge into the mask; its voxels' centres (mm), for the branches along it.
std::vector<Vec> draw_bridge(Volume<uint8_t>& mask, const std::vector<std::array<int64_t, 3>>& voxels) {
  std::vector<Vec> path;
  for (const auto& v : voxels)
    if (mask.inside(v[0], v[1], v[2])) {
      mask(v[0], v[1], v[2]) = 1;
      path.push_back(mask.geometry().to_physical({double(v[0]), double(v[1]), double(v[2])}));
    }
  return path;
}

}  // namespace

void chord_tangents(std::vector<CentrelinePoint>& points, double tangent_half_mm) {
  const size_t n = points.size();
  if (n == 0) return;
  const double step = n > 1 ? (points.back().arc_mm - points.front().arc_mm) / static_cast<double>(n - 1) : 1.0;
  const size_t w = std::max<size_t>(1, static_cast<size_t>(std::lround(std::max(0.0, tangent_half_mm) / std::max(step, 1e-9))));
  for (size_t k = 0; k < n; ++k) {
    const Vec t = sub(points[std::min(n - 1, k + w)].position_mm, points[k < w ? 0 : k - w].position_mm);
    const double l = norm(t);
    points[k].tangent = l > 0 ? Vec{t[0] / l, t[1] / l, t[2] / l} : Vec{0, 0, 1};
  }
}

CentrelineTree extract_centrelines(const Volume<uint8_t>& lumen_in, const Volume<float>& to_wide,
                                   const CentrelineParams& p, const Volume<float>* ct) {
  CentrelineTree tree;
  const Geometry& g = lumen_in.geometry();
  if (ct && !ct->geometry().same_grid(g))
    throw std::invalid_argument("extract_centrelines: the CT and the lumen mask must share one grid");
  Volume<uint8_t> lumen = lumen_in.clone();
  Volume<float> depth = distance_to_background_mm(lumen);
  std::vector<Traced> traced = trace_all(lumen, depth, to_wide, p);

  // A stenosed gap (at an ostium, or where a vessel bends) holds plaque and what is left of
  // the lumen; a gap through fat joins two vessels that only come near (the LAD's tip and
  // the RCA's course). Along the straight bridge's points outside the mask, the brightest
  // CT outside the mask within 1 mm of each (the vessel's own path bends away from the
  // chord); their median.
  // `outside_wide`: without the voxels on and in the wide structures (the aorta's blood
  // beside an ostium is not plaque).
  auto gap_level_hu = [&](const Vec& a, const Vec& b, bool outside_wide = false) {
    const bool skip_wide = outside_wide && !to_wide.empty();
    std::vector<float> peak;
    const double l = norm(sub(b, a)), step = 0.5 * std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
    int64_t reach[3];
    for (int k = 0; k < 3; ++k) reach[k] = std::max<int64_t>(1, std::llround(1.0 / g.spacing[k]));
    for (double t = 0; l > 0 && t <= l; t += step) {
      const auto ix = g.to_index({a[0] + (b[0] - a[0]) * t / l, a[1] + (b[1] - a[1]) * t / l, a[2] + (b[2] - a[2]) * t / l});
      const int64_t x = std::llround(ix[0]), y = std::llround(ix[1]), z = std::llround(ix[2]);
      if (!lumen_in.inside(x, y, z) || lumen_in(x, y, z)) continue;  // the gap only
      float best = -std::numeric_limits<float>::infinity();
      for (int64_t Z = z - reach[2]; Z <= z + reach[2]; ++Z)
        for (int64_t Y = y - reach[1]; Y <= y + reach[1]; ++Y)
          for (int64_t X = x - reach[0]; X <= x + reach[0]; ++X)
            if (ct->inside(X, Y, Z) && !lumen_in(X, Y, Z) && !(skip_wide && to_wide(X, Y, Z) <= 0))
              best = std::max(best, (*ct)(X, Y, Z));
      if (std::isfinite(best)) peak.push_back(best);
    }
    if (peak.empty()) return -std::numeric_limits<double>::infinity();
    std::nth_element(peak.begin(), peak.begin() + peak.size() / 2, peak.end());
    return double(peak[peak.size() / 2]);
  };
  // Noise in the myocardium of a low-contrast scan leaves fragments just above the
  // lumen threshold; a vessel cut off at its origin is bright along its centre.
  std::vector<uint8_t> bright(traced.size(), 0);
  for (size_t ci = 0; ct && ci < traced.size(); ++ci) {
    std::vector<float> hu;
    for (const RawBranch& rb : traced[ci].branches)
      for (int32_t v : rb.path) hu.push_back((*ct)[traced[ci].voxels[v]]);
    if (hu.empty()) continue;
    std::nth_element(hu.begin(), hu.begin() + hu.size() / 2, hu.end());
    bright[ci] = hu[hu.size() / 2] >= p.side_bridge_min_hu;
  }
  // Bridges between the ends of different components that point at each other.
  std::vector<End> ends;
  for (size_t ci = 0; ci < traced.size(); ++ci) {
    auto e = tree_ends(traced[ci], ci, g);
    ends.insert(ends.end(), e.begin(), e.end());
  }
  struct Candidate {
    double score;
    size_t a, b;
    bool bend;  // a bridge at a bend: after every plain one
  };
  std::vector<Candidate> candidates;
  const double cos_max = std::cos(45.0 * M_PI / 180.0), cos_short = std::cos(70.0 * M_PI / 180.0);
  const double cos_bend = std::cos(p.bend_bridge_max_deg * M_PI / 180.0);
  for (size_t i = 0; i < ends.size(); ++i)
    for (size_t j = i + 1; j < ends.size(); ++j) {
      if (ends[i].component == ends[j].component) continue;
      const Vec v = sub(ends[j].at, ends[i].at);
      const double l = norm(v);
      if (l > p.max_gap_mm || l <= 0) continue;
      const Vec u{v[0] / l, v[1] / l, v[2] / l};
      const double ci = dot(ends[i].out, u), cj = -dot(ends[j].out, u);
      // Short gaps tolerate more bend: the direction of a ragged end is poorly defined.
      const double need = l < 3.0 ? cos_short : cos_max;
      // A vessel that bends at its stenosis or occlusion: ends that point past each other
      // by up to bend_bridge_max_deg, when both trees are bright along their centrelines
      // and the gap between holds plaque, not fat (as for side bridges, but without the
      // wide structures' blood beside it); after the plain bridges.
      const bool bend = ci < need || cj < need;
      if (bend) {
        if (!ct || ci < cos_bend || cj < cos_bend) continue;
        if (!bright[ends[i].component] || !bright[ends[j].component]) continue;
        if (gap_level_hu(ends[i].at, ends[j].at, true) < p.side_bridge_gap_min_hu) continue;
      }
      candidates.push_back({l * (3.0 - ci - cj), i, j, bend});
    }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& x, const auto& y) { return x.bend != y.bend ? y.bend : x.score < y.score; });
  std::vector<size_t> root(traced.size());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](size_t x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  std::vector<uint8_t> used(ends.size(), 0);
  std::vector<std::vector<Vec>> bridges;  // each bridge's voxel centres
  for (const auto& c : candidates) {
    if (used[c.a] || used[c.b]) continue;
    const size_t ra = find(ends[c.a].component), rb = find(ends[c.b].component);
    if (ra == rb) continue;
    root[ra] = rb;
    used[c.a] = used[c.b] = 1;
    bridges.push_back(draw_bridge(lumen, bridge_voxels(g, ct, p.tissue_hu, p.lumen_hu, ends[c.a].at, ends[c.b].at)));
  }
  // Side bridges: a stenosis at a side branch's origin cuts the branch off its parent's
  // lumen, and no end of the parent points back at it. An end of a tree that is not
  // rooted at a wide structure, bright along its centreline, is bridged to the nearest
  // centreline voxel of a larger tree whose lumen surface lies within max_gap_mm in the
  // end's cone, when it faces that tree where it is nearest and the gap holds plaque,
  // not fat; the merged tree keeps the larger one's root.
  std::vector<size_t> preferred_roots;
  {
    std::vector<size_t> set_size(traced.size(), 0);
    std::vector<uint8_t> set_anchored(traced.size(), 0), child_done(traced.size(), 0);
    for (size_t ci = 0; ci < traced.size(); ++ci) {
      set_size[find(ci)] += traced[ci].voxels.size();
      if (traced[ci].anchored) set_anchored[find(ci)] = 1;
    }
    struct Side {
      double score;
      size_t end, component;
      Vec at;
    };
    std::vector<Side> sides;
    for (size_t i = 0; i < ends.size(); ++i) {
      const size_t si = find(ends[i].component);
      if (used[i] || set_anchored[si] || !bright[ends[i].component]) continue;
      Side best{kInf, i, 0, {}};
      for (size_t cj = 0; cj < traced.size(); ++cj) {
        if (find(cj) == si || set_size[find(cj)] <= set_size[si]) continue;
        Side in_cone{kInf, i, cj, {}};
        double nearest_gap = kInf, nearest_cos = -1;
        for (const RawBranch& rb : traced[cj].branches)
          for (int32_t v : rb.path) {
            const size_t gi = traced[cj].voxels[v];
            const Vec q = physical(g, gi), d = sub(q, ends[i].at);
            const double l = norm(d), gap = l - depth[gi];
            if (l <= 0) continue;
            const double c = dot(ends[i].out, d) / l;
            if (gap < nearest_gap) nearest_gap = gap, nearest_cos = c;
            // Within the end's cone, as for the bridges between ends.
            if (gap > p.max_gap_mm || c < (gap < 3.0 ? cos_short : cos_max)) continue;
            const double score = std::max(gap, 0.0) * (2.0 - c) + 1e-3 * l;
            if (score < in_cone.score) in_cone = {score, i, cj, q};
          }
        // The end faces the tree where it is nearest (70 degrees): not a vessel that
        // runs alongside it and ends there.
        if (nearest_cos >= cos_short && in_cone.score < best.score) best = in_cone;
      }
      if (std::isfinite(best.score)) sides.push_back(best);
    }
    std::sort(sides.begin(), sides.end(), [](const auto& x, const auto& y) { return x.score < y.score; });
    std::vector<size_t> pre_side(traced.size());
    for (size_t ci = 0; ci < traced.size(); ++ci) pre_side[ci] = find(ci);
    for (const Side& sd : sides) {
      const size_t child = pre_side[ends[sd.end].component];
      if (child_done[child]) continue;
      if (gap_level_hu(ends[sd.end].at, sd.at) < p.side_bridge_gap_min_hu) continue;
      const size_t a = find(ends[sd.end].component), b = find(sd.component);
      if (a == b) continue;
      root[a] = b;
      child_done[child] = 1;
      bridges.push_back(draw_bridge(lumen, bridge_voxels(g, ct, p.tissue_hu, p.lumen_hu, ends[sd.end].at, sd.at)));
      preferred_roots.push_back(traced[sd.component].root);
    }
  }
  tree.bridges = static_cast<int>(bridges.size());
  if (!bridges.empty()) {
    depth = distance_to_background_mm(lumen);
    traced = trace_all(lumen, depth, to_wide, p, preferred_roots);
  }

  // Branches in the patient frame, smoothed and resampled.
  for (const Traced& t : traced) {
    const int offset = static_cast<int>(tree.branches.size());
    std::vector<std::vector<CentrelinePoint>> resampled;
    for (const RawBranch& rb : t.branches) {
      std::vector<Vec> raw;
      for (int32_t v : rb.path) raw.push_back(physical(g, t.voxels[v]));
      Branch b;
      b.id = static_cast<int>(tree.branches.size());
      b.parent = rb.parent < 0 ? -1 : rb.parent + offset;
      b.points = smooth_and_resample(raw, p.smooth_mm, p.step_mm, p.tangent_mm);
      if (b.parent >= 0) {
        // The parent's resampled point nearest to the junction.
        const auto& pp = tree.branches[b.parent].points;
        double best = kInf;
        for (size_t k = 0; k < pp.size(); ++k) {
          const double d = norm(sub(pp[k].position_mm, b.points.front().position_mm));
          if (d < best) best = d, b.parent_point = static_cast<int>(k);
        }
      }
      for (auto& cp : b.points) {
        const auto [x, y, z] = g.nearest_voxel(cp.position_mm);
        cp.radius_mm = depth(x, y, z);
      }
      // A branch is bridged when it runs along the middle of one of the bridges.
      for (const auto& path : bridges) {
        const size_t m = path.size();
        for (size_t k = m / 5; k < m - m / 5 && !b.bridged; ++k)
          for (const auto& cp : b.points)
            if (norm(sub(cp.position_mm, path[k])) < 0.5) {
              b.bridged = true;
              break;
            }
      }
      tree.branches.push_back(std::move(b));
    }
  }
  return tree;
}

// A branch that bends by less than this at a junction is not turning into another vessel.
constexpr double kMinCornerTurnDeg = 30.0;

std::vector<std::pair<size_t, size_t>> turning_junctions(const CentrelineTree& tree, double arm_mm) {
  std::vector<std::pair<size_t, size_t>> out;
  // The unit chord from the point `from` of b to its farthest point within arm_mm of arc
  // (backwards when dir < 0); nullopt where that lies under half of arm_mm away (the
  // branch ends there).
  auto arm = [&](const Branch& b, size_t from, int dir) -> std::optional<std::array<double, 3>> {
    const double s0 = b.points[from].arc_mm;
    size_t far = from;
    for (size_t k = from; k < b.points.size() && std::abs(b.points[k].arc_mm - s0) <= arm_mm; k = dir > 0 ? k + 1 : k - 1) {
      far = k;
      if (dir < 0 && k == 0) break;
    }
    if (std::abs(b.points[far].arc_mm - s0) < 0.5 * arm_mm) return std::nullopt;
    std::array<double, 3> d;
    for (int a = 0; a < 3; ++a) d[a] = b.points[far].position_mm[a] - b.points[from].position_mm[a];
    const double l = std::hypot(d[0], d[1], d[2]);
    if (l <= 0) return std::nullopt;
    for (double& c : d) c /= l;
    return d;
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  for (const Branch& child : tree.branches) {
    if (child.parent < 0 || child.parent_point < 0 || child.points.empty() ||
        static_cast<size_t>(child.parent) >= tree.branches.size())
      continue;
    const Branch& parent = tree.branches[static_cast<size_t>(child.parent)];
    const size_t at = static_cast<size_t>(child.parent_point);
    if (at >= parent.points.size()) continue;
    const auto before = arm(parent, at, -1), after = arm(parent, at, +1), side = arm(child, 0, +1);
    if (!before || !after || !side) continue;
    // The most nearly opposite pair has the lowest dot product; a branch that bends by
    // under kMinCornerTurnDeg runs on in its own vessel (a bifurcation whose child
    // leaves a little straighter, as the LCX may from the LM).
    const double own = dot(*before, *after);
    if (own <= -std::cos(kMinCornerTurnDeg * M_PI / 180)) continue;
    if (dot(*before, *side) < own || dot(*after, *side) < own)
      out.emplace_back(static_cast<size_t>(child.parent), at);
  }
  return out;
}

}  // namespace stenomap
