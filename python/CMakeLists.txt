# The Python module `packsim` (docs/python.md): the package in python/packsim/ and its native
# half `packsim._packsim`, a pybind11 extension over the same libraries as the programs.
# Built into build/python/packsim/, so `PYTHONPATH=build/python python3 -c "import packsim"`
# works from the repository root; `cmake --install` puts it where Debian's python3 finds it.
#
# Debian's python3 (/usr/bin/python3) is the interpreter that python3-numpy, python3-pytest and
# pybind11-dev serve; it is taken unless -DPython_EXECUTABLE names another, so a python3 of a
# version manager earlier on PATH (without numpy) is not picked up by accident.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(PACKSIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/packsim)
file(GLOB PYTHON_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_packsim MODULE ${PYTHON_BINDING_SOURCES})
target_link_libraries(_packsim PRIVATE packsim_core packsim_sim_float packsim_render)
set_target_properties(_packsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PACKSIM_PYTHON_DIR})

# The pure-Python files, copied next to the extension whenever they change.
file(GLOB PYTHON_PACKAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/packsim/*.py)
set(copied)
foreach(f ${PYTHON_PACKAGE_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${PACKSIM_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${PACKSIM_PYTHON_DIR}/${name}
                     DEPENDS ${f} COMMENT "packsim python: ${name}")
  list(APPEND copied ${PACKSIM_PYTHON_DIR}/${name})
endforeach()
add_custom_target(packsim_python_files ALL DEPENDS ${copied})
add_dependencies(_packsim packsim_python_files)

# Debian's python3 looks in /usr/local/lib/python3.X/dist-packages for what is installed by hand.
set(PACKSIM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the packsim package, relative to the prefix")
install(TARGETS _packsim LIBRARY DESTINATION ${PACKSIM_PYTHON_INSTALL_DIR}/packsim)
install(FILES ${PYTHON_PACKAGE_FILES} DESTINATION ${PACKSIM_PYTHON_INSTALL_DIR}/packsim)

# For the tests (tests/CMakeLists.txt): the interpreter the module was built for.
set(PACKSIM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "python3 of the packsim module")
