#pragma once
// Seeded random numbers whose sequence is fixed by the C++ standard alone: std::mt19937_64 is
// specified bit for bit, its distributions are not, so uniform and normal samples are made here.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace stride::sim {

class Rng {
  public:
    explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}

    void seed(std::uint64_t s) {
        engine_.seed(s);
        has_spare_ = false;
    }

    // Uniform in (0, 1): the top 53 bits, offset by half a step so that 0 never occurs.
    double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }

    // Standard normal (Box-Muller; the second value of each pair is kept for the next call).
    double normal() {
        if (has_spare_) {
            has_spare_ = false;
            return spare_;
        }
        const double r = std::sqrt(-2.0 * std::log(uniform()));
        const double phi = 2.0 * std::numbers::pi * uniform();
        spare_ = r * std::sin(phi);
        has_spare_ = true;
        return r * std::cos(phi);
    }

  private:
    std::mt19937_64 engine_;
    double spare_ = 0.0;
    bool has_spare_ = false;
};

}  // namespace stride::sim
