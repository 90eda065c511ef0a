find_package(GTest 1.10 QUIET)
ndacatch_require(GTest_FOUND libgtest-dev "GoogleTest 1.10 or newer")
include(GoogleTest)

add_executable(ndacatch_core_tests
  test_contact.cpp
  test_seed001_example.cpp
  test_grasp_properties.cpp
  test_manipulability.cpp
)
target_link_libraries(ndacatch_core_tests PRIVATE ndacatch_core GTest::gtest_main)
gtest_discover_tests(ndacatch_core_tests DISCOVERY_TIMEOUT 60)

add_executable(ndacatch_kinematics_tests test_hand_model.cpp test_catch_planner.cpp)
target_link_libraries(ndacatch_kinematics_tests PRIVATE ndacatch_planning GTest::gtest_main)
target_compile_definitions(ndacatch_kinematics_tests PRIVATE
  NDA_HAND_URDF="${PROJECT_SOURCE_DIR}/python/ndacatch/data/nda_hand.urdf")
gtest_discover_tests(ndacatch_kinematics_tests DISCOVERY_TIMEOUT 60)

add_executable(ndacatch_sim_tests test_world.cpp)
target_link_libraries(ndacatch_sim_tests PRIVATE ndacatch_sim GTest::gtest_main)
target_compile_definitions(ndacatch_sim_tests PRIVATE
  NDA_HAND_URDF="${PROJECT_SOURCE_DIR}/python/ndacatch/data/nda_hand.urdf")
gtest_discover_tests(ndacatch_sim_tests DISCOVERY_TIMEOUT 60)

add_executable(ndacatch_vision_tests test_vision.cpp)
target_link_libraries(ndacatch_vision_tests PRIVATE ndacatch_vision GTest::gtest_main)
gtest_discover_tests(ndacatch_vision_tests DISCOVERY_TIMEOUT 60)

add_executable(ndacatch_trial_tests test_trial.cpp)
target_link_libraries(ndacatch_trial_tests PRIVATE ndacatch_trial GTest::gtest_main)
target_compile_definitions(ndacatch_trial_tests PRIVATE
  NDA_HAND_URDF="${PROJECT_SOURCE_DIR}/python/ndacatch/data/nda_hand.urdf"
  PAPER_TOML="${PROJECT_SOURCE_DIR}/python/ndacatch/data/scenarios/paper.toml")
gtest_discover_tests(ndacatch_trial_tests DISCOVERY_TIMEOUT 120)

add_executable(ndacatch_arm_tests test_arm_hand.cpp)
target_link_libraries(ndacatch_arm_tests PRIVATE ndacatch_sim GTest::gtest_main)
target_compile_definitions(ndacatch_arm_tests PRIVATE
  NDA_HAND_URDF="${PROJECT_SOURCE_DIR}/python/ndacatch/data/nda_hand.urdf"
  NDA_ARM_URDF="${PROJECT_SOURCE_DIR}/python/ndacatch/data/nda_arm.urdf")
gtest_discover_tests(ndacatch_arm_tests DISCOVERY_TIMEOUT 60)
