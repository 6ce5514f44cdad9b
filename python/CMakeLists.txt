# mapsim._mapsim, the native part of the Python package (python/mapsim). Built for Debian's interpreter,
# whose numpy and torch the package uses: python3 first on PATH may be another one.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3)
endif()
find_package(pybind11 2.10 REQUIRED CONFIG)
# The static libraries it links go into a shared object. Only these: mapsim_benchmark's precompiled
# header must keep the executables' code model, which its tests reuse.
set_target_properties(mapsim_common mapsim_renderer mapsim_scenes mapsim_generator PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
pybind11_add_module(_mapsim MODULE src/module.cpp)
target_link_libraries(_mapsim PRIVATE mapsim_generator mapsim_scenes mapsim_renderer mapsim_common mapsim_options)
set_target_properties(_mapsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
