#pragma once
// The whole state of a run as bytes, and back. Layout (little-endian):
//   "ADAMEVO\n"   8 bytes, the magic
//   version       u32, kCheckpointVersion
//   size          u64, bytes of the payload
//   payload       config, counters, population, archive, log, new bests, failures, context,
//                 robust_evaluations, genes.one_frequency, protect_new_bodies, each
//                 member's body_born, verify_top, then each log row's verified,
//                 mutation.smallest_scale, then each member's verified flag,
//                 verify_agreement, then each member's farthest and nominal distances
//                 (version 2
//                 had no context, read as empty; versions 2 and 3 had no
//                 robust_evaluations, read as 1: one episode per robot; versions 2 to 4
//                 had no one_frequency, read as 0: a frequency per module;
//                 versions 2 to 5 had neither protect_new_bodies nor body_born, read as 0
//                 and as the member's birth: ranked by fitness alone, as those runs were;
//                 versions 2 to 6 had no verify_top, read as 0: no child verified;
//                 versions 2 to 7 had no count of verified children, read as 0;
//                 versions 2 to 8 had no smallest_scale, read as 1: full sigmas, and
//                 no verified flags, read as 0: a member among the verify_top best runs
//                 the reference conditions after the next iteration, which leaves the
//                 fitness of one verified at its birth as it was; versions 2 to 9 had
//                 no verify_agreement, read as 0: no robot fails for it, and no
//                 farthest or nominal distances, read as the member's fitness)
//   checksum      u64, FNV-1a of everything before it
// Doubles are stored as bit patterns, so a restored run continues bit for bit. Anything
// that does not check out (magic, version, size, checksum, then the contents) is refused
// with a message; a damaged checkpoint is never used.

#include <cstdint>
#include <string>
#include <string_view>

#include "core/result.h"
#include "evo/ga_state.h"

namespace adam::evo {

inline constexpr std::uint32_t kCheckpointVersion = 10;
inline constexpr std::uint32_t kCheckpointVersionWithoutAgreement = 9;
inline constexpr std::uint32_t kCheckpointVersionWithoutSmallestScale = 8;
inline constexpr std::uint32_t kCheckpointVersionWithoutVerified = 7;
inline constexpr std::uint32_t kCheckpointVersionWithoutVerifyTop = 6;
inline constexpr std::uint32_t kCheckpointVersionWithoutProtection = 5;
inline constexpr std::uint32_t kCheckpointVersionWithoutOneFrequency = 4;
inline constexpr std::uint32_t kCheckpointVersionWithoutRobust = 3;
inline constexpr std::uint32_t kCheckpointVersionWithoutContext = 2;

std::string encode_checkpoint(const GaState& state);

/// The state, or one error saying what is wrong; `file` names the checkpoint in it.
core::Result<GaState> decode_checkpoint(std::string_view bytes, const std::string& file = "");

}  // namespace adam::evo
