# Warnings and sanitizers shared by every MAPSim target.
add_library(mapsim_options INTERFACE)
target_compile_options(mapsim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wfloat-conversion)
if(MAPSIM_SANITIZE)
  # Every finding is fatal, so a test that triggers undefined behaviour fails instead of printing.
  target_compile_options(mapsim_options INTERFACE -fsanitize=${MAPSIM_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(mapsim_options INTERFACE -fsanitize=${MAPSIM_SANITIZE})
endif()

# mapsim_library(NAME SOURCES... DEPS ...): one library per top-level folder, public headers in include/.
function(mapsim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE mapsim_options ${ARG_PRIVATE_DEPS})
endfunction()
