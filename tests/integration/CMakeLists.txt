# Integration tests: the real binaries over real Fast DDS on loopback, each test on its own
# DDS domain so that tests never hear each other.
add_library(rovsim_test_processes STATIC process_group.cpp)
target_include_directories(rovsim_test_processes PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rovsim_test_processes PUBLIC
  ROVSIM_BUILD_DIR="${PROJECT_BINARY_DIR}" ROVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(rovsim_test_processes PUBLIC rovsim_common)
# The config/paper loop run by a test, and its CSV record read back and scored independently.
add_library(rovsim_test_loop STATIC inject_test_support.cpp)
target_link_libraries(rovsim_test_loop PUBLIC rovsim_test_processes rovsim_dds)

add_executable(integration_tests
  closed_loop_dds_test.cpp
  bad_input_test.cpp
  lockstep_test.cpp
)
target_link_libraries(integration_tests PRIVATE rovsim_test_loop
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(integration_tests rov_plant rov_controller rov_allocator rov_disturbance
                 rov_monitor)
gtest_discover_tests(integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# rov_monitor echo and list against real processes (domains 150-170).
add_executable(monitor_integration_tests
  monitor_echo_list_test.cpp
)
target_link_libraries(monitor_integration_tests PRIVATE rovsim_test_processes rovsim_dds
                      GTest::gtest_main)
add_dependencies(monitor_integration_tests rov_plant rov_controller rov_allocator
                 rov_disturbance rov_monitor)
gtest_discover_tests(monitor_integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# rov_inject against real processes (domains 120-149): disturbance steps, thruster faults, the
# bumpless law switch (their physics on lockstep rov_sim runs with the event scheduled, their
# live path in real time on domains 95-96), every command live, and every bad command form;
# processes killed and restarted (domains 175-179).
add_executable(inject_integration_tests
  inject_bad_command_test.cpp
  inject_force_step_test.cpp
  inject_thruster_fault_test.cpp
  inject_law_switch_test.cpp
  inject_live_commands_test.cpp
  restart_test.cpp
  failsafe_test.cpp
)
target_link_libraries(inject_integration_tests PRIVATE rovsim_test_loop
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(inject_integration_tests rov_plant rov_controller rov_allocator
                 rov_disturbance rov_monitor rov_inject)
gtest_discover_tests(inject_integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# A Cyclone DDS peer against the real processes (domains 220-221): what it decodes is what the
# monitor recorded, and the commands it sends are applied, composed in rov_sim too (221). Skipped
# without Cyclone DDS.
if(TARGET cyclone_peer)
  add_executable(cyclone_interop_tests
    cyclone_interop_test.cpp
  )
  target_link_libraries(cyclone_interop_tests PRIVATE rovsim_test_loop
                        GTest::gtest_main)
  target_compile_definitions(cyclone_interop_tests PRIVATE
    ROVSIM_CYCLONE_CONFIG="${PROJECT_SOURCE_DIR}/tests/interop/cyclone-loopback.xml")
  add_dependencies(cyclone_interop_tests rov_plant rov_controller rov_allocator
                   rov_disturbance rov_monitor rov_sim cyclone_peer)
  gtest_discover_tests(cyclone_interop_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)
endif()

# DDS Security (issue 11) over the real processes, credentials from scripts/secure-setup
# (domains 200-219): the secure loop tracks, strangers neither hear nor steer it, the grants
# hold, the wire carries no plaintext (raw capture on lo: needs CAP_NET_RAW, else skipped).
add_library(rovsim_secure_test_support STATIC secure_test_support.cpp)
target_link_libraries(rovsim_secure_test_support PUBLIC rovsim_test_processes rovsim_dds
                      GTest::gtest)
add_executable(secure_integration_tests
  secure_test.cpp
)
target_link_libraries(secure_integration_tests PRIVATE rovsim_secure_test_support
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(secure_integration_tests rov_plant rov_controller rov_allocator
                 rov_disturbance rov_monitor rov_inject)
if(TARGET cyclone_peer)  # the Cyclone peer as a second stranger to the secure loop
  target_compile_definitions(secure_integration_tests PRIVATE
    ROVSIM_CYCLONE_CONFIG="${PROJECT_SOURCE_DIR}/tests/interop/cyclone-loopback.xml")
  add_dependencies(secure_integration_tests cyclone_peer)
endif()
# SecureLoopTest's tests share one secure run and one open run (SetUpTestSuite): one ctest
# entry runs them together, instead of the two runs again for each of its tests.
gtest_discover_tests(secure_integration_tests TEST_FILTER "-SecureLoopTest.*"
                     DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)
add_test(NAME SecureLoopTest COMMAND secure_integration_tests --gtest_filter=SecureLoopTest.*)
set_tests_properties(SecureLoopTest PROPERTIES RUN_SERIAL TRUE)

# Secure starts (issue 32, domains 191-196): 20 secure lockstep starts of config/paper, each on
# the first start (ROVSIM_SECURE_STARTS=N for more by hand); a node whose peer's handshake hangs
# rejoins on a new participant and then matches it; a peer killed in its handshake does not stop
# the start; a secure container records what an open
# one does, and with its monitor outside, encrypts what leaves it.
add_executable(secure_start_tests
  secure_start_test.cpp
)
target_link_libraries(secure_start_tests PRIVATE rovsim_secure_test_support rovsim_test_loop
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(secure_start_tests rov_plant rov_controller rov_allocator rov_disturbance
                 rov_monitor rov_sim)
gtest_discover_tests(secure_start_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# Several hosts (domains 225-228): the dds: keys that open the loop to a network, discovery by
# initial peers and by a Fast DDS discovery server, and the loop split over two network
# namespaces (skipped unless root).
add_executable(hosts_integration_tests
  hosts_test.cpp
)
target_link_libraries(hosts_integration_tests PRIVATE rovsim_test_processes rovsim_dds
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(hosts_integration_tests rov_plant rov_controller rov_allocator
                 rov_disturbance rov_monitor)
gtest_discover_tests(hosts_integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# Vehicles from YAML (issue 18, domains 84-86): the shipped BlueROV2 scenarios and a
# ten-thruster vehicle written by the test, in lockstep.
add_executable(vehicle_scenario_tests
  vehicle_scenarios_test.cpp
)
target_link_libraries(vehicle_scenario_tests PRIVATE rovsim_test_loop rovsim_vehicle
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(vehicle_scenario_tests rov_plant rov_controller rov_allocator
                 rov_disturbance rov_monitor)
gtest_discover_tests(vehicle_scenario_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# The loop composed in one process, rov_sim (issue 19, domains 22-24, 59, 87-90, 94): the same
# record as separate processes, a node or a recorder (late too) outside the container, a killed
# container, a slow monitor inside it (its real-time record still from t = 0).
add_executable(composed_loop_tests
  composed_loop_test.cpp
)
target_link_libraries(composed_loop_tests PRIVATE rovsim_test_loop GTest::gtest_main)
add_dependencies(composed_loop_tests rov_sim rov_plant rov_controller rov_allocator
                 rov_disturbance rov_monitor)
gtest_discover_tests(composed_loop_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# Scheduled events in lockstep (issue 19 item 6, domains 91-92): at their sim time, twice equal.
add_executable(scheduled_events_tests
  scheduled_events_test.cpp
  allocator_hold_test.cpp  # the allocator's lockstep hold, domain 82
)
target_link_libraries(scheduled_events_tests PRIVATE rovsim_test_loop GTest::gtest_main)
add_dependencies(scheduled_events_tests rov_sim rov_allocator)
gtest_discover_tests(scheduled_events_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# Waves and a tether (issue 30, domains 133-136): config/bluerov2-tether twice the same, a
# scheduled `waves` on config/paper.
add_executable(waves_tether_tests
  waves_tether_test.cpp
)
target_link_libraries(waves_tether_tests PRIVATE rovsim_test_loop GTest::gtest_main)
add_dependencies(waves_tether_tests rov_sim)
gtest_discover_tests(waves_tether_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)
# rovsim/tether (issue 30, domains 107-108): a rogue NaN dropped and counted; the lockstep
# record's cable against the state and the vehicle file.
add_executable(tether_topic_tests
  tether_topic_test.cpp
)
target_link_libraries(tether_topic_tests PRIVATE rovsim_test_loop rovsim_tether rovsim_vehicle
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(tether_topic_tests rov_sim)
gtest_discover_tests(tether_topic_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# Several vehicles on one domain and ROS 2 names (issue 9, domains 229-231).
add_executable(vehicles_integration_tests
  vehicles_test.cpp
)
target_link_libraries(vehicles_integration_tests PRIVATE rovsim_test_processes rovsim_dds
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(vehicles_integration_tests rov_plant rov_controller rov_allocator
                 rov_disturbance rov_monitor rov_inject)
gtest_discover_tests(vehicles_integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# The sensed loop (issue 21, domains 31-34): rov_sensors and rov_navigator in rov_sim with the
# controller on the estimate; determinism, filter consistency, live sensor faults.
add_executable(sensing_integration_tests
  sensing_test.cpp
)
target_link_libraries(sensing_integration_tests PRIVATE rovsim_test_loop
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(sensing_integration_tests rov_sim rov_inject)
gtest_discover_tests(sensing_integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)

# The seabed in the real loop (issue 29, domains 103-106, 117): the survey's altitude hold, the DVL's
# beams, the altimeter and the navigator's altitude over config/bluerov2-survey, and a hull
# driven into the seabed, on lockstep rov_sim runs.
add_executable(seabed_integration_tests
  seabed_test.cpp
)
target_link_libraries(seabed_integration_tests PRIVATE rovsim_test_loop
                      nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(seabed_integration_tests rov_sim)
gtest_discover_tests(seabed_integration_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)
# A controller of one's own (issue 33, domains 64-70, 78-80): a minimal foreign writer on
# Cyclone DDS (built here from idl/, as cyclone_peer), the external PD examples (built with
# ROVSIM_BUILD_EXAMPLES, as scripts/build does), the PD plug-in and the test plug-ins of
# tests/controller.
if(TARGET rovsim_cyclone_types)
  enable_language(C)  # in this folder too: CMake enables a language per directory
  # Its imported target is per directory too: found at the top only with the examples on.
  find_package(CycloneDDS REQUIRED CONFIG)
  add_executable(foreign_wrench_writer foreign_wrench_writer.c)
  set_target_properties(foreign_wrench_writer PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_compile_definitions(foreign_wrench_writer PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(foreign_wrench_writer PRIVATE rovsim_cyclone_types CycloneDDS::ddsc)
endif()
add_executable(own_controller_tests own_controller_test.cpp)
target_link_libraries(own_controller_tests PRIVATE rovsim_test_loop nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(own_controller_tests PRIVATE
  ROVSIM_PD_PLUGIN="$<TARGET_FILE:rovsim_pd_controller>"
  ROVSIM_ERRATIC_PLUGIN="$<TARGET_FILE:rovsim_test_erratic_plugin>"
  ROVSIM_WRONG_VERSION_PLUGIN="$<TARGET_FILE:rovsim_test_wrong_version_plugin>"
  ROVSIM_NO_CREATE_PLUGIN="$<TARGET_FILE:rovsim_test_no_create_plugin>")
add_dependencies(own_controller_tests rov_sim rov_plant rov_controller rov_allocator
                 rov_disturbance rov_monitor rovsim_pd_controller rovsim_test_erratic_plugin
                 rovsim_test_wrong_version_plugin rovsim_test_no_create_plugin)
foreach(own foreign_wrench_writer pd_fastdds pd_cyclone)
  if(TARGET ${own})
    string(TOUPPER ${own} own_upper)
    target_compile_definitions(own_controller_tests PRIVATE ROVSIM_HAVE_${own_upper})
    add_dependencies(own_controller_tests ${own})
  endif()
endforeach()
gtest_discover_tests(own_controller_tests DISCOVERY_TIMEOUT 30 PROPERTIES RUN_SERIAL TRUE)
