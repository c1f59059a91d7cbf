// The check that scripts/test.sh --sanitize thread runs before the suite: TSan, with the oneTBB
// it loads, must stay silent at TBB's fork and join and must report a real race in a body.
//   tsan_canary clean   the caller writes the input, two bodies on two threads read it and
//                       write their own slots, the caller reads the slots after the join
//   tsan_canary race    the same two bodies also write one shared int (TSan must report it)
// Each body waits until the other has started, so two threads do run them; the waits are
// relaxed atomics, which give TSan no ordering. Exit 0 when the bodies ran on two threads.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

namespace {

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
    // TBB's workers start in the first round; their pthread_create orders that round's input
    // for TSan whatever the library, so only the rounds after it test TBB's own hand-offs.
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
