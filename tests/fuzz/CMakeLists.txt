# Fuzz targets, one per parser of user files: <name>.cpp defines lidarmesh::fuzz::fuzzOne()
# (support/fuzz_target.hpp), corpus/<name>/ holds small valid seeds and regressions/<name>/ the
# inputs of every crash found and fixed.
#
# Every build makes fuzz_replay_<name>, which replays the corpus (each must parse) and the
# regressions (each must give a typed error) as the ctest fuzz_<name>, so CI keeps them fixed
# without clang. With LIDARMESH_FUZZ (the clang tree of scripts/fuzz.sh) fuzz_<name> is the
# libFuzzer binary too.
#
# A new parser is <name>.cpp, a corpus/<name>/ folder and one line at the end.
add_custom_target(lidarmesh_fuzz)
add_custom_target(lidarmesh_fuzz_replay)

# The drivers and the scratch-file helper, compiled once for every target.
foreach(driver replay libfuzzer)
  if(driver STREQUAL "libfuzzer" AND NOT LIDARMESH_FUZZ)
    continue()
  endif()
  add_library(lidarmesh_fuzz_driver_${driver} OBJECT support/${driver}_main.cpp support/fuzz_files.cpp)
  target_include_directories(lidarmesh_fuzz_driver_${driver} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lidarmesh_fuzz_driver_${driver} PRIVATE lidarmesh_core)
  lidarmesh_warnings(lidarmesh_fuzz_driver_${driver})
endforeach()

function(lidarmesh_fuzz_executable exe driver source)
  add_executable(${exe} ${source} $<TARGET_OBJECTS:lidarmesh_fuzz_driver_${driver}>)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  lidarmesh_warnings(${exe})
endfunction()

# lidarmesh_fuzz_target(NAME LIBRARIES...)
function(lidarmesh_fuzz_target name)
  lidarmesh_fuzz_executable(fuzz_replay_${name} replay ${name}.cpp)
  target_link_libraries(fuzz_replay_${name} PRIVATE ${ARGN})
  add_dependencies(lidarmesh_fuzz_replay fuzz_replay_${name})
  add_test(NAME fuzz_${name}
    COMMAND fuzz_replay_${name} --valid ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                                --error ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  if(LIDARMESH_FUZZ)
    lidarmesh_fuzz_executable(fuzz_${name} libfuzzer ${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(lidarmesh_fuzz fuzz_${name})
  endif()
endfunction()

lidarmesh_fuzz_target(kitti_bin lidarmesh_io)
lidarmesh_fuzz_target(kitti_calib lidarmesh_io)
lidarmesh_fuzz_target(poses lidarmesh_io)
lidarmesh_fuzz_target(ply lidarmesh_io)
lidarmesh_fuzz_target(pcd lidarmesh_io)
lidarmesh_fuzz_target(config_layers lidarmesh_core)
lidarmesh_fuzz_target(pipeline_config lidarmesh_pipeline)
lidarmesh_fuzz_target(experiment_config lidarmesh_pipeline)
lidarmesh_fuzz_target(bag lidarmesh_io)
