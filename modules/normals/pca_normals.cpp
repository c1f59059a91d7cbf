#include "normals/pca_normals.hpp"

#include <tbb/parallel_for.h>
#include <Eigen/Eigenvalues>
#include <nanoflann.hpp>

#include "core/kdtree.hpp"

namespace lidarmesh {

void PcaNormals::Config::validate(const ConfigNode& node) const {
    require(k >= 3, node, "k", ">= 3", k);
    require(radius >= 0.0, node, "radius", ">= 0", radius);
    require(min_neighbors >= 3 && min_neighbors <= k, node, "min_neighbors", "in [3, k]",
            min_neighbors);
}

void PcaNormals::compute(Scan& scan) const {
    scan.normals.assign(scan.size(), Eigen::Vector3d::Zero());
    if (scan.size() < static_cast<std::size_t>(config_.min_neighbors)) return;
    const KdTree3d tree(scan.points);
    const double r2 = config_.radius * config_.radius;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scan.size(), 1024),
                      [&](const auto& range) {
                          std::vector<std::size_t> idx(config_.k);
                          std::vector<double> d2(config_.k);
                          for (std::size_t i = range.begin(); i != range.end(); ++i) {
                              const std::size_t found =
                                  tree.knn(scan.points[i], config_.k, idx.data(), d2.data());
                              Eigen::Vector3d mean = Eigen::Vector3d::Zero();
                              std::size_t n = 0;
                              for (std::size_t j = 0; j < found; ++j) {
                                  if (r2 > 0.0 && d2[j] > r2) continue;
                                  mean += scan.points[idx[j]];
                                  ++n;
                              }
                              if (n < static_cast<std::size_t>(config_.min_neighbors)) continue;
                              mean /= static_cast<double>(n);
                              Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
                              for (std::size_t j = 0; j < found; ++j) {
                                  if (r2 > 0.0 && d2[j] > r2) continue;
                                  const Eigen::Vector3d q = scan.points[idx[j]] - mean;
                                  cov += q * q.transpose();
                              }
                              const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
                              Eigen::Vector3d normal = eig.eigenvectors().col(0);
                              if (normal.dot(scan.points[i] - scan.origin) > 0.0) normal = -normal;
                              scan.normals[i] = normal;
                          }
                      });
}

}  // namespace lidarmesh
