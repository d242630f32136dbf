// og::Error: the one exception type; its message names the object and the problem.
#pragma once
#include <stdexcept>
#include <string>

namespace og {
/// The exception of opengeom: its message names the object and the rule it broke.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Throws og::Error(what) when condition is false.
inline void Require(bool condition, const char* what) {
  if (!condition) throw Error(what);
}

}  // namespace og
