# The independent check of a sensed run's record (issue 21): yaml-cpp and the CSVs only, none of
# rovsim's libraries. sensing_record_check records config/paper-sensed with scripts/launch in
# lockstep (domain 35, 30 s of sim time) and checks every sensor's σ against the YAML's.
add_executable(check_sensor_record check_sensor_record.cpp)
target_link_libraries(check_sensor_record PRIVATE yaml-cpp)

add_test(NAME sensing_record_check
         COMMAND ${CMAKE_COMMAND} -E env ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${PROJECT_SOURCE_DIR}/tests/sensing/record_and_check
                 ${CMAKE_CURRENT_BINARY_DIR}/paper-sensed-record 35)
set_tests_properties(sensing_record_check PROPERTIES RUN_SERIAL TRUE TIMEOUT 150)

# The sensed loop under DDS Security (scripts/secure-setup's identities for rov_sensors,
# rov_navigator, rov_foxglove), lockstep, 3 s of sim time, domain 21.
add_test(NAME secure_sensed_loop
         COMMAND ${CMAKE_COMMAND} -E env ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${PROJECT_SOURCE_DIR}/tests/sensing/secure_sensed_loop
                 ${CMAKE_CURRENT_BINARY_DIR}/secure-sensed-loop 21)
set_tests_properties(secure_sensed_loop PROPERTIES RUN_SERIAL TRUE TIMEOUT 150)
