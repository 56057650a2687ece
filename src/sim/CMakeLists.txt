add_library(vdsim_sim recorder.cpp simulation.cpp linear_form.cpp)
target_link_libraries(vdsim_sim PUBLIC vdsim_core vdsim_integrators vdsim_excitation
  PRIVATE vdsim_analysis)
