#pragma once
// Synthetic CCTA-like phantoms with ground truth: the in-memory API used by the CLI
// (`stenomap phantom`), the sweep runner and the tests.
//
// A phantom name is a built-in (blob_and_line, three_stenoses, coronary_tree,
// brain_tumor_like), a suite (test9, eval10, challenge18; phantoms/suites/*.yaml) or
// the path of a spec YAML file (docs/phantoms.md). Built-ins and suites are registered
// as PluginKind::Phantom with a PhantomFactory and declared parameters.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/registry/parameter.h"
#include "framework/volume/volume.h"

namespace stenomap {

struct PhantomDataset {
  std::string name;
  Volume<float> image;        // HU
  Volume<uint8_t> truth;      // significant (>= 50 %) stenosis regions labelled 1..n
  Volume<uint8_t> vessel;     // lumen mask of the tubular structures of interest
  Volume<uint16_t> segments;  // segment ids (SCCT numbering for coronary phantoms)
  nlohmann::json meta;        // what <name>.json holds
};

// The factory stored in the registry for every built-in phantom and suite.
using PhantomFactory = std::function<std::vector<PhantomDataset>(const ParamSet& params, uint64_t seed)>;

// A built-in phantom, a suite name, or a spec YAML path -> its datasets (a built-in
// gives one). `assignments` ("key=value") override a registered phantom's parameters.
std::vector<PhantomDataset> generate_phantoms(const std::string& name_or_spec, uint64_t seed,
                                              const std::vector<std::string>& assignments = {});

// The same datasets, each made when its source is called: suites and spec files are only
// parsed here (names known, no voxels), so a sweep holds one dataset at a time and a
// job script can count them cheaply; a built-in is made here. A source gives the same
// voxels as generate_phantoms, byte for byte.
struct PhantomSource {
  std::string name;
  std::function<PhantomDataset()> generate;
};
std::vector<PhantomSource> list_phantoms(const std::string& name_or_spec, uint64_t seed,
                                         const std::vector<std::string>& assignments = {});

// Registered built-ins and suites, sorted.
std::vector<std::string> phantom_names();

// Writes <name>.mha (float32 HU), <name>.truth.mha, <name>.vessel.mha (uint8),
// <name>.segments.mha (uint16) and <name>.json into `dir` (created), each atomically.
void write_phantom(const PhantomDataset& d, const std::string& dir);

// Recorded in every dataset's JSON; bump when the same spec and seed give other voxels.
inline constexpr const char* kPhantomGeneratorVersion = "stenomap-phantoms 1";

}  // namespace stenomap
