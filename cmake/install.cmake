# The C++ library as an installed package, for programs built against it:
#   .venv/bin/cmake --install build/py --prefix PREFIX --component dev
#   find_package(ndacatch CONFIG REQUIRED)   # with CMAKE_PREFIX_PATH=PREFIX
#   target_link_libraries(app PRIVATE ndacatch::ndacatch_parsers)   # or any layer
# The wheel takes only the "python" component (pyproject.toml install.components).
include(CMakePackageConfigHelpers)
set(NDACATCH_DATA_INSTALL_DIR share/ndacatch)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cpp/include/ndacatch DESTINATION include COMPONENT dev)
install(FILES ${PROJECT_SOURCE_DIR}/python/ndacatch/data/nda_hand.urdf ${PROJECT_SOURCE_DIR}/python/ndacatch/data/nda_arm.urdf
        DESTINATION ${NDACATCH_DATA_INSTALL_DIR} COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/ndacatch/data/scenarios DESTINATION ${NDACATCH_DATA_INSTALL_DIR} COMPONENT dev)
install(EXPORT ndacatchTargets NAMESPACE ndacatch:: DESTINATION lib/cmake/ndacatch COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ndacatchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ndacatchConfig.cmake INSTALL_DESTINATION lib/cmake/ndacatch PATH_VARS NDACATCH_DATA_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ndacatchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ndacatchConfig.cmake ${PROJECT_BINARY_DIR}/ndacatchConfigVersion.cmake
        DESTINATION lib/cmake/ndacatch COMPONENT dev)
