#pragma once
// Base64 (RFC 4648, standard alphabet, '=' padding), for data URIs.
#include <string>

namespace stenomap {

std::string base64_encode(const std::string& bytes);

}  // namespace stenomap
