// stenomap convert <in> <out> [--type T]: change format (by extension) and pixel type.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "app/command.h"
#include "framework/io/image_io.h"
#include "framework/util/error.h"

namespace stenomap::cli {

namespace {

template <class T>
Volume<T> cast_checked(const Volume<float>& in, const std::string& what) {
  Volume<T> out = in.like<T>();
  size_t bad = 0;
  const double lo = std::numeric_limits<T>::lowest(), hi = std::numeric_limits<T>::max();
  for (size_t i = 0; i < in.voxels(); ++i) {
    double r = std::nearbyint(static_cast<double>(in[i]));
    if (!std::isfinite(r) || r < lo || r > hi) {
      ++bad;
      continue;
    }
    out[i] = static_cast<T>(r);
  }
  if (bad)
    throw runtime_error(what, fmt::format("{} voxels are NaN or outside [{:g}, {:g}] and cannot be stored as this type", bad, lo, hi));
  return out;
}

}  // namespace

Command convert_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("convert", "Convert an image to another format (by extension) or pixel type");
  set_example(app, "stenomap convert ct_dicom/ ct.mha --type int16");
  auto in = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  auto type = std::make_shared<std::string>("float");
  auto no_compress = std::make_shared<bool>(false);
  auto offset = std::make_shared<double>(0.0);
  app->add_option("input", *in, "Input image or DICOM folder")->required();
  app->add_option("output", *out, std::string("Output image: ") + writable_formats())->required();
  app->add_option("--type", *type, "Pixel type of the output (values are rounded; out-of-range is an error)")
      ->check(CLI::IsMember({"float", "int16", "uint8", "uint16"}))
      ->capture_default_str();
  app->add_flag("--no-compress", *no_compress, "Write uncompressed (.mha and .nrrd)");
  app->add_option("--intensity-offset", *offset,
                  "Add this to every voxel first (e.g. -1024: unsigned CT without its rescale intercept, to HU)");
  return {app, [=] {
            Volume<float> v = read_volume<float>(*in);
            if (*offset != 0)
              for (float& x : v) x += static_cast<float>(*offset);
            WriteOptions opt{!*no_compress};
            if (*type == "float") write_volume(v, *out, opt);
            else if (*type == "int16") write_volume(cast_checked<int16_t>(v, *in), *out, opt);
            else if (*type == "uint8") write_volume(cast_checked<uint8_t>(v, *in), *out, opt);
            else write_volume(cast_checked<uint16_t>(v, *in), *out, opt);
            fmt::print(stderr, "wrote {} ({}, {})\n", *out, v.geometry().describe(), *type);
            return 0;
          }};
}

STENOMAP_REGISTER_COMMAND(convert, 11, convert_command);

}  // namespace stenomap::cli
