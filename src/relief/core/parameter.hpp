#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace relief {

// One tunable value, described once. The preset reader and writer, validation, the CLI and the viewer's
// widgets read this description, so a parameter is one entry in its stage's table and nothing else.
enum class ParameterType { real, integer, boolean };

struct ParameterSpec {
  std::string_view key;    // the preset key (snake_case)
  std::string_view label;  // what the viewer shows
  ParameterType type = ParameterType::real;
  double min = 0.0;
  double max = 1.0;
  double default_value = 0.0;
  std::string_view unit;     // "m", "m/yr", "deg"; empty for a pure number
  std::string_view help;     // one sentence: what it does to the terrain
  bool logarithmic = false;  // spans decades: the viewer's slider moves in log steps
};

// The spec of `key` in `specs`, or nullptr.
const ParameterSpec* find_parameter(std::span<const ParameterSpec> specs, std::string_view key);

// Refuses a value its spec does not allow with relief::Error "WHERE = VALUE is outside [MIN, MAX] UNIT"
// (or "is not a whole number", "must be 0 or 1"), the numbers written exactly.
void check_parameter(const ParameterSpec& spec, double value, std::string_view where);

// "[0.0001, 1] m/yr": the range as messages and help texts show it.
std::string describe_range(const ParameterSpec& spec);

// Values for a table of specs (static storage: the tables are constexpr arrays), in its order. Made with
// the defaults; every value set is checked against its spec.
class ParameterValues {
 public:
  ParameterValues() = default;
  explicit ParameterValues(std::span<const ParameterSpec> specs);

  std::span<const ParameterSpec> specs() const { return specs_; }
  // The value of `key`; an unknown key is a programming error and throws std::logic_error.
  double operator[](std::string_view key) const;
  double value(std::size_t index) const { return values_.at(index); }
  // Checked (check_parameter, `where` naming it in the message); an unknown key throws relief::Error
  // listing the known ones.
  void set(std::string_view key, double value, std::string_view where);
  void set(std::size_t index, double value, std::string_view where);

  bool operator==(const ParameterValues& other) const;

 private:
  std::span<const ParameterSpec> specs_;
  std::vector<double> values_;
};

}  // namespace relief
