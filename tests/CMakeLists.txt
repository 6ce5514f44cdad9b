# One GoogleTest executable per library folder; every TEST is its own CTest case, labelled with the
# folder. mapsim_test_folder(FOLDER [RUNS_MAPSIM] LIBS...): RUNS_MAPSIM for suites that run the binary;
# the others build without it (scripts/test.sh builds common, renderer and scenes sanitized alone).
function(mapsim_test_folder folder)
  cmake_parse_arguments(ARG "RUNS_MAPSIM" "" "" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  set(target mapsim_${folder}_tests)
  add_executable(${target} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/bad_input.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${target} PRIVATE ${ARG_UNPARSED_ARGUMENTS} mapsim_options GTest::gtest_main GTest::gmock)
  target_compile_definitions(${target} PRIVATE
    MAPSIM_BINARY="$<TARGET_FILE:mapsim>"
    MAPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(ARG_RUNS_MAPSIM)
    add_dependencies(${target} mapsim)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${folder} ${sanitizer_environment})
endfunction()

# A leak inside a third-party library is not MAPSim's to fix (tests/sanitizers/lsan_suppressions.txt).
set(sanitizer_environment "")
if(MAPSIM_SANITIZE)
  set(sanitizer_environment ENVIRONMENT LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan_suppressions.txt)
endif()

mapsim_test_folder(common mapsim_common ZLIB::ZLIB opencv_core opencv_imgproc opencv_imgcodecs)
mapsim_test_folder(renderer mapsim_scenes mapsim_renderer)
mapsim_test_folder(scenes mapsim_scenes)
mapsim_test_folder(cli RUNS_MAPSIM mapsim_scenes mapsim_renderer)
mapsim_test_folder(generator RUNS_MAPSIM mapsim_generator mapsim_scenes mapsim_renderer)
if(MAPSIM_WITH_BENCHMARK)
  mapsim_test_folder(benchmark RUNS_MAPSIM mapsim_benchmark nlohmann_json::nlohmann_json)
  target_precompile_headers(mapsim_benchmark_tests REUSE_FROM mapsim_benchmark)
endif()
mapsim_test_folder(report RUNS_MAPSIM mapsim_report mapsim_common nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)
# The report's end-to-end tests run mapsim bench; without the benchmark they are skipped.
target_compile_definitions(mapsim_report_tests PRIVATE MAPSIM_WITH_BENCHMARK=$<BOOL:${MAPSIM_WITH_BENCHMARK}>)
