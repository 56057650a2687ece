# The vdsim Python module: a package `vdsim` (vdsim/__init__.py, the presentation: results as
# NumPy arrays, tables, exceptions) over the extension `vdsim._vdsim` (pybind11), which calls the
# same library functions as the CLI. In the build tree the package is assembled in
# <build>/python, so `PYTHONPATH=build/release/python` imports it; `cmake --install` puts it in
# <prefix>/${VDSIM_PYTHON_INSTALL_DIR}.
# NO_EXTRAS: no link-time optimisation (it only slows the build and warns; the engine is in the
# static libraries) and no stripping.
pybind11_add_module(vdsim_python MODULE NO_EXTRAS vdsim_module.cpp memory_recorder.cpp
                    callback_profile.cpp)
target_link_libraries(vdsim_python PRIVATE vdsim_io_config vdsim_io_hdf5 vdsim_analysis
                                           vdsim_studies)
# A shared module needs position-independent objects: every vdsim library it links, directly or
# through another, is built so (for the CLI too: the same archives; results and run time are
# unchanged, -fPIC only keeps calls between them interposable). The closure is walked rather
# than listed, so a new library cannot be forgotten. Only libraries: the test and CLI objects
# keep their flags.
function(vdsim_position_independent target)
  get_target_property(libs ${target} LINK_LIBRARIES)
  foreach(lib IN LISTS libs)
    if(TARGET ${lib} AND lib MATCHES "^vdsim_")
      get_target_property(pic ${lib} POSITION_INDEPENDENT_CODE)
      if(NOT pic)
        set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
        vdsim_position_independent(${lib})
      endif()
    endif()
  endforeach()
endfunction()
vdsim_position_independent(vdsim_python)
set(vdsim_python_dir ${PROJECT_BINARY_DIR}/python/vdsim)
set_target_properties(vdsim_python PROPERTIES OUTPUT_NAME _vdsim
                                              LIBRARY_OUTPUT_DIRECTORY ${vdsim_python_dir})
# The pure-Python part is copied next to the extension at build time (edits need a rebuild).
add_custom_command(
  OUTPUT ${vdsim_python_dir}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/vdsim/__init__.py
          ${vdsim_python_dir}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vdsim/__init__.py)
add_custom_target(vdsim_python_files ALL DEPENDS ${vdsim_python_dir}/__init__.py)
add_dependencies(vdsim_python vdsim_python_files)

# Debian's layout for a /usr/local prefix: <prefix>/lib/python3.X/dist-packages.
set(VDSIM_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the vdsim package, relative to the prefix")
install(TARGETS vdsim_python LIBRARY DESTINATION ${VDSIM_PYTHON_INSTALL_DIR}/vdsim)
install(FILES vdsim/__init__.py DESTINATION ${VDSIM_PYTHON_INSTALL_DIR}/vdsim)
