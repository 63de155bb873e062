#pragma once
// The description of a synthetic CCTA-like scene in physical units (mm, HU), before it
// is sampled on a voxel grid: background tissues, a heart shell (myocardium around a
// blood-filled cavity), chamber-like blobs, thick tubes (aorta), the coronary-like
// vessels of interest with their segments, and the stenoses with their plaque.
//
// Built-in phantoms and templates build a Scene in C++; spec files build one from YAML
// (spec.h); rasterize_scene (rasterizer.h) turns it into volumes and ground truth.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "framework/volume/volume.h"

namespace stenomap::phantoms {

using Vec3 = Eigen::Vector3d;

// A named arc-length range of a vessel with its SCCT-style segment id.
struct SegmentSpan {
  int id = 0;
  std::string name;
  double from = 0, to = 1;  // fractions of the vessel length
};

enum class PlaqueType { NonCalcified, Calcified, Mixed };
enum class StenosisProfile { Cosine, Gaussian, Flat };
const char* to_string(PlaqueType p);       // noncalcified, calcified, mixed
const char* to_string(StenosisProfile p);  // cosine, gaussian, flat
// The inverses; std::out_of_range for any other name.
PlaqueType plaque_type_from_string(const std::string& s);
StenosisProfile stenosis_profile_from_string(const std::string& s);

struct Stenosis {
  std::string vessel;
  double at = 0.5;           // centre, fraction of the vessel length
  double obstruction = 0.5;  // fraction of the reference lumen diameter, 0..1 (1: occlusion)
  double length_mm = 6;
  StenosisProfile profile = StenosisProfile::Cosine;
  double eccentricity = 0;   // 0: concentric lumen; 1: lumen touching the wall opposite the plaque
  double angle_deg = 0;      // direction of the plaque's thickest part around the centreline
  PlaqueType plaque = PlaqueType::NonCalcified;
};

// A tube along a densely sampled centreline. Vessels of interest make the vessel mask,
// the segments and the truth; the others (aorta) are intensity neighbours only.
struct Tube {
  std::string name;
  std::vector<Vec3> centreline;     // mm, uniformly resampled (see centreline.h)
  double radius_start = 1.5, radius_end = 1.5;  // mm, linear taper along the arc
  double hu_start = 400, hu_end = 400;          // lumen HU, linear along the arc
  bool of_interest = true;
  // A side branch, its centreline starting on its parent's: the tube ends flat at its
  // start instead of in a rounded cap, so the branch opens from the parent's lumen
  // towards its own side only (a cap of the branch's radius would fill the parent's
  // lumen all round the junction point, and undo a stenosis of the parent there).
  bool opens_from_parent = false;
  std::vector<SegmentSpan> segments;            // of_interest only; cover [0, 1]
};

// The vessel fraction of the point `at` (0..1) of the way through segment `id` of the
// tube; nullopt when the tube has no such segment.
std::optional<double> segment_fraction(const Tube& t, int id, double at);

struct Blob {  // an axis-aligned ellipsoid of uniform intensity (chamber-like)
  std::string name;
  Vec3 centre{0, 0, 0}, radii{5, 5, 5};
  double hu = 380;
};

struct HeartShell {  // myocardium between two concentric spheres, blood inside
  Vec3 centre{0, 0, 0};
  double radius_mm = 50, wall_mm = 10;
  double myocardium_hu = 100, cavity_hu = 380;
};

struct Imaging {
  double blur_mm = 0.4;               // scanner PSF, Gaussian sigma
  double noise_hu = 25;               // standard deviation of the added noise
  double noise_correlation_mm = 0.3;  // Gaussian sigma that correlates the noise (0: white)
  int supersample = 3;                // k x k x k samples in voxels on a boundary
};

struct PlaqueIntensities {
  double noncalcified_hu = 45;
  double calcium_hu = 750;
  double calcified_fraction = 0.75;  // calcium share of a calcified plaque (> 50 %)
  double mixed_fraction = 0.3;       // calcium share of a mixed plaque (< 50 %)
};

struct Scene {
  std::string name;
  Geometry grid;
  double background_hu = -100;  // epicardial fat
  std::optional<HeartShell> heart;
  std::vector<Blob> blobs;
  std::vector<Tube> tubes;
  std::vector<Stenosis> stenoses;
  PlaqueIntensities plaque;
  Imaging imaging;
};

// Significant stenoses (>= 50 % diameter obstruction) get a truth label (§3.6.3).
constexpr double kSignificantObstruction = 0.5;

}  // namespace stenomap::phantoms
