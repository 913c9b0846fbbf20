# The Python module (docs/python.md): auvsim._auvsim, built with pybind11 for Debian's
# /usr/bin/python3 (where python3-numpy lives; another python3 may come first on PATH, so the
# interpreter is named, not searched for). The package is laid out in the build tree as
# build/<preset>/python/auvsim, so PYTHONPATH=build/<preset>/python imports it; `cmake
# --install` puts it in that interpreter's site folder under the prefix.
if(NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(AUVSIM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/auvsim)
# NO_EXTRAS: no link-time optimisation (the hot code is in the static library, and LTO of the
# module took a minute of every build).
pybind11_add_module(auvsim_python MODULE NO_EXTRAS src/module.cpp src/tuning_bindings.cpp)
set_target_properties(auvsim_python PROPERTIES OUTPUT_NAME _auvsim
  LIBRARY_OUTPUT_DIRECTORY ${AUVSIM_PYTHON_PACKAGE_DIR})
target_link_libraries(auvsim_python PRIVATE auvsim::auvsim auvsim_campaign auvsim_warnings
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(auvsim_python PRIVATE AUVSIM_VERSION="${PROJECT_VERSION}")

set(AUVSIM_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file ${AUVSIM_PYTHON_FILES})
  configure_file(auvsim/${file} ${AUVSIM_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

set(AUVSIM_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where `cmake --install` puts the auvsim package (relative to the prefix)")
install(TARGETS auvsim_python LIBRARY DESTINATION ${AUVSIM_PYTHON_INSTALL_DIR}/auvsim
  COMPONENT python)
list(TRANSFORM AUVSIM_PYTHON_FILES PREPEND auvsim/)
install(FILES ${AUVSIM_PYTHON_FILES} DESTINATION ${AUVSIM_PYTHON_INSTALL_DIR}/auvsim
  COMPONENT python)
set(AUVSIM_PYTHON_INTERPRETER ${Python_EXECUTABLE} CACHE INTERNAL "The interpreter the module is for")
message(STATUS "auvsim: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")
