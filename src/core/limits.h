#pragma once
// The size limits of the files Adam reads (README, "Limits"): far above any real file of
// each kind, and low enough that a wrong file (a device, a huge log) is refused at once.

#include <cstddef>

namespace adam::core {

inline constexpr std::size_t kMaxScriptBytes = std::size_t{1} << 20;       ///< a robot script: 1 MiB
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;       ///< a config file: 1 MiB
inline constexpr std::size_t kMaxRecordBytes = std::size_t{16} << 20;      ///< a run's run.json: 16 MiB
inline constexpr std::size_t kMaxCheckpointBytes = std::size_t{1} << 30;   ///< a run's checkpoint: 1 GiB
inline constexpr std::size_t kMaxShaderBytes = std::size_t{1} << 20;       ///< a shader file: 1 MiB
inline constexpr std::size_t kMaxPictureBytes = std::size_t{64} << 20;     ///< a PNG read back: 64 MiB (4096² RGBA)

}  // namespace adam::core
