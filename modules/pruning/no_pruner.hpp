#pragma once
// pruner: {type: none} - keeps the mesh as it is.

#include "pruning/pruner.hpp"

namespace lidarmesh {

class NoPruner : public Pruner {
public:
    struct Config : lidarmesh::Config<Config> {
        template <class V>
        void fields(V&) {}
    };
    explicit NoPruner(const Config&) {}
    std::vector<std::string> requiredAttributes() const override { return {}; }
    void prune(TriangleMesh&) const override {}
};

}  // namespace lidarmesh
