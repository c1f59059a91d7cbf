// The Slurm settings of an experiment become the sbatch options a cluster gets, a bad value is
// a ConfigError naming the key, and the commands put into the array script survive the shell
// unchanged (paths with spaces and quotes included).

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "pipelines/cluster/slurm_client.hpp"
#include "pipelines/cluster/slurm_settings.hpp"

using namespace lidarmesh;

TEST_CASE("the slurm: block gives the sbatch options, unset ones left to the cluster",
          "[experiment][slurm]") {
    const auto s = SlurmSettings::fromYaml(ConfigNode::parse(
        "{partition: cpu, time: \"02:00:00\", cpus_per_run: 4, mem_per_run: 8G}", "exp.yaml"));
    CHECK(s.sbatchOptions() == std::vector<std::string>{"--partition=cpu", "--time=02:00:00",
                                                        "--cpus-per-task=4", "--mem=8G"});
    CHECK(SlurmSettings().sbatchOptions() == std::vector<std::string>{"--cpus-per-task=1"});
    CHECK_THROWS_WITH(SlurmSettings::fromYaml(ConfigNode::parse("{cpus_per_run: 0}", "exp.yaml")),
                      Catch::Contains("cpus_per_run"));
    CHECK_THROWS_AS(SlurmSettings::fromYaml(ConfigNode::parse("{memory: 8G}", "exp.yaml")),
                    ConfigError);
}

TEST_CASE("shell-quoted arguments reach the program as they were", "[experiment][slurm]") {
    const std::vector<std::string> args{"plain", "with space", "it's", "$HOME", "a\"b", ""};
    std::string line = "printf '%s\\n'";
    for (const auto& a : args) line += " " + shellQuote(a);
    const CommandOutput out = runCommandCaptured({"sh", "-c", line});
    CHECK(out.exit_code == 0);
    CHECK(out.output == "plain\nwith space\nit's\n$HOME\na\"b\n\n");
    CHECK(runCommandCaptured({"lidarmesh-no-such-program"}).exit_code == 127);
}
