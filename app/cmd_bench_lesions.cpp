// stenomap bench lesions --suite <suite>: the lumen-profile detector on a phantom suite,
// scored lesion by lesion (eval/lesion_score.h): sensitivity, false positives per
// volume, PPV, degree error and grade agreement, and a FROC over the threshold. With
// several --seed values every dataset is made once per seed (its tortuosity and noise
// drawn anew, its stenoses as specified): the scores per seed, and pooled over all.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "app/command.h"
#include "eval/lesion_score.h"
#include "framework/registry/registry.h"
#include "framework/util/results.h"
#include "methods/lumen/lesion_files.h"
#include "methods/lumen/lumen_profile.h"
#include "phantoms/phantom.h"

namespace stenomap::cli {

Command bench_lesions_command(CLI::App& parent) {
  auto* app = bench_group(parent)->add_subcommand(
      "lesions", "Score the lumen-profile detector lesion by lesion on a phantom suite (held-out: eval10, challenge18)");
  set_example(app, "stenomap bench lesions --suite eval10 --json out/bench/lesions_eval10.json\n"
                   "  stenomap bench lesions --suite test9 --seed 1 2 3 4 5");
  struct Opts {
    std::string suite = "test9", json;
    std::vector<std::string> set;
    std::vector<uint64_t> seeds{1};
    double tolerance_mm = 2.0;
    bool verbose = false;
  };
  auto o = std::make_shared<Opts>();
  app->add_option("--suite", o->suite, "Phantom suite or spec")->capture_default_str();
  app->add_option("--json", o->json, "Write per-dataset and pooled scores as JSON");
  app->add_option("--tolerance", o->tolerance_mm, "Matching tolerance beyond half the lesion length, mm")->capture_default_str();
  app->add_flag("-v,--verbose", o->verbose, "Print every stenosis and lesion");
  app->add_option("--seed", o->seeds, "Phantom seeds (tortuosity and noise; one or more): each dataset is made once per seed")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& v) {
            return v.empty() || v.find_first_not_of("0123456789") != std::string::npos
                       ? std::string("expected a non-negative integer, got '" + v + "'")
                       : std::string();
          },
          "UINT"));
  add_set_option(app, o->set);
  return {app, [o] {
            const ParamSet params = Registry::instance().resolve(PluginKind::Measure, "lumen_profile", o->set);
            const LumenProfileParams p = LumenProfileParams::from(params);
            const double T = p.lesions.significant_degree;
            const std::vector<double> froc_t{0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.8};
            std::vector<eval::LesionScore> scores;
            std::vector<std::vector<eval::LesionScore>> froc(froc_t.size());
            nlohmann::json rows = nlohmann::json::array();
            double total_s = 0;
            std::sort(o->seeds.begin(), o->seeds.end());  // a seed named twice is one draw
            o->seeds.erase(std::unique(o->seeds.begin(), o->seeds.end()), o->seeds.end());
            const bool many = o->seeds.size() > 1;
            std::vector<std::pair<uint64_t, std::vector<eval::LesionScore>>> per_seed;
            for (const uint64_t seed : o->seeds) {
              per_seed.push_back({seed, {}});
              for (const PhantomSource& src : list_phantoms(o->suite, seed)) {
                PhantomDataset d = src.generate();
                if (many) d.name += fmt::format("#{}", seed);
                const auto t0 = std::chrono::steady_clock::now();
                LumenProfileResult r = detect_lesions(d.image, p);
                const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                total_s += secs;
                const auto truth = eval::truth_stenoses(d.meta);
                const auto found = eval::detected_lesions(lesions_document(r));
                const eval::LesionScore s = eval::score_lesions(truth, found, T, o->tolerance_mm);
                for (size_t k = 0; k < froc_t.size(); ++k)
                  froc[k].push_back(eval::score_lesions(truth, found, froc_t[k], o->tolerance_mm));
                scores.push_back(s);
                per_seed.back().second.push_back(s);
                fmt::print("{:<16} {:3} branches {:2} bridges  TP {} FN {} FP {}  degree error {:5.1f} pts  {:.2f} s\n",
                           d.name, r.tree.branches.size(), r.tree.bridges, s.tp, s.fn, s.fp, s.degree_error_points, secs);
                if (o->verbose) {
                  std::vector<int> lesion_of(truth.size(), -1);
                  for (const auto& m : s.matches) lesion_of[m.truth] = m.lesion;
                  for (size_t t = 0; t < truth.size(); ++t) {
                    const int l = lesion_of[t];
                    fmt::print("    truth {} {:>3.0f} % {:<12} L {:4.1f} mm -> {}\n", truth[t].vessel, 100 * truth[t].degree,
                               truth[t].plaque, truth[t].length_mm,
                               l >= 0 ? fmt::format("lesion {} {:.0f} % ({} {:.1f} mm)", r.lesions[l].id,
                                                    100 * r.lesions[l].degree, r.lesions[l].plaque, r.lesions[l].length_mm)
                                      : std::string("missed"));
                  }
                  std::vector<uint8_t> matched(found.size(), 0);
                  for (const auto& m : s.matches) matched[m.lesion] = 1;
                  for (size_t l = 0; l < found.size(); ++l)
                    if (!matched[l])
                      fmt::print("    unmatched lesion {} {:.0f} % branch {} at ({:.1f}, {:.1f}, {:.1f}) L {:.1f} mm\n",
                                 r.lesions[l].id, 100 * r.lesions[l].degree, r.lesions[l].branch, r.lesions[l].centre_mm[0],
                                 r.lesions[l].centre_mm[1], r.lesions[l].centre_mm[2], r.lesions[l].length_mm);
                }
                nlohmann::json row = s.to_json();
                row["dataset"] = d.name;
                row["seconds"] = secs;
                row["lesions"] = lesions_document(r)["lesions"];
                row["seed"] = seed;
                rows.push_back(row);
              }
            }
            const eval::LesionScore all = eval::pool(scores);
            const double n = static_cast<double>(scores.size());
            nlohmann::json seed_rows = nlohmann::json::array();
            for (const auto& [seed, ss] : per_seed) {
              const eval::LesionScore one = eval::pool(ss);
              const double m = static_cast<double>(ss.size());
              if (many)
                fmt::print("seed {}: sensitivity {:.1f} % ({}/{}), FP/volume {:.2f}, PPV {:.1f} %, degree error {:.1f} pts\n",
                           seed, 100 * one.sensitivity, one.tp, one.tp + one.fn, one.fp / m, 100 * one.ppv,
                           one.degree_error_points);
              nlohmann::json j = one.to_json();
              j["seed"] = seed;
              j["fp_per_volume"] = one.fp / m;
              seed_rows.push_back(j);
            }
            fmt::print("{}: {} datasets, T {:g}: sensitivity {:.1f} % ({}/{}), FP/volume {:.2f}, PPV {:.1f} %, degree error "
                       "{:.1f} pts ({} matched), weighted kappa {:.2f}, {:.1f} s\n",
                       o->suite, scores.size(), T, 100 * all.sensitivity, all.tp, all.tp + all.fn, all.fp / n,
                       100 * all.ppv, all.degree_error_points, all.matched, all.kappa, total_s);
            nlohmann::json curve = nlohmann::json::array();
            std::string line = "FROC (T: sensitivity %, FP/volume):";
            for (size_t k = 0; k < froc_t.size(); ++k) {
              const auto f = eval::pool(froc[k]);
              curve.push_back({{"threshold", froc_t[k]}, {"sensitivity", f.sensitivity}, {"fp_per_volume", f.fp / n}});
              line += fmt::format(" {:g}: {:.0f} %, {:.2f};", froc_t[k], 100 * f.sensitivity, f.fp / n);
            }
            fmt::print("{}\n", line);
            if (!o->json.empty())
              write_result_json(o->json,
                                {{"suite", o->suite}, {"pooled", all.to_json()}, {"fp_per_volume", all.fp / n},
                                 {"froc", curve}, {"datasets", rows}, {"seeds", seed_rows}, {"seconds", total_s}},
                                {{"bench", "lesions"}, {"suite", o->suite}, {"params", params.to_json()},
                                 {"tolerance_mm", o->tolerance_mm}, {"seeds", o->seeds}});
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(bench_lesions, 82, bench_lesions_command);

}  // namespace stenomap::cli
