#include "reports/sweep_plots.h"

#include <filesystem>

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "reports/froc_curve.h"

namespace stenomap {

namespace {

const char* colour(size_t i) {
  static const char* palette[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return palette[i % (sizeof palette / sizeof *palette)];
}

std::string value_text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

bool all_numbers(const std::vector<nlohmann::json>& values) {
  return std::all_of(values.begin(), values.end(), [](const auto& v) { return v.is_number(); });
}

// The x coordinate of each value: the value itself, or its position for categories.
std::vector<double> positions(const SweptParameter& p) {
  std::vector<double> x;
  for (size_t i = 0; i < p.values.size(); ++i) x.push_back(all_numbers(p.values) ? p.values[i].get<double>() : double(i));
  return x;
}

struct Mean {
  double sum = 0;
  int n = 0;
  void add(double v) { sum += v, ++n; }
};

// Means of `metric` per value index, over the rows `keep` accepts.
template <class Keep>
std::map<size_t, Mean> means_by_value(const SweepFolder& f, const SweptParameter& p, const std::string& metric, Keep keep) {
  std::map<size_t, Mean> out;
  for (const auto& row : f.rows) {
    if (!keep(row) || !row.contains(p.param) || !row.contains(metric) || !row[metric].is_number()) continue;
    const auto at = std::find(p.values.begin(), p.values.end(), row[p.param]);
    if (at != p.values.end()) out[static_cast<size_t>(at - p.values.begin())].add(row[metric].get<double>());
  }
  return out;
}

// The tooltips read "T_noise = 0.0035: mean E_FP 1.5".
PlotSeries series(const std::string& label, const std::map<size_t, Mean>& means, const SweptParameter& p,
                  const std::vector<double>& x, const char* c, bool emphasised) {
  PlotSeries s{label, {}, {}, c, emphasised};
  for (const auto& [i, m] : means) {
    const double y = m.sum / m.n;
    s.points.push_back({x[i], y});
    s.tooltips.push_back(fmt::format("{} = {}: {} {:g}", p.param, value_text(p.values[i]), label, y));
  }
  return s;
}

std::vector<std::string> datasets(const SweepFolder& f) {
  std::vector<std::string> names;
  for (const auto& r : f.rows)
    if (std::find(names.begin(), names.end(), r["dataset"].get<std::string>()) == names.end())
      names.push_back(r["dataset"].get<std::string>());
  return names;
}

}  // namespace

LinePlot parameter_plot(const SweepFolder& f, const SweptParameter& p, const std::vector<std::string>& metrics) {
  LinePlot plot{fmt::format("{} against {}", fmt::join(metrics, " and "), p.param), p.param, fmt::format("{}", fmt::join(metrics, ", ")),
                {}, {}, {}, false};
  const std::vector<double> x = positions(p);
  if (!all_numbers(p.values))
    for (size_t i = 0; i < p.values.size(); ++i) plot.x_ticks.emplace_back(x[i], value_text(p.values[i]));
  const std::vector<std::string> names = datasets(f);
  for (size_t m = 0; m < metrics.size(); ++m) {
    for (const auto& d : names) {
      auto mine = [&](const nlohmann::json& row) { return row["dataset"] == d; };
      plot.series.push_back(series(d + " " + metrics[m], means_by_value(f, p, metrics[m], mine), p, x, colour(m), false));
    }
    auto all = [](const nlohmann::json&) { return true; };
    plot.series.push_back(series("mean " + metrics[m], means_by_value(f, p, metrics[m], all), p, x, colour(m), true));
  }
  return plot;
}

std::optional<LinePlot> froc_plot(const SweepFolder& f) {
  std::vector<FrocCurve> curves = froc_curves_from_rows(f);
  if (!f.froc.is_null()) curves.push_back(froc_curve_from_json(f.froc, f.dir + "/froc.json"));
  // Compared sweeps (stenomap report --compare): each curve named by its experiment.
  if (!f.compared.empty()) {
    auto name = [](const SweepFolder& s) { return s.config.value("name", std::filesystem::path(s.dir).filename().string()); };
    for (auto& c : curves) c.label = c.label == "sweep" ? name(f) : name(f) + ": " + c.label;
    for (const SweepFolder& other : f.compared)
      for (FrocCurve c : froc_curves_from_rows(other)) {
        c.label = c.label == "sweep" ? name(other) : name(other) + ": " + c.label;
        curves.push_back(std::move(c));
      }
  }
  if (curves.empty()) return std::nullopt;
  LinePlot plot{"FROC", "false positives per dataset", "sensitivity", {}, {}, std::pair{0.0, 1.0}, true};
  for (size_t c = 0; c < curves.size(); ++c) {
    PlotSeries s{curves[c].label, {}, {}, colour(c), true};
    for (const auto& p : curves[c].points) {
      s.points.push_back({p.fp_per_dataset, p.sensitivity});
      s.tooltips.push_back(fmt::format("threshold {:g}: {:g} FP per dataset, sensitivity {:g}", p.threshold, p.fp_per_dataset,
                                       p.sensitivity));
    }
    plot.series.push_back(std::move(s));
  }
  return plot;
}

}  // namespace stenomap
