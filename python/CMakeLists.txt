# The Python module `partsynth` (pybind11) over the library stages, built against Debian's
# /usr/bin/python3 and NumPy (docs/PYTHON.md). The build tree's python/ folder is importable
# (PYTHONPATH=build/python); `cmake --install` puts the package into
# PREFIX/${PARTSYNTH_PYTHON_INSTALL_DIR}.
if(PARTSYNTH_SANITIZE OR PARTSYNTH_FUZZ)
  # An extension built with sanitizers cannot load into Debian's uninstrumented python3.
  message(STATUS "partsynth: Python module skipped in a sanitizer or fuzzing build")
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # The python3 first on PATH may be another interpreter without Debian's packages.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python module is built for")
endif()
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python_FOUND)
  find_package(pybind11 2.10 QUIET CONFIG)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "partsynth: Python module skipped (needs python3-dev, python3-numpy and "
                 "pybind11-dev for ${Python_EXECUTABLE}; tools/install-deps.sh all)")
  return()
endif()
message(STATUS "partsynth: Python module for ${Python_EXECUTABLE} ${Python_VERSION}, "
               "NumPy ${Python_NumPy_VERSION}, pybind11 ${pybind11_VERSION}")

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_partsynth ${binding_sources})
target_link_libraries(_partsynth PRIVATE partsynth_synth partsynth_coanalysis partsynth_sample
                      partsynth_io partsynth_store partsynth_warnings)
target_compile_definitions(_partsynth PRIVATE PARTSYNTH_VERSION="${PROJECT_VERSION}")
# The package folder of the build tree: the module beside __init__.py and the stub.
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/partsynth)
set_target_properties(_partsynth PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set(package_files __init__.py __init__.pyi py.typed dask_pipeline.py)
foreach(f ${package_files})
  configure_file(partsynth/${f} ${package_dir}/${f} COPYONLY)
endforeach()

set(PARTSYNTH_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS _partsynth LIBRARY DESTINATION ${PARTSYNTH_PYTHON_INSTALL_DIR}/partsynth)
list(TRANSFORM package_files PREPEND partsynth/)
install(FILES ${package_files} DESTINATION ${PARTSYNTH_PYTHON_INSTALL_DIR}/partsynth)

include(GNUInstallDirs)
# partsynth-dask (docs/SCALE.md): build/python/partsynth-dask beside the build tree's package,
# and PREFIX/bin/partsynth-dask finding the installed package relative to itself.
set(PARTSYNTH_DASK_PACKAGE_DIR ".")
configure_file(scripts/partsynth-dask.in ${CMAKE_CURRENT_BINARY_DIR}/partsynth-dask @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
if(IS_ABSOLUTE "${PARTSYNTH_PYTHON_INSTALL_DIR}")
  set(PARTSYNTH_DASK_PACKAGE_DIR "${PARTSYNTH_PYTHON_INSTALL_DIR}")
else()
  file(RELATIVE_PATH PARTSYNTH_DASK_PACKAGE_DIR /prefix/${CMAKE_INSTALL_BINDIR}
       /prefix/${PARTSYNTH_PYTHON_INSTALL_DIR})
endif()
configure_file(scripts/partsynth-dask.in ${CMAKE_CURRENT_BINARY_DIR}/install/partsynth-dask @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/install/partsynth-dask DESTINATION ${CMAKE_INSTALL_BINDIR})

if(PARTSYNTH_BUILD_TESTS)
  # One ctest per pytest file; they import the build tree's package.
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${python_tests})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${t}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PARTSYNTH_BINARY=$<TARGET_FILE:partsynth>;PARTSYNTH_DATASETS=${PARTSYNTH_DATASETS};PARTSYNTH_SOURCE_DIR=${PROJECT_SOURCE_DIR};PARTSYNTH_BUILD_DIR=${PROJECT_BINARY_DIR};PARTSYNTH_DASK=${CMAKE_CURRENT_BINARY_DIR}/partsynth-dask")
  endforeach()
endif()
