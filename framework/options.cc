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
  // Columns as wide as their entries, up to a cap (a longer entry pushes
  // the rest of its line).
  size_t key = 3, value = 7, unit = 4, range = 5;
  for (const OptionDoc& d : docs) {
    key = std::max(key, std::min<size_t>(d.key.size(), 48));
    value = std::max(value, std::min<size_t>(d.default_value.size(), 10));
    unit = std::max(unit, std::min<size_t>(d.unit.size(), 7));
    range = std::max(range, std::min<size_t>(d.range.size(), 16));
  }
  auto pad = [](const std::string& s, size_t width) {
    return s + std::string(s.size() < width ? width - s.size() + 2 : 2, ' ');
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
