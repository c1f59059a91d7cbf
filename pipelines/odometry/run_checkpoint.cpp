#include "pipelines/odometry/run_checkpoint.hpp"

#include <signal.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "pipelines/odometry/run_writer.hpp"

namespace lidarmesh {

std::string checkpointDir(const std::string& out_dir) { return out_dir + "/checkpoint"; }
std::string checkpointFile(const std::string& out_dir) {
    return checkpointDir(out_dir) + "/state.bin";
}

void writeCheckpoint(const std::string& out_dir, const CheckpointWriter& archive) {
    std::error_code ec;
    std::filesystem::create_directories(checkpointDir(out_dir), ec);
    if (ec) throw DataError(checkpointDir(out_dir) + ": cannot create it: " + ec.message());
    const std::string bytes = archive.file();
    AtomicFile f(checkpointFile(out_dir));
    static int writes = 0;
    ++writes;
    if (const char* kill_at = std::getenv("LIDARMESH_TEST_KILL_IN_CHECKPOINT");
        kill_at != nullptr && std::atoi(kill_at) == writes) {
        f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
        f.stream().flush();
        raise(SIGKILL);
    }
    f.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.commit();
}

CheckpointReader readCheckpoint(const std::string& out_dir) {
    const std::string path = checkpointFile(out_dir);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw DataError(path + ": cannot read the checkpoint: " + std::strerror(errno));
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return CheckpointReader(std::move(bytes), path);
}

void saveResumeKeys(CheckpointWriter& out, const std::vector<ResumeKey>& keys) {
    out.section("resume_keys");
    out.u64(keys.size());
    for (const auto& k : keys) {
        out.string(k.name);
        out.string(k.value);
    }
}

namespace {
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}
}  // namespace

void checkResumeKeys(CheckpointReader& in, const std::vector<ResumeKey>& keys) {
    in.section("resume_keys");
    const std::uint64_t n = in.count(2 * sizeof(std::uint64_t));
    std::vector<ResumeKey> saved;
    for (std::uint64_t i = 0; i < n; ++i) {
        ResumeKey k;
        k.name = in.string();
        k.value = in.string();
        saved.push_back(std::move(k));
    }
    const std::string advice =
        "; resume with the same settings, or run without --resume to start over";
    for (const ResumeKey& key : keys) {
        const ResumeKey* found = nullptr;
        for (const auto& s : saved) {
            if (s.name == key.name) found = &s;
        }
        if (found == nullptr) {
            throw ConfigError(in.name() + ": --resume: the checkpoint does not record " + key.name +
                              advice);
        }
        if (found->value == key.value) continue;
        const auto a = lines(found->value), b = lines(key.value);
        std::string what = "'" + found->value + "', now '" + key.value + "'";
        if (a.size() > 1 || b.size() > 1) {
            std::size_t l = 0;
            while (l < a.size() && l < b.size() && a[l] == b[l]) ++l;
            what = "line " + std::to_string(l + 1) + ": '" + (l < a.size() ? a[l] : "") +
                   "' in the checkpoint, '" + (l < b.size() ? b[l] : "") + "' now";
        }
        throw ConfigError(in.name() + ": --resume: " + key.name + " differs from the run that " +
                          "wrote the checkpoint: " + what + advice);
    }
}

// RunWriter's part: the per-frame files as they are now on disk, and their columns.
namespace {
std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw DataError(path + ": cannot read it back for the checkpoint");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void writeAll(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw DataError(path + ": cannot restore it from the checkpoint");
}
void saveStrings(CheckpointWriter& out, const std::vector<std::string>& v) {
    out.u64(v.size());
    for (const auto& s : v) out.string(s);
}
std::vector<std::string> loadStrings(CheckpointReader& in) {
    const std::uint64_t n = in.count(sizeof(std::uint64_t));
    std::vector<std::string> v;
    for (std::uint64_t i = 0; i < n; ++i) v.push_back(in.string());
    return v;
}
}  // namespace

void RunWriter::save(CheckpointWriter& out) {
    out.section("run_writer");
    saveStrings(out, stages_);
    out.boolean(first_frame_);
    saveStrings(out, memory_columns_);
    saveStrings(out, stats_columns_);
    out.boolean(stats_.is_open());
    for (auto* stream : {&poses_, &poses_hex_, &timings_, &memory_, &stats_}) stream->flush();
    for (const char* name : {"poses.txt", "poses_hex.txt", "timings.csv", "memory.csv"}) {
        out.string(readAll(path(name) + ".partial"));
    }
    if (stats_.is_open()) out.string(readAll(path("map_stats.csv") + ".partial"));
}

void RunWriter::restore(CheckpointReader& in) {
    in.section("run_writer");
    if (loadStrings(in) != stages_) in.fail("the timings.csv stages differ");
    first_frame_ = in.boolean();
    memory_columns_ = loadStrings(in);
    stats_columns_ = loadStrings(in);
    const bool stats = in.boolean();
    std::ofstream* streams[] = {&poses_, &poses_hex_, &timings_, &memory_};
    const char* names[] = {"poses.txt", "poses_hex.txt", "timings.csv", "memory.csv"};
    auto reopen = [&](std::ofstream& stream, const std::string& file) {
        const std::string text = in.string();
        if (stream.is_open()) stream.close();
        writeAll(file, text);
        stream.open(file, std::ios::app);
        if (!stream) throw DataError(file + ": cannot reopen it to resume");
    };
    for (int i = 0; i < 4; ++i) reopen(*streams[i], path(names[i]) + ".partial");
    if (stats) {
        reopen(stats_, path("map_stats.csv") + ".partial");
        stats_.precision(9);
    }
}

}  // namespace lidarmesh
