#pragma once

#include <stdexcept>
#include <string>

namespace relief {

// The one exception type Relief throws for bad input and failed operations. Its message is written for
// the user: it names the offending value and, where there is one, what would have been accepted.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace relief
