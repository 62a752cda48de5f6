// An error that a subcommand ends with its own exit status (main() prints it as the one error
// line): `rpb golden check` keeps 1 for "differs" and exits 2 on an error (docs/scenarios.md,
// "Golden runs").
#pragma once

#include <stdexcept>
#include <string>

namespace rpb::app {

/// An error line with the exit status the command documents for it.
class CommandError : public std::runtime_error {
 public:
  /// `message` is the error line (without "rpb: error: "); `status` the exit status, > 0.
  CommandError(const std::string& message, int status) : std::runtime_error(message), status_(status) {}

  /// The exit status.
  [[nodiscard]] int status() const { return status_; }

 private:
  int status_;
};

}  // namespace rpb::app
