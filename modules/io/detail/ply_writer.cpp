#include "io/detail/ply_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <set>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/detail/binary.hpp"

namespace lidarmesh::io_detail {

namespace {

void checkAttributeName(const std::string& path, const std::string& name) {
    static const std::set<std::string> kReserved = {"x", "y", "z", "nx", "ny", "nz"};
    const bool printable = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isgraph(static_cast<unsigned char>(c));
    });
    if (!printable || kReserved.count(name)) {
        throw DataError(path + ": attribute name '" + name +
                        "' cannot be a PLY vertex property; use a non-empty name without spaces, "
                        "other than x y z nx ny nz");
    }
}

void checkLength(const std::string& path, const std::string& what, std::size_t n,
                 std::size_t vertices) {
    if (n == vertices) return;
    throw DataError(path + ": " + std::to_string(n) + " " + what + " for " +
                    std::to_string(vertices) + " vertices; expected one per vertex");
}

void writeHeader(std::ostream& out, const PlyVertices& v, const std::vector<Eigen::Vector3i>* f) {
    std::vector<std::string> names;
    if (v.attributes) {
        for (const auto& [name, values] : *v.attributes) names.push_back(name);
    }
    writePlyHeader(out, v.positions.size(), v.normals != nullptr, names,
                   f ? std::optional<std::size_t>(f->size()) : std::nullopt);
}

}  // namespace

void writePlyHeader(std::ostream& out, std::size_t vertices, bool normals,
                    const std::vector<std::string>& attributes, std::optional<std::size_t> faces) {
    out << "ply\nformat binary_little_endian 1.0\ncomment written by lidarmesh\n"
        << "element vertex " << vertices << '\n'
        << "property double x\nproperty double y\nproperty double z\n";
    if (normals) out << "property float nx\nproperty float ny\nproperty float nz\n";
    for (const auto& name : attributes) out << "property float " << name << '\n';
    if (faces) out << "element face " << *faces << "\nproperty list uchar int vertex_indices\n";
    out << "end_header\n";
}

void checkPlyAttributeName(const std::string& path, const std::string& name) {
    checkAttributeName(path, name);
}

void writeBinaryPly(const std::string& path, const PlyVertices& v,
                    const std::vector<Eigen::Vector3i>* triangles) {
    const std::size_t n = v.positions.size();
    if (v.normals) checkLength(path, "normals", v.normals->size(), n);
    std::vector<const std::vector<double>*> columns;
    if (v.attributes) {
        for (const auto& [name, values] : *v.attributes) {
            checkAttributeName(path, name);
            checkLength(path, "values of attribute '" + name + "'", values.size(), n);
            columns.push_back(&values);
        }
    }

    AtomicFile file(path);
    writeHeader(file.stream(), v, triangles);
    {
        BinaryWriter out(file.stream());
        for (std::size_t i = 0; i < n; ++i) {
            for (int k = 0; k < 3; ++k) out.put(v.positions[i][k]);
            if (v.normals) {
                for (int k = 0; k < 3; ++k) out.put(static_cast<float>((*v.normals)[i][k]));
            }
            for (const auto* column : columns) out.put(static_cast<float>((*column)[i]));
        }
        if (triangles) {
            for (const Eigen::Vector3i& t : *triangles) {
                out.put(std::uint8_t{3});
                for (int k = 0; k < 3; ++k) out.put(static_cast<std::int32_t>(t[k]));
            }
        }
    }
    file.commit();
}

}  // namespace lidarmesh::io_detail
