#pragma once
/// The one error type for bad input (scene files, --set overrides, command-line values).

#include <stdexcept>
#include <string>

namespace repose {

/// Bad input. what() is one line that names the key at fault by its dotted path and quotes the
/// value, e.g. `bodies[2].radius: must be > 0, got -0.001`. The program prints it and exits 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace repose
