# cmake --install: the executables, the static libraries with their public headers, and the CMake
# package (find_package(MAPSim)); cpack -G DEB: the same as a Debian package.
include(CMakePackageConfigHelpers)

install(TARGETS mapsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(MAPSIM_WITH_BENCHMARK)
  install(TARGETS mapsim-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})  # beside mapsim: `mapsim bench`
endif()

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/MAPSim)
install(EXPORT MAPSimTargets NAMESPACE mapsim:: DESTINATION ${package_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/MAPSimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/MAPSimConfig.cmake INSTALL_DESTINATION ${package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/MAPSimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/MAPSimConfig.cmake ${PROJECT_BINARY_DIR}/MAPSimConfigVersion.cmake
  DESTINATION ${package_dir})

set(CPACK_PACKAGE_NAME mapsim)
set(CPACK_PACKAGE_CONTACT "MAPSim developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Multi-agent perception datasets and benchmarks, rendered headlessly on the CPU")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Dependencies: the Debian packages of the libraries the executables link (dpkg-shlibdeps, which CPack
# runs through `file`: install_deps.sh installs it), and libosmesa6, which the renderer loads at run time
# rather than links.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6")
include(CPack)
