#include "phantoms/scene.h"

#include <stdexcept>

namespace stenomap::phantoms {

const char* to_string(PlaqueType p) {
  switch (p) {
    case PlaqueType::NonCalcified:
      return "noncalcified";
    case PlaqueType::Calcified:
      return "calcified";
    case PlaqueType::Mixed:
      return "mixed";
  }
  return "?";
}

const char* to_string(StenosisProfile p) {
  switch (p) {
    case StenosisProfile::Cosine:
      return "cosine";
    case StenosisProfile::Gaussian:
      return "gaussian";
    case StenosisProfile::Flat:
      return "flat";
  }
  return "?";
}

std::optional<double> segment_fraction(const Tube& t, int id, double at) {
  for (const auto& seg : t.segments)
    if (seg.id == id) return seg.from + at * (seg.to - seg.from);
  return std::nullopt;
}

PlaqueType plaque_type_from_string(const std::string& s) {
  for (PlaqueType p : {PlaqueType::NonCalcified, PlaqueType::Calcified, PlaqueType::Mixed})
    if (s == to_string(p)) return p;
  throw std::out_of_range(s);
}

StenosisProfile stenosis_profile_from_string(const std::string& s) {
  for (StenosisProfile p : {StenosisProfile::Cosine, StenosisProfile::Gaussian, StenosisProfile::Flat})
    if (s == to_string(p)) return p;
  throw std::out_of_range(s);
}

}  // namespace stenomap::phantoms
