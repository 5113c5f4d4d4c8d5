# One folder per component: tests/<component>/<unit>_test.cpp (STYLE.md rule 8).
foreach(dir common plant disturbance controller allocator monitor integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
