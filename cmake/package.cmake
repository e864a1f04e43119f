# The MujocoPlayground CMake package. Another project uses the libraries as
# MujocoPlayground::<name> either way:
#   find_package(MujocoPlayground)   against an install (cmake --install)
#   add_subdirectory(<this folder>)  from a source tree (ALIAS targets)
# Targets: sim io render linsys opt lmi fit run sweep, core (all of src/ but
# sweep), controllers, cameras; each is the pg_<name> library of this build.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(pg_package MujocoPlayground)
set(pg_libraries pg_sim pg_io pg_render pg_linsys pg_opt pg_lmi pg_fit pg_run
    pg_sweep pg_core pg_controllers pg_cameras)
foreach(lib ${pg_libraries})
  string(REGEX REPLACE "^pg_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
  add_library(${pg_package}::${short} ALIAS ${lib})
endforeach()

# headers keep their paths (#include "src/sim/simulation.h") under
# include/mujoco_playground; models go where the programs look for them
set(pg_include_dir ${CMAKE_INSTALL_INCLUDEDIR}/${PG_DATA_SUBDIR})
if(NOT CMAKE_INSTALL_BINDIR STREQUAL "bin" OR
   NOT CMAKE_INSTALL_DATADIR STREQUAL "share")
  message(WARNING "installed programs look for their models at "
          "../share/${PG_DATA_SUBDIR}/mjcf beside them (src/sim/model.h); "
          "with CMAKE_INSTALL_BINDIR=${CMAKE_INSTALL_BINDIR} and "
          "CMAKE_INSTALL_DATADIR=${CMAKE_INSTALL_DATADIR} they need PG_MJCF_DIR")
endif()
set(pg_mjcf_dir ${CMAKE_INSTALL_DATADIR}/${PG_DATA_SUBDIR}/mjcf)
set(pg_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/${pg_package})

install(TARGETS ${pg_libraries} EXPORT ${pg_package}Targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        INCLUDES DESTINATION ${pg_include_dir})
install(DIRECTORY src controllers cameras DESTINATION ${pg_include_dir}
        COMPONENT Development FILES_MATCHING PATTERN "*.h")
install(DIRECTORY mjcf/ DESTINATION ${pg_mjcf_dir} COMPONENT Runtime
        FILES_MATCHING PATTERN "*.xml")
install(TARGETS ${PG_EXPERIMENTS} cf_firmware_replay sweep
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)

install(EXPORT ${pg_package}Targets NAMESPACE ${pg_package}::
        DESTINATION ${pg_config_dir} COMPONENT Development)
configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/${pg_package}Config.cmake.in
  ${PROJECT_BINARY_DIR}/${pg_package}Config.cmake
  INSTALL_DESTINATION ${pg_config_dir}
  PATH_VARS pg_mjcf_dir)
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/${pg_package}ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/${pg_package}Config.cmake
              ${PROJECT_BINARY_DIR}/${pg_package}ConfigVersion.cmake
        DESTINATION ${pg_config_dir} COMPONENT Development)
