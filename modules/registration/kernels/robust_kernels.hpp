#pragma once
// The classic M-estimators as IRLS weights of the scaled residual u = r / c (Zhang 1997,
// "Parameter estimation techniques: a tutorial with application to conic fitting", Table 1).

#include <cmath>

#include "registration/kernel.hpp"

namespace lidarmesh {

// kernel: {type: none} - plain least squares.
class NoKernel : public Kernel {
public:
    struct Config : lidarmesh::Config<Config> {
        template <class V>
        void fields(V&) {}
    };
    explicit NoKernel(const Config&) {}
    void weights(const std::vector<double>& residuals, std::vector<double>& w) const override {
        w.assign(residuals.size(), 1.0);
    }
};

struct HuberWeight {
    double operator()(double u) const { return u <= 1.0 ? 1.0 : 1.0 / u; }
};
struct CauchyWeight {
    double operator()(double u) const { return 1.0 / (1.0 + u * u); }
};
struct GemanMcClureWeight {
    double operator()(double u) const {
        const double d = 1.0 + u * u;
        return 1.0 / (d * d);
    }
};
struct TukeyWeight {
    double operator()(double u) const {
        if (u >= 1.0) return 0.0;
        const double d = 1.0 - u * u;
        return d * d;
    }
};

using HuberKernel = ScaledKernel<HuberWeight>;
using CauchyKernel = ScaledKernel<CauchyWeight>;
using GemanMcClureKernel = ScaledKernel<GemanMcClureWeight>;
using TukeyKernel = ScaledKernel<TukeyWeight>;

}  // namespace lidarmesh
