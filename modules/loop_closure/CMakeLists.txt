# Loop closure: keyframes, place recognition, geometric verification with the registration
# module's solver, and a pose graph optimised with Ceres (found in the top-level CMakeLists.txt;
# a SYSTEM dependency, so that -Werror judges our code only).
lidarmesh_module(loop_closure DEPENDS lidarmesh_core lidarmesh_association
  lidarmesh_registration TBB::tbb SYSTEM_DEPENDS Ceres::ceres)
