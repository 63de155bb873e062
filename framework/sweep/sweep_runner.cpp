#include "framework/sweep/sweep_runner.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <thread>
#include <set>
#include <sstream>

#include "framework/util/atomic_file.h"
#include "framework/util/folder_lock.h"
#include "framework/util/error.h"
#include "framework/util/progress.h"
#include "framework/util/provenance.h"
#include "framework/util/results.h"

namespace fs = std::filesystem;

namespace stenomap {

nlohmann::json SweepSummary::to_json() const {
  return {{"points", points},   {"datasets", datasets}, {"rows", rows}, {"rows_run", rows_run},
          {"hessian_computations", hessian_computations}, {"wall_s", wall_s}, {"shard", shard}};
}

std::string describe_plan(const Experiment& ex, const std::vector<std::string>& names, const std::vector<SweepPoint>& points) {
  std::ostringstream s;
  s << fmt::format("experiment {}: {} datasets x {} points = {} runs, measure {}{}\n", ex.name, names.size(), points.size(),
                   names.size() * points.size(), ex.pipeline.plugin, ex.has_scoring ? ", scorer " + ex.scoring.plugin : "");
  s << "datasets: " << fmt::format("{}", fmt::join(names, ", ")) << "\n";
  for (const auto& p : points) s << "  " << p.id << " " << p.values.dump() << "\n";
  return s.str();
}

std::vector<nlohmann::json> read_result_rows(const std::string& path) {
  std::vector<nlohmann::json> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      rows.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception&) {
      if (in.peek() != EOF) throw runtime_error(path, "corrupt row in the middle of the file");
      // a torn last line from an interrupted run: dropped, its pair runs again
    }
  }
  return rows;
}

void write_sweep_outputs(const std::string& dir, std::vector<nlohmann::json> rows, const SweepSummary& summary,
                         const nlohmann::json& config) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a["dataset_index"].template get<size_t>(), a["point_index"].template get<size_t>()) <
           std::make_pair(b["dataset_index"].template get<size_t>(), b["point_index"].template get<size_t>());
  });
  // Rewrite results.jsonl in canonical order so that merged shards equal a single run.
  std::string text;
  for (const auto& r : rows) text += r.dump() + "\n";
  write_text_atomically((fs::path(dir) / "results.jsonl").string(), text);
  write_result_csv((fs::path(dir) / "results.csv").string(), rows, config);
  write_result_json((fs::path(dir) / "summary.json").string(), summary.to_json(), config);
}

SweepSummary run_sweep(const Experiment& ex, const SweepBackend& backend, const SweepOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<SweepPoint> points = expand_points(ex);

  // The datasets are listed up front, so the plan can name them; each is read when
  // its turn comes.
  std::vector<DatasetSource> sources;
  std::vector<std::string> names;
  for (const DatasetSpec& spec : ex.datasets)
    for (DatasetSource& s : backend.list(spec, ex.seed)) {
      names.push_back(s.name);
      sources.push_back(std::move(s));
    }
  if (opt.dry_run) {
    std::fputs(describe_plan(ex, names, points).c_str(), stdout);
    return {points.size(), names.size(), 0, 0, 0, 0};
  }

  ensure_directory(opt.out_dir);
  const FolderLock lock(opt.out_dir);  // one sweep at a time writes this folder
  const std::string jsonl = (fs::path(opt.out_dir) / "results.jsonl").string();
  std::set<std::pair<size_t, size_t>> done;
  std::vector<nlohmann::json> rows;
  // The config a folder's rows belong to, recorded before the first row: a resume with
  // another config (or another shard) would mix rows of two experiments.
  const std::string started = (fs::path(opt.out_dir) / "sweep.started.json").string();
  const nlohmann::json begun{{"config", ex.resolved()}, {"shard", fmt::format("{}/{}", opt.shard.index, opt.shard.count)}};
  if (fs::exists(jsonl)) {
    if (!opt.resume) throw usage_error(jsonl, "exists; continue it with --resume or choose another -o folder");
    if (fs::exists(started)) {
      const nlohmann::json before = read_json(started);
      if (before.value("config", nlohmann::json()) != begun["config"])
        throw usage_error(opt.out_dir, "was begun by another experiment config; --resume continues only the same "
                                       "experiment (choose another -o folder)");
      if (before.value("shard", std::string("1/1")) != begun["shard"].get<std::string>())
        throw usage_error(opt.out_dir, fmt::format("was begun as shard {}, not {}; resume it with --shard {}",
                                                   before.value("shard", std::string("1/1")), begun["shard"].get<std::string>(),
                                                   before.value("shard", std::string("1/1"))));
    }
    rows = read_result_rows(jsonl);
    for (const auto& r : rows) done.insert({r["dataset_index"].get<size_t>(), r["point_index"].get<size_t>()});
    // Drop a torn tail so appends start on a fresh line.
    std::string text;
    for (const auto& r : rows) text += r.dump() + "\n";
    write_text_atomically(jsonl, text);
  }
  if (!fs::exists(started)) write_text_atomically(started, begun.dump(2) + "\n");
  std::ofstream out(jsonl, std::ios::app);
  if (!out) throw runtime_error(jsonl, "cannot open for appending");

  SweepSummary summary{points.size(), names.size(), 0, 0, 0, 0};
  summary.shard = begun["shard"].get<std::string>();
  const size_t pairs = names.size() * points.size();
  Progress progress("sweep " + ex.name, static_cast<int64_t>(pairs));
  std::mutex mutex;  // guards out, rows and summary
  std::atomic<bool> failed{false};
  auto run_dataset = [&](size_t d) {
    bool wanted = false;
    for (const SweepPoint& p : points)
      wanted = wanted || (opt.shard.contains(d * points.size() + p.index, pairs) && !done.count({d, p.index}));
    if (!wanted) {
      progress.advance(static_cast<int64_t>(points.size()));
      return;
    }
    const SweepDataset ds = sources[d].load();
    const std::unique_ptr<DatasetCache> cache = backend.make_cache();
    std::string last_key;
    Volume<float> map;
    for (const SweepPoint& p : points) {
      if (failed) return;  // another dataset failed: stop between points
      const size_t pair = d * points.size() + p.index;
      progress.advance();
      if (!opt.shard.contains(pair, pairs) || done.count({d, p.index})) continue;
      const std::string key = pipeline_key(p);
      if (key != last_key) {
        map = backend.measure(ds, ex.pipeline.plugin, p.pipeline, *cache);
        last_key = key;
      }
      nlohmann::json row{{"dataset", ds.name}, {"dataset_index", d}, {"point", p.id}, {"point_index", p.index}};
      for (const auto& [k, v] : p.values.items()) row[k] = v;
      if (ex.has_scoring) {
        const nlohmann::json metrics = backend.score(map, ds, ex.scoring.plugin, p.scoring);
        for (const auto& [k, v] : metrics.items()) row[k] = v;
      }
      std::lock_guard lock(mutex);
      out << row.dump() << "\n";
      out.flush();  // a killed run loses at most the row being written
      // A full disk: the rows before this one are on disk; --resume reruns from here.
      if (!out)
        throw runtime_error(jsonl, fmt::format("cannot write the row of {} {} (disk full?); the {} rows before it are kept, "
                                               "--resume continues",
                                               ds.name, p.id, rows.size()));
      rows.push_back(std::move(row));
      ++summary.rows_run;
    }
    std::lock_guard lock(mutex);
    summary.hessian_computations += cache->computations();
  };
  // Each dataset's source is dropped once done or skipped, which frees what it holds.
  auto run_and_release = [&](size_t d) {
    run_dataset(d);
    sources[d] = DatasetSource{};
  };
  const size_t jobs = std::clamp<size_t>(opt.jobs, 1, std::max<size_t>(1, sources.size()));
  if (jobs == 1) {
    for (size_t d = 0; d < sources.size(); ++d) run_and_release(d);
  } else {
    // Datasets are taken in order by `jobs` threads. A failure stops the others between
    // points, and the error reported is that of the first failing dataset in order, as
    // one job would report it.
    std::atomic<size_t> next{0};
    std::map<size_t, std::exception_ptr> errors;
    {
      std::vector<std::jthread> workers;
      for (size_t j = 0; j < jobs; ++j)
        workers.emplace_back([&] {
          for (size_t d; !failed && (d = next++) < sources.size();) {
            try {
              run_and_release(d);
            } catch (...) {
              std::lock_guard lock(mutex);
              errors.emplace(d, std::current_exception());
              failed = true;
            }
          }
        });
    }  // joined here, also when starting a thread throws
    if (!errors.empty()) std::rethrow_exception(errors.begin()->second);
  }
  out.close();
  progress.finish();
  summary.rows = rows.size();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_sweep_outputs(opt.out_dir, rows, summary, ex.resolved());
  return summary;
}

}  // namespace stenomap
