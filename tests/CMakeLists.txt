# One folder per component: tests/<component>/<unit>_test.cpp (STYLE.md rule 8).
# interop comes before integration, whose Cyclone test needs the cyclone_peer target.
foreach(dir common plant disturbance controller allocator monitor interop integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
