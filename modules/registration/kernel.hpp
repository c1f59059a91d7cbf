#pragma once
// Stage `kernel`: a robust M-estimator, used as iteratively reweighted least squares. It maps
// a batch of residual magnitudes to weights in one call, so no virtual call is made per point.

#include <memory>
#include <vector>

#include "core/registry.hpp"

namespace lidarmesh {

class Kernel {
public:
    virtual ~Kernel() = default;
    // weights[i] = w(residuals[i]) = rho'(r) / r for the residual magnitudes r >= 0.
    virtual void weights(const std::vector<double>& residuals,
                         std::vector<double>& weights) const = 0;
    // The same kernel with its scale multiplied by `factor`, for a solver that starts wide and
    // narrows (registration.solver.kernel_start); null for a kernel without a scale.
    virtual std::unique_ptr<Kernel> scaled(double /*factor*/) const { return nullptr; }
};

Registry<Kernel>& kernelRegistry();

// The Config every scaled kernel shares: the residual scale c in metres.
struct KernelScaleConfig : Config<KernelScaleConfig> {
    double scale = 0.5;  // the reference PUMA code's Huber threshold
    template <class V>
    void fields(V& v) {
        v("scale", scale, "kernel scale c [m]");
    }
    void validate(const ConfigNode& node) const {
        require(scale > 0.0, node, "scale", "> 0", scale);
    }
};

// A kernel defined by its weight function w(r / c); one class per kernel in kernels/.
template <class WeightOfScaled>
class ScaledKernel : public Kernel {
public:
    using Config = KernelScaleConfig;
    explicit ScaledKernel(const Config& config) : config_(config) {}
    void weights(const std::vector<double>& residuals, std::vector<double>& w) const override {
        w.resize(residuals.size());
        const double inv = 1.0 / config_.scale;
        for (std::size_t i = 0; i < residuals.size(); ++i)
            w[i] = WeightOfScaled{}(residuals[i] * inv);
    }
    std::unique_ptr<Kernel> scaled(double factor) const override {
        Config wider = config_;
        wider.scale *= factor;
        return std::make_unique<ScaledKernel>(wider);
    }

private:
    Config config_;
};

}  // namespace lidarmesh
