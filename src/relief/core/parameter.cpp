#include "relief/core/parameter.hpp"

#include <cmath>
#include <stdexcept>

#include "relief/core/error.hpp"

namespace relief {

const ParameterSpec* find_parameter(std::span<const ParameterSpec> specs, std::string_view key) {
  for (const ParameterSpec& spec : specs)
    if (spec.key == key) return &spec;
  return nullptr;
}

std::string describe_range(const ParameterSpec& spec) {
  if (spec.type == ParameterType::boolean) return "true or false";
  std::string text = "[" + format_shortest(spec.min) + ", " + format_shortest(spec.max) + "]";
  if (!spec.unit.empty()) text += " " + std::string(spec.unit);
  return text;
}

void check_parameter(const ParameterSpec& spec, double value, std::string_view where) {
  const std::string name(where.empty() ? spec.key : where);
  if (spec.type == ParameterType::boolean) {
    if (value != 0.0 && value != 1.0)
      throw Error(name + " = " + format_shortest(value) + " must be true or false");
    return;
  }
  if (!std::isfinite(value) || value < spec.min || value > spec.max)
    throw Error(name + " = " + format_shortest(value) + " is outside " + describe_range(spec));
  if (spec.type == ParameterType::integer && value != std::floor(value))
    throw Error(name + " = " + format_shortest(value) + " is not a whole number");
}

ParameterValues::ParameterValues(std::span<const ParameterSpec> specs) : specs_(specs) {
  values_.reserve(specs.size());
  for (const ParameterSpec& spec : specs) values_.push_back(spec.default_value);
}

double ParameterValues::operator[](std::string_view key) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].key == key) return values_[i];
  throw std::logic_error("no parameter '" + std::string(key) + "'");
}

void ParameterValues::set(std::string_view key, double value, std::string_view where) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].key == key) {
      set(i, value, where);
      return;
    }
  }
  std::string known;
  for (const ParameterSpec& spec : specs_) known += (known.empty() ? "" : ", ") + std::string(spec.key);
  throw Error("unknown parameter '" + std::string(where.empty() ? key : where) + "' (known here: " + known +
              ")");
}

void ParameterValues::set(std::size_t index, double value, std::string_view where) {
  check_parameter(specs_[index], value, where);
  values_[index] = value;
}

bool ParameterValues::operator==(const ParameterValues& other) const {
  return specs_.data() == other.specs_.data() && specs_.size() == other.specs_.size() &&
         values_ == other.values_;
}

}  // namespace relief
