#pragma once
// A cache of eigen fields keyed by the input's content hash, sigma, window, intensity
// normalisation and any input transform, so that a sweep over thresholds computes each
// dataset's Hessian once per (sigma, window). In memory, and optionally on disk
// (one raw file per key under `disk_dir`) so that separate runs share it.
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "framework/sweep/dataset_cache.h"
#include "methods/hessian/hessian_eigen.h"

namespace stenomap {

// FNV-1a 64-bit over the voxel bytes and the grid, as 16 hex digits.
std::string content_hash(const Volume<float>& image);

class EigenFieldCache : public DatasetCache {
 public:
  explicit EigenFieldCache(std::string disk_dir = "");

  // `input_tag` names the input transform (e.g. "ct12bit" or "calcium:550:40"); it is
  // part of the key along with the options. `input` may be null (the image as is).
  std::shared_ptr<const EigenFields> get(const Volume<float>& image, const HessianOptions& opt,
                                         const std::string& input_tag, const SliceProvider& input);

  size_t computations() const override { return computations_; }  // Hessians actually computed
  size_t hits() const { return hits_; }

 private:
  std::string disk_dir_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const EigenFields>> memory_;
  std::atomic<size_t> computations_{0}, hits_{0};
};

}  // namespace stenomap
