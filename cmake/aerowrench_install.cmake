# cmake --install <build> [--prefix DIR] lays out
#   bin/aerowrench
#   lib/libaerowrench_{control,sim,runtime,experiment}.a
#   lib/cmake/aerowrench/aerowrench{Config,ConfigVersion,Targets,Targets-<config>}.cmake
#   include/aerowrench/{check,control,sim,runtime,experiment}/**.hpp
#   include/aerowrench/aerowrench/version.hpp
#   share/aerowrench/{urdf,meshes,experiments,scripts,docs}
# A consumer writes find_package(aerowrench) and links aerowrench::experiment (or ::runtime,
# ::sim, ::control); its sources include "experiment/runner.hpp" as ours do. The installed
# executable finds share/aerowrench from its own location (src/experiment/data_dir.hpp).
include(CMakePackageConfigHelpers)

set(AEROWRENCH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/aerowrench)
set(AEROWRENCH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/aerowrench)

set(aerowrench_layers check control sim runtime experiment)
foreach(layer ${aerowrench_layers})
  set_target_properties(aerowrench_${layer} PROPERTIES EXPORT_NAME ${layer})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/${layer}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerowrench/${layer}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
list(TRANSFORM aerowrench_layers PREPEND aerowrench_ OUTPUT_VARIABLE aerowrench_libraries)
install(TARGETS ${aerowrench_libraries} EXPORT aerowrenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/aerowrench/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerowrench/aerowrench)
install(TARGETS aerowrench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(EXPORT aerowrenchTargets NAMESPACE aerowrench:: DESTINATION ${AEROWRENCH_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/aerowrenchConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/aerowrenchConfig.cmake
                              INSTALL_DESTINATION ${AEROWRENCH_INSTALL_CMAKEDIR}
                              PATH_VARS AEROWRENCH_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/aerowrenchConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/aerowrenchConfig.cmake
              ${PROJECT_BINARY_DIR}/aerowrenchConfigVersion.cmake
        DESTINATION ${AEROWRENCH_INSTALL_CMAKEDIR})

# Data: URDFs and their vehicle files, meshes (the URDFs name ../meshes/), scenarios (they name
# ../../urdf/), the plot scripts the executable runs, the docs. The other scripts build and test
# the source tree and stay there.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/urdf ${PROJECT_SOURCE_DIR}/meshes ${PROJECT_SOURCE_DIR}/web
                  ${PROJECT_SOURCE_DIR}/experiments ${PROJECT_SOURCE_DIR}/docs
        DESTINATION ${AEROWRENCH_INSTALL_DATADIR})
file(GLOB aerowrench_plot_scripts ${PROJECT_SOURCE_DIR}/scripts/plot_*.py)
install(PROGRAMS ${aerowrench_plot_scripts} DESTINATION ${AEROWRENCH_INSTALL_DATADIR}/scripts)
