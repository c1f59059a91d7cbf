// Reading one frame: a simulated HDL-64E city sweep (motion distortion, ~125k points with
// per-point times) from the KITTI folder (velodyne/ .bin and the timestamps/ sidecar) and from
// ROS bags of the same scans in each driver layout, page cache warm.
//   lidarmesh bench --benchmark_filter=ReadFrame

#include <unistd.h>

#include <filesystem>

#include <benchmark/benchmark.h>

#include "io/bag_source.hpp"
#include "io/bag_writer.hpp"
#include "io/kitti_sequence.hpp"
#include "sim/simulate_sequence.hpp"

namespace {

using namespace lidarmesh;
namespace fs = std::filesystem;

constexpr int kFrames = 10;

// Removes the benchmark's data when the program ends.
struct ScratchDir {
    fs::path path;
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

// The KITTI sequence folder and, beside it, <layout>.bag of its scans, made once.
const fs::path& readBenchData() {
    static const ScratchDir dir{[] {
        const fs::path d =
            fs::temp_directory_path() / ("lidarmesh_bench_read_" + std::to_string(getpid()));
        fs::remove_all(d);
        sim::SimulationConfig c;
        c.frames = kFrames;
        c.lidar.motion_distortion = true;
        c.ground_truth.enabled = false;
        sim::simulateSequence(c, (d / "kitti").string());
        const KittiSequence kitti((d / "kitti" / "sequences" / "00").string(), "00");
        for (const std::string& layout : pointLayoutNames()) {
            BagWriter writer((d / (layout + ".bag")).string(), "/points", parsePointLayout(layout));
            for (std::size_t i = 0; i < kitti.size(); ++i) writer.write(kitti.read(i).scan);
            writer.commit();
        }
        return d;
    }()};
    return dir.path;
}

void readFrames(benchmark::State& state, const ScanSource& source) {
    std::size_t frame = 0, points = 0;
    for (auto _ : state) {
        const Frame f = source.read(frame);
        points += f.scan.size();
        frame = (frame + 1) % source.size();
        benchmark::DoNotOptimize(f.scan.points.data());
    }
    state.counters["points/s"] = benchmark::Counter(double(points), benchmark::Counter::kIsRate);
}

void BM_ReadFrameKitti(benchmark::State& state) {
    const KittiSequence kitti((readBenchData() / "kitti" / "sequences" / "00").string(), "00");
    readFrames(state, kitti);
}
BENCHMARK(BM_ReadFrameKitti)->Unit(benchmark::kMillisecond)->UseRealTime();

// Arg: the layout, in pointLayoutNames() order (velodyne, ouster, hesai, livox, xyzi).
void BM_ReadFrameBag(benchmark::State& state) {
    const std::string layout = pointLayoutNames()[static_cast<std::size_t>(state.range(0))];
    state.SetLabel(layout);
    const BagSource bag((readBenchData() / (layout + ".bag")).string(), "/points");
    readFrames(state, bag);
}
BENCHMARK(BM_ReadFrameBag)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
