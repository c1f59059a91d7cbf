#include "io/bag_source.hpp"

#include <cstdint>
#include <map>
#include <stdexcept>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <boost/make_shared.hpp>

#include "core/error.hpp"
#include "io/detail/bag_records.hpp"
#include "io/detail/point_cloud2.hpp"
#include "io/trajectory_io.hpp"

namespace lidarmesh {

namespace {

constexpr const char* kPointCloud2 = "sensor_msgs/PointCloud2";

struct TopicInfo {
    std::string type;
    std::size_t messages = 0;
};

std::map<std::string, TopicInfo> topicsOf(const rosbag::Bag& bag) {
    std::map<std::string, TopicInfo> topics;
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
        TopicInfo& info = topics[c->topic];
        if (info.type.empty() || c->datatype == kPointCloud2) info.type = c->datatype;
    }
    for (auto& [topic, info] : topics) {
        info.messages = rosbag::View(bag, rosbag::TopicQuery(topic)).size();
    }
    return topics;
}

std::string messages(std::size_t n) {
    return std::to_string(n) + (n == 1 ? " message" : " messages");
}

// "point cloud topics: /points (10 messages), ..." or, without any, the bag's topics.
std::string pointCloudTopics(const std::map<std::string, TopicInfo>& topics) {
    std::string clouds, others;
    for (const auto& [topic, info] : topics) {
        std::string& list = info.type == kPointCloud2 ? clouds : others;
        list += (list.empty() ? "" : ", ") + topic + " (" +
                (info.type == kPointCloud2 ? "" : info.type + ", ") + messages(info.messages) + ")";
    }
    if (!clouds.empty()) return "point cloud topics: " + clouds;
    return std::string("no ") + kPointCloud2 +
           " topic in the bag (its topics: " + (others.empty() ? "none" : others) + ")";
}

}  // namespace

struct BagSource::Bag {
    rosbag::Bag bag;
    // Pointers into `bag` (its connections and index): read() instantiates them one by one.
    std::vector<rosbag::MessageInstance> messages;

    // Message `index`, read under `mutex`; DataError prefixed with `where` if it cannot be.
    boost::shared_ptr<sensor_msgs::PointCloud2> cloud(std::size_t index, std::mutex& mutex,
                                                      const std::string& where) const {
        const rosbag::MessageInstance& m = messages[index];
        if (!m.isType<sensor_msgs::PointCloud2>()) {
            throw DataError(where + ": the message does not deserialise as " +
                            std::string(kPointCloud2) + " (another definition, MD5 " +
                            m.getMD5Sum() + ")");
        }
        // The serialised bytes, checked before they are deserialised (instantiate() would
        // trust the lengths inside them).
        std::vector<std::uint8_t> bytes;
        try {
            std::lock_guard<std::mutex> lock(mutex);
            bytes.resize(m.size());
            ros::serialization::OStream out(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
            m.write(out);
        } catch (const std::exception& e) {
            throw DataError(where + ": cannot read the message: " + e.what());
        }
        return boost::make_shared<sensor_msgs::PointCloud2>(
            io_detail::deserializePointCloud2(bytes, where));
    }
};

BagSource::BagSource(const std::string& path, const std::string& topic,
                     const std::string& poses_file)
    : path_(path), topic_(topic), poses_file_(poses_file), bag_(std::make_unique<Bag>()) {
    // The records are walked first: rosbag trusts every length and position in the file
    // (io/detail/bag_records.hpp), and the walk also says where a truncated bag was cut.
    const io_detail::BagRecordWalk walk = io_detail::walkBagRecords(path);
    if (!walk.is_bag) {
        throw DataError(path + ": not a ROS 1 bag (it does not start with '#ROSBAG V2.0')");
    }
    if (walk.truncated) throw DataError(path + ": " + describeTruncation(walk, topic));
    const std::string problem = io_detail::bagIndexProblem(walk);
    if (!problem.empty()) throw DataError(path + ": malformed ROS 1 bag: " + problem);
    try {
        bag_->bag.open(path, rosbag::bagmode::Read);
    } catch (const rosbag::BagException& e) {
        throw DataError(path + ": cannot read the ROS 1 bag: " + e.what());
    }
    const auto topics = topicsOf(bag_->bag);
    if (topic.empty()) {
        throw ConfigError(path + ": a ROS bag; choose a topic with --topic; " +
                          pointCloudTopics(topics));
    }
    if (topics.count(topic) == 0) {
        throw ConfigError(path + ": no topic '" + topic + "'; " + pointCloudTopics(topics));
    }
    rosbag::View view(bag_->bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
        if (m.getDataType() != kPointCloud2) {
            throw DataError(where(bag_->messages.size()) + ": a " + m.getDataType() +
                            " message, not " + kPointCloud2 + "; " + pointCloudTopics(topics));
        }
        bag_->messages.push_back(m);
    }
    if (bag_->messages.empty()) throw DataError(where(0) + ": the topic has no messages");
    // The layout is checked on the first message, before any run starts.
    io_detail::CloudFields fields;
    io_detail::decodePointCloud2(*bag_->cloud(0, mutex_, where(0)), where(0), &fields);
    fields_ = fields.description;

    if (poses_file.empty()) return;
    Trajectory poses = readPoses(poses_file);
    if (poses.size() != size()) {
        throw DataError(poses_file + ": " + std::to_string(poses.size()) + " poses for " +
                        messages(size()) + " on topic " + topic + " of " + path +
                        "; expected one pose per message");
    }
    if (poses.stamps.empty()) {
        for (const auto& m : bag_->messages) poses.stamps.push_back(m.getTime().toSec());
    }
    ground_truth_ = std::move(poses);
}

BagSource::~BagSource() = default;

std::size_t BagSource::size() const { return bag_->messages.size(); }

std::string BagSource::where(std::size_t index) const {
    return path_ + ": topic " + topic_ + ", message " + std::to_string(index);
}

Frame BagSource::read(std::size_t index) const {
    if (index >= size()) {
        throw std::out_of_range(description() + ": no frame " + std::to_string(index));
    }
    Frame frame;
    frame.index = index;
    frame.source = where(index);
    frame.scan =
        io_detail::decodePointCloud2(*bag_->cloud(index, mutex_, frame.source), frame.source);
    if (ground_truth_) frame.ground_truth = ground_truth_->poses[index];
    return frame;
}

std::string BagSource::description() const {
    std::string d =
        "ROS bag " + path_ + " topic " + topic_ + " (" + std::to_string(size()) + " frames";
    if (!fields_.empty()) d += "; fields " + fields_;
    if (ground_truth_) d += "; ground truth " + poses_file_;
    return d + ")";
}

}  // namespace lidarmesh
