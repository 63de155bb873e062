// `import stenomap`: the library for Python notebooks (docs/python.md). Images are
// stenomap.Image: a float32 numpy array in (z, y, x) order with spacing, origin and
// direction in the (x, y, z) order of ITK and the CLI. Parameters are checked against the
// plugins' declarations, the same as `--set`; a bad one raises ValueError with the CLI's
// message. Long work releases the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "app/sweep_backend.h"
#include "eval/scorer.h"
#include "framework/config/experiment.h"
#include "framework/io/image_io.h"
#include "framework/render/camera.h"
#include "framework/render/classification.h"
#include "framework/render/paraview_preset.h"
#include "framework/render/renderer.h"
#include "framework/registry/registry.h"
#include "framework/util/error.h"
#include "framework/util/progress.h"
#include "methods/lumen/lesion_files.h"
#include "methods/lumen/lumen_profile.h"
#include "methods/measures/measure.h"
#include "methods/texture/features.h"
#include "phantoms/phantom.h"

namespace py = pybind11;
using namespace stenomap;

namespace {

// stenomap::Error as Python's: usage -> ValueError, input or runtime -> RuntimeError;
// the message is the CLI's line without "stenomap: error: ".
template <class F>
auto translated(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error& e) {
    const std::string message = e.subject() + ": " + e.reason();
    if (e.kind() == ErrorKind::Usage) throw py::value_error(message);
    throw std::runtime_error(message);
  } catch (const ParamProblem& e) {
    throw py::value_error(e.key + ": " + e.message);
  }
}

struct Image {
  Volume<float> volume;
};

std::array<double, 3> triple(const py::handle& h, const char* what) {
  const auto v = h.cast<std::vector<double>>();
  if (v.size() != 3) throw py::value_error(fmt::format("{}: expected 3 numbers (x, y, z), got {}", what, v.size()));
  for (double x : v)
    if (!std::isfinite(x)) throw py::value_error(fmt::format("{}: expected finite numbers", what));
  return {v[0], v[1], v[2]};
}

// A 3-D numpy array (z, y, x) as a volume: float32 C-contiguous arrays are shared (no
// copy); other float arrays and integer arrays whose values float32 holds exactly are
// converted; anything else is a TypeError.
Volume<float> volume_of(const py::array& a, const Geometry& frame) {
  if (a.ndim() != 3)
    throw py::value_error(fmt::format("expected a 3-D array in (z, y, x) order, got {} dimension{}", a.ndim(), a.ndim() == 1 ? "" : "s"));
  Geometry g = frame;
  g.size = {a.shape(2), a.shape(1), a.shape(0)};
  if (g.voxels() == 0) throw py::value_error("expected a non-empty array");
  const char kind = a.dtype().kind();
  const auto itemsize = a.dtype().itemsize();
  if (kind == 'f' && itemsize == 4 && (a.flags() & py::array::c_style)) {
    auto* keep = new py::object(py::reinterpret_borrow<py::object>(a));
    std::shared_ptr<void> owner(keep, [](void* p) {
      py::gil_scoped_acquire gil;
      delete static_cast<py::object*>(p);
    });
    return Volume<float>::view(g, static_cast<float*>(const_cast<void*>(a.data())), owner);
  }
  const bool small_int = (kind == 'i' || kind == 'u') && itemsize <= 2;
  const bool wide_int = (kind == 'i' || kind == 'u') && itemsize > 2;
  if (kind != 'f' && !small_int && !wide_int)
    throw py::type_error(fmt::format("expected a float or integer array, got dtype {}", std::string(py::str(a.dtype()))));
  auto f = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!f) throw py::type_error("cannot convert the array to float32");
  Volume<float> v(g);
  std::memcpy(v.data(), f.data(), v.voxels() * sizeof(float));
  if (wide_int) {  // exact only up to 2^24
    auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    for (size_t i = 0; i < v.voxels(); ++i)
      if (double(v[i]) != d.data()[i])
        throw py::type_error(fmt::format("the {} array holds values float32 cannot hold exactly (e.g. {}); convert it first",
                                         std::string(py::str(a.dtype())), d.data()[i]));
  }
  return v;
}

// The volume's voxels as a numpy array (z, y, x) that shares its memory.
py::array array_of(const Volume<float>& v) {
  auto* keep = new Volume<float>(v);  // shares the voxels
  py::capsule owner(keep, [](void* p) { delete static_cast<Volume<float>*>(p); });
  const auto& s = v.geometry().size;
  return py::array_t<float>({s[2], s[1], s[0]},
                            {ssize_t(sizeof(float) * s[0] * s[1]), ssize_t(sizeof(float) * s[0]), ssize_t(sizeof(float))},
                            const_cast<float*>(v.data()), owner);
}

template <class T>
Image image_of(const Volume<T>& v) {
  Image out{Volume<float>(v.geometry())};
  std::copy(v.begin(), v.end(), out.volume.begin());
  return out;
}

// kwargs as the "key=value" assignments of --set, checked by the declaration.
std::vector<std::string> assignments(const py::kwargs& kw) {
  std::vector<std::string> out;
  for (const auto& [k, v] : kw) {
    std::string text;
    if (py::isinstance<py::bool_>(v)) text = v.cast<bool>() ? "true" : "false";
    else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
      for (const auto& e : v) text += (text.empty() ? "" : ",") + std::string(py::str(e));
    } else text = py::str(v);
    out.push_back(std::string(py::str(k)) + "=" + text);
  }
  return out;
}

ParamSet resolved(PluginKind kind, const std::string& name, const py::kwargs& kw) {
  return translated([&] {
    ParamSet p(Registry::instance().get(kind, name).params);
    for (const auto& a : assignments(kw)) p.apply_assignment(a);
    return p;
  });
}

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::list plugin_list(PluginKind kind) {
  py::list out;
  for (const PluginInfo* info : Registry::instance().list(kind)) {
    py::list params;
    for (const ParamSpec& s : info->params) {
      py::dict d;
      d["name"] = s.name;
      d["default"] = json_to_python(param_to_json(s.default_value));
      d["min"] = s.min ? py::cast(*s.min) : py::none();
      d["max"] = s.max ? py::cast(*s.max) : py::none();
      d["unit"] = s.unit;
      d["doc"] = s.doc;
      if (!s.choices.empty()) d["choices"] = s.choices;
      params.append(d);
    }
    py::dict d;
    d["name"] = info->name;
    d["doc"] = info->doc;
    d["params"] = params;
    out.append(d);
  }
  return out;
}

Image run_measure(const std::string& name, const Image& image, const std::string& backend, const py::kwargs& kw) {
  const ParamSet p = resolved(PluginKind::Measure, name, kw);
  return translated([&] {
    require_finite(image.volume, "the image");
    MeasureContext ctx;
    ctx.backend = compute_backend_from(backend, "backend");
    py::gil_scoped_release nogil;
    return Image{make_measure(name, p)->run(image.volume, ctx)};
  });
}

}  // namespace

PYBIND11_MODULE(stenomap, m) {
  m.doc() = "stenomap: stenosis maps, the lumen-profile lesion detector, phantoms and scores (docs/python.md)";

  py::class_<Image>(m, "Image", py::buffer_protocol(),
                    "A volume: `array` is float32 in (z, y, x) order; spacing, origin (mm) and direction (3x3, "
                    "columns the x, y, z axes) follow ITK and the CLI in (x, y, z) order")
      .def(py::init([](const py::array& array, const py::object& spacing, const py::object& origin, const py::object& direction) {
             Geometry g;
             if (!spacing.is_none()) g.spacing = triple(spacing, "spacing");
             for (double s : g.spacing)
               if (!(s > 0)) throw py::value_error("spacing: expected numbers > 0 (mm)");
             if (!origin.is_none()) g.origin = triple(origin, "origin");
             if (!direction.is_none()) {
               auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(direction);
               if (!d || d.ndim() != 2 || d.shape(0) != 3 || d.shape(1) != 3)
                 throw py::value_error("direction: expected a 3x3 matrix");
               for (int i = 0; i < 9; ++i) g.direction[i] = d.data()[i];
             }
             return Image{volume_of(array, g)};
           }),
           py::arg("array"), py::arg("spacing") = py::none(), py::arg("origin") = py::none(), py::arg("direction") = py::none())
      .def_property_readonly("array", [](const Image& i) { return array_of(i.volume); }, "the voxels, (z, y, x), sharing memory")
      .def("__array__", [](const Image& i, const py::object&) { return array_of(i.volume); }, py::arg("dtype") = py::none())
      .def_property_readonly("shape", [](const Image& i) {
        const auto& s = i.volume.geometry().size;
        return py::make_tuple(s[2], s[1], s[0]);
      })
      .def_property_readonly("spacing", [](const Image& i) { return i.volume.geometry().spacing; })
      .def_property_readonly("origin", [](const Image& i) { return i.volume.geometry().origin; })
      .def_property_readonly("direction", [](const Image& i) {
        const auto& d = i.volume.geometry().direction;
        py::array_t<double> out({3, 3});
        std::copy(d.begin(), d.end(), out.mutable_data());
        return out;
      })
      .def("__repr__", [](const Image& i) { return "<stenomap.Image " + i.volume.geometry().describe() + ">"; });

  m.def("read", [](const std::string& path) { return translated([&] { return Image{read_volume<float>(path)}; }); },
        py::arg("path"), "Read .mha, .mhd, .nrrd, .nhdr, .nii, .nii.gz or a DICOM folder (HU for CT)");
  m.def("write", [](const Image& image, const std::string& path, bool compress) {
          translated([&] {
            WriteOptions o;
            o.compress = compress;
            write_volume(image.volume, path, o);
            return 0;
          });
        },
        py::arg("image"), py::arg("path"), py::arg("compress") = true, "Write .mha, .nrrd, .nii or .nii.gz (atomically)");

  m.def("measures", [] { return plugin_list(PluginKind::Measure); },
        "The measure plugins with their declared parameters (as `stenomap list measures`)");
  m.def("phantoms", [] { return plugin_list(PluginKind::Phantom); }, "The built-in phantoms and suites");
  m.def("measure", &run_measure, py::arg("name"), py::arg("image"), py::kw_only(), py::arg("backend") = "cpu",
        "Run a measure plugin; keyword arguments are its declared parameters (checked as --set is); backend: cpu, gl or auto "
        "(where the Hessian engine runs, as the CLI's --backend)");
  m.def("stenosis_map",
        [](const Image& image, const std::string& measure, const std::string& backend, const py::kwargs& kw) {
          if (measure != "lumen_profile" && measure != "stenosis_map" && measure != "stenosis_map_published")
            throw py::value_error("measure: expected lumen_profile, stenosis_map or stenosis_map_published, as `stenomap map`");
          return run_measure(measure, image, backend, kw);
        },
        py::arg("image"), py::arg("measure") = "lumen_profile", py::kw_only(), py::arg("backend") = "cpu",
        "The stenosis map of `stenomap map` (default: lumen_profile); backend: cpu, gl or auto");
  m.def("lesions",
        [](const Image& image, const std::string& backend, const py::kwargs& kw) {
          const LumenProfileParams p = translated([&] {
            LumenProfileParams q = LumenProfileParams::from(resolved(PluginKind::Measure, "lumen_profile", kw));
            q.mask.backend = compute_backend_from(backend, "backend");
            return q;
          });
          const nlohmann::json doc = translated([&] {
            py::gil_scoped_release nogil;
            const LumenProfileResult r = detect_lesions(image.volume, p);
            nlohmann::json d = lesions_document(r);
            // The centrelines (as the .centrelines.csv holds them): per branch its points.
            nlohmann::json lines = nlohmann::json::array();
            for (const Branch& b : r.tree.branches) {
              nlohmann::json points = nlohmann::json::array(), radius = nlohmann::json::array(), arc = nlohmann::json::array();
              for (const auto& pt : b.points) points.push_back(pt.position_mm), radius.push_back(pt.radius_mm), arc.push_back(pt.arc_mm);
              lines.push_back({{"branch", b.id}, {"parent", b.parent}, {"points_mm", points}, {"radius_mm", radius}, {"arc_mm", arc}});
            }
            d["centrelines"] = lines;
            return d;
          });
          return json_to_python(doc);
        },
        py::arg("image"), py::kw_only(), py::arg("backend") = "cpu",
        "The lumen-profile detector's lesions.json as a dict: lesions (list of dicts), branches, notes, psf_sigma_mm, and "
        "centrelines (per branch: points_mm, radius_mm, arc_mm; patient frame)");
  m.def("phantom",
        [](const std::string& name, uint64_t seed, const py::kwargs& kw) {
          const std::vector<std::string> sets_of = assignments(kw);  // with the GIL
          const auto sets = translated([&] {
            py::gil_scoped_release nogil;
            return generate_phantoms(name, seed, sets_of);
          });
          py::list out;
          for (const PhantomDataset& d : sets) {
            py::dict item;
            item["name"] = d.name;
            item["ct"] = Image{d.image};
            item["truth"] = image_of(d.truth);
            item["vessel"] = image_of(d.vessel);
            item["segments"] = image_of(d.segments);
            item["meta"] = json_to_python(d.meta);
            out.append(item);
          }
          return out;
        },
        py::arg("name"), py::arg("seed") = 1,
        "Phantom datasets (a built-in, a suite or a spec YAML) as dicts of name, ct, truth, vessel, segments, meta");
  m.def("render",
        [](const Image& image, const std::string& tf, const py::object& map, const std::string& strategy,
           const py::object& camera, std::pair<int, int> size, const std::string& backend, const py::kwargs& kw) {
          if (size.first < 8 || size.second < 8 || size.first > 8192 || size.second > 8192)
            throw py::value_error("size: expected a width and height between 8 and 8192 pixels");
          const std::vector<std::string> sets = assignments(kw);
          std::optional<std::array<double, 3>> cam;
          if (!camera.is_none()) cam = triple(camera, "camera (azimuth, elevation, zoom)");
          render::Image rgb = translated([&] {
            render::RenderScene scene;
            scene.tf = render::read_paraview_preset(tf);
            scene.intensity = image.volume;
            render::ClassificationInputs inputs;
            if (!map.is_none()) {
              const Image& stenosis = map.cast<const Image&>();
              if (!stenosis.volume.geometry().same_grid(image.volume.geometry()))
                throw usage_error("map", "expected a map on the volume's grid");
              inputs.stenosis_map = stenosis.volume;
            }
            scene.strategy = render::make_strategy(strategy, sets, inputs);
            render::ViewSettings view;
            view.width = size.first, view.height = size.second;
            if (cam) {
              view.camera.azimuth_deg = (*cam)[0], view.camera.elevation_deg = (*cam)[1], view.camera.zoom = (*cam)[2];
            } else {  // as `stenomap render` without --camera: anterior, the volume filling the frame
              view.camera.zoom = render::fill_zoom(view.camera, image.volume.geometry(), view.width, view.height);
            }
            py::gil_scoped_release nogil;
            auto renderer = render::make_renderer(render::parse_backend(backend));
            renderer->load(scene);
            return renderer->render(view);
          });
          py::array_t<uint8_t> out({rgb.height, rgb.width, 4});
          uint8_t* o = out.mutable_data();
          for (size_t i = 0; i < size_t(rgb.width) * rgb.height; ++i) {
            std::copy_n(&rgb.rgb[3 * i], 3, o + 4 * i);
            o[4 * i + 3] = 255;
          }
          return out;
        },
        py::arg("image"), py::arg("tf"), py::arg("map") = py::none(), py::arg("strategy") = "tf1d",
        py::arg("camera") = py::none(), py::arg("size") = std::pair<int, int>{512, 512}, py::arg("backend") = "cpu",
        "Ray-cast image as `stenomap render` makes it: an (height, width, 4) uint8 RGBA array for matplotlib's imshow; "
        "tf: a ParaView preset; keyword arguments are the strategy's declared parameters");
  m.def("sweep",
        [](const py::object& experiment, const std::string& out_dir, bool resume, int jobs, const py::object& progress) {
          // A YAML path, or a dict (JSON is YAML) checked as the file would be.
          const bool is_path = py::isinstance<py::str>(experiment);
          const std::string text = is_path ? std::string() : std::string(py::str(py::module_::import("json").attr("dumps")(experiment)));
          const std::string path = is_path ? experiment.cast<std::string>() : std::string();
          // progress(label, done, total), called with the GIL from the sweep's threads; an
          // exception it raises is reported as unraisable and the sweep goes on.
          struct SinkGuard {
            ~SinkGuard() { Progress::set_sink({}); }
          } guard;
          if (!progress.is_none()) {
            if (!PyCallable_Check(progress.ptr())) throw py::type_error("progress: expected a callable(label, done, total)");
            // Held by a shared_ptr: the sink is copied on other threads without the GIL.
            std::shared_ptr<py::object> callback(new py::object(progress), [](py::object* p) {
              py::gil_scoped_acquire gil;
              delete p;
            });
            Progress::set_sink([callback](const std::string& label, int64_t done, int64_t total) {
              py::gil_scoped_acquire gil;
              try {
                (*callback)(label, done, total);
              } catch (py::error_already_set& e) {
                e.discard_as_unraisable("stenomap.sweep progress callback");
              }
            });
          }
          translated([&] {
            const Experiment ex = is_path ? load_experiment(path) : parse_experiment(text, "the experiment dict");
            SweepOptions opt;
            opt.out_dir = out_dir;
            opt.resume = resume;
            opt.jobs = size_t(std::max(1, jobs));
            py::gil_scoped_release nogil;
            cli::run_experiment(ex, opt);
            return 0;
          });
          return py::module_::import("pandas").attr("read_csv")(out_dir + "/results.csv");
        },
        py::arg("experiment"), py::arg("out_dir"), py::arg("resume") = false, py::arg("jobs") = 1, py::arg("progress") = py::none(),
        "Run an experiment (a YAML path or a dict of the same schema, docs/configs.md) into out_dir, as `stenomap "
        "sweep`; returns results.csv as a pandas DataFrame");
  m.def("texture",
        [](const Image& image, const Image& mask, const std::string& aggregation, const std::string& discretisation, int bins,
           double bin_width) {
          return translated([&] {
            texture::Discretisation d;
            d.mode = texture::discretisation_mode_from_string(discretisation);
            d.bins = bins;
            d.bin_width = bin_width;
            const texture::Aggregation agg = texture::aggregation_from_string(aggregation);
            if (!mask.volume.geometry().same_grid(image.volume.geometry()))
              throw usage_error("mask", "expected a mask on the image's grid");
            Volume<uint8_t> roi(mask.volume.geometry());
            for (size_t i = 0; i < roi.voxels(); ++i) roi[i] = mask.volume[i] != 0;
            texture::TextureFeatures f;
            {
              py::gil_scoped_release nogil;
              f = texture::roi_texture(image.volume, roi, d, agg);
            }
            py::dict out;
            const auto values = texture::as_array(f);
            for (size_t k = 0; k < values.size(); ++k) out[py::str(texture::texture_feature_names()[k])] = values[k];
            return out;
          });
        },
        py::arg("image"), py::arg("mask"), py::arg("aggregation") = "averaged", py::arg("discretisation") = "none",
        py::arg("bins") = 16, py::arg("bin_width") = 1.0,
        "Whole-ROI GLCM texture features of `stenomap texture` (13 directions, symmetric): energy, contrast, "
        "correlation, homogeneity, entropy, idm");
  m.def("score",
        [](const Image& map, const Image& truth, const py::kwargs& kw) {
          const ParamSet p = resolved(PluginKind::Scorer, "regions", kw);
          return json_to_python(translated([&] {
            Volume<uint8_t> labels(truth.volume.geometry());
            for (size_t i = 0; i < labels.voxels(); ++i) {
              const float v = truth.volume[i];
              if (!(v >= 0 && v <= 255 && v == std::floor(v)))
                throw usage_error("truth", "expected region labels 0..255");
              labels[i] = static_cast<uint8_t>(v);
            }
            const auto scorer = Registry::instance().factory<eval::ScorerFactory>(PluginKind::Scorer, "regions")(p);
            eval::ScoreInput in;
            in.map = &map.volume;
            in.truth = &labels;
            return scorer->score(in).metrics;
          }));
        },
        py::arg("map"), py::arg("truth"), "E_FP and E_FN of a [0,1] map against truth regions (the `regions` scorer, eq. 3.15)");
}
