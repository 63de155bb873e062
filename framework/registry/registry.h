#pragma once
// The plugin registry: Hessian measures, TF strategies, phantom generators and scorers
// register by name with their declared parameters and a factory. The registry does not
// know the plugin interfaces (those live in methods/, phantoms/, eval/); each kind's
// factory type is stored type-erased and retrieved with factory<F>().
//
// Registering, in the plugin's own .cpp (nothing else needs editing):
//   STENOMAP_REGISTER_PLUGIN(frangi, PluginInfo{PluginKind::Measure, "frangi", "...", {...}},
//                            MeasureFactory([](const ParamSet& p) { ... }));
#include <any>
#include <map>
#include <string>
#include <vector>

#include "framework/registry/parameter.h"

namespace stenomap {

enum class PluginKind { Measure, TransferFunction, Phantom, Scorer };
const char* to_string(PluginKind k);        // "measure", "tf", "phantom", "scorer"
PluginKind plugin_kind_from_string(const std::string& s);  // throws usage_error

struct PluginInfo {
  PluginKind kind;
  std::string name;
  std::string doc;  // one line; the dissertation's equation or the paper it follows
  ParamSchema params;
  // Volumes besides the intensity that the plugin reads, by name (TF strategies:
  // "stenosis_map", "selection"); tools rebuild a plugin only when one of these changes.
  std::vector<std::string> inputs = {};
};

class Registry {
 public:
  static Registry& instance();

  // Returns true so registration can initialise a static. A duplicate name aborts
  // at start-up (a programming error, not a user error).
  bool add(PluginInfo info, std::any factory);

  const PluginInfo* find(PluginKind kind, const std::string& name) const;
  // Like find, but a usage error naming the closest registered plugin when unknown.
  const PluginInfo& get(PluginKind kind, const std::string& name) const;
  std::vector<const PluginInfo*> list(PluginKind kind) const;
  std::vector<std::string> names(PluginKind kind) const;

  template <class F>
  const F& factory(PluginKind kind, const std::string& name) const {
    get(kind, name);
    return std::any_cast<const F&>(entries_.at(key(kind, name)).factory);
  }

  // Default parameters of a plugin with `--set`-style assignments applied; a usage
  // error names the offending key.
  ParamSet resolve(PluginKind kind, const std::string& name, const std::vector<std::string>& assignments) const;

 private:
  struct Entry {
    PluginInfo info;
    std::any factory;
  };
  static std::string key(PluginKind k, const std::string& n) { return std::string(to_string(k)) + "/" + n; }
  std::map<std::string, Entry> entries_;
};

#define STENOMAP_CONCAT_(a, b) a##b
#define STENOMAP_CONCAT(a, b) STENOMAP_CONCAT_(a, b)
#define STENOMAP_REGISTER_PLUGIN(id, info, factory) \
  [[maybe_unused]] static const bool STENOMAP_CONCAT(stenomap_registered_, id) = \
      ::stenomap::Registry::instance().add(info, std::any(factory))

}  // namespace stenomap
