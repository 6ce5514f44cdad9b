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
mapsim_fuzz_target(image LIBS mapsim_common)
mapsim_fuzz_target(deflate LIBS mapsim_common ZLIB::ZLIB)
foreach(name frames labels)
  mapsim_fuzz_target(${name} LIBS mapsim_generator)
endforeach()
