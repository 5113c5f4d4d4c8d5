# rovsim_navigation: the navigation filter (an EKF with out-of-sequence re-processing) that
# fuses the sensors of rovsim_sensors into η, ν and a covariance, and the navigator that feeds it
# from the sensor samples and answers the plant's states. No DDS.
add_library(rovsim_navigation navigation_filter.cpp navigator.cpp)
target_link_libraries(rovsim_navigation PUBLIC rovsim_sensors rovsim_vehicle)

# rov_navigator as a component, for its own main and for rov_sim.
add_library(rovsim_navigator_node navigator_node.cpp)
target_link_libraries(rovsim_navigator_node PUBLIC rovsim_navigation rovsim_dds)

add_executable(rov_navigator main.cpp)
target_link_libraries(rov_navigator PRIVATE rovsim_navigator_node)
