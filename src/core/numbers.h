#pragma once
// Text <-> double conversions that round-trip exactly: the shortest decimal that reads
// back as the same double, so saved robots reproduce their fitness to the last bit.

#include <optional>
#include <string>
#include <string_view>

namespace adam::core {

/// Shortest decimal text that parses back to exactly `value` ("1", "-30", "0.1", "1e-07").
std::string format_double(double value);

/// Parses the whole of `text` as a decimal number; nullopt if it is not one or overflows.
std::optional<double> parse_double(std::string_view text);

/// A fixed number of decimals, for human summaries ("0.254").
std::string format_fixed(double value, int decimals);

}  // namespace adam::core
