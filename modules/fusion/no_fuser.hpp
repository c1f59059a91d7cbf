#pragma once
// fuser: {type: none} - no global mesh: the map keeps only its local mesh (odometry only, the
// least memory). The mesh map then writes its latest local mesh as the result.

#include "fusion/fuser.hpp"

namespace lidarmesh {

class NoFuser : public Fuser {
public:
    struct Config : lidarmesh::Config<Config> {
        template <class V>
        void fields(V&) {}
    };
    explicit NoFuser(const Config&) {}
    int every() const override { return 0; }
    void fuse(TriangleMesh&, const TriangleMesh&) const override {}
};

}  // namespace lidarmesh
