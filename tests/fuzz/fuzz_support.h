#pragma once
// libFuzzer harness support: the input as a file for the parsers that read paths, and the
// rule of every harness: a stenomap::Error (a clean one-line error) is a correct answer;
// a crash, a sanitizer report, another exception or a hang is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace stenomap::fuzz {

// A file holding `data`, named with `extension`, removed when done.
class InputFile {
 public:
  InputFile(const uint8_t* data, size_t size, const std::string& extension) {
    path_ = "/tmp/stenomap_fuzz_" + std::to_string(getpid()) + extension;
    FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) throw std::runtime_error("fuzz: cannot write " + path_);
    if (size && std::fwrite(data, 1, size, f) != size) throw std::runtime_error("fuzz: short write to " + path_);
    std::fclose(f);
  }
  ~InputFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace stenomap::fuzz
