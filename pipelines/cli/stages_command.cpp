// lidarmesh stages: every registered stage of every kind, with its settings and defaults.

#include <cstdio>

#include "cli/command.hpp"
#include "pipelines/stages/builtin_stages.hpp"

namespace lidarmesh::cli {

void addStagesCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand("stages",
                                   "List the stages a pipeline YAML can name, with their settings");
    auto kind = std::make_shared<std::string>();
    cmd->add_option(
        "kind", *kind,
        "only this kind: normals, association, metric, kernel, mesher, pruner, fuser, map");
    cmd->callback([&action, kind] {
        action = [kind] {
            bool found = false;
            forEachStageKind([&](const StageKindInfo& k) {
                if (!kind->empty() && *kind != k.kind) return;
                found = true;
                std::printf("%s:\n", k.kind.c_str());
                if (k.names.empty()) std::printf("  (none registered yet)\n");
                for (std::size_t i = 0; i < k.names.size(); ++i) {
                    std::printf("  %-18s %s\n", k.names[i].c_str(), k.descriptions[i].c_str());
                    for (const auto& f : k.fields[i]) {
                        std::printf("      %-22s %-10s default %-10s %s\n", f.key.c_str(),
                                    f.type.c_str(), f.value.c_str(), f.help.c_str());
                    }
                }
            });
            if (!found) {
                std::fprintf(stderr,
                             "lidarmesh: unknown stage kind '%s'; valid: normals, association, "
                             "metric, kernel, mesher, pruner, fuser, map\n",
                             kind->c_str());
                return 2;
            }
            return 0;
        };
    });
}

}  // namespace lidarmesh::cli
