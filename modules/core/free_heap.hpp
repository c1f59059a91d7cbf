#pragma once
// Hands the heap's free pages back to the operating system (glibc's malloc_trim; elsewhere
// nothing).
//
// A map that rebuilds thousands of small meshes every scan (map: {type: tsdf_blocks}) frees
// most of what it releases between live blocks and on several threads' arenas, and glibc
// returns only the free memory at the top of the main heap on its own. At the end of a run,
// once the scenes are gone, this takes the process from 900 to 530 MB (300 city frames of
// configs/realtime.yaml). Not after every scan: the pages come back by page faults, which
// cost 81 ms a frame there.

namespace lidarmesh {

void releaseFreeHeap();

}  // namespace lidarmesh
