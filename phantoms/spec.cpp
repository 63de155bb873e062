#include "phantoms/spec.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "framework/util/error.h"
#include "framework/util/path_queries.h"
#include "phantoms/centreline.h"
#include "phantoms/coronary_anatomy.h"
#include "phantoms/seeds.h"
#include "phantoms/yaml_reader.h"

namespace stenomap::phantoms {

namespace {

const std::vector<std::string> kDatasetKeys{"name",     "template", "size",     "spacing", "origin",
                                            "background_hu", "heart", "blobs", "tubes", "vessels",
                                            "stenoses", "imaging",  "plaque", "contrast_hu", "calcium_nodules"};
const std::vector<std::string> kTubeKeys{"name", "parent", "parent_at", "centreline", "radius_mm", "lumen_hu", "segments"};
const std::vector<std::string> kCentrelineKeys{"type", "from",    "to",    "points",       "start",        "axis",
                                               "radius_mm", "pitch_mm", "turns", "amplitude_mm", "wavelength_mm"};
const std::vector<std::string> kNoduleKeys{"vessel", "segment", "at", "diameter_mm", "angle_deg"};
const std::vector<std::string> kStenosisKeys{"vessel", "segment", "at", "obstruction", "length_mm",
                                             "profile", "eccentricity", "angle_deg", "plaque"};

// The arc (mm) along `t` from its start to its first point outside every other tube's
// lumen: a coronary starts inside the aorta, a side branch on its parent's centreline.
// A tube's lumen is the ball of its radius around its centreline samples. The walk stops
// beyond `up_to_mm` (the answer is then only known to exceed it).
double arc_where_it_leaves_other_lumens(const Scene& s, const Tube& t, double up_to_mm) {
  auto inside_other = [&](const Vec3& p) {
    for (const Tube& o : s.tubes) {
      if (&o == &t || o.centreline.empty()) continue;
      const size_t n = o.centreline.size();
      for (size_t k = 0; k < n; ++k) {
        const double f = n > 1 ? double(k) / (n - 1) : 0.0;
        const double r = o.radius_start + f * (o.radius_end - o.radius_start);
        if ((o.centreline[k] - p).squaredNorm() < r * r) return true;
      }
    }
    return false;
  };
  double arc = 0;
  for (size_t k = 0; k < t.centreline.size(); ++k) {
    if (k > 0) arc += (t.centreline[k] - t.centreline[k - 1]).norm();
    if (arc > up_to_mm || !inside_other(t.centreline[k])) return arc;
  }
  return arc;
}

class SpecParser {
 public:
  SpecParser(const YamlReader& r, uint64_t seed) : r_(r), seed_(seed) {}

  Scene dataset(const YAML::Node& n) const {
    r_.keys(n, "a dataset", kDatasetKeys);
    r_.require(n, "name", "a dataset");
    Scene s;
    s.name = r_.text(n["name"], "name");
    if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
      r_.fail(n["name"], "'name' must be a non-empty file name without spaces or slashes");
    grid(n, s);
    if (n["background_hu"]) s.background_hu = r_.number(n["background_hu"], "background_hu", -1024, 3071);
    if (n["heart"]) s.heart = heart(n["heart"]);
    for (const auto& b : list(n, "blobs")) s.blobs.push_back(blob(b));
    for (const auto& t : list(n, "tubes")) add_tube(t, false, s);
    for (const auto& v : list(n, "vessels")) add_tube(v, true, s);
    for (const auto& st : list(n, "stenoses")) s.stenoses.push_back(stenosis(st, s));
    if (n["imaging"]) imaging(n["imaging"], s.imaging);
    if (n["plaque"]) plaque(n["plaque"], s.plaque);
    if (n["contrast_hu"]) set_contrast(s, r_.number(n["contrast_hu"], "contrast_hu", 150, 1000));
    for (const auto& c : list(n, "calcium_nodules")) s.blobs.push_back(calcium_nodule(c, s));
    return s;
  }

 private:
  std::vector<YAML::Node> list(const YAML::Node& n, const std::string& key) const {
    std::vector<YAML::Node> out;
    if (!n[key]) return out;
    if (!n[key].IsSequence()) r_.fail(n[key], fmt::format("'{}' must be a list", key));
    for (const auto& item : n[key]) out.push_back(item);
    return out;
  }

  void grid(const YAML::Node& n, Scene& s) const {
    std::array<double, 3> spacing{0.35, 0.35, 0.45};
    if (n["spacing"]) {
      const Vec3 v = r_.vec3(n["spacing"], "spacing");
      for (int a = 0; a < 3; ++a) {
        if (v[a] < 0.05 || v[a] > 10) r_.fail(n["spacing"], fmt::format("'spacing' must be in [0.05, 10] mm, got {:g}", v[a]));
        spacing[a] = v[a];
      }
    }
    if (n["template"]) {
      const std::string name = r_.choice(n["template"], "template", coronary_view_names());
      for (const char* key : {"size", "origin"})
        if (n[key]) r_.fail(n[key], fmt::format("'{}' is fixed by the template '{}'; give only 'spacing'", key, name));
      const std::string dataset = s.name;
      s = coronary_scene(coronary_view_from_name(name), spacing, mix_seed(seed_, name_seed(dataset)));
      s.name = dataset;
      return;
    }
    r_.require(n, "size", "a dataset without a template");
    const YAML::Node size = n["size"];
    if (!size.IsSequence() || size.size() != 3) r_.fail(size, "'size' must be a list of three voxel counts [nx, ny, nz]");
    for (int a = 0; a < 3; ++a) {
      s.grid.size[a] = r_.integer(size[a], "size", 1, 2048);
      s.grid.spacing[a] = spacing[a];
    }
    if (n["origin"]) {
      const Vec3 o = r_.vec3(n["origin"], "origin");
      s.grid.origin = {o.x(), o.y(), o.z()};
    }
  }

  HeartShell heart(const YAML::Node& n) const {
    r_.keys(n, "heart", {"centre", "radius_mm", "wall_mm", "myocardium_hu", "cavity_hu"});
    HeartShell h;
    if (n["centre"]) h.centre = r_.vec3(n["centre"], "centre");
    if (n["radius_mm"]) h.radius_mm = r_.number(n["radius_mm"], "radius_mm", 1);
    if (n["wall_mm"]) h.wall_mm = r_.number(n["wall_mm"], "wall_mm", 0.5, h.radius_mm);
    if (n["myocardium_hu"]) h.myocardium_hu = r_.number(n["myocardium_hu"], "myocardium_hu", -1024, 3071);
    if (n["cavity_hu"]) h.cavity_hu = r_.number(n["cavity_hu"], "cavity_hu", -1024, 3071);
    return h;
  }

  Blob blob(const YAML::Node& n) const {
    r_.keys(n, "a blob", {"name", "centre", "radius_mm", "hu"});
    r_.require(n, "centre", "a blob");
    r_.require(n, "radius_mm", "a blob");
    Blob b;
    if (n["name"]) b.name = r_.text(n["name"], "name");
    b.centre = r_.vec3(n["centre"], "centre");
    if (n["radius_mm"].IsScalar()) {
      const double v = r_.number(n["radius_mm"], "radius_mm", 0.1);
      b.radii = Vec3(v, v, v);
    } else {
      b.radii = r_.vec3(n["radius_mm"], "radius_mm");
      if (b.radii.minCoeff() < 0.1) r_.fail(n["radius_mm"], "'radius_mm' must be at least 0.1 mm on every axis");
    }
    if (n["hu"]) b.hu = r_.number(n["hu"], "hu", -1024, 3071);
    return b;
  }

  std::vector<Vec3> centreline(const YAML::Node& n, const std::optional<Vec3>& start, std::mt19937_64& rng) const {
    r_.keys(n, "a centreline", kCentrelineKeys);
    r_.require(n, "type", "a centreline");
    const std::string type = r_.choice(n["type"], "type", {"straight", "tortuous", "spline", "helix"});
    auto start_point = [&](const char* key) {
      if (start && n[key]) r_.fail(n[key], fmt::format("'{}' is the parent's point for a branch; leave it out", key));
      if (start) return *start;
      r_.require(n, key, fmt::format("a {} centreline", type));
      return r_.vec3(n[key], key);
    };
    std::vector<Vec3> curve;
    if (type == "straight" || type == "tortuous") {
      const Vec3 from = start_point("from");
      r_.require(n, "to", fmt::format("a {} centreline", type));
      curve = straight_line(from, r_.vec3(n["to"], "to"));
    } else if (type == "spline") {
      r_.require(n, "points", "a spline centreline");
      const YAML::Node pts = n["points"];
      if (!pts.IsSequence()) r_.fail(pts, "'points' must be a list of [x, y, z] points");
      std::vector<Vec3> points;
      if (start) points.push_back(*start);
      for (const auto& p : pts) points.push_back(r_.vec3(p, "points"));
      if (points.size() < 2) r_.fail(pts, "a spline needs at least two points");
      curve = spline_through(points);
    } else {
      const Vec3 from = start_point("start");
      for (const char* key : {"axis", "radius_mm", "pitch_mm", "turns"}) r_.require(n, key, "a helix centreline");
      curve = helix(from, r_.vec3(n["axis"], "axis"), r_.number(n["radius_mm"], "radius_mm", 0.1),
                    r_.number(n["pitch_mm"], "pitch_mm", 0), r_.number(n["turns"], "turns", 0.01, 100));
    }
    if (arc_length(curve) < 1) r_.fail(n, "the centreline must be at least 1 mm long");
    const double amplitude = n["amplitude_mm"] ? r_.number(n["amplitude_mm"], "amplitude_mm", 0, 20) : type == "tortuous" ? 1.0 : 0.0;
    const double wavelength = n["wavelength_mm"] ? r_.number(n["wavelength_mm"], "wavelength_mm", 1, 1000) : 15.0;
    return make_tortuous(curve, amplitude, wavelength, rng);
  }

  void add_tube(const YAML::Node& n, bool of_interest, Scene& s) const {
    const std::string where = of_interest ? "a vessel" : "a tube";
    r_.keys(n, where, kTubeKeys);
    r_.require(n, "name", where);
    r_.require(n, "centreline", where);
    Tube t;
    t.name = r_.text(n["name"], "name");
    t.of_interest = of_interest;
    for (const auto& other : s.tubes)
      if (other.name == t.name) r_.fail(n["name"], fmt::format("a vessel or tube named '{}' already exists", t.name));
    std::optional<Vec3> start;
    if (n["parent"]) {
      const std::string parent = r_.text(n["parent"], "parent");
      auto it = std::find_if(s.tubes.begin(), s.tubes.end(), [&](const Tube& o) { return o.name == parent; });
      if (it == s.tubes.end()) r_.fail(n["parent"], fmt::format("unknown parent '{}' (parents are defined before their branches)", parent));
      const double at = n["parent_at"] ? r_.number(n["parent_at"], "parent_at", 0, 1) : 1.0;
      start = it->centreline[static_cast<size_t>(std::lround(at * (it->centreline.size() - 1)))];
      t.opens_from_parent = true;
    } else if (n["parent_at"]) {
      r_.fail(n["parent_at"], "'parent_at' needs 'parent'");
    }
    std::mt19937_64 rng(mix_seed(seed_, name_seed(s.name + "/" + t.name)));
    t.centreline = centreline(n["centreline"], start, rng);
    if (n["radius_mm"]) std::tie(t.radius_start, t.radius_end) = as_tuple(r_.pair(n["radius_mm"], "radius_mm", 0.1));
    if (n["lumen_hu"]) std::tie(t.hu_start, t.hu_end) = as_tuple(r_.pair(n["lumen_hu"], "lumen_hu", -1024));
    if (of_interest) {
      int next_id = 1;  // default segment id: one above every id so far
      for (const auto& o : s.tubes)
        for (const auto& seg : o.segments) next_id = std::max(next_id, seg.id + 1);
      t.segments = segments(n, t.name, next_id);
      check_inside(n["centreline"], s.grid, t);
    }
    s.tubes.push_back(std::move(t));
  }

  static std::tuple<double, double> as_tuple(const std::array<double, 2>& p) { return {p[0], p[1]}; }

  // `segments: [{id, name, to}]`, consecutive from 0; default one segment.
  std::vector<SegmentSpan> segments(const YAML::Node& n, const std::string& vessel, int default_id) const {
    if (!n["segments"]) return {{default_id, vessel, 0, 1}};
    const YAML::Node list = n["segments"];
    if (!list.IsSequence() || list.size() == 0) r_.fail(list, "'segments' must be a non-empty list of {id, name, to}");
    std::vector<SegmentSpan> out;
    double from = 0;
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node seg = list[i];
      r_.keys(seg, "a segment", {"id", "name", "to"});
      r_.require(seg, "id", "a segment");
      SegmentSpan span;
      span.id = static_cast<int>(r_.integer(seg["id"], "id", 1, 65535));
      span.name = seg["name"] ? r_.text(seg["name"], "name") : fmt::format("{} {}", vessel, span.id);
      span.from = from;
      span.to = 1.0;
      if (i + 1 < list.size()) {
        r_.require(seg, "to", "a segment before the last");
        span.to = r_.number(seg["to"], "to", from, 1);
      }
      from = span.to;
      out.push_back(span);
    }
    return out;
  }

  void check_inside(const YAML::Node& at, const Geometry& g, const Tube& t) const {
    for (const Vec3& p : t.centreline) {
      const auto i = g.to_index({p.x(), p.y(), p.z()});
      for (int a = 0; a < 3; ++a)
        if (i[a] < -0.5 || i[a] > g.size[a] - 0.5)
          r_.fail(at, fmt::format("the centreline of vessel '{}' leaves the volume at ({:.2f}, {:.2f}, {:.2f}) mm "
                                  "(voxel {:.1f}, {:.1f}, {:.1f} of a {}x{}x{} grid)",
                                  t.name, p.x(), p.y(), p.z(), i[0], i[1], i[2], g.size[0], g.size[1], g.size[2]));
    }
  }

  Stenosis stenosis(const YAML::Node& n, const Scene& s) const {
    r_.keys(n, "a stenosis", kStenosisKeys);
    for (const char* key : {"vessel", "obstruction"}) r_.require(n, key, "a stenosis");
    Stenosis st;
    st.vessel = r_.text(n["vessel"], "vessel");
    auto it = std::find_if(s.tubes.begin(), s.tubes.end(), [&](const Tube& t) { return t.name == st.vessel && t.of_interest; });
    if (it == s.tubes.end()) {
      std::vector<std::string> names;
      for (const auto& t : s.tubes)
        if (t.of_interest) names.push_back(t.name);
      r_.fail(n["vessel"], fmt::format("unknown vessel '{}' (vessels: {})", st.vessel, fmt::join(names, ", ")));
    }
    st.obstruction = r_.number(n["obstruction"], "obstruction", 0, 1);
    if (n["at"]) st.at = r_.number(n["at"], "at", 0, 1);
    if (n["segment"]) {
      const int id = static_cast<int>(r_.integer(n["segment"], "segment", 1, 65535));
      const auto at = segment_fraction(*it, id, st.at);
      if (!at) r_.fail(n["segment"], fmt::format("vessel '{}' has no segment {} in view", st.vessel, id));
      st.at = *at;
    }
    if (n["length_mm"]) st.length_mm = r_.number(n["length_mm"], "length_mm", 0.5, 100);
    if (n["profile"]) st.profile = stenosis_profile_from_string(r_.choice(n["profile"], "profile", {"cosine", "gaussian", "flat"}));
    if (n["eccentricity"]) st.eccentricity = r_.number(n["eccentricity"], "eccentricity", 0, 1);
    if (n["angle_deg"]) st.angle_deg = r_.number(n["angle_deg"], "angle_deg", -360, 360);
    if (n["plaque"]) st.plaque = plaque_type_from_string(r_.choice(n["plaque"], "plaque", {"noncalcified", "calcified", "mixed"}));
    const double length = arc_length(it->centreline), centre = st.at * length;
    if (centre - st.length_mm / 2 < -1e-6 || centre + st.length_mm / 2 > length + 1e-6)
      r_.fail(n, fmt::format("a {:g} mm stenosis centred {:.1f} mm along vessel '{}' does not fit in its {:.1f} mm", st.length_mm,
                             centre, st.vessel, length));
    // A narrowing inside the aorta's or a parent's lumen is filled by that lumen: the
    // scan shows nothing there, and its truth would mark a lesion no reader can see.
    double leaves = arc_where_it_leaves_other_lumens(s, *it, centre);
    if (centre < leaves) {
      leaves = arc_where_it_leaves_other_lumens(s, *it, std::numeric_limits<double>::infinity());  // for the message
      double least = leaves / length;  // the least 'at', in the units it was given
      std::string of = "of the vessel";
      for (const auto& seg : it->segments)
        if (n["segment"] && seg.id == r_.integer(n["segment"], "segment", 1, 65535) && seg.to > seg.from) {
          least = (least - seg.from) / (seg.to - seg.from);
          of = fmt::format("of segment {}", seg.id);
        }
      r_.fail(n, fmt::format("a stenosis centred {:.1f} mm along vessel '{}' lies inside another vessel's lumen (the aorta's or its "
                             "parent's, which '{}' leaves {:.1f} mm along): the scan shows no narrowing there; expected 'at' >= {:.3f} {}",
                             centre, st.vessel, st.vessel, leaves, least, of));
    }
    return st;
  }

  // A calcified nodule in the wall that narrows nothing: a sphere of calcium whose centre
  // lies 0.3 of its diameter outside the reference lumen, towards angle_deg around the
  // centreline (the parallel-transported frame of the eccentric plaque); the lumen paints
  // over it, so only its blooming reaches the lumen.
  Blob calcium_nodule(const YAML::Node& n, const Scene& s) const {
    r_.keys(n, "a calcium nodule", kNoduleKeys);
    r_.require(n, "vessel", "a calcium nodule");
    const std::string vessel = r_.text(n["vessel"], "vessel");
    auto it = std::find_if(s.tubes.begin(), s.tubes.end(), [&](const Tube& t) { return t.name == vessel && t.of_interest; });
    if (it == s.tubes.end()) r_.fail(n["vessel"], fmt::format("unknown vessel '{}'", vessel));
    double at = n["at"] ? r_.number(n["at"], "at", 0, 1) : 0.5;
    if (n["segment"]) {
      const int id = static_cast<int>(r_.integer(n["segment"], "segment", 1, 65535));
      const auto f = segment_fraction(*it, id, at);
      if (!f) r_.fail(n["segment"], fmt::format("vessel '{}' has no segment {} in view", vessel, id));
      at = *f;
    }
    const double d = n["diameter_mm"] ? r_.number(n["diameter_mm"], "diameter_mm", 0.3, 10) : 1.5;
    const double angle = (n["angle_deg"] ? r_.number(n["angle_deg"], "angle_deg", -360, 360) : 0.0) * M_PI / 180;
    const auto frames = transport_frames(it->centreline);
    const size_t k = std::min(it->centreline.size() - 1, static_cast<size_t>(std::llround(at * (it->centreline.size() - 1))));
    const double radius = it->radius_start + at * (it->radius_end - it->radius_start);
    const Vec3 dir = std::cos(angle) * frames[k].n1 + std::sin(angle) * frames[k].n2;
    Blob b;
    b.name = "calcium_nodule:" + vessel;
    b.centre = it->centreline[k] + (radius + 0.3 * d) * dir;
    b.radii = Vec3(d / 2, d / 2, d / 2);
    b.hu = s.plaque.calcium_hu;
    return b;
  }

  void imaging(const YAML::Node& n, Imaging& im) const {
    r_.keys(n, "imaging", {"blur_mm", "noise_hu", "noise_correlation_mm", "supersample"});
    if (n["blur_mm"]) im.blur_mm = r_.number(n["blur_mm"], "blur_mm", 0, 5);
    if (n["noise_hu"]) im.noise_hu = r_.number(n["noise_hu"], "noise_hu", 0, 500);
    if (n["noise_correlation_mm"]) im.noise_correlation_mm = r_.number(n["noise_correlation_mm"], "noise_correlation_mm", 0, 5);
    if (n["supersample"]) im.supersample = static_cast<int>(r_.integer(n["supersample"], "supersample", 1, 8));
  }

  void plaque(const YAML::Node& n, PlaqueIntensities& p) const {
    r_.keys(n, "plaque", {"noncalcified_hu", "calcium_hu"});
    // §3.6.1: calcification is >= 130 HU; non-calcified plaque is below it.
    if (n["noncalcified_hu"]) p.noncalcified_hu = r_.number(n["noncalcified_hu"], "noncalcified_hu", -100, 129);
    if (n["calcium_hu"]) p.calcium_hu = r_.number(n["calcium_hu"], "calcium_hu", 130, 3071);
  }

  // Rescales the iodine enhancement of the blood pool (every tube, blob and the heart
  // cavity) so that a 430 HU aorta becomes `aorta_hu`:
  //   h' = 40 + (h - 40) (aorta_hu - 40) / (430 - 40),  40 HU being unenhanced blood.
  static void set_contrast(Scene& s, double aorta_hu) {
    constexpr double kBlood = 40, kReferenceAorta = 430;
    auto rescale = [&](double h) { return kBlood + (h - kBlood) * (aorta_hu - kBlood) / (kReferenceAorta - kBlood); };
    for (auto& t : s.tubes) t.hu_start = rescale(t.hu_start), t.hu_end = rescale(t.hu_end);
    for (auto& b : s.blobs) b.hu = rescale(b.hu);
    if (s.heart) s.heart->cavity_hu = rescale(s.heart->cavity_hu);
  }

  const YamlReader& r_;
  uint64_t seed_;
};

}  // namespace

namespace {
std::vector<Scene> parse_spec_unguarded(const YamlReader& r, const std::string& text, const std::string& file, uint64_t seed);
}  // namespace

std::vector<Scene> parse_spec(const std::string& text, const std::string& file, uint64_t seed) {
  const YamlReader r(file);
  return r.guard([&] { return parse_spec_unguarded(r, text, file, seed); });
}

namespace {
std::vector<Scene> parse_spec_unguarded(const YamlReader& r, const std::string& text, const std::string& file, uint64_t seed) {
  const YAML::Node root = r.parse(text);
  if (!root || root.IsNull()) throw usage_error(file, "empty phantom spec, expected a dataset map or 'datasets:'");
  const SpecParser parser(r, seed);
  std::vector<Scene> scenes;
  if (root.IsMap() && root["datasets"]) {
    r.keys(root, "a spec with 'datasets'", {"datasets"});
    const YAML::Node list = root["datasets"];
    if (!list.IsSequence() || list.size() == 0) r.fail(list, "'datasets' must be a non-empty list");
    for (const auto& d : list) {
      scenes.push_back(parser.dataset(d));
      for (size_t i = 0; i + 1 < scenes.size(); ++i)
        if (scenes[i].name == scenes.back().name) r.fail(d["name"], fmt::format("two datasets are named '{}'", scenes.back().name));
    }
  } else {
    scenes.push_back(parser.dataset(root));
  }
  return scenes;
}
}  // namespace

std::vector<Scene> load_spec(const std::string& path, uint64_t seed) {
  if (is_directory_path(path)) throw usage_error(path, "is a directory, expected a phantom spec YAML, a built-in phantom or a suite");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw usage_error(path, "cannot read phantom spec (no such file, or not a built-in phantom or suite)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_spec(ss.str(), path, seed);
}

}  // namespace stenomap::phantoms
