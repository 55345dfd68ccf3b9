find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

# One executable per test file, named after it. Files named test_kdl_* also link Orocos KDL,
# which must come before OMPL on the link line (both export Eigen's JacobiSVD; see docs/puma560-kinematics.md).
file(GLOB PUMA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${PUMA_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${PUMA_WARNINGS})
  if(name MATCHES "^test_kdl_")
    target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${orocos_kdl_LIBRARIES})
  endif()
  target_link_libraries(${name} PRIVATE puma_blocks_core urdfdom::urdfdom_model nlohmann_json::nlohmann_json
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PUMA_BLOCKS_CLI="$<TARGET_FILE:puma-blocks>" PUMA_BLOCKS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} puma-blocks)
  # Tests whose file name contains "_slow" are labelled slow; "ctest -LE slow" skips them. Every test has a
  # timeout well under CI's, so a hang (the yaml-cpp loop the fuzzer found, say) fails one test, not the run.
  if(name MATCHES "_slow")
    gtest_discover_tests(${name} PROPERTIES LABELS "slow" TIMEOUT 900 DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES TIMEOUT 240 DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The viewer's browser test: a C++ program writes a page for a synthetic solution with the values it
# must show, then a node script opens it in headless Chromium (Debian's) through playwright-core. The
# script exits 77 (skipped) when Chromium or viewer/node_modules is missing; the test is added only
# where node is found.
add_executable(make_viewer_fixture browser/make_viewer_fixture.cpp)
target_compile_options(make_viewer_fixture PRIVATE ${PUMA_WARNINGS})
target_link_libraries(make_viewer_fixture PRIVATE puma_blocks_core nlohmann_json::nlohmann_json)
find_program(PUMA_NODE node)
if(PUMA_NODE)
  set(viewer_fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/viewer_fixture)
  file(MAKE_DIRECTORY ${viewer_fixture_dir})
  add_test(NAME viewer_browser
    COMMAND sh -c "\"$1\" \"$3\" && \"$2\" \"$4\" \"$3/viewer_fixture.html\" \"$3/viewer_fixture.expected.json\""
            viewer_browser $<TARGET_FILE:make_viewer_fixture> ${PUMA_NODE} ${viewer_fixture_dir}
            ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer_test.mjs)
  set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS "browser")
endif()

# The benchmark sweep through Slurm: a job array of `bench --shard` runs and a dependent merge on the one-node
# cluster of scripts/slurm-cluster, checked against the single-process sweep. Fails (does not skip) when Slurm's
# packages are missing (scripts/setup installs them); "ctest -L cluster" runs it alone, "-LE cluster" leaves it out.
add_test(NAME cluster_sweep
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_sweep_test.sh $<TARGET_FILE:puma-blocks> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_sweep PROPERTIES LABELS "cluster" TIMEOUT 300)
