#include "framework/registry/registry.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "framework/util/error.h"

namespace stenomap {

const char* to_string(PluginKind k) {
  switch (k) {
    case PluginKind::Measure: return "measure";
    case PluginKind::TransferFunction: return "tf";
    case PluginKind::Phantom: return "phantom";
    case PluginKind::Scorer: return "scorer";
  }
  return "?";
}

PluginKind plugin_kind_from_string(const std::string& s) {
  if (s == "measure" || s == "measures") return PluginKind::Measure;
  if (s == "tf" || s == "tfs") return PluginKind::TransferFunction;
  if (s == "phantom" || s == "phantoms") return PluginKind::Phantom;
  if (s == "scorer" || s == "scorers") return PluginKind::Scorer;
  throw usage_error(s, "unknown plugin kind, expected measures, tf, phantoms or scorers");
}

Registry& Registry::instance() {
  static Registry r;
  return r;
}

bool Registry::add(PluginInfo info, std::any factory) {
  std::string k = key(info.kind, info.name);
  if (entries_.count(k)) {
    std::fprintf(stderr, "stenomap: internal error: plugin %s registered twice\n", k.c_str());
    std::abort();
  }
  entries_.emplace(k, Entry{std::move(info), std::move(factory)});
  return true;
}

const PluginInfo* Registry::find(PluginKind kind, const std::string& name) const {
  auto it = entries_.find(key(kind, name));
  return it == entries_.end() ? nullptr : &it->second.info;
}

const PluginInfo& Registry::get(PluginKind kind, const std::string& name) const {
  if (const PluginInfo* p = find(kind, name)) return *p;
  std::string hint = closest_name(name, names(kind));
  throw usage_error(name, fmt::format("unknown {} plugin{}", to_string(kind),
                                      hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
}

std::vector<const PluginInfo*> Registry::list(PluginKind kind) const {
  std::vector<const PluginInfo*> out;
  for (const auto& [k, e] : entries_)
    if (e.info.kind == kind) out.push_back(&e.info);
  return out;
}

std::vector<std::string> Registry::names(PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto* p : list(kind)) out.push_back(p->name);
  return out;
}

ParamSet Registry::resolve(PluginKind kind, const std::string& name, const std::vector<std::string>& assignments) const {
  ParamSet p(get(kind, name).params);
  for (const auto& a : assignments) {
    try {
      p.apply_assignment(a);
    } catch (const ParamProblem& e) {
      throw usage_error("--set " + e.key, e.message);
    }
  }
  return p;
}

}  // namespace stenomap
