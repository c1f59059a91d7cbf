// kernel: {type: welsch} - the Welsch (Leclerc) M-estimator, w(u) = exp(-u^2), as a stage
// plugin: a class implementing the kernel interface with a nested Config, and the one line
// that registers it, run by `lidarmesh` when it loads libwelsch_kernel.so.

#include <cmath>
#include <vector>

#include "core/plugin.hpp"
#include "registration/kernel.hpp"

namespace {

using namespace lidarmesh;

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

void registerWelsch() {
    kernelRegistry().add<WelschKernel>("welsch", "Welsch / Leclerc (plugin: libwelsch_kernel.so)");
}

}  // namespace

LIDARMESH_PLUGIN(registerWelsch)
