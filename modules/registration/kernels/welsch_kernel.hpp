#pragma once
// kernel: {type: welsch} - the Welsch (Leclerc) M-estimator, w(u) = exp(-u^2).
// This file is the README's worked example of adding a stage: one file, one registry line.

#include <cmath>

#include "registration/kernel.hpp"

namespace lidarmesh {

class WelschKernel : public Kernel {
public:
    struct Config : lidarmesh::Config<Config> {
        double scale = 0.5;  // metres
        template <class V>
        void fields(V& v) {
            v("scale", scale, "kernel scale c [m]");
        }
        void validate(const ConfigNode& node) const {
            require(scale > 0.0, node, "scale", "> 0", scale);
        }
    };
    explicit WelschKernel(const Config& config) : config_(config) {}

    void weights(const std::vector<double>& residuals, std::vector<double>& w) const override {
        w.resize(residuals.size());
        for (std::size_t i = 0; i < residuals.size(); ++i) {
            const double u = residuals[i] / config_.scale;
            w[i] = std::exp(-u * u);
        }
    }

private:
    Config config_;
};

}  // namespace lidarmesh
