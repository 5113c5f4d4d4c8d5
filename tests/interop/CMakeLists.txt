# Interop with other DDS systems (issue 9): a Cyclone DDS peer built from idl/ with Cyclone's
# idlc, and the ROS 2 / OMG IDL layout proof of the serialized samples.

# The Cyclone peer: C, against Cyclone DDS 0.10 (Debian cyclonedds-dev + cyclonedds-tools, which
# scripts/install-deps installs). idlc runs at build time; its output stays in the build tree.
find_package(CycloneDDS QUIET CONFIG)
if(CycloneDDS_FOUND)
  enable_language(C)
  file(GLOB rovsim_idl_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/*.idl)
  # Final is the default of both vendors and the only extensibility Fast DDS 2.9 reads from
  # Cyclone (the others make it write XCDR2); it is said here so no default can change it.
  idlc_generate(TARGET rovsim_cyclone_types FILES ${rovsim_idl_files}
                INCLUDES ${PROJECT_SOURCE_DIR}/idl DEFAULT_EXTENSIBILITY final)
  add_executable(cyclone_peer cyclone_peer.c)
  set_target_properties(cyclone_peer PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_compile_definitions(cyclone_peer PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(cyclone_peer PRIVATE rovsim_cyclone_types CycloneDDS::ddsc)
else()
  message(STATUS "Cyclone DDS not found: cyclone_peer and its interop test are skipped "
                 "(scripts/install-deps installs cyclonedds-dev and cyclonedds-tools)")
endif()

# The ROS 2 / OMG IDL layout proof (ros2/rovsim_msgs): serialized_samples writes one sample of
# every type as Fast DDS serializes it, and the Node tool in decode/ decodes them against the
# .msg files and idl/ with npm decoders (package-lock.json pins them) and compares every field.
# The tool and its lock file are copied into the build tree and installed there by `npm ci`, so
# node_modules never lands in the source tree.
add_executable(serialized_samples serialized_samples.cpp)
target_link_libraries(serialized_samples PRIVATE rovsim_msgs nlohmann_json::nlohmann_json)

find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
if(NODE_EXECUTABLE AND NPM_EXECUTABLE)
  set(decode_dir ${CMAKE_CURRENT_BINARY_DIR}/decode)
  foreach(f package.json package-lock.json decode_samples.mjs check_drift.mjs definitions.mjs)
    configure_file(decode/${f} ${decode_dir}/${f} COPYONLY)
  endforeach()
  set(samples_dir ${CMAKE_CURRENT_BINARY_DIR}/serialized-samples)

  add_test(NAME interop_npm_ci
           COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
           WORKING_DIRECTORY ${decode_dir})
  set_tests_properties(interop_npm_ci PROPERTIES FIXTURES_SETUP interop_decoders)
  add_test(NAME interop_serialized_samples COMMAND serialized_samples ${samples_dir})
  set_tests_properties(interop_serialized_samples PROPERTIES FIXTURES_SETUP interop_samples)

  add_test(NAME interop_ros2_idl_decode
           COMMAND ${NODE_EXECUTABLE} decode_samples.mjs --samples ${samples_dir}
                   --msg ${PROJECT_SOURCE_DIR}/ros2/rovsim_msgs/msg --idl ${PROJECT_SOURCE_DIR}/idl
           WORKING_DIRECTORY ${decode_dir})
  set_tests_properties(interop_ros2_idl_decode PROPERTIES
                       FIXTURES_REQUIRED "interop_decoders;interop_samples")
  add_test(NAME interop_msg_idl_drift
           COMMAND ${NODE_EXECUTABLE} check_drift.mjs
                   --package ${PROJECT_SOURCE_DIR}/ros2/rovsim_msgs --idl ${PROJECT_SOURCE_DIR}/idl
           WORKING_DIRECTORY ${decode_dir})
  set_tests_properties(interop_msg_idl_drift PROPERTIES FIXTURES_REQUIRED interop_decoders)
else()
  message(STATUS "node or npm not found: the ROS 2 / IDL layout tests are skipped")
endif()
