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

include(cmake/dependencies.cmake)
include(cmake/layer.cmake)

# --- the layers, bottom up: each knows only the ones listed as its DEPS ---------
ndacatch_layer(util DEPS Eigen3::Eigen)                       # input checks
ndacatch_layer(grasp DEPS ndacatch_util                       # G, J, contact models, null spaces, sigma, quality
  PRIVATE_DEPS ${QHULL_R_LIBRARY} ${GLPK_LIBRARY} SYSTEM_INCLUDES ${QHULL_R_INCLUDE_DIR} ${GLPK_INCLUDE_DIR})
ndacatch_layer(kinematics DEPS ndacatch_grasp)                # hand model, IK, self-collision
ndacatch_layer(planning DEPS ndacatch_kinematics              # the catching-grasp table
  PRIVATE_DEPS ${NLOPT_CXX_LIBRARY} SYSTEM_INCLUDES ${NLOPT_INCLUDE_DIR})
ndacatch_layer(sim DEPS ndacatch_kinematics                   # the 1 kHz Bullet world, table bounce
  PRIVATE_DEPS PkgConfig::BT64)
# OpenCV stays out of the public headers (the tracker uses a pimpl): a private dependency.
ndacatch_layer(vision DEPS ndacatch_util                      # camera, renderer, tracker, triangulation
  PRIVATE_DEPS ${OPENCV_IMGPROC_LIBRARY} ${OPENCV_CORE_LIBRARY} SYSTEM_INCLUDES ${OPENCV_INCLUDE_DIR})
ndacatch_layer(estimation DEPS ndacatch_sim)                  # ball-state fit and prediction (the sim's bounce)
ndacatch_layer(control DEPS ndacatch_planning)                # the phase controller
ndacatch_layer(trial DEPS ndacatch_control ndacatch_sim ndacatch_vision ndacatch_estimation)
                                                              # scenario, one trial: sense, estimate, act, judge
ndacatch_layer(parsers DEPS ndacatch_trial                    # files -> models: URDF, scenario TOML
  PRIVATE_DEPS tomlplusplus::tomlplusplus ${URDFDOM_MODEL_LIBRARY} ${CONSOLE_BRIDGE_LIBRARY}
  SYSTEM_INCLUDES ${URDFDOM_INCLUDE_DIR} ${URDFDOM_HEADERS_INCLUDE_DIR})

# --- apps ---------------------------------------------------------------------
add_executable(ndacatch_run apps/ndacatch_run.cpp)
target_link_libraries(ndacatch_run PRIVATE ndacatch_parsers)

add_executable(ndacatch_bench_prediction bench/bench_prediction.cpp)
target_link_libraries(ndacatch_bench_prediction PRIVATE ndacatch_parsers)

add_executable(ndacatch_bench_core bench/bench_core.cpp)
target_link_libraries(ndacatch_bench_core PRIVATE ndacatch_planning ndacatch_sim ndacatch_parsers)

add_executable(ndacatch_bench_quality bench/bench_quality.cpp)
target_link_libraries(ndacatch_bench_quality PRIVATE ndacatch_grasp)

add_executable(ndacatch_bench_vision bench/bench_vision.cpp)
target_link_libraries(ndacatch_bench_vision PRIVATE ndacatch_vision)

add_executable(ndacatch_bench_pool bench/bench_pool.cpp)
target_link_libraries(ndacatch_bench_pool PRIVATE ndacatch_util)

# --- Python module --------------------------------------------------------------
if(NDACATCH_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 3.0 CONFIG REQUIRED)
  file(GLOB binding_sources CONFIGURE_DEPENDS bindings/*.cpp bindings/*/*.cpp)
  pybind11_add_module(_core MODULE ${binding_sources})
  target_include_directories(_core PRIVATE bindings)
  target_link_libraries(_core PRIVATE ndacatch_parsers)
  target_compile_definitions(_core PRIVATE NDACATCH_VERSION="${PROJECT_VERSION}")
  install(TARGETS _core LIBRARY DESTINATION ndacatch COMPONENT python)
  install(TARGETS ndacatch_run RUNTIME DESTINATION ndacatch/bin COMPONENT python)
endif()

include(cmake/install.cmake)

# --- tests ----------------------------------------------------------------------
if(NDACATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
  if(NOT NDACATCH_SANITIZE)  # the example links the installed layers without the sanitizer runtime
    add_test(NAME Examples.OneCatchAgainstTheInstalledLibrary
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                     -DWORK=${PROJECT_BINARY_DIR}/example-one-catch -DGENERATOR=${CMAKE_GENERATOR}
                     -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} -DCXX=${CMAKE_CXX_COMPILER}
                     -P ${PROJECT_SOURCE_DIR}/tests/examples/one_catch.cmake)
  endif()
endif()
