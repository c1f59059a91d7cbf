// The built-in robust kernels: one line each.
#include "registration/kernels/robust_kernels.hpp"

namespace lidarmesh {

Registry<Kernel>& kernelRegistry() {
    static Registry<Kernel> registry = [] {
        Registry<Kernel> r("kernel");
        r.add<NoKernel>("none", "plain least squares");
        r.add<HuberKernel>("huber", "Huber (PUMA's choice)");
        r.add<CauchyKernel>("cauchy", "Cauchy / Lorentzian");
        r.add<GemanMcClureKernel>("geman_mcclure", "Geman-McClure");
        r.add<TukeyKernel>("tukey", "Tukey biweight (zero weight beyond the scale)");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
