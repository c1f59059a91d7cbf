#pragma once
// Inputs that are several files: the configuration targets read a YAML file and the bases it
// names, so one fuzz input holds them all, split at lines that are exactly "%%" (a line YAML
// cannot contain: '%' starts a directive). Part 0 is written to a.yaml, part 1 to b.yaml, up
// to d.yaml, in a scratch folder of this process, and a.yaml's `base: b.yaml` finds the next.

#include <string>
#include <vector>

namespace lidarmesh::fuzz {

// The scratch folder of this process (under /dev/shm when it exists), made on first use and
// removed at exit.
const std::string& scratchDir();

// Writes the parts of `bytes` to a.yaml, b.yaml, ... in scratchDir(), removing the files of the
// previous input, and returns their paths (a.yaml first).
std::vector<std::string> writeFiles(const std::string& bytes);

// Writes `bytes` to scratchDir()/name and returns the path.
std::string writeFile(const std::string& name, const std::string& bytes);

}  // namespace lidarmesh::fuzz
