# Wheel/rail contact geometry from profiles: smoothing-spline profiles, the rigid/quasi-elastic
# contact search of a wheelset, Hertz, equivalent conicity (core + elements + Eigen only).
add_library(vdsim_contact profile_curve.cpp hertz.cpp wheel_rail_pair.cpp conicity.cpp sweep_summary.cpp)
target_link_libraries(vdsim_contact PUBLIC vdsim_elements Eigen3::Eigen)
# Linked into the Python module through vdsim_io_config (src/python/CMakeLists.txt), so
# position-independent like the other libraries the module links.
set_target_properties(vdsim_contact PROPERTIES POSITION_INDEPENDENT_CODE ON)
