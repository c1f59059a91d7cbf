#pragma once
// While an object of this class lives, the process's standard output goes to /dev/null.
// PCL's bundled PoissonRecon printf()s diagnostics such as "Vertex pair not in list" to
// stdout, about 20 lines a 30-scan window, which would bury a run's own output. lidarmesh
// writes stdout only before and after a run's frames, so nothing of its own is lost; a program
// embedding the pcl backend that prints on stdout from another thread while a window is
// meshed would lose those lines. Nested and concurrent scopes share one redirection.

namespace lidarmesh::meshing_detail {

class SilencedStdout {
public:
    SilencedStdout();
    ~SilencedStdout();
    SilencedStdout(const SilencedStdout&) = delete;
    SilencedStdout& operator=(const SilencedStdout&) = delete;
};

}  // namespace lidarmesh::meshing_detail
