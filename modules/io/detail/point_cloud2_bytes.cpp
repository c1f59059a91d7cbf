// deserializePointCloud2: a serialised sensor_msgs/PointCloud2 checked before ROS's
// deserialiser sees it. ros::serialization resizes each array to the length the bytes give
// before it checks that the bytes hold it, so a length of 4e9 in a damaged bag would allocate
// and zero 4 GB; every length is checked against the bytes left first.
#include <cstdint>
#include <cstring>
#include <string>

#include <ros/serialization.h>

#include "core/error.hpp"
#include "io/detail/point_cloud2.hpp"

namespace lidarmesh::io_detail {

namespace {

// Walks the message's layout (sensor_msgs/PointCloud2.msg); false at the first length that
// runs past the end.
class LayoutCheck {
public:
    LayoutCheck(const std::uint8_t* data, std::size_t size) : data_(data), left_(size) {}

    bool skip(std::size_t n) {
        if (n > left_) return false;
        data_ += n;
        left_ -= n;
        return true;
    }
    bool u32(std::uint32_t& v) {
        if (left_ < sizeof v) return false;
        std::memcpy(&v, data_, sizeof v);
        return skip(sizeof v);
    }
    // A uint32 length and that many elements of `element` bytes.
    bool array(std::size_t element) {
        std::uint32_t n = 0;
        return u32(n) && (element == 0 || n <= left_ / element) && skip(n * element);
    }

    bool pointCloud2() {
        // header: seq, stamp (sec, nsec), frame_id; then height, width.
        if (!skip(12) || !array(1) || !skip(8)) return false;
        std::uint32_t fields = 0;
        if (!u32(fields)) return false;
        for (std::uint32_t i = 0; i < fields; ++i) {
            // name, offset uint32, datatype uint8, count uint32
            if (!array(1) || !skip(9)) return false;
        }
        // is_bigendian, point_step, row_step, data, is_dense
        return skip(9) && array(1) && skip(1);
    }

private:
    const std::uint8_t* data_;
    std::size_t left_;
};

}  // namespace

sensor_msgs::PointCloud2 deserializePointCloud2(std::vector<std::uint8_t>& bytes,
                                                const std::string& where) {
    if (!LayoutCheck(bytes.data(), bytes.size()).pointCloud2()) {
        throw DataError(where + ": the message's " + std::to_string(bytes.size()) +
                        " bytes do not hold the lengths of its header, fields and data");
    }
    sensor_msgs::PointCloud2 msg;
    ros::serialization::IStream in(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
    ros::serialization::deserialize(in, msg);
    return msg;
}

}  // namespace lidarmesh::io_detail
