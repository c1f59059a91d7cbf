// The check that scripts/test.sh --sanitize thread runs before the suite: TSan, with the oneTBB
// it loads and tests/sanitizers/tsan.supp, must stay silent at TBB's fork and join and must
// report a real race in a body.
//   tsan_canary clean   the caller writes the input, two bodies on two threads read it and
//                       write their own slots, the caller reads the slots after the join
//   tsan_canary race    the same two bodies also write one shared int (TSan must report it)
// Each body waits until the other has started, so two threads do run them; the waits are
// relaxed atomics, which give TSan no ordering. First an Embree scene is built, so that TBB's
// workers start inside Embree's BVH builder: the suppressions for Embree must cover its build
// (clean stays silent) and must not cover our bodies on those workers (race is reported).
// Exit 0 when the bodies ran on two threads and gave the expected sums.
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

namespace {

// A 400 x 400 grid, 320,000 triangles: enough for Embree to build its BVH in parallel.
void buildEmbreeScene() {
    constexpr unsigned kCells = 400;
    RTCDevice device = rtcNewDevice(nullptr);
    RTCScene scene = rtcNewScene(device);
    RTCGeometry grid = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(grid, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), (kCells + 1) * (kCells + 1)));
    for (unsigned i = 0; i <= kCells; ++i) {
        for (unsigned j = 0; j <= kCells; ++j) {
            float* p = vertices + 3 * (i * (kCells + 1) + j);
            p[0] = static_cast<float>(i);
            p[1] = static_cast<float>(j);
            p[2] = static_cast<float>((i * j) % 7);
        }
    }
    auto* triangles = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(grid, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), 2 * kCells * kCells));
    for (unsigned i = 0; i < kCells; ++i) {
        for (unsigned j = 0; j < kCells; ++j) {
            const unsigned a = i * (kCells + 1) + j;
            const unsigned corners[6] = {a, a + 1, a + kCells + 1, a + 1, a + kCells + 2,
                                         a + kCells + 1};
            std::copy(corners, corners + 6, triangles + 6 * (i * kCells + j));
        }
    }
    rtcCommitGeometry(grid);
    rtcAttachGeometry(scene, grid);
    rtcReleaseGeometry(grid);
    rtcCommitScene(scene);
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
}

// One fork and join: returns false when both bodies ran on one thread.
bool forkJoin(bool race, int round, int& sum, int& shared) {
    std::vector<int> input(2);
    for (int i = 0; i < 2; ++i) input[i] = round + 10 * (i + 1);  // written before the fork
    std::vector<int> slots(2, 0);
    std::vector<std::thread::id> threads(2);
    std::atomic<int> started{0};
    tbb::parallel_for(tbb::blocked_range<int>(0, 2, 1), [&](const tbb::blocked_range<int>& r) {
        started.fetch_add(1, std::memory_order_relaxed);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (started.load(std::memory_order_relaxed) < 2 &&
               std::chrono::steady_clock::now() < deadline) {
            std::this_thread::yield();
        }
        for (int i = r.begin(); i < r.end(); ++i) {
            slots[i] = input[i] + 1;
            threads[i] = std::this_thread::get_id();
            if (race) shared = i + 1;
        }
    });
    sum += slots[0] + slots[1];  // read after the join
    return threads[0] != threads[1];
}

}  // namespace

int main(int argc, char** argv) {
    const bool race = argc > 1 && std::strcmp(argv[1], "race") == 0;
    buildEmbreeScene();
    // Were TBB's workers to start in the first round, their pthread_create would order that
    // round's input for TSan whatever the library: the rounds after it test TBB's hand-offs.
    constexpr int kRounds = 20;
    int sum = 0;
    int shared = 0;
    int two_threads = 0;
    for (int round = 0; round < kRounds; ++round) {
        two_threads += forkJoin(race, round, sum, shared) ? 1 : 0;
    }
    if (two_threads < 2) {
        std::fprintf(stderr, "tsan_canary: the bodies ran on two threads in %d of %d rounds\n",
                     two_threads, kRounds);
        return 1;
    }
    std::printf("tsan_canary %s: %d of %d rounds on two threads, sum %d, shared %d\n",
                race ? "race" : "clean", two_threads, kRounds, sum, shared);
    const int expected = 2 * (kRounds * (kRounds - 1) / 2) + kRounds * 32;
    return sum == expected ? 0 : 1;
}
