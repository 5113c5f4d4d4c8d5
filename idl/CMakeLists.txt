# Topic types: fastddsgen turns each IDL file into a type and its TopicDataType at build time.
# The generated code lands in the build tree and is never committed.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(ROVSIM_IDL_FILES VehicleState WrenchCommand ThrusterCommand Disturbance ControllerStatus)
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

add_library(rovsim_msgs ${generated_sources})
target_include_directories(rovsim_msgs SYSTEM PUBLIC ${generated_dir})
target_link_libraries(rovsim_msgs PUBLIC fastcdr fastrtps)
# Generated code is not ours to fix; keep our warning flags for our own code only.
target_compile_options(rovsim_msgs PRIVATE -w)
