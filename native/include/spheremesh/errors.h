#pragma once
// Exceptions the library throws. Everything the library rejects is one of these, with a message
// meant for the user (the CLI prints it, the bindings turn it into ValueError / RuntimeError).
#include <stdexcept>
#include <string>

namespace spheremesh {

/// Bad input: a file that cannot be read, arrays of the wrong shape, indices out of range,
/// non-finite coordinates, a sphere count out of range. The message names the problem.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The caller's progress callback asked to stop.
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace spheremesh
