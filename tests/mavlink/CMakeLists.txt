# The MAVLink codec (mavlink/), no DDS: every message against frames node-mavlink made; the
# vehicle's side of the link, bytes in and out.
add_executable(mavlink_tests codec_test.cpp mavlink_vehicle_test.cpp pilot_link_test.cpp)
target_link_libraries(mavlink_tests PRIVATE rovsim_mavlink_vehicle GTest::gtest_main)
gtest_discover_tests(mavlink_tests)

# The ground station on npm's node-mavlink (gcs/package-lock.json pins it; `npm ci` installs it
# in the build tree, as tests/foxglove and tests/interop do).
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
if(NODE_EXECUTABLE AND NPM_EXECUTABLE)
  set(gcs_dir ${CMAKE_CURRENT_BINARY_DIR}/gcs)
  file(GLOB gcs_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/gcs CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/gcs/*.mjs ${CMAKE_CURRENT_SOURCE_DIR}/gcs/package*.json)
  foreach(f ${gcs_files})
    configure_file(gcs/${f} ${gcs_dir}/${f} COPYONLY)
  endforeach()
  add_test(NAME mavlink_npm_ci
           COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
           WORKING_DIRECTORY ${gcs_dir})
  set_tests_properties(mavlink_npm_ci PROPERTIES FIXTURES_SETUP mavlink_gcs)

  # known_frames.h is what known_frames.mjs prints today (node-mavlink's frames, not edited).
  add_test(NAME mavlink_known_frames_current
           COMMAND sh -c "${NODE_EXECUTABLE} known_frames.mjs | diff -u ${CMAKE_CURRENT_SOURCE_DIR}/known_frames.h -"
           WORKING_DIRECTORY ${gcs_dir})
  set_tests_properties(mavlink_known_frames_current PROPERTIES FIXTURES_REQUIRED mavlink_gcs)

  # The vehicle from outside (domain 36, vehicle on UDP 24555, ground station on 24550): the
  # heartbeat, the streams and their rate commands, and a flood counted with the streams going on;
  # on the six-thruster BlueROV2, ALT_HOLD (it needs pitch) refused and never in the HEARTBEAT.
  add_test(NAME mavlink_link
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/link_test.sh ${gcs_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/link config/bluerov2 36 24555 24550 link_test.mjs
                   --thrusters 6 --refused-mode 2)
  set_tests_properties(mavlink_link PROPERTIES FIXTURES_REQUIRED mavlink_gcs
                       ENVIRONMENT "ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" RUN_SERIAL TRUE
                       TIMEOUT 300)

  # Flying it (domain 37, vehicle on 24557, ground station on 24552): arm, ALT_HOLD under the
  # medium disturbance, 50 % forward stick, POSHOLD under the current, disarm, a refused mode.
  add_test(NAME mavlink_flight
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/link_test.sh ${gcs_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/flight config/bluerov2-heavy 37 24557 24552 flight_test.mjs
                   --vehicle ${PROJECT_SOURCE_DIR}/config/bluerov2-heavy/vehicle.yaml
                   --inject "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/rov_inject --domain 37")
  set_tests_properties(mavlink_flight PROPERTIES FIXTURES_REQUIRED mavlink_gcs
                       ENVIRONMENT "ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" RUN_SERIAL TRUE
                       TIMEOUT 300)

  # Parameters and failsafes (domain 38, vehicle on 24558, ground station on 24553), each on the
  # monitor too; the HEARTBEAT's mode as flown.
  add_test(NAME mavlink_failsafe
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/link_test.sh ${gcs_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/failsafe config/bluerov2-heavy 38 24558 24553 failsafe_test.mjs
                   --monitor-log ${CMAKE_CURRENT_BINARY_DIR}/failsafe/logs/rov_monitor.log
                   --inject "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/rov_inject --domain 38")
  set_tests_properties(mavlink_failsafe PROPERTIES FIXTURES_REQUIRED mavlink_gcs
                       ENVIRONMENT "ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" RUN_SERIAL TRUE
                       TIMEOUT 300)

  # Two vehicles in one rov_sim (domain 39, vehicles on 24560 and 24561, ground station on
  # 24554): each its own system id, no cross-talk.
  add_test(NAME mavlink_fleet
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fleet_test.sh ${gcs_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/fleet config/bluerov2-heavy 39 24560 24554)
  set_tests_properties(mavlink_fleet PROPERTIES FIXTURES_REQUIRED mavlink_gcs
                       ENVIRONMENT "ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" RUN_SERIAL TRUE
                       TIMEOUT 200)
else()
  message(STATUS "node or npm not found: the MAVLink ground-station tests are skipped")
endif()
