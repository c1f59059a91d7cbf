#include "core/triangle_mesh.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace lidarmesh {

void TriangleMesh::computeTriangleNormals() {
    triangle_normals.resize(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const auto& t = triangles[i];
        const Eigen::Vector3d n =
            (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
        const double len = n.norm();
        triangle_normals[i] = len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
    }
}

void TriangleMesh::computeVertexNormals() { computeVertexNormals(0, 0); }

void TriangleMesh::computeVertexNormals(std::size_t first_vertex, std::size_t first_triangle) {
    vertex_normals.resize(vertices.size());
    std::fill(vertex_normals.begin() + static_cast<std::ptrdiff_t>(first_vertex),
              vertex_normals.end(), Eigen::Vector3d::Zero());
    for (std::size_t i = first_triangle; i < triangles.size(); ++i) {
        const auto& t = triangles[i];
        // The unnormalised cross product weights each face by twice its area.
        const Eigen::Vector3d n =
            (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
        for (int k = 0; k < 3; ++k) vertex_normals[t[k]] += n;
    }
    for (std::size_t i = first_vertex; i < vertex_normals.size(); ++i) {
        Eigen::Vector3d& n = vertex_normals[i];
        const double len = n.norm();
        if (len > 0.0) n /= len;
    }
}

void TriangleMesh::keepVertices(const std::vector<bool>& keep) {
    std::vector<int> new_index(vertices.size(), -1);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        if (keep[i]) new_index[i] = static_cast<int>(kept++);
    }
    auto compact = [&](auto& values) {
        if (values.size() != vertices.size()) return;
        std::size_t j = 0;
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (keep[i]) values[j++] = values[i];
        }
        values.resize(j);
    };
    compact(vertex_normals);
    for (auto& [name, values] : vertex_attributes) compact(values);
    compact(vertices);

    std::size_t j = 0;
    const bool with_normals = triangle_normals.size() == triangles.size();
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const auto& t = triangles[i];
        const Eigen::Vector3i r(new_index[t[0]], new_index[t[1]], new_index[t[2]]);
        if (r.minCoeff() < 0) continue;
        if (with_normals) triangle_normals[j] = triangle_normals[i];
        triangles[j++] = r;
    }
    triangles.resize(j);
    if (with_normals) triangle_normals.resize(j);
}

void TriangleMesh::removeUnreferencedVertices() {
    std::vector<bool> used(vertices.size(), false);
    for (const auto& t : triangles) {
        for (int k = 0; k < 3; ++k) used[t[k]] = true;
    }
    keepVertices(used);
}

void TriangleMesh::append(const TriangleMesh& other) {
    const int offset = static_cast<int>(vertices.size());
    const std::size_t n_before = vertices.size();
    const bool normals_ok =
        vertex_normals.size() == n_before && other.vertex_normals.size() == other.vertices.size();
    const bool tri_normals_ok = triangle_normals.size() == triangles.size() &&
                                other.triangle_normals.size() == other.triangles.size();
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const auto& t : other.triangles)
        triangles.push_back(t + Eigen::Vector3i::Constant(offset));
    if (normals_ok) {
        vertex_normals.insert(vertex_normals.end(), other.vertex_normals.begin(),
                              other.vertex_normals.end());
    } else {
        vertex_normals.clear();
    }
    if (tri_normals_ok) {
        triangle_normals.insert(triangle_normals.end(), other.triangle_normals.begin(),
                                other.triangle_normals.end());
    } else {
        triangle_normals.clear();
    }
    for (auto& [name, values] : vertex_attributes) {
        const auto it = other.vertex_attributes.find(name);
        if (it != other.vertex_attributes.end()) {
            values.insert(values.end(), it->second.begin(), it->second.end());
        } else {
            values.resize(vertices.size(), 0.0);
        }
    }
    for (const auto& [name, values] : other.vertex_attributes) {
        if (vertex_attributes.count(name)) continue;
        auto& mine = vertex_attributes[name];
        mine.assign(n_before, 0.0);
        mine.insert(mine.end(), values.begin(), values.end());
    }
}

std::size_t TriangleMesh::memoryBytes() const {
    std::size_t bytes = vertices.size() * sizeof(Eigen::Vector3d) +
                        triangles.size() * sizeof(Eigen::Vector3i) +
                        vertex_normals.size() * sizeof(Eigen::Vector3d) +
                        triangle_normals.size() * sizeof(Eigen::Vector3d);
    for (const auto& [name, values] : vertex_attributes) bytes += values.size() * sizeof(double);
    return bytes;
}

void TriangleMesh::validate(const std::string& what) const {
    const auto n = static_cast<int>(vertices.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const auto& t = triangles[i];
        if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
            throw DataError(what + ": triangle " + std::to_string(i) + " references vertex " +
                            std::to_string(t.minCoeff() < 0 ? t.minCoeff() : t.maxCoeff()) +
                            ", valid indices are 0.." + std::to_string(n - 1));
        }
    }
    if (!vertex_normals.empty() && vertex_normals.size() != vertices.size()) {
        throw DataError(what + ": " + std::to_string(vertex_normals.size()) +
                        " vertex normals for " + std::to_string(n) + " vertices");
    }
    if (!triangle_normals.empty() && triangle_normals.size() != triangles.size()) {
        throw DataError(what + ": " + std::to_string(triangle_normals.size()) +
                        " triangle normals for " + std::to_string(triangles.size()) + " triangles");
    }
    for (const auto& [name, values] : vertex_attributes) {
        if (values.size() != vertices.size()) {
            throw DataError(what + ": attribute '" + name + "' has " +
                            std::to_string(values.size()) + " values for " + std::to_string(n) +
                            " vertices");
        }
    }
}

}  // namespace lidarmesh
