include(GNUInstallDirs)

# Warnings and sanitizers shared by every MAPSim target. Exported because the static libraries name it
# (for its link options only); an outside project gets none of its warnings.
add_library(mapsim_options INTERFACE)
set_target_properties(mapsim_options PROPERTIES EXPORT_NAME options)
install(TARGETS mapsim_options EXPORT MAPSimTargets)
target_compile_options(mapsim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wfloat-conversion)
if(MAPSIM_SANITIZE)
  # Every finding is fatal, so a test that triggers undefined behaviour fails instead of printing.
  target_compile_options(mapsim_options INTERFACE -fsanitize=${MAPSIM_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(mapsim_options INTERFACE -fsanitize=${MAPSIM_SANITIZE})
endif()

# mapsim_library(NAME SOURCES... DEPS ...): one library per top-level folder, public headers in include/.
# Installed and exported as mapsim::<NAME without mapsim_> (cmake/MapsimInstall.cmake).
function(mapsim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  string(REGEX REPLACE "^mapsim_" "" export_name ${name})
  add_library(mapsim::${export_name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE mapsim_options ${ARG_PRIVATE_DEPS})
  install(TARGETS ${name} EXPORT MAPSimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
