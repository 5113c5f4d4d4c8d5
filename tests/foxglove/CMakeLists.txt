# Unit tests of rovsim_foxglove (protocol, sessions, queue, rate cap, scene, config), no DDS.
add_executable(foxglove_tests
  frame_queue_test.cpp
  scene_test.cpp
  tether_scene_test.cpp
  seabed_scene_test.cpp
  ws_protocol_test.cpp
  ws_server_test.cpp
)
target_link_libraries(foxglove_tests PRIVATE rovsim_foxglove rovsim_seabed GTest::gtest_main)
target_compile_definitions(foxglove_tests PRIVATE ROVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(foxglove_tests)

add_executable(foxglove_scene_sample scene_sample.cpp)
target_link_libraries(foxglove_scene_sample PRIVATE rovsim_foxglove)

# The independent checks, on the npm libraries the Foxglove and Lichtblick apps use
# (check/package-lock.json pins them; `npm ci` installs them in the build tree, as tests/mcap).
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
if(NODE_EXECUTABLE AND NPM_EXECUTABLE)
  set(check_dir ${CMAKE_CURRENT_BINARY_DIR}/check)
  foreach(f package.json package-lock.json export_schemas.mjs check_schemas.mjs live_client.mjs)
    configure_file(check/${f} ${check_dir}/${f} COPYONLY)
  endforeach()
  add_test(NAME foxglove_npm_ci
           COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
           WORKING_DIRECTORY ${check_dir})
  set_tests_properties(foxglove_npm_ci PROPERTIES FIXTURES_SETUP foxglove_client)

  # The scene channels' messages and schemas against @foxglove/schemas.
  set(sample_dir ${CMAKE_CURRENT_BINARY_DIR}/scene-samples)
  file(MAKE_DIRECTORY ${sample_dir})
  add_test(NAME foxglove_scene_sample COMMAND foxglove_scene_sample ${sample_dir})
  set_tests_properties(foxglove_scene_sample PROPERTIES FIXTURES_SETUP foxglove_samples)
  add_test(NAME foxglove_scene_matches_schemas
           COMMAND ${NODE_EXECUTABLE} check_schemas.mjs ${PROJECT_SOURCE_DIR}/foxglove/schemas
                   ${sample_dir}
           WORKING_DIRECTORY ${check_dir})
  set_tests_properties(foxglove_scene_matches_schemas PROPERTIES
                       FIXTURES_REQUIRED "foxglove_client;foxglove_samples")

  # The live view of a real-time loop (domain 20, port 18720): three clients, one stalled,
  # every channel subscribed and decoded, states equal to state.csv, the healthy clients'
  # states without a gap, and clientPublish "preset large" in disturbance.csv.
  add_test(NAME foxglove_live_view
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_view_test.sh ${check_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/live-view 20 18720 4 3 1 "preset large")
  set_tests_properties(foxglove_live_view PROPERTIES FIXTURES_REQUIRED foxglove_client
                       ENVIRONMENT "ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" RUN_SERIAL TRUE
                       TIMEOUT 120)

  # The survey's seabed in the scene (domain 116, port 18716): a real-time run of
  # config/bluerov2-survey, two clients; each gets rovsim/seabed once, the mesh of ridge.asc as
  # the client reads the file itself, and rovsim/dvl_beams as dvl.csv records the beams.
  add_test(NAME foxglove_live_view_seabed
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_view_test.sh ${check_dir}
                   ${CMAKE_CURRENT_BINARY_DIR}/live-view-seabed 116 18716 4 2 0 "")
  set_tests_properties(foxglove_live_view_seabed PROPERTIES FIXTURES_REQUIRED foxglove_client
                       ENVIRONMENT "ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SCENARIO=config/bluerov2-survey;CLIENT_ARGS=--seabed ${PROJECT_SOURCE_DIR}/config/bluerov2-survey/ridge.asc"
                       RUN_SERIAL TRUE TIMEOUT 120)
else()
  message(STATUS "node or npm not found: the Foxglove client checks are skipped")
endif()
