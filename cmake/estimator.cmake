# Ball-state estimation: the fit of the ball's flight to the camera
# measurements and the prediction of its crossing of the catch plane.
# Included from the top-level CMakeLists.txt.
#
# It reuses the simulator's impact model (resolve_table_contact, in the math
# layer ndacatch_core) so that prediction and simulation share one bounce.
add_library(ndacatch_estimation STATIC ${PROJECT_SOURCE_DIR}/cpp/src/ball_estimator.cpp)
target_link_libraries(ndacatch_estimation PUBLIC ndacatch_core)
target_compile_options(ndacatch_estimation PRIVATE -Wall -Wextra)

if(NDACATCH_BUILD_TESTS)
  enable_testing()  # harmless if the top level did it already; needed if this comes first
  find_package(GTest QUIET)
  ndacatch_require(GTest_FOUND libgtest-dev "GoogleTest")
  include(GoogleTest)
  add_executable(ndacatch_estimator_tests ${PROJECT_SOURCE_DIR}/tests/cpp/test_ball_estimator.cpp)
  target_link_libraries(ndacatch_estimator_tests PRIVATE ndacatch_estimation GTest::gtest_main)
  target_compile_options(ndacatch_estimator_tests PRIVATE -Wall -Wextra)
  set_target_properties(ndacatch_estimator_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/cpp)
  gtest_discover_tests(ndacatch_estimator_tests DISCOVERY_TIMEOUT 60)
endif()
