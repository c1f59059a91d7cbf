find_package(Catch2 2 REQUIRED)
include(Catch)

# One test binary: every tests/unit/<module>/*.cpp and tests/integration/*.cpp, so a new test
# is a new file. Tests that need ../shared/data report "skipped" when it is absent.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(lidarmesh_tests ${test_sources})
target_include_directories(lidarmesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lidarmesh_tests PRIVATE lidarmesh_pipeline lidarmesh_view Catch2::Catch2)
target_compile_definitions(lidarmesh_tests PRIVATE
  LIDARMESH_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
  LIDARMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LIDARMESH_CLI="$<TARGET_FILE:lidarmesh>")
lidarmesh_warnings(lidarmesh_tests)
add_dependencies(lidarmesh_tests lidarmesh)
# Label catch2: what `scripts/test.sh --sanitize` runs (ctest -L catch2).
catch_discover_tests(lidarmesh_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS catch2)

# The fuzz targets' seeds and regression inputs, replayed (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# The plotting scripts (scripts/*.py, Debian's python3-matplotlib, -numpy, -scipy) on the
# outputs of a tiny simulated run: each writes a valid, non-blank PNG; bad input exits 1
# naming the file. About 20 s on 2 cores (22 s of CPU).
add_test(NAME plot_scripts_write_png
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_scripts_test.py
    --lidarmesh $<TARGET_FILE:lidarmesh> --work ${CMAKE_CURRENT_BINARY_DIR}/plot_scripts)
set_tests_properties(plot_scripts_write_png PROPERTIES LABELS "plots;scripts" TIMEOUT 120)

# The Python module (Debian's /usr/bin/python3, PYTHONPATH=build/python) against the CLI: the
# same poses as `lidarmesh run` to the last bit, the same metrics and error messages.
if(LIDARMESH_BUILD_PYTHON)
  add_test(NAME python_module
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/python_module_test.py
      --lidarmesh $<TARGET_FILE:lidarmesh> --work ${CMAKE_CURRENT_BINARY_DIR}/python_module)
  set_tests_properties(python_module PROPERTIES LABELS "python" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()

# `cmake --install` into a prefix, tests/external_stage built against it with
# find_package(lidarmesh), its plugin run by the installed executable.
add_test(NAME external_stage
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/external_stage_test.py
    --build ${PROJECT_BINARY_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/external_stage
    --cmake ${CMAKE_COMMAND})
set_tests_properties(external_stage PROPERTIES LABELS "install;plugins" TIMEOUT 600)

# `lidarmesh run --checkpoint-every K --resume` against kill -9 (scripts/resume_kill_test.py):
# frame-to-map, realtime (tsdf_blocks) and a small PUMA, each SIGKILLed at three seeded random
# frames and resumed, give the uninterrupted run's poses, map and metrics byte for byte; a kill
# inside a checkpoint write keeps the previous one; an experiment killed mid-run reruns only
# the unfinished run and writes the same tables.
add_test(NAME resume_after_kill
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/resume_kill_test.py
    --lidarmesh $<TARGET_FILE:lidarmesh> --work ${CMAKE_CURRENT_BINARY_DIR}/resume_after_kill)
set_tests_properties(resume_after_kill PROPERTIES LABELS "resume;experiment;scripts" TIMEOUT 900)

# `lidarmesh view` in a real browser (tests/browser/view_browser_test.mjs): Debian's chromium
# headless (SwiftShader's WebGL), driven by puppeteer-core from pipelines/view/web/node_modules:
# a simulated 24-frame run's mesh drawn in the error colours, paths out of the folder refused,
# a run in progress followed, a point map, an experiment's runs side by side. About 30 s.
# Skipped (exit 77, saying why) without node, chromium or node_modules (scripts/install_deps.sh
# installs them).
find_program(LIDARMESH_NODE node)
if(LIDARMESH_NODE)
  add_test(NAME view_browser
    COMMAND ${LIDARMESH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/view_browser_test.mjs
      --lidarmesh $<TARGET_FILE:lidarmesh> --web ${PROJECT_SOURCE_DIR}/pipelines/view/web
      --config ${PROJECT_SOURCE_DIR}/configs/realtime.yaml
      --work ${CMAKE_CURRENT_BINARY_DIR}/view_browser)
else()
  add_test(NAME view_browser
    COMMAND sh -c "echo 'SKIPPED: no node on PATH (the nodejs package)'; exit 77")
endif()
set_tests_properties(view_browser PROPERTIES LABELS "browser;view" TIMEOUT 180
  SKIP_RETURN_CODE 77)

# `lidarmesh experiment --backend slurm` on a real one-node Slurm started and stopped by the
# test (scripts/slurm_local.sh; Debian's slurm-wlm and munge, as root): the CI twin's tables
# through Slurm are the local backend's bytes, a resubmission runs only the unfinished run, a
# cancelled element is reported with its Slurm log. Skipped (exit 77) where Slurm cannot start.
add_test(NAME slurm_backend
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_backend_test.py
    --lidarmesh $<TARGET_FILE:lidarmesh>
    --experiment ${PROJECT_SOURCE_DIR}/configs/experiments/ci_smoke.yaml
    --work ${CMAKE_CURRENT_BINARY_DIR}/slurm_backend)
set_tests_properties(slurm_backend PROPERTIES LABELS "slurm;experiment;scripts" TIMEOUT 420
  SKIP_RETURN_CODE 77 RESOURCE_LOCK slurm)
