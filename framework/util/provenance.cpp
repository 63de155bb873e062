#include "framework/util/provenance.h"

#include <unistd.h>

#include <Eigen/Core>
#include <chrono>
#include <ctime>
#include <fmt/core.h>
#include <oneapi/tbb/version.h>
#include <opencv2/core/version.hpp>
#include <yaml-cpp/yaml.h>

#include "framework/util/library_versions.h"

namespace stenomap {

namespace {
std::string g_command_line;
}

void set_command_line(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) {
    if (i) g_command_line += ' ';
    g_command_line += argv[i];
  }
}

nlohmann::json library_versions() {
  nlohmann::json v;
  v["itk"] = STENOMAP_ITK_VERSION;
  v["eigen"] = fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  v["opencv"] = CV_VERSION;
  v["tbb"] = TBB_VERSION_STRING;
  v["fmt"] = fmt::format("{}.{}.{}", FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100);
  v["nlohmann_json"] = fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                   NLOHMANN_JSON_VERSION_PATCH);
  v["yaml_cpp"] = STENOMAP_YAML_CPP_VERSION;
  v["cli11"] = STENOMAP_CLI11_VERSION;
  v["compiler"] = fmt::format("gcc {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
  return v;
}

nlohmann::json provenance(const nlohmann::json& config) {
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  nlohmann::json p;
  p["code_version"] = code_version();
  p["libraries"] = library_versions();
  p["host"] = host;
  p["date"] = date;
  if (!g_command_line.empty()) p["command"] = g_command_line;
  p["config"] = config;
  return p;
}

}  // namespace stenomap
