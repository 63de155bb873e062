#pragma once
// Comma-separated numbers from the command line ("30,-10,1.5"); a usage error names the
// option and what was expected.
#include <cstdint>
#include <string>
#include <vector>

namespace stenomap::render {

// Exactly `count` numbers; `expected` describes them for the message ("az,el,zoom").
std::vector<double> parse_numbers(const std::string& text, size_t count, const std::string& what, const std::string& expected);
// Exactly `count` integers (voxel indices).
std::vector<int64_t> parse_integers(const std::string& text, size_t count, const std::string& what);

}  // namespace stenomap::render
