#include "methods/hessian/eigen_cache.h"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "framework/util/atomic_file.h"
#include "framework/util/error.h"
#include "framework/util/path_queries.h"

namespace stenomap {

std::string content_hash(const Volume<float>& image) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  const Geometry& g = image.geometry();
  mix(g.size.data(), sizeof g.size);
  mix(g.spacing.data(), sizeof g.spacing);
  mix(image.data(), image.voxels() * sizeof(float));
  return fmt::format("{:016x}", h);
}

EigenFieldCache::EigenFieldCache(std::string disk_dir) : disk_dir_(std::move(disk_dir)) {}

namespace {

constexpr char kMagic[8] = {'S', 'M', 'E', 'I', 'G', '0', '0', '1'};

bool load(const std::string& path, const Geometry& g, bool gradient, EigenFields& f) {
  std::ifstream in(path, std::ios::binary);
  char magic[8];
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return false;
  const size_t n = g.voxels();
  f.l1 = Volume<float>(g), f.l2 = Volume<float>(g), f.l3 = Volume<float>(g);
  if (gradient) f.g = Volume<float>(g);
  for (Volume<float>* v : {&f.l1, &f.l2, &f.l3, &f.g})
    if (!v->empty() && !in.read(reinterpret_cast<char*>(v->data()), static_cast<std::streamsize>(n * sizeof(float))))
      return false;
  return true;
}

void save(const std::string& path, const EigenFields& f) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(kMagic, 8);
    for (const Volume<float>* v : {&f.l1, &f.l2, &f.l3, &f.g})
      if (!v->empty()) out.write(reinterpret_cast<const char*>(v->data()), static_cast<std::streamsize>(v->voxels() * sizeof(float)));
    if (!out.flush()) throw runtime_error(path, "cannot write the eigen-field cache (disk full?)");
  });
}

}  // namespace

std::shared_ptr<const EigenFields> EigenFieldCache::get(const Volume<float>& image, const HessianOptions& opt,
                                                        const std::string& input_tag, const SliceProvider& input) {
  const std::string key = fmt::format("{}-s{:.6g}-w{}-n{}-i{:.9g}-g{}-{}{}", content_hash(image), opt.sigma_mm, opt.window,
                                      opt.scale_normalized ? 1 : 0, opt.intensity_scale, opt.gradient ? 1 : 0, input_tag,
                                      opt.backend == ComputeBackend::Gl ? "-gl" : "");
  {
    std::lock_guard lock(mutex_);
    auto it = memory_.find(key);
    if (it != memory_.end()) {
      ++hits_;
      return it->second;
    }
  }
  auto fields = std::make_shared<EigenFields>();
  std::string path;
  if (!disk_dir_.empty()) {
    ensure_directory(disk_dir_);
    path = (std::filesystem::path(disk_dir_) / (key + ".eig")).string();
  }
  if (!path.empty() && path_exists(path) && load(path, image.geometry(), opt.gradient, *fields)) {
    ++hits_;
  } else {
    *fields = compute_eigen_fields(image, opt, input);
    ++computations_;
    if (!path.empty()) {
      // The cache only saves time: a file that cannot be written (a full disk) is said
      // once and left out (write_atomically removes its partial file), the run goes on.
      try {
        save(path, *fields);
      } catch (const Error& e) {
        fmt::print(stderr, "stenomap: warning: {}: {}; continuing without caching it\n", e.subject(), e.reason());
      }
    }
  }
  std::lock_guard lock(mutex_);
  return memory_.emplace(key, std::move(fields)).first->second;
}

}  // namespace stenomap
