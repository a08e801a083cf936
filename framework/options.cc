#include "framework/options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mpteb {

std::string FormatOptionValue(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

std::string FormatOptionRange(double min, double max) {
  return (std::isinf(min) ? "(" : "[") + FormatOptionValue(min) + ", " +
         FormatOptionValue(max) + (std::isinf(max) ? ")" : "]");
}

std::string JoinOptionChoices(const std::vector<std::string>& choices) {
  std::string text;
  for (const std::string& c : choices) text += (text.empty() ? "" : "|") + c;
  return text;
}

std::string FormatOptionDocs(const std::vector<OptionDoc>& docs) {
  size_t key = 3, value = 7, unit = 4, range = 5;
  for (const OptionDoc& d : docs) {
    key = std::max(key, d.key.size());
    value = std::max(value, d.default_value.size());
    unit = std::max(unit, d.unit.size());
    range = std::max(range, d.range.size());
  }
  auto pad = [](const std::string& s, size_t width) {
    return s + std::string(width - s.size() + 2, ' ');
  };
  std::string out = pad("key", key) + pad("default", value) +
                    pad("unit", unit) + pad("range", range) + "help\n";
  for (const OptionDoc& d : docs) {
    out += pad(d.key, key) + pad(d.default_value, value) +
           pad(d.unit.empty() ? "-" : d.unit, unit) + pad(d.range, range) +
           d.help + "\n";
  }
  return out;
}

}  // namespace mpteb
