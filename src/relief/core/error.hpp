#pragma once

#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>

namespace relief {

// The one exception type Relief throws for bad input and failed operations. Its message is written for
// the user: it names the offending value and, where there is one, what would have been accepted.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// A number as messages show it: the shortest readable form (1e-07 and 91, not 0.000000 and 91.000000).
template <class T>
std::string format_number(T value) {
  std::ostringstream out;
  out << std::setprecision(7) << value;
  return out.str();
}

}  // namespace relief
