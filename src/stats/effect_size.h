#pragma once
// The Vargha–Delaney A measure of effect size (A12): the probability that a value drawn
// from the first sample is larger than one drawn from the second, ties counting one half.
// 0.5 is no difference; Vargha and Delaney (2000) call |A - 0.5| below 0.06 negligible,
// below 0.14 small, below 0.21 medium, and larger large (A = 0.56, 0.64, 0.71).

#include <string>
#include <vector>

namespace adam::stats {

/// A12 of `x` over `y`, in [0, 1]; both must be non-empty (std::invalid_argument).
double vargha_delaney_a12(const std::vector<double>& x, const std::vector<double>& y);

enum class Magnitude { negligible, small, medium, large };

Magnitude a12_magnitude(double a12);

/// "negligible", "small", "medium", "large".
std::string magnitude_name(Magnitude magnitude);

}  // namespace adam::stats
