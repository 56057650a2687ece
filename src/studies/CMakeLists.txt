# Studies that run the time integrator many times (hunting: bifurcation, ramp, bisection).
add_library(vdsim_studies hunting.cpp sweep.cpp periodic_orbit.cpp orbit_continuation.cpp)
target_link_libraries(vdsim_studies PUBLIC vdsim_sim vdsim_analysis)
