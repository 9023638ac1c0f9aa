#pragma once
// Coordinates for error messages, with enough digits to find the spot in a large domain.
#include <array>
#include <sstream>
#include <string>

namespace fracas::mesh {

inline std::string pointText(const std::array<double, 2>& p) {
  std::ostringstream out;
  out.precision(12);
  out << "(" << p[0] << ", " << p[1] << ")";
  return out.str();
}

}  // namespace fracas::mesh
