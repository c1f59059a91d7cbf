// ROS 1 bags (io/bag_source.hpp) as `lidarmesh run --topic /points` reads them: Debian's
// rosbag_storage opens the file and its index (it takes a file name, so the input goes through
// a scratch file), BagSource checks the topic's messages, and every PointCloud2 is decoded
// (io/detail/point_cloud2_decode.cpp). The record walk that explains a bag rosbag refuses
// (io/detail/bag_records.cpp) runs on every input first, so that it sees the bags rosbag
// accepts as well as those it does not.
#include <cstddef>
#include <string>

#include "io/bag_source.hpp"
#include "io/detail/bag_records.hpp"
#include "support/fuzz_files.hpp"
#include "support/fuzz_target.hpp"

void lidarmesh::fuzz::fuzzOne(const std::string& bytes) {
    const std::string path = writeFile("drive.bag", bytes);
    io_detail::describeTruncation(io_detail::walkBagRecords(path), "/points");
    const BagSource bag(path, "/points");
    for (std::size_t i = 0; i < bag.size(); ++i) bag.read(i);
}
