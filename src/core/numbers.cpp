#include "core/numbers.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace adam::core {

std::string format_double(double value) {
  char buf[64];
  // general: plain decimals unless the exponent is large, like %g, yet exact
  const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general);
  return std::string(buf, res.ptr);
}

std::optional<double> parse_double(std::string_view text) {
  // from_chars rejects a leading '+', which the script grammar allows
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '-' || text.front() == '+')) return std::nullopt;
  }
  if (text.empty()) return std::nullopt;
  double value = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size()) return std::nullopt;
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::string format_fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace adam::core
