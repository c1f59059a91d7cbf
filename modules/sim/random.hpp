#pragma once
// Deterministic random numbers for the simulator. The engine is std::mt19937_64, whose output
// the C++ standard fixes; the distributions are written here (std::normal_distribution and
// friends differ between standard libraries), so a seed gives the same world and the same
// scans everywhere.

#include <cstdint>
#include <random>

namespace lidarmesh::sim {

// The independent random streams of one simulation.
enum Stream : std::uint64_t {
    kWorldStream = 1,
    kTrajectoryStream = 2,
    kSensorNoiseStream = 3,
    kClutterStream = 4,  // city.clutter: with or without it, the rest of the city is the same
};

// A well-mixed seed for stream `stream`, item `index` (SplitMix64 finaliser; Steele et al.,
// "Fast splittable pseudorandom number generators", OOPSLA 2014). Frame i's noise uses
// deriveSeed(seed, kSensorNoiseStream, i), so it does not depend on how many frames came before.
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream, std::uint64_t index = 0);

class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    double uniform();                      // [0, 1), 53 random bits
    double uniform(double lo, double hi);  // [lo, hi)
    int uniformInt(int lo, int hi);        // [lo, hi], inclusive
    bool chance(double probability);       // true with the given probability
    double normal();                       // standard normal (Box-Muller)
    double normal(double sigma) { return sigma * normal(); }
    double exponential(double mean);  // with the given mean (inverse transform)

private:
    std::mt19937_64 engine_;
    bool has_spare_ = false;
    double spare_ = 0.0;
};

}  // namespace lidarmesh::sim
