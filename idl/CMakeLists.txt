# Topic types: fastddsgen turns each IDL file into a type and its TopicDataType at build time.
# The generated code lands in the build tree and is never committed.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(ROVSIM_IDL_FILES VehicleState WrenchCommand ThrusterCommand Disturbance ControllerStatus
  RecorderProgress)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated_dir})

set(generated_sources "")
foreach(name ${ROVSIM_IDL_FILES})
  set(outputs
    ${generated_dir}/${name}.h ${generated_dir}/${name}.cxx
    ${generated_dir}/${name}PubSubTypes.h ${generated_dir}/${name}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN} -replace -d ${generated_dir} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND generated_sources ${generated_dir}/${name}.cxx ${generated_dir}/${name}PubSubTypes.cxx)
endforeach()

# IDL files that #include others (for their enums). fastddsgen regenerates every included file
# next to the one it is given, so each of these is generated in a scratch folder of its own and
# only its own four files are copied into generated/: no two commands write the same file.
# Each entry is NAME:INCLUDED1,INCLUDED2 (everything it includes, directly or not).
set(ROVSIM_IDL_FILES_WITH_INCLUDES
  DisturbanceCommand:Disturbance
  DisturbanceActive:DisturbanceCommand,Disturbance
  ControllerCommand:ControllerStatus)
foreach(entry ${ROVSIM_IDL_FILES_WITH_INCLUDES})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 included)
  string(REPLACE "," ";" included ${included})
  set(depends ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  foreach(inc ${included})
    list(APPEND depends ${CMAKE_CURRENT_SOURCE_DIR}/${inc}.idl)
  endforeach()
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/generated-scratch/${name})
  set(own_files ${name}.h ${name}.cxx ${name}PubSubTypes.h ${name}PubSubTypes.cxx)
  set(outputs "")
  set(scratch_files "")
  foreach(f ${own_files})
    list(APPEND outputs ${generated_dir}/${f})
    list(APPEND scratch_files ${scratch}/${f})
  endforeach()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${scratch}
    COMMAND ${FASTDDSGEN} -replace -d ${scratch} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl
    COMMAND ${CMAKE_COMMAND} -E copy ${scratch_files} ${generated_dir}
    DEPENDS ${depends}
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND generated_sources ${generated_dir}/${name}.cxx ${generated_dir}/${name}PubSubTypes.cxx)
endforeach()

add_library(rovsim_msgs ${generated_sources})
target_include_directories(rovsim_msgs SYSTEM PUBLIC ${generated_dir})
target_link_libraries(rovsim_msgs PUBLIC fastcdr fastrtps)
# Generated code is not ours to fix; keep our warning flags for our own code only.
target_compile_options(rovsim_msgs PRIVATE -w)
