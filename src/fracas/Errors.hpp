#pragma once
// Two kinds of failure: the user's input is wrong (InputError, exit 2, nothing written) or the run went wrong
// (RunError, exit 3, earlier results untouched).
#include <stdexcept>
#include <string>

namespace fracas {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace fracas
