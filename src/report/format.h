#pragma once
// Numbers as the report prints them: durations a person reads at a glance, counts with
// thin-space thousands separators (SI style), fixed decimals for measured values.

#include <cstdint>
#include <string>

#include "core/machine.h"

namespace adam::report {

/// "0.42 s", "11.7 s", "3 min 12 s", "2 h 05 min".
std::string format_duration(double seconds);

/// "987", "12 345" (the separator is U+202F, a narrow no-break space).
std::string format_count(std::int64_t count);

/// A value with a fixed number of decimals and its unit: format_measure(0.2481, 3, "m")
/// is "0.248 m".
std::string format_measure(double value, int decimals, const std::string& unit);

/// "2026-12-12T10:20:25Z" as "2026-12-12 10:20:25 UTC"; other text as it is.
std::string format_utc(const std::string& iso);

/// "host · 2 CPUs · Linux 6.1 x86_64", as run.json records the machine; "unknown" when it
/// says nothing.
std::string format_machine(const core::Machine& machine);

}  // namespace adam::report
