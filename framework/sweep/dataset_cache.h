#pragma once
// What a sweep keeps for one dataset between its parameter points (the eigen fields of
// methods/hessian/eigen_cache.h, behind this interface, since framework/ cannot name
// them): made by the backend per dataset, handed back to its measure, dropped after it.
#include <cstddef>

namespace stenomap {

class DatasetCache {
 public:
  virtual ~DatasetCache() = default;
  virtual size_t computations() const = 0;  // Hessians actually computed so far
};

}  // namespace stenomap
