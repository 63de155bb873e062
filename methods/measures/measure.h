#pragma once
// The measure plugin interface: a measure maps an image (CT in HU, or any scalar
// volume) to a response volume on the same grid. Measures register as
// PluginKind::Measure with a MeasureFactory and their declared parameters.
//
// A measure may take its eigen fields from a shared EigenFieldCache (the sweep runner
// passes one per dataset so that threshold sweeps never recompute a Hessian); without a
// cache it computes what it needs and keeps memory low.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "framework/registry/parameter.h"
#include "framework/render/compute_backend.h"
#include "framework/volume/volume.h"

namespace stenomap {

class EigenFieldCache;

struct MeasureContext {
  EigenFieldCache* cache = nullptr;                 // optional
  ComputeBackend backend = ComputeBackend::Cpu;     // where per-voxel compute runs
};

class Measure {
 public:
  virtual ~Measure() = default;
  virtual Volume<float> run(const Volume<float>& image, MeasureContext& ctx) const = 0;
};

using MeasureFactory = std::function<std::unique_ptr<Measure>(const ParamSet&)>;

// Builds a registered measure by name with --set style assignments.
std::unique_ptr<Measure> make_measure(const std::string& name, const ParamSet& params);

}  // namespace stenomap
