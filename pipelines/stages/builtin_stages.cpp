#include "pipelines/stages/builtin_stages.hpp"

#include "association/association.hpp"
#include "fusion/fuser.hpp"
#include "loop_closure/detector.hpp"
#include "loop_closure/optimizer.hpp"
#include "loop_closure/verifier.hpp"
#include "maps/map.hpp"
#include "meshing/mesher.hpp"
#include "normals/normal_estimator.hpp"
#include "pruning/pruner.hpp"
#include "registration/kernel.hpp"
#include "registration/metric.hpp"

namespace lidarmesh {

namespace {
template <class Interface>
StageKindInfo describe(Registry<Interface>& registry) {
    StageKindInfo info;
    info.kind = registry.kind();
    for (const auto& name : registry.names()) {
        info.names.push_back(name);
        info.descriptions.push_back(registry.entry(name).description);
        info.fields.push_back(registry.entry(name).describe());
    }
    info.roundTrips = [&registry](const std::string& name, const ConfigNode& node) {
        return registry.entry(name).roundTrips(node);
    };
    info.create = [&registry](const ConfigNode& node) { registry.create(node); };
    return info;
}
}  // namespace

void forEachStageKind(const std::function<void(const StageKindInfo&)>& visit) {
    visit(describe(normalsRegistry()));
    visit(describe(associationRegistry()));
    visit(describe(metricRegistry()));
    visit(describe(kernelRegistry()));
    visit(describe(mesherRegistry()));
    visit(describe(prunerRegistry()));
    visit(describe(fuserRegistry()));
    visit(describe(mapRegistry()));
    visit(describe(loopDetectorRegistry()));
    visit(describe(loopVerifierRegistry()));
    visit(describe(poseGraphOptimizerRegistry()));
}

}  // namespace lidarmesh
