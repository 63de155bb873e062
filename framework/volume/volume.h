#pragma once
// Volume<T>: a 3-D image in contiguous memory, x fastest (index = x + nx*(y + ny*z)),
// with the physical frame of ITK: spacing (mm), origin (mm, centre of voxel 0) and a
// direction matrix (row-major; columns are the physical directions of the i, j, k axes).
//
// A Volume is a handle: copies share the voxels (like a numpy array or an
// itk::Image::Pointer); clone() makes a deep copy. A volume can also view memory owned
// by someone else (an itk::Image) without copying; `owner` keeps that memory alive.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace stenomap {

struct Geometry {
  std::array<int64_t, 3> size{0, 0, 0};
  std::array<double, 3> spacing{1.0, 1.0, 1.0};
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};

  size_t voxels() const { return static_cast<size_t>(size[0]) * size[1] * size[2]; }
  bool same_grid(const Geometry& o, double tol = 1e-6) const;
  // Physical point (mm) of a continuous index.
  std::array<double, 3> to_physical(const std::array<double, 3>& index) const;
  // Continuous index of a physical point (mm).
  std::array<double, 3> to_index(const std::array<double, 3>& point) const;
  // The voxel nearest to a physical point (mm), clamped into the grid.
  std::array<int64_t, 3> nearest_voxel(const std::array<double, 3>& point) const;
  std::string describe() const;  // "512x512x300 @ 0.35x0.35x0.45 mm"
};

// Voxel storage: large blocks are 2 MiB aligned and advised for transparent huge pages,
// so first touch faults once per 2 MiB instead of once per 4 KiB (page faults dominated
// filling whole-volume fields on this VM).
std::shared_ptr<void> allocate_voxels(size_t bytes);

template <class T>
class Volume {
 public:
  using value_type = T;

  Volume() = default;
  explicit Volume(const Geometry& g, T fill = T{}) : geometry_(g), owner_(allocate_voxels(g.voxels() * sizeof(T))) {
    data_ = static_cast<T*>(owner_.get());
    std::fill(data_, data_ + g.voxels(), fill);
  }
  // A volume over existing memory of g.voxels() elements, kept alive by `owner`.
  static Volume view(const Geometry& g, T* data, std::shared_ptr<void> owner) {
    Volume v;
    v.geometry_ = g;
    v.data_ = data;
    v.owner_ = std::move(owner);
    return v;
  }

  const Geometry& geometry() const { return geometry_; }
  Geometry& geometry() { return geometry_; }  // frame only; the size must not change
  int64_t nx() const { return geometry_.size[0]; }
  int64_t ny() const { return geometry_.size[1]; }
  int64_t nz() const { return geometry_.size[2]; }
  size_t voxels() const { return geometry_.voxels(); }
  bool empty() const { return voxels() == 0; }

  T* data() { return data_; }
  const T* data() const { return data_; }
  T* begin() { return data_; }
  T* end() { return data_ + voxels(); }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + voxels(); }

  size_t index(int64_t x, int64_t y, int64_t z) const {
    return static_cast<size_t>(x + geometry_.size[0] * (y + geometry_.size[1] * z));
  }
  T& operator()(int64_t x, int64_t y, int64_t z) { return data_[index(x, y, z)]; }
  const T& operator()(int64_t x, int64_t y, int64_t z) const { return data_[index(x, y, z)]; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }
  bool inside(int64_t x, int64_t y, int64_t z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < nx() && y < ny() && z < nz();
  }

  Volume clone() const {
    Volume c(geometry_);
    std::copy(begin(), end(), c.begin());
    return c;
  }
  // A new volume of another type on the same grid.
  template <class U>
  Volume<U> like(U fill = U{}) const {
    return Volume<U>(geometry_, fill);
  }
  const std::shared_ptr<void>& owner() const { return owner_; }

 private:
  Geometry geometry_;
  std::shared_ptr<void> owner_;
  T* data_ = nullptr;
};

// A [0,1] map stored as 8 bit: 0..255 with round-to-nearest; values outside are clamped.
Volume<uint8_t> quantize_unit_interval(const Volume<float>& map);
Volume<float> dequantize_unit_interval(const Volume<uint8_t>& map);

// Summary statistics over finite voxels; NaNs are counted, not included.
struct VolumeStatistics {
  double min = 0, max = 0, mean = 0, std = 0;
  size_t nan_count = 0, finite_count = 0;
};
VolumeStatistics statistics(const Volume<float>& v);

// Throws a runtime error naming `what` if any voxel is NaN or infinite.
void require_finite(const Volume<float>& v, const std::string& what);

}  // namespace stenomap
