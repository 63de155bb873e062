#pragma once
#include <optional>

#include <nlohmann/json.hpp>

namespace stenomap::eval {

// An undefined ratio (0/0) is null in JSON.
inline nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

}  // namespace stenomap::eval
