cmake_minimum_required(VERSION 3.20)
project(ndacatch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static layers link into the Python module
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(NDACATCH_BUILD_TESTS "Build the GoogleTest suite and register pytest with ctest" OFF)
if(DEFINED SKBUILD)  # scikit-build-core sets it when pip builds the wheel
  set(_ndacatch_python_default ON)
else()
  set(_ndacatch_python_default OFF)
endif()
option(NDACATCH_BUILD_PYTHON "Build the pybind11 module" ${_ndacatch_python_default})
option(NDACATCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NDACATCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/require.cmake)
find_package(Eigen3 3.4 QUIET NO_MODULE)
ndacatch_require(Eigen3_FOUND libeigen3-dev "Eigen 3.4")

# --- math layer: Eigen only -------------------------------------------------
add_library(ndacatch_core STATIC
  cpp/src/check.cpp
  cpp/src/contact.cpp
  cpp/src/grasp_matrix.cpp
  cpp/src/jacobian.cpp
  cpp/src/subspace.cpp
  cpp/src/grasp_properties.cpp
  cpp/src/manipulability.cpp
  cpp/src/table_bounce.cpp
)
target_include_directories(ndacatch_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include)
target_link_libraries(ndacatch_core PUBLIC Eigen3::Eigen)
target_compile_options(ndacatch_core PRIVATE -Wall -Wextra -Wpedantic)

# --- kinematics + planning: math, urdfdom, NLopt -----------------------------------
# Debian's urdfdom config is usable but the plain find_* is enough and robust.
find_path(URDFDOM_INCLUDE_DIR urdf_parser/urdf_parser.h PATH_SUFFIXES urdfdom)
ndacatch_require(URDFDOM_INCLUDE_DIR liburdfdom-dev "urdfdom (urdf_parser/urdf_parser.h)")
find_path(URDFDOM_HEADERS_INCLUDE_DIR urdf_model/model.h PATH_SUFFIXES urdfdom_headers)
ndacatch_require(URDFDOM_HEADERS_INCLUDE_DIR liburdfdom-headers-dev "urdfdom_headers (urdf_model/model.h)")
find_library(URDFDOM_MODEL_LIBRARY urdfdom_model)
ndacatch_require(URDFDOM_MODEL_LIBRARY liburdfdom-dev "the urdfdom_model library")
find_library(CONSOLE_BRIDGE_LIBRARY console_bridge)
ndacatch_require(CONSOLE_BRIDGE_LIBRARY libconsole-bridge-dev "the console_bridge library")
find_path(NLOPT_INCLUDE_DIR nlopt.hpp)
ndacatch_require(NLOPT_INCLUDE_DIR libnlopt-cxx-dev "NLopt's C++ header nlopt.hpp")
find_library(NLOPT_CXX_LIBRARY nlopt_cxx)
ndacatch_require(NLOPT_CXX_LIBRARY libnlopt-cxx-dev "the nlopt_cxx library")

add_library(ndacatch_kinematics STATIC
  cpp/src/hand_model.cpp
  cpp/src/fingertip_ik.cpp
  cpp/src/hand_collision.cpp
)
target_include_directories(ndacatch_kinematics SYSTEM PRIVATE ${URDFDOM_INCLUDE_DIR} ${URDFDOM_HEADERS_INCLUDE_DIR})
target_link_libraries(ndacatch_kinematics PUBLIC ndacatch_core PRIVATE ${URDFDOM_MODEL_LIBRARY} ${CONSOLE_BRIDGE_LIBRARY})
target_compile_options(ndacatch_kinematics PRIVATE -Wall -Wextra)

add_library(ndacatch_planning STATIC cpp/src/catch_planner.cpp)
target_include_directories(ndacatch_planning SYSTEM PRIVATE ${NLOPT_INCLUDE_DIR})
target_link_libraries(ndacatch_planning PUBLIC ndacatch_kinematics PRIVATE ${NLOPT_CXX_LIBRARY})
target_compile_options(ndacatch_planning PRIVATE -Wall -Wextra)

# --- sim: kinematics, Bullet (Debian's double-precision build) -------------------------
find_package(PkgConfig QUIET)
ndacatch_require(PKG_CONFIG_FOUND pkg-config "pkg-config")
# The prefix must not be BULLET: a later FindBullet would mix the float and double builds.
pkg_check_modules(BT64 QUIET IMPORTED_TARGET bullet-float64)
ndacatch_require(BT64_FOUND libbullet-dev "Bullet's double-precision build (bullet-float64.pc)")
add_library(ndacatch_sim STATIC cpp/src/actuator.cpp cpp/src/world.cpp)
target_link_libraries(ndacatch_sim PUBLIC ndacatch_kinematics PRIVATE PkgConfig::BT64)
target_compile_options(ndacatch_sim PRIVATE -Wall -Wextra)

# --- estimation: the ball-state estimator (math, the sim layer's impact model) ---------
include(cmake/estimator.cmake)

# --- vision: math, OpenCV core + imgproc (Debian's lean pair has no CMake config) ----
include(cmake/vision.cmake)

# --- control + trial: everything above, toml++ for scenarios ---------------------------
find_package(tomlplusplus 3 CONFIG QUIET)
if(NOT tomlplusplus_FOUND)
  pkg_check_modules(TOMLPP QUIET IMPORTED_TARGET tomlplusplus)
  ndacatch_require(TOMLPP_FOUND libtomlplusplus-dev "toml++ (tomlplusplus)")
  add_library(tomlplusplus::tomlplusplus ALIAS PkgConfig::TOMLPP)
endif()
add_library(ndacatch_trial STATIC
  cpp/src/scenario.cpp
  cpp/src/phase_controller.cpp
  cpp/src/world_scene.cpp
  cpp/src/trial.cpp
)
target_link_libraries(ndacatch_trial PUBLIC ndacatch_planning ndacatch_sim ndacatch_vision ndacatch_estimation
                      PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(ndacatch_trial PRIVATE -Wall -Wextra)

# --- apps ---------------------------------------------------------------------
add_executable(ndacatch_run apps/ndacatch_run.cpp)
target_link_libraries(ndacatch_run PRIVATE ndacatch_trial)

add_executable(ndacatch_bench_prediction bench/bench_prediction.cpp)
target_link_libraries(ndacatch_bench_prediction PRIVATE ndacatch_trial)

add_executable(ndacatch_bench_core bench/bench_core.cpp)
target_link_libraries(ndacatch_bench_core PRIVATE ndacatch_planning ndacatch_sim)

# --- Python module --------------------------------------------------------------
if(NDACATCH_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 3.0 CONFIG REQUIRED)
  pybind11_add_module(_core MODULE
    bindings/module.cpp
    bindings/convert.cpp
    bindings/bind_contact.cpp
    bindings/bind_grasp_matrix.cpp
    bindings/bind_jacobian.cpp
    bindings/bind_grasp_properties.cpp
    bindings/bind_manipulability.cpp
    bindings/bind_hand_model.cpp
    bindings/bind_catch_planner.cpp
    bindings/bind_world.cpp
    bindings/bind_vision.cpp
    bindings/bind_trial.cpp
  )
  target_link_libraries(_core PRIVATE ndacatch_trial)
  target_compile_definitions(_core PRIVATE NDACATCH_VERSION="${PROJECT_VERSION}")
  install(TARGETS _core LIBRARY DESTINATION ndacatch)
  install(TARGETS ndacatch_bench_core ndacatch_bench_vision ndacatch_run RUNTIME DESTINATION ndacatch/bin)
endif()

# --- tests ----------------------------------------------------------------------
if(NDACATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
