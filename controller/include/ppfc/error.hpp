#pragma once

#include <stdexcept>
#include <string>

namespace ppfc {

// The one error type thrown at the edges (loading a URDF, building a path,
// validating configuration). The control step itself never throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ppfc
