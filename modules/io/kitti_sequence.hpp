#pragma once
// The KITTI odometry layout (Geiger, Lenz, Urtasun, CVPR 2012; devkit_odometry readme):
//
//   ROOT/sequences/NN/velodyne/NNNNNN.bin   scans, see readKittiBin()
//   ROOT/sequences/NN/calib.txt             "Tr:" velodyne -> left camera, 3x4 row-major
//   ROOT/sequences/NN/times.txt             optional, one stamp [s] per scan
//   ROOT/poses/NN.txt                       optional ground truth, LEFT CAMERA frame
//
// and, in the sequence folder, the per-scan sidecars the lidarmesh simulator writes, each a
// raw little-endian array with one value per point of the matching velodyne .bin:
//
//   timestamps/NNNNNN.bin   float32 seconds since the sweep start  -> Scan::times
//   pixels/NNNNNN.bin       int32 row-major pixel index            -> Scan::pixels
//   image_size.txt          "W H"                                  -> Scan::width, height

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/trajectory.hpp"
#include "io/scan_source.hpp"
#include "io/trajectory_io.hpp"  // readKittiPoses

namespace lidarmesh {

// The "Tr:" line of a KITTI calib.txt (12 numbers, 3x4 row-major, velodyne -> left camera).
// DataError naming the file if it is missing, has no Tr line, or Tr has the wrong count.
SE3 readKittiCalibration(const std::string& calib_txt);
// The same for the text of a calib.txt; `calib_txt` names it in messages.
SE3 parseKittiCalibration(const std::string& text, const std::string& calib_txt);

// Ground truth from the left-camera frame to the LiDAR frame: T_lidar_i = Tr^-1 T_cam_i Tr,
// so that the first LiDAR pose is the identity when the first camera pose is.
Trajectory cameraToLidar(const Trajectory& camera_poses, const SE3& Tr);

class KittiSequence : public ScanSource {
public:
    // `root` is a KITTI root (with sequences/) or one sequence folder (with velodyne/; its poses
    // are then looked for at ../../poses/NN.txt, then poses.txt beside velodyne/). `sequence`
    // is required for a root; for a sequence folder it defaults to the folder's name.
    // `poses_file`, if given, replaces the default poses (still KITTI, camera frame).
    KittiSequence(const std::string& root, const std::string& sequence,
                  const std::string& poses_file = "");

    std::size_t size() const override { return scan_files_.size(); }
    Frame read(std::size_t index) const override;
    const std::optional<Trajectory>& groundTruth() const override { return ground_truth_; }
    std::string description() const override;

    const std::string& sequenceDir() const { return dir_; }

private:
    void loadStamps();
    void loadGroundTruth(const std::string& poses_file);
    void loadImageSize();

    std::string root_;
    std::string sequence_;
    std::string dir_;                      // the sequence folder
    std::vector<std::string> scan_files_;  // velodyne/*.bin, sorted
    std::vector<double> stamps_;           // one per scan
    std::optional<Trajectory> ground_truth_;
    std::string poses_file_;  // where the ground truth came from, or ""
    int width_ = 0;           // from image_size.txt, or 0
    int height_ = 0;
};

// Writes frame `index` into `sequence_dir`: velodyne/NNNNNN.bin and, when the scan has them,
// timestamps/NNNNNN.bin, pixels/NNNNNN.bin and image_size.txt (once per sequence; a scan with
// another size is a DataError). Folders are created as needed; a stale sidecar of an earlier
// run is removed when the new scan has no such values. KittiSequence reads back exactly this.
void writeKittiScan(const std::string& sequence_dir, std::size_t index, const Scan& scan);

}  // namespace lidarmesh
