#pragma once
// Centrelines: dense polylines resampled at a uniform arc-length step, built from
// straight lines, helices and splines through points, optionally made tortuous by a
// seeded smooth random displacement.
#include <random>
#include <vector>

#include "phantoms/scene.h"

namespace stenomap::phantoms {

// The arc-length step of every centreline (mm); fine enough that taking the nearest
// sample and projecting onto its normal plane gives the exact radial distance.
constexpr double kCentrelineStep = 0.05;

std::vector<Vec3> straight_line(const Vec3& from, const Vec3& to);
// A helix around `axis` through `start`, `radius_mm` from the axis, rising `pitch_mm`
// per turn.
std::vector<Vec3> helix(const Vec3& start, const Vec3& axis, double radius_mm, double pitch_mm, double turns);
// Centripetal Catmull-Rom spline through the points (no cusps or self-intersections
// within a span), resampled.
std::vector<Vec3> spline_through(const std::vector<Vec3>& points);

// Resamples a polyline at kCentrelineStep along its arc length (end points kept).
std::vector<Vec3> resample(const std::vector<Vec3>& polyline);
double arc_length(const std::vector<Vec3>& polyline);

// Displaces the curve perpendicular to itself by a smooth random function: a sum of
// three sinusoids per normal direction with wavelengths around `wavelength_mm` and
// random phases, scaled to peak `amplitude_mm`, faded in over the first wavelength so a
// branch stays attached to its parent.
std::vector<Vec3> make_tortuous(const std::vector<Vec3>& curve, double amplitude_mm, double wavelength_mm,
                                std::mt19937_64& rng);

// Unit tangent and two unit normals per sample, by parallel transport (rotation
// minimising, no twist), so eccentric plaque keeps its side along the vessel.
struct Frame {
  Vec3 t, n1, n2;
};
std::vector<Frame> transport_frames(const std::vector<Vec3>& curve);

}  // namespace stenomap::phantoms
