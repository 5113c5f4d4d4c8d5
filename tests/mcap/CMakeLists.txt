# Unit tests of rovsim_mcap (the MCAP writer), read back by a reader of the tests' own
# (mcap_test_reader) and by the npm reader @mcap/core.
find_package(zstd CONFIG REQUIRED)  # the test reader decompresses zstd chunks itself

add_executable(mcap_tests
  crc32_test.cpp
  mcap_test_reader.cpp
  mcap_writer_test.cpp
)
target_link_libraries(mcap_tests PRIVATE rovsim_mcap rovsim_allocation_counter zstd::libzstd_shared
                      GTest::gtest_main)
gtest_discover_tests(mcap_tests)

# The independent check: mcap_sample_file writes files with McapWriter and check/check_mcap.mjs
# reads them with @mcap/core 2.2.2 and @mcap/support 1.1.0 (package-lock.json pins them),
# validating every CRC and index, and asserts the per-topic counts. As in tests/interop, the
# script and its lock file are copied into the build tree and `npm ci` installs them there.
add_executable(mcap_sample_file mcap_sample_file.cpp)
target_link_libraries(mcap_sample_file PRIVATE rovsim_mcap)

find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
if(NODE_EXECUTABLE AND NPM_EXECUTABLE)
  set(check_dir ${CMAKE_CURRENT_BINARY_DIR}/check)
  foreach(f package.json package-lock.json check_mcap.mjs decode_mcap.mjs)
    configure_file(check/${f} ${check_dir}/${f} COPYONLY)
  endforeach()
  set(files_dir ${CMAKE_CURRENT_BINARY_DIR}/sample-files)
  file(MAKE_DIRECTORY ${files_dir})

  add_test(NAME mcap_npm_ci
           COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
           WORKING_DIRECTORY ${check_dir})
  set_tests_properties(mcap_npm_ci PROPERTIES FIXTURES_SETUP mcap_reader)

  set(counts --expect rovsim/state=200 --expect rovsim/wrench_cmd=100
             --expect rovsim/controller_status=50)
  foreach(kind plain zstd empty)
    set(flags "")
    set(expect ${counts})
    if(kind STREQUAL "zstd")
      set(flags --zstd)
    elseif(kind STREQUAL "empty")
      set(flags --empty)
      set(expect "")
    endif()
    add_test(NAME mcap_sample_file_${kind}
             COMMAND mcap_sample_file ${files_dir}/${kind}.mcap ${flags})
    set_tests_properties(mcap_sample_file_${kind} PROPERTIES FIXTURES_SETUP mcap_file_${kind})
    add_test(NAME mcap_npm_read_${kind}
             COMMAND ${NODE_EXECUTABLE} check_mcap.mjs ${files_dir}/${kind}.mcap ${expect}
             WORKING_DIRECTORY ${check_dir})
    set_tests_properties(mcap_npm_read_${kind} PROPERTIES
                         FIXTURES_REQUIRED "mcap_reader;mcap_file_${kind}")
  endforeach()

  # The check can fail: one inverted byte inside a chunk is reported by @mcap/core's chunk CRC.
  add_test(NAME mcap_sample_file_corrupt
           COMMAND mcap_sample_file ${files_dir}/corrupt.mcap --corrupt)
  set_tests_properties(mcap_sample_file_corrupt PROPERTIES FIXTURES_SETUP mcap_file_corrupt)
  add_test(NAME mcap_npm_rejects_corrupt
           COMMAND ${NODE_EXECUTABLE} check_mcap.mjs ${files_dir}/corrupt.mcap
           WORKING_DIRECTORY ${check_dir})
  set_tests_properties(mcap_npm_rejects_corrupt PROPERTIES
                       FIXTURES_REQUIRED "mcap_reader;mcap_file_corrupt"
                       PASS_REGULAR_EXPRESSION "Incorrect chunk CRC")
  # rov_monitor --mcap over the real loop (domain 93): config/paper in lockstep for 10 s through
  # scripts/launch --mcap; the file passes @mcap/core's CRC and index checks, and every message
  # decodes with the schema it carries, the counts and the states equal to the CSV record.
  set(loop_dir ${CMAKE_CURRENT_BINARY_DIR}/loop-record)
  add_test(NAME mcap_lockstep_record
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/launch ${PROJECT_SOURCE_DIR}/config/paper
                   --clock lockstep --domain 93 --out ${loop_dir} --mcap -- --duration 10
                   --timeout 60)
  set_tests_properties(mcap_lockstep_record PROPERTIES FIXTURES_SETUP mcap_loop_record
                       ENVIRONMENT "ROVSIM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}" RUN_SERIAL TRUE)
  add_test(NAME mcap_npm_read_loop_record
           COMMAND ${NODE_EXECUTABLE} check_mcap.mjs ${loop_dir}/record.mcap
           WORKING_DIRECTORY ${check_dir})
  add_test(NAME mcap_npm_decode_loop_record
           COMMAND ${NODE_EXECUTABLE} decode_mcap.mjs ${loop_dir}/record.mcap ${loop_dir}/csv
           WORKING_DIRECTORY ${check_dir})
  set_tests_properties(mcap_npm_read_loop_record mcap_npm_decode_loop_record PROPERTIES
                       FIXTURES_REQUIRED "mcap_reader;mcap_loop_record")
else()
  message(STATUS "node or npm not found: the @mcap/core check of the MCAP writer is skipped")
endif()
