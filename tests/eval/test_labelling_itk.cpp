// The run-based labeller against ITK's ConnectedComponentImageFilter (a peer for 6 and
// 26 connectivity, the two it offers), and a hidden benchmark of both:
//   build/bin/test_eval "[.benchmark]"
#include <itkConnectedComponentImageFilter.h>
#include <itkImage.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "eval/detection.h"
#include "eval/region_score.h"
#include "tests/eval/hand_built.h"

using namespace stenomap;
using namespace stenomap::eval;

namespace {

using MaskImage = itk::Image<uint8_t, 3>;
using LabelImage = itk::Image<uint32_t, 3>;

MaskImage::Pointer to_itk_mask(const Volume<float>& map, float threshold) {
  auto img = MaskImage::New();
  MaskImage::RegionType region;
  region.SetSize({static_cast<itk::SizeValueType>(map.nx()), static_cast<itk::SizeValueType>(map.ny()),
                  static_cast<itk::SizeValueType>(map.nz())});
  img->SetRegions(region);
  img->Allocate();
  uint8_t* out = img->GetBufferPointer();
  for (size_t i = 0; i < map.voxels(); ++i) out[i] = map[i] > threshold;
  return img;
}

LabelImage::Pointer itk_components(const MaskImage::Pointer& mask, Connectivity c) {
  auto f = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
  f->SetInput(mask);
  f->SetFullyConnected(c == Connectivity::Vertex);
  f->Update();
  return f->GetOutput();
}

// A smooth random field in [0, 1]: blobs of all sizes above most thresholds.
Volume<float> smooth_random_map(const Geometry& g, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> phase(0, 6.283), freq(0.05, 0.6);
  std::array<double, 12> f{}, p{};
  for (int i = 0; i < 12; ++i) f[i] = freq(rng), p[i] = phase(rng);
  Volume<float> m(g);
  for (int64_t z = 0; z < g.size[2]; ++z)
    for (int64_t y = 0; y < g.size[1]; ++y)
      for (int64_t x = 0; x < g.size[0]; ++x) {
        double s = 0;
        for (int i = 0; i < 4; ++i)
          s += std::sin(f[3 * i] * x + p[3 * i]) * std::sin(f[3 * i + 1] * y + p[3 * i + 1]) *
               std::sin(f[3 * i + 2] * z + p[3 * i + 2]);
        m(x, y, z) = static_cast<float>(0.5 + s / 8);
      }
  return m;
}

// True when the two labellings are the same partition of the voxels (a bijection
// between their non-zero labels).
bool same_partition(const Volume<uint32_t>& ours, const uint32_t* theirs) {
  std::map<uint32_t, uint32_t> forward, backward;
  for (size_t i = 0; i < ours.voxels(); ++i) {
    if ((ours[i] == 0) != (theirs[i] == 0)) return false;
    if (!ours[i]) continue;
    auto [f, fnew] = forward.emplace(ours[i], theirs[i]);
    auto [b, bnew] = backward.emplace(theirs[i], ours[i]);
    if (f->second != theirs[i] || b->second != ours[i]) return false;
  }
  return true;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

TEST_CASE("the labeller gives the same components as ITK's ConnectedComponentImageFilter at 6 and 26",
          "[eval][labelling][itk]") {
  const Geometry g = test::grid(40, 36, 30);
  for (unsigned seed : {1u, 2u, 3u})
    for (double t : {0.3, 0.5, 0.6})
      for (Connectivity c : {Connectivity::Face, Connectivity::Vertex}) {
        INFO("seed " << seed << " threshold " << t << " connectivity " << to_int(c));
        Volume<float> map = smooth_random_map(g, seed);
        Detection d = detect_regions(map, {t, c, 1});
        auto theirs = itk_components(to_itk_mask(map, static_cast<float>(t)), c);
        CHECK(same_partition(d.components.label_volume(g), theirs->GetBufferPointer()));
      }
}

TEST_CASE("benchmark: region detection against ITK labelling", "[.benchmark]") {
  for (auto size : {std::array<int64_t, 3>{160, 160, 128}, std::array<int64_t, 3>{512, 512, 300}}) {
    const Geometry g = test::grid(size[0], size[1], size[2]);
    Volume<float> map = smooth_random_map(g, 7);
    for (Connectivity c : {Connectivity::Face, Connectivity::Edge, Connectivity::Vertex}) {
      const int reps = size[0] > 200 ? 3 : 20;
      auto t0 = std::chrono::steady_clock::now();
      size_t regions = 0;
      for (int i = 0; i < reps; ++i) regions = detect_regions(map, {0.6, c, 1}).regions.size();
      const double ours = seconds_since(t0) / reps;
      std::cout << g.describe() << " connectivity " << to_int(c) << ": detect_regions " << ours * 1e3 << " ms ("
                << regions << " regions)";
      if (c != Connectivity::Edge) {
        t0 = std::chrono::steady_clock::now();
        size_t itk_regions = 0;
        for (int i = 0; i < reps; ++i) {
          auto labels = itk_components(to_itk_mask(map, 0.6f), c);
          itk_regions = 0;  // the filter's object count
          const uint32_t* p = labels->GetBufferPointer();
          for (size_t k = 0; k < map.voxels(); ++k) itk_regions = std::max<size_t>(itk_regions, p[k]);
        }
        std::cout << ", ITK threshold + ConnectedComponentImageFilter " << seconds_since(t0) / reps * 1e3 << " ms ("
                  << itk_regions << " regions)";
      }
      std::cout << "\n";
    }
    // Whole region scoring against 20 truth boxes, tolerance 1.5 mm: with the truth
    // prepared once (as a threshold sweep does) and prepared on every call.
    Volume<uint8_t> truth(g, 0);
    for (int k = 0; k < 20; ++k)
      test::fill_box<uint8_t>(truth, {10 + 7 * k, 20 + 5 * k, 10 + 5 * k}, {14 + 7 * k, 24 + 5 * k, 14 + 5 * k},
                              static_cast<uint8_t>(k + 1));
    const int reps = size[0] > 200 ? 3 : 20;
    auto t0 = std::chrono::steady_clock::now();
    RegionTruth prepared(truth, 1.5);
    const double prepare = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    int64_t fp = 0;
    for (int i = 0; i < reps; ++i) fp = score_regions(detect_regions(map, {0.6, Connectivity::Vertex, 1}), prepared).e_fp;
    const double scored = seconds_since(t0) / reps;
    t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < reps; ++i) score_regions(map, truth, {{0.6, Connectivity::Vertex, 1}, 1.5, TruthRegionMode::Labels});
    std::cout << g.describe() << " score_regions, 20 truth regions, tolerance 1.5 mm: truth prepared once " << prepare * 1e3
              << " ms then " << scored * 1e3 << " ms per map (E_FP " << fp << "); prepared per call "
              << seconds_since(t0) / reps * 1e3 << " ms\n";
  }
}
