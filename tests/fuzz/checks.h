#pragma once
// The properties the fuzzers check, as plain functions so that the regular test suite
// can replay every saved input (tests/data/fuzz/<target>/) without a fuzzing build.
// Each returns an empty string when the input passes, else what went wrong.

#include <cstddef>
#include <cstdint>
#include <string>

namespace adam::fuzz {

/// Any text: parsing never crashes; a script that loads prints to a canonical text that
/// loads to the identical robot and prints back unchanged.
std::string check_script(const std::uint8_t* data, std::size_t size);

/// Any text: a script that loads is simulated for 1 s (0.25 s settling, 0.75 s timed) with
/// the default physics. The physics never aborts or crashes, and the episode ends as it
/// promises: completed with a finite distance as its fitness, or stopped with a reason.
std::string check_simulation(const std::uint8_t* data, std::size_t size);

/// Any text: reading a config never crashes; a config that reads writes back to a text
/// that reads to the same config.
std::string check_config(const std::uint8_t* data, std::size_t size);

/// Any bytes, as they are and with their trailing checksum recomputed (so that the
/// contents, not only the checksum, meet the decoder): a checkpoint is refused with a
/// message or decoded to a state that encodes back to the same bytes.
std::string check_checkpoint(const std::uint8_t* data, std::size_t size);

}  // namespace adam::fuzz
