#pragma once
// The suites of phantoms/suites/ as lists of datasets made on demand (phantoms/suites.cpp).
#include "framework/registry/parameter.h"
#include "phantoms/embedded_suites.h"
#include "phantoms/phantom.h"

namespace stenomap::phantoms {

// The suite named `name`, or nullptr.
const EmbeddedSuite* find_embedded_suite(const std::string& name);

// Its datasets (parameters noise_scale and only applied), each rasterized when called.
std::vector<PhantomSource> suite_sources(const EmbeddedSuite& suite, const ParamSet& params, uint64_t seed);

}  // namespace stenomap::phantoms
