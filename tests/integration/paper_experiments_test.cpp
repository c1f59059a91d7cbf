// The papers' experiments as shipped files (configs/experiments/*.yaml), each in its CI-sized
// variant (configs/experiments/ci/*_ci.yaml): every one runs, writes its table in the paper's
// layout with the expected rows and columns and sensible values (maps built at ground-truth
// poses have no pose error; TSDF, mesh and points reach a stated F-score; the PPM beats raw
// triangulation on the wall), the best value per column is bold in the right direction, and a
// second invocation reuses every run and writes the same tables and curves.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "support/test_data.hpp"

using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, sep);) out.push_back(f);
    if (!line.empty() && line.back() == sep) out.emplace_back();
    return out;
}

// table.csv: <table>,<row>,<columns...>; cell(table, row, column), NaN where empty.
struct Table {
    std::vector<std::string> header;
    std::vector<std::string> tables, rows;  // in file order, without repeats
    std::map<std::string, double> cells;    // "table/row/column"

    static Table read(const fs::path& file) {
        Table t;
        std::ifstream in(file);
        std::string line;
        std::getline(in, line);
        t.header = split(line, ',');
        while (std::getline(in, line)) {
            const auto f = split(line, ',');
            if (t.tables.empty() || t.tables.back() != f[0]) t.tables.push_back(f[0]);
            if (std::find(t.rows.begin(), t.rows.end(), f[1]) == t.rows.end()) {
                t.rows.push_back(f[1]);
            }
            for (std::size_t c = 2; c < t.header.size(); ++c) {
                const std::string v = c < f.size() ? f[c] : "";
                t.cells[f[0] + "/" + f[1] + "/" + t.header[c]] = v.empty() ? NAN : std::stod(v);
            }
        }
        return t;
    }
    std::vector<std::string> columns() const { return {header.begin() + 2, header.end()}; }
    double at(const std::string& table, const std::string& row, const std::string& col) const {
        const auto it = cells.find(table + "/" + row + "/" + col);
        if (it == cells.end()) FAIL("no cell " << table << "/" << row << "/" << col);
        return it->second;
    }
};

// The Markdown cell of `row` and `column` in the table under "### <heading>".
std::string markdownCell(const std::string& md, const std::string& heading, const std::string& row,
                         const std::string& column) {
    std::stringstream in(md.substr(md.find("### " + heading)));
    std::string line;
    std::getline(in, line);  // heading
    std::getline(in, line);  // blank
    std::getline(in, line);
    const auto header = split(line, '|');
    std::size_t col = 0;
    while (col < header.size() && header[col] != " " + column + " ") ++col;
    while (std::getline(in, line) && !line.empty()) {
        const auto cells = split(line, '|');
        if (cells.size() > col && cells[1] == " " + row + " ") return cells[col];
    }
    return "(missing)";
}

// Curves: frame -> one text cell per run column.
struct Curve {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    static Curve read(const fs::path& file) {
        Curve c;
        std::ifstream in(file);
        std::string line;
        std::getline(in, line);
        c.columns = split(line, ',');
        while (std::getline(in, line)) c.rows.push_back(split(line, ','));
        return c;
    }
    double value(std::size_t row, const std::string& column) const {
        const auto it = std::find(columns.begin(), columns.end(), column);
        REQUIRE(it != columns.end());
        const std::string& v = rows.at(row).at(static_cast<std::size_t>(it - columns.begin()));
        return v.empty() ? NAN : std::stod(v);
    }
};

const std::vector<std::string> kExperiments{"table1_ci", "table2_ci", "table3_ci", "fig4_ci",
                                            "ppm_wall_ci"};

std::vector<std::string> outputsOf(const fs::path& dir) {
    std::vector<std::string> files{"summary.md", "summary.csv", "summary.tex",
                                   "table.md",   "table.csv",   "table.tex"};
    if (fs::exists(dir / "curves")) {
        for (const auto& e : fs::directory_iterator(dir / "curves")) {
            files.push_back("curves/" + e.path().filename().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

TEST_CASE("the papers' experiments in CI size tabulate as the papers do, twice alike",
          "[experiment][paper]") {
    const fs::path out = scratchDir("paper_experiments");
    auto command = [&](const std::string& name) {
        return "experiment " + std::string(LIDARMESH_SOURCE_DIR) + "/configs/experiments/ci/" +
               name + ".yaml --workers 2 --out " + out.string();
    };
    std::map<std::string, std::map<std::string, std::string>> first;  // experiment -> file -> text
    for (const auto& name : kExperiments) {
        const std::string cmd = command(name);
        std::string log;
        INFO(name);
        const int status = runCli(cmd, &log);
        INFO(log);
        REQUIRE(status == 0);
        for (const auto& f : outputsOf(out / name)) first[name][f] = readText(out / name / f);
    }

    {  // Table I: map accuracy, ground-truth poses and estimated
        const fs::path dir = out / "table1_ci";
        const Table t = Table::read(dir / "table.csv");
        CHECK(t.header[0] == "dataset");
        CHECK(t.tables == std::vector<std::string>{"city"});
        CHECK(t.rows == std::vector<std::string>{"tsdf_gt", "surfel_gt", "points_gt", "puma_gt",
                                                 "ppm_gt", "tsdf", "surfel", "points", "puma",
                                                 "ppm"});
        CHECK(t.columns() == std::vector<std::string>{"accuracy_m", "completeness_m",
                                                      "chamfer_l1_m", "precision_percent",
                                                      "recall_percent", "fscore_percent",
                                                      "far_percent", "ate_rmse_m", "map_bytes"});
        for (const auto& row : t.rows) {
            INFO(row);
            const bool gt = row.size() > 3 && row.substr(row.size() - 3) == "_gt";
            // Mapping at the ground-truth poses: the written trajectory is the ground truth.
            if (gt) CHECK(t.at("city", row, "ate_rmse_m") < 1e-9);
            // 10 frames, 8 m of street: the odometry stays within decimetres.
            if (!gt) CHECK(t.at("city", row, "ate_rmse_m") < 0.3);
            CHECK(t.at("city", row, "map_bytes") > 0.0);
            CHECK(t.at("city", row, "accuracy_m") < 0.1);
        }
        // Against the observed ground truth at 10 cm (5 cm voxels), at the true poses. What a
        // map holds is right (precision); 16 beams leave gaps between the rings, so the
        // recall, and the F-score, stay low (measured F: TSDF 41 %, mesh 49 %, points 69 %).
        for (const std::string row : {"tsdf_gt", "puma_gt", "points_gt", "ppm_gt"}) {
            INFO(row);
            CHECK(t.at("city", row, "precision_percent") > 75.0);
        }
        CHECK(t.at("city", "tsdf_gt", "fscore_percent") > 30.0);
        CHECK(t.at("city", "puma_gt", "fscore_percent") > 35.0);
        CHECK(t.at("city", "points_gt", "fscore_percent") > 50.0);
        // Bold marks the best of each group: the highest F-score, the lowest accuracy error.
        const std::string md = readText(dir / "table.md");
        for (const std::string group : {"_gt", ""}) {
            std::string best_f, best_acc;
            for (const auto& row : t.rows) {
                const bool in_group = group.empty() ? row.find("_gt") == std::string::npos
                                                    : row.find("_gt") != std::string::npos;
                if (!in_group) continue;
                if (best_f.empty() ||
                    t.at("city", row, "fscore_percent") > t.at("city", best_f, "fscore_percent")) {
                    best_f = row;
                }
                if (best_acc.empty() ||
                    t.at("city", row, "accuracy_m") < t.at("city", best_acc, "accuracy_m")) {
                    best_acc = row;
                }
            }
            CHECK_THAT(markdownCell(md, "dataset: city", best_f, "fscore_percent"),
                       Catch::Contains("**"));
            CHECK_THAT(markdownCell(md, "dataset: city", best_acc, "accuracy_m"),
                       Catch::Contains("**"));
        }
    }

    {  // Table II: one table per metric, methods x sequences
        const Table t = Table::read(out / "table2_ci" / "table.csv");
        CHECK(t.header[0] == "metric");
        CHECK(t.columns() == std::vector<std::string>{"city", "rural"});
        CHECK(t.tables == std::vector<std::string>{"kitti_t_err_percent",
                                                   "kitti_r_err_deg_per_100m", "ate_rmse_m",
                                                   "rpe_t_mean_m", "registration_ms"});
        CHECK(t.rows == std::vector<std::string>{"puma_rc", "puma_nn", "surfel",
                                                 "icp_frame_to_frame", "icp_frame_to_map"});
        for (const auto& row : t.rows) {
            for (const std::string seq : {"city", "rural"}) {
                INFO(row << " " << seq);
                // 10 frames are shorter than the devkit's 100 m: no segment, no t_err.
                CHECK(std::isnan(t.at("kitti_t_err_percent", row, seq)));
                CHECK(std::isnan(t.at("kitti_r_err_deg_per_100m", row, seq)));
                // About 9 m driven: every method tracks within decimetres (measured 2-30 cm).
                CHECK(t.at("ate_rmse_m", row, seq) < 0.5);
                CHECK(t.at("registration_ms", row, seq) > 0.0);
            }
        }
        CHECK_THAT(markdownCell(readText(out / "table2_ci" / "table.md"),
                                "metric: kitti_t_err_percent", "puma_rc", "city"),
                   Catch::Contains("-"));
        CHECK_THAT(readText(out / "table2_ci" / "table.md"),
                   Catch::Contains("### metric: ate_rmse_m") &&
                       Catch::Contains("| variant | city | rural |"));
        CHECK_THAT(readText(out / "table2_ci" / "table.tex"), Catch::Contains("\\textbf{"));
    }

    {  // Table III: RC vs MS as the window grows, and the per-frame registration time
        const fs::path dir = out / "table3_ci";
        const Table t = Table::read(dir / "table.csv");
        CHECK(t.rows == std::vector<std::string>{"N3-ray_cast", "N3-mesh_sample", "N5-ray_cast",
                                                 "N5-mesh_sample"});
        for (const auto& row : t.rows) CHECK(t.at("city", row, "registration_ms") > 0.0);
        const Curve c = Curve::read(dir / "curves" / "timings.registration.csv");
        CHECK(c.columns == std::vector<std::string>{"frame", "city/N3-ray_cast",
                                                    "city/N3-mesh_sample", "city/N5-ray_cast",
                                                    "city/N5-mesh_sample"});
        CHECK(c.rows.size() == 10);
        const Curve tri = Curve::read(dir / "curves" / "map_stats.local_triangles.csv");
        REQUIRE(tri.rows.size() == 10);
        CHECK(std::isnan(tri.value(0, "city/N5-ray_cast")) == false);
        CHECK(tri.value(9, "city/N5-ray_cast") > 1000.0);  // a local mesh exists at the end
    }

    {  // Fig. 4: memory over frames per map and sequence
        const fs::path dir = out / "fig4_ci";
        const Table t = Table::read(dir / "table.csv");
        CHECK(t.rows == std::vector<std::string>{"mesh", "tsdf", "surfel", "points"});
        CHECK(t.columns() == std::vector<std::string>{"city", "rural"});
        const Curve c = Curve::read(dir / "curves" / "memory.map_bytes.csv");
        REQUIRE(c.rows.size() == 10);
        CHECK(c.columns.size() == 1 + 8);
        for (const std::string seq : {"city", "rural"}) {
            for (const std::string map : {"mesh", "tsdf", "surfel", "points"}) {
                INFO(seq << "/" << map);
                CHECK(c.value(9, seq + "/" + map) == t.at("map_bytes", map, seq));
            }
            // Every scan is kept, so the point map only grows.
            for (std::size_t i = 1; i < c.rows.size(); ++i) {
                CHECK(c.value(i, seq + "/points") >= c.value(i - 1, seq + "/points"));
            }
            const Curve mesh = Curve::read(dir / "curves" / "memory.global_mesh.csv");
            CHECK(mesh.value(9, seq + "/mesh") > 0.0);
            CHECK(std::isnan(mesh.value(9, seq + "/points")));  // a point map has no mesh
            CHECK(mesh.value(9, seq + "/mesh") == t.at("mesh_bytes", "mesh", seq));
            // The whole global mesh per km once the drive is over, for the mesh map only; the
            // process holds at least its map.
            CHECK(t.at("global_mesh_mb_per_km", "mesh", seq) > 0.0);
            CHECK(std::isnan(t.at("global_mesh_mb_per_km", "points", seq)));
            for (const std::string map : {"mesh", "tsdf", "surfel", "points"}) {
                CHECK(t.at("peak_rss_bytes", map, seq) > t.at("map_bytes_max", map, seq));
            }
            const Curve rss = Curve::read(dir / "curves" / "memory.process_rss.csv");
            CHECK(rss.value(9, seq + "/points") > c.value(9, seq + "/points"));
        }
    }

    {  // PPM wall: the PPM's plane fit beats the raw triangulation
        const fs::path dir = out / "ppm_wall_ci";
        const Table t = Table::read(dir / "table.csv");
        CHECK(t.rows == std::vector<std::string>{"ppm", "capped"});
        CHECK(t.at("wall", "ppm", "plane_rms_m") < 0.7 * t.at("wall", "ppm", "raw_plane_rms_m"));
        CHECK(t.at("wall", "ppm", "plane_correlation") >
              t.at("wall", "ppm", "raw_plane_correlation"));
        const Curve rms = Curve::read(dir / "curves" / "map_stats.plane_rms_m.csv");
        REQUIRE(rms.rows.size() == 20);
        CHECK(rms.value(19, "wall/ppm") < rms.value(0, "wall/ppm"));
        CHECK(rms.value(19, "wall/ppm") == Approx(t.at("wall", "ppm", "plane_rms_m")));
        // Lower RMS and higher correlation are better: bold follows each one's direction.
        const std::string md = readText(dir / "table.md");
        const std::string better_rms =
            t.at("wall", "ppm", "plane_rms_m") < t.at("wall", "capped", "plane_rms_m") ? "ppm"
                                                                                       : "capped";
        CHECK_THAT(markdownCell(md, "dataset: wall", better_rms, "plane_rms_m"),
                   Catch::Contains("**"));
    }

    // Again: every run is reused and every table and curve is the same bytes.
    for (const auto& name : kExperiments) {
        const std::string cmd = command(name);
        std::string log;
        INFO(name);
        REQUIRE(runCli(cmd, &log) == 0);
        CHECK_THAT(log, Catch::Contains("0 runs done"));
        const auto files = outputsOf(out / name);
        CHECK(files.size() == first[name].size());
        for (const auto& f : files) {
            INFO(f);
            CHECK(readText(out / name / f) == first[name][f]);
        }
    }
    fs::remove_all(out);
}

TEST_CASE("mapping at ground-truth poses without ground truth names the data and the key",
          "[experiment][paper]") {
    const fs::path dir = scratchDir("gt_poses_missing");
    std::string log;
    REQUIRE(runCli("simulate --world city --sensor lidar --frames 2 --no-ground-truth --out " +
                       (dir / "data").string(),
                   &log) == 0);
    std::ofstream(dir / "gt.yaml") << "base: " << LIDARMESH_SOURCE_DIR
                                   << "/configs/frame_to_map.yaml\n"
                                      "poses: {source: ground_truth}\n";
    // A folder of scans without --poses: no ground truth.
    const fs::path scans = dir / "data" / "sequences" / "00" / "velodyne";
    CHECK(runCli("run --config " + (dir / "gt.yaml").string() + " --data " + scans.string() +
                     " --out " + (dir / "res").string(),
                 &log) == 1);
    INFO(log);
    CHECK_THAT(log, Catch::Contains("poses.source") && Catch::Contains("ground_truth") &&
                        Catch::Contains(scans.string()));
    CHECK_FALSE(fs::exists(dir / "res" / "run.json"));
    // With the simulator's poses the same pipeline writes the ground truth as its trajectory.
    REQUIRE(runCli("run --config " + (dir / "gt.yaml").string() + " --data " +
                       (dir / "data").string() + " --sequence 00 --out " + (dir / "res").string(),
                   &log) == 0);
    auto numbers = [](const fs::path& file) {
        std::ifstream in(file);
        std::vector<double> v;
        for (double x; in >> x;) v.push_back(x);
        return v;
    };
    const auto poses = numbers(dir / "res" / "poses.txt");
    const auto truth = numbers(dir / "res" / "ground_truth.txt");
    REQUIRE(poses.size() == 2 * 12);
    REQUIRE(truth.size() == poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) CHECK(poses[i] == Approx(truth[i]).margin(1e-8));
    CHECK_THAT(readText(dir / "res" / "timings.csv"), Catch::Contains("ground_truth"));
    fs::remove_all(dir);
}

TEST_CASE("a bad layout, curve or missing base fails before running, naming the key",
          "[experiment][paper]") {
    const fs::path dir = scratchDir("paper_experiment_bad");
    const fs::path file = dir / "bad.yaml";
    const std::string head = "datasets:\n  - {name: city, simulate: {world: city, frames: 3}}\n";
    const std::string base =
        "base: " + std::string(LIDARMESH_SOURCE_DIR) + "/configs/frame_to_map.yaml\n";
    const std::string metrics = "metrics: [ate_rmse_m]\n";
    const std::vector<std::pair<std::string, std::string>> cases{
        {head + base + metrics + "layout: {rows: variant, columns: variant}\n", "columns"},
        {head + base + metrics + "layout: {rows: method, columns: dataset}\n", "method"},
        {head + base + metrics + "curves: [memory]\n", "FILE.COLUMN"},
        {head + base + metrics + "curves: [poses.x]\n", "poses.x"},
        {head + "variants:\n  - {name: alone}\n" + metrics, "alone"},
    };
    for (const auto& [text, expected] : cases) {
        std::ofstream(file) << text;
        std::string log;
        INFO(text);
        CHECK(runCli("experiment " + file.string() + " --out " + (dir / "results").string(),
                     &log) == 2);
        CHECK_THAT(log, Catch::Contains(expected) && Catch::Contains("bad.yaml"));
        CHECK_FALSE(fs::exists(dir / "results" / "bad" / "data"));  // nothing simulated
    }
    fs::remove_all(dir);
}
