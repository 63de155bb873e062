#include "framework/sweep/sweep_plan.h"

#include <fmt/format.h>

#include <cstdio>

#include "framework/util/error.h"

namespace stenomap {

std::vector<SweepPoint> expand_points(const Experiment& ex) {
  std::vector<std::vector<size_t>> combos;
  if (ex.axes.empty()) {
    combos.push_back({});
  } else if (ex.sweep_mode == "zip") {
    for (size_t i = 0; i < ex.axes.front().values.size(); ++i) combos.push_back(std::vector<size_t>(ex.axes.size(), i));
  } else {
    std::vector<size_t> idx(ex.axes.size(), 0);
    while (true) {
      combos.push_back(idx);
      int a = static_cast<int>(ex.axes.size()) - 1;
      while (a >= 0 && ++idx[a] == ex.axes[a].values.size()) idx[a--] = 0;
      if (a < 0) break;
    }
  }
  std::vector<SweepPoint> points;
  for (size_t n = 0; n < combos.size(); ++n) {
    SweepPoint p{n, fmt::format("p{:04d}", n), ex.pipeline.params, ex.scoring.params, nlohmann::json::object()};
    for (size_t a = 0; a < ex.axes.size(); ++a) {
      const SweepAxis& axis = ex.axes[a];
      const ParamValue& v = axis.values[combos[n][a]];
      (axis.target == "scoring" ? p.scoring : p.pipeline).set(axis.param, v);
      p.values[axis.target == "scoring" ? "scoring." + axis.param : axis.param] = param_to_json(v);
    }
    points.push_back(std::move(p));
  }
  return points;
}

std::string pipeline_key(const SweepPoint& p) { return p.pipeline.to_json().dump(); }

Shard Shard::parse(const std::string& text) {
  Shard s;
  if (text.empty()) return s;
  if (std::sscanf(text.c_str(), "%zu/%zu", &s.index, &s.count) != 2 || s.count == 0 || s.index == 0 || s.index > s.count)
    throw usage_error("--shard", fmt::format("expected i/N with 1 <= i <= N, got '{}'", text));
  return s;
}

bool Shard::contains(size_t pair, size_t pairs) const {
  const size_t lo = (index - 1) * pairs / count, hi = index * pairs / count;
  return pair >= lo && pair < hi;
}

}  // namespace stenomap
