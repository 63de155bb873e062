// stenomap texture <image> --mask <mask>: whole-ROI GLCM texture features (§4.3).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "app/command.h"
#include "framework/io/image_io.h"
#include "framework/util/results.h"
#include "methods/texture/features.h"

namespace stenomap::cli {

namespace {

struct TextureArgs {
  std::string image, mask, json, aggregation = "averaged", discretisation = "none";
  int bins = 16;
  double bin_width = 1.0;
};

int run_texture(const TextureArgs& a) {
  texture::Discretisation d;
  d.mode = texture::discretisation_mode_from_string(a.discretisation);
  d.bins = a.bins;
  d.bin_width = a.bin_width;
  texture::Aggregation agg = texture::aggregation_from_string(a.aggregation);
  Volume<float> image = read_volume<float>(a.image);
  Volume<uint8_t> mask = read_volume<uint8_t>(a.mask);
  texture::TextureFeatures f = texture::roi_texture(image, mask, d, agg);
  nlohmann::json result;
  auto values = texture::as_array(f);
  for (size_t k = 0; k < values.size(); ++k) result[texture::texture_feature_names()[k]] = values[k];
  if (!a.json.empty()) {
    nlohmann::json config{{"image", a.image},         {"mask", a.mask},     {"aggregation", a.aggregation},
                          {"discretisation", a.discretisation}, {"bins", a.bins}, {"bin_width", a.bin_width}};
    write_result_json(a.json, result, config);
  }
  for (size_t k = 0; k < values.size(); ++k) fmt::print("{:<12} {:.6g}\n", texture::texture_feature_names()[k], values[k]);
  return 0;
}

}  // namespace

Command texture_command(CLI::App& parent) {
  auto* app = parent.add_subcommand("texture", "Whole-ROI GLCM texture features (13 directions, symmetric; Table 4.1 + IDM)");
  set_example(app, "stenomap texture Phantom.nrrd --mask Phantom-label.nrrd --aggregation merged --json texture.json");
  auto a = std::make_shared<TextureArgs>();
  app->add_option("image", a->image, "Image file")->required();
  app->add_option("--mask", a->mask, "ROI mask (non-zero = in ROI); pairs need both voxels inside")->required();
  app->add_option("--aggregation", a->aggregation, "averaged (per direction, then mean) or merged (summed matrices)")
      ->check(CLI::IsMember({"averaged", "merged"}))
      ->capture_default_str();
  app->add_option("--discretisation", a->discretisation, "none (grey levels as they are), bin_number or bin_size")
      ->check(CLI::IsMember({"none", "bin_number", "bin_size"}))
      ->capture_default_str();
  app->add_option("--bins", a->bins, "Number of grey levels for bin_number")->capture_default_str();
  app->add_option("--bin-width", a->bin_width, "Bin width (image units) for bin_size")->capture_default_str();
  app->add_option("--json", a->json, "Write the features (keys energy, contrast, correlation, homogeneity, entropy, idm)");
  return {app, [a] { return run_texture(*a); }};
}

STENOMAP_REGISTER_COMMAND(texture, 60, texture_command);

}  // namespace stenomap::cli
