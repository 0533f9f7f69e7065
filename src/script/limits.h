#pragma once
// The limits of the Adam script, as the README's "The Adam script" section documents them.
// Every number a script can give stays in a range the physics can take: with these, a
// hinge's target angle theta0 + A sin(2 pi f t + phi) is finite for any time of a run.

namespace adam::script {

/// Diagnostics reported at most per file; a last "too many errors" line says there were more.
inline constexpr int kMaxErrors = 20;

/// Modules nest at most this deep in one block (the body, or one part), and parts use parts
/// at most this deep. A robot has at most 1000 modules, so no robot needs more.
inline constexpr int kMaxNesting = 1000;

/// deg, amplitudes are in [0, kMaxAmplitude]: swinging from stop to stop (-90 to 90 deg).
inline constexpr double kMaxAmplitude = 180.0;
/// Hz, frequencies are in [0, kMaxFrequency]: what a hinge servo can follow.
inline constexpr double kMaxFrequency = 10.0;
/// deg, phases are in [-kMaxPhase, kMaxPhase]: ten turns either way, room for a phase step
/// written along a long chain.
inline constexpr double kMaxPhase = 3600.0;

}  // namespace adam::script
