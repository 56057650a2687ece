add_library(vdsim_core errors.cpp format.cpp interrupt.cpp layout.cpp model.cpp units.cpp parameter_checks.cpp)
target_include_directories(vdsim_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(vdsim_core PUBLIC Eigen3::Eigen)
