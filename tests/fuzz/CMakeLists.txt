# libFuzzer targets (docs/fuzzing.md): each feeds its input to a reader, which must return or throw
# mapsim::Error. MAPSim's own code is instrumented for coverage, ASan and UBSan (UB aborts, so the
# fuzzer sees it); the third-party libraries are not.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MAPSIM_FUZZ needs clang for libFuzzer; configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(got ${CMAKE_CXX_COMPILER_ID})")
endif()
set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(mapsim_options INTERFACE -fsanitize=fuzzer-no-link ${fuzz_sanitizers})
target_link_options(mapsim_options INTERFACE -fsanitize=address,undefined)

# mapsim_fuzz_target(NAME SOURCES... LIBS ...): NAME_fuzz, and a CTest case running its seed corpus once.
function(mapsim_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cpp ${ARG_SOURCES})
  target_link_libraries(${name}_fuzz PRIVATE ${ARG_LIBS} mapsim_options)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  add_test(NAME fuzz_corpus_${name}
           COMMAND ${name}_fuzz -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_corpus_${name} PROPERTIES TIMEOUT 300)
endfunction()

mapsim_fuzz_target(config LIBS mapsim_scenes mapsim_generator)
mapsim_fuzz_target(road_graph LIBS mapsim_scenes)
mapsim_fuzz_target(off LIBS mapsim_scenes)
# The dataset reader is Torch-free: built from its source rather than linking all of mapsim_benchmark.
# clang 14 cannot capture a structured binding in a lambda (C++20, clang 16), which dataset.cpp does
# once; until it stops, the fuzz build compiles a copy with that binding spelled out.
set(dataset_cpp ${PROJECT_SOURCE_DIR}/benchmark/src/dataset.cpp)
file(READ ${dataset_cpp} dataset_text)
set(binding "const auto [edge, frame_id] = edge_and_frame(path, gt, line);")
string(FIND "${dataset_text}" "${binding}" binding_at)
if(binding_at GREATER_EQUAL 0)
  string(REPLACE "${binding}" "const auto edge_frame = edge_and_frame(path, gt, line);
    const std::string& edge = edge_frame.first;
    const std::string& frame_id = edge_frame.second;" dataset_text "${dataset_text}")
  set(dataset_cpp ${CMAKE_CURRENT_BINARY_DIR}/dataset_clang14.cpp)
  file(CONFIGURE OUTPUT ${dataset_cpp} CONTENT "${dataset_text}" @ONLY)
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/benchmark/src/dataset.cpp)
foreach(name frames labels)
  mapsim_fuzz_target(${name} SOURCES ${dataset_cpp}
                     LIBS mapsim_common nlohmann_json::nlohmann_json)
  target_include_directories(${name}_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/benchmark/include)
endforeach()
