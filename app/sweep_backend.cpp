#include "app/sweep_backend.h"

#include <fmt/format.h>

#include <fnmatch.h>

#include <filesystem>

#include "eval/scorer.h"
#include "eval/segment_grades.h"
#include "framework/io/image_io.h"
#include "framework/util/memory_budget.h"
#include "framework/registry/registry.h"
#include "framework/volume/hu_check.h"
#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/results.h"
#include "methods/hessian/eigen_cache.h"
#include "methods/measures/measure.h"
#include "phantoms/phantom.h"
#include "reports/tables.h"

namespace fs = std::filesystem;

namespace stenomap::cli {

namespace {

// Paths matching a glob in its folder (sorted), or the path itself.
std::vector<std::string> glob_files(const std::string& pattern) {
  fs::path p(pattern);
  if (pattern.find_first_of("*?[") == std::string::npos) return {pattern};
  fs::path dir = p.parent_path().empty() ? "." : p.parent_path();
  std::vector<std::string> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (fnmatch(p.filename().c_str(), e.path().filename().c_str(), 0) == 0) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  if (out.empty()) throw runtime_error(pattern, "matches no file");
  return out;
}

// "{stem}.truth.mha" with {stem} (file name without image extension) and {dir}.
std::string expand(const std::string& pattern, const std::string& image) {
  const std::string ext = full_extension(image);
  const std::string name = fs::path(image).filename().string();
  std::string stem = name.substr(0, name.size() - ext.size());
  std::string dir = fs::path(image).parent_path().string();
  std::string out = pattern;
  for (auto [key, value] : {std::pair<std::string, std::string>{"{stem}", stem}, {"{dir}", dir.empty() ? "." : dir}})
    for (size_t at; (at = out.find(key)) != std::string::npos;) out.replace(at, key.size(), value);
  if (!fs::path(out).is_absolute() && pattern.find("{dir}") == std::string::npos) out = (fs::path(dir) / out).string();
  return out;
}

// Only listed here: a suite's or spec's phantoms are rasterized, and image files read,
// when the sweep reaches them.
std::vector<DatasetSource> list_datasets(const DatasetSpec& spec, int64_t seed) {
  std::vector<DatasetSource> out;
  if (spec.source != "image") {
    for (PhantomSource& p : list_phantoms(spec.name, static_cast<uint64_t>(seed)))
      out.push_back({p.name, [generate = std::move(p.generate)] {
                       PhantomDataset d = generate();
                       return SweepDataset{d.name, d.image, d.truth, d.segments, d.meta};
                     }});
    return out;
  }
  for (const auto& image : glob_files(spec.name)) {
    const std::string file = fs::path(image).filename().string();
    const std::string name = file.substr(0, file.size() - full_extension(image).size());
    out.push_back({name, [spec, image, name] {
                     SweepDataset d;
                     d.name = name;
                     check_memory_for(image, kMapBytesPerVoxel, "a sweep's map");
                     d.image = read_volume<float>(image);
                     require_finite(d.image, image);
                     if (const std::string w = hu_warning(d.image); !w.empty())
                       fmt::print(stderr, "stenomap: warning: {}: {}\n", image, w);
                     if (!spec.truth.empty()) d.truth = read_volume<uint8_t>(expand(spec.truth, image));
                     if (!spec.segments.empty()) d.segments = read_volume<uint16_t>(expand(spec.segments, image));
                     if (!spec.grades.empty()) d.grades = read_json(expand(spec.grades, image));
                     return d;
                   }});
  }
  return out;
}

}  // namespace

SweepBackend plugin_sweep_backend(const std::string& cache_dir, ComputeBackend hessian) {
  SweepBackend b;
  b.list = list_datasets;
  b.make_cache = [cache_dir]() -> std::unique_ptr<DatasetCache> { return std::make_unique<EigenFieldCache>(cache_dir); };
  b.measure = [hessian](const SweepDataset& d, const std::string& measure, const ParamSet& p, DatasetCache& c) {
    // The cache this backend made (make_cache above), checked.
    MeasureContext ctx{&dynamic_cast<EigenFieldCache&>(c), hessian};
    return make_measure(measure, p)->run(d.image, ctx);
  };
  b.score = [](const Volume<float>& map, const SweepDataset& d, const std::string& scorer, const ParamSet& p) {
    auto s = Registry::instance().factory<eval::ScorerFactory>(PluginKind::Scorer, scorer)(p);
    eval::SegmentGrades grades;
    eval::ScoreInput in;
    in.map = &map;
    in.map_name = d.name + " map";
    if (!d.truth.empty()) in.truth = &d.truth, in.truth_name = d.name + " truth";
    if (!d.segments.empty()) in.segments = &d.segments, in.segments_name = d.name + " segments";
    if (!d.grades.is_null()) {
      grades = eval::parse_segment_grades(d.grades, d.name);
      in.grades = &grades;
    }
    return s->score(in).metrics;
  };
  return b;
}

SweepSummary run_experiment(const Experiment& ex, const SweepOptions& opt, const std::string& cache_dir,
                            ComputeBackend hessian) {
  SweepSummary s = run_sweep(ex, plugin_sweep_backend(cache_dir, hessian), opt);
  if (opt.dry_run) return s;
  auto rows = read_result_rows((fs::path(opt.out_dir) / "results.jsonl").string());
  const std::string column = ex.outputs.table_column.empty() ? "dataset" : ex.outputs.table_column;
  write_table(opt.out_dir, experiment_table(ex.description.empty() ? ex.name : ex.description, rows, column, ex.outputs.table_rows));
  return s;
}

}  // namespace stenomap::cli
