#pragma once
// Errors a user can cause. The CLI turns each into one line on stderr,
//   stenomap: error: <what>: <why>
// and exits with exit_code(): 2 for usage and configuration errors, 1 for runtime errors.
#include <stdexcept>
#include <string>

namespace stenomap {

enum class ErrorKind { Usage = 2, Runtime = 1 };

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string what, std::string why)
      : std::runtime_error(what + ": " + why), kind_(kind), what_(std::move(what)), why_(std::move(why)) {}
  ErrorKind kind() const { return kind_; }
  int exit_code() const { return static_cast<int>(kind_); }
  const std::string& subject() const { return what_; }
  const std::string& reason() const { return why_; }

 private:
  ErrorKind kind_;
  std::string what_, why_;
};

// A bad command line, config file or parameter value (exit code 2).
inline Error usage_error(std::string what, std::string why) { return {ErrorKind::Usage, std::move(what), std::move(why)}; }
// A bad input file or a failure while running (exit code 1).
inline Error runtime_error(std::string what, std::string why) { return {ErrorKind::Runtime, std::move(what), std::move(why)}; }

}  // namespace stenomap
