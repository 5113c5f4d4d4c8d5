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
