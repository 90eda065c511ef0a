# Vision layer: camera model, analytic renderer, blob tracker, triangulation.
# Included from the top-level CMakeLists.txt.
#
# Debian's lean OpenCV pair (libopencv-core-dev + libopencv-imgproc-dev) ships
# no CMake config and no .pc file, so find the header and the two libraries
# directly; only opencv2/core.hpp and opencv2/imgproc.hpp are used.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
ndacatch_require(OPENCV_INCLUDE_DIR libopencv-core-dev "OpenCV's headers (opencv2/core.hpp)")
find_library(OPENCV_CORE_LIBRARY opencv_core)
ndacatch_require(OPENCV_CORE_LIBRARY libopencv-core-dev "the opencv_core library")
find_library(OPENCV_IMGPROC_LIBRARY opencv_imgproc)
ndacatch_require(OPENCV_IMGPROC_LIBRARY libopencv-imgproc-dev "the opencv_imgproc library")

add_library(ndacatch_vision STATIC
  ${PROJECT_SOURCE_DIR}/cpp/src/camera.cpp
  ${PROJECT_SOURCE_DIR}/cpp/src/render.cpp
  ${PROJECT_SOURCE_DIR}/cpp/src/blob_tracker.cpp
  ${PROJECT_SOURCE_DIR}/cpp/src/triangulation.cpp
)
target_include_directories(ndacatch_vision SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
# OpenCV stays out of the public headers (the tracker uses a pimpl), so it is
# a private dependency; CMake still adds the libraries to consumers' link lines.
target_link_libraries(ndacatch_vision PUBLIC ndacatch_core PRIVATE ${OPENCV_IMGPROC_LIBRARY} ${OPENCV_CORE_LIBRARY})
target_compile_options(ndacatch_vision PRIVATE -Wall -Wextra)

# Per-frame render and track timings (JSON); a figure, not a pass/fail test.
add_executable(ndacatch_bench_vision ${PROJECT_SOURCE_DIR}/bench/bench_vision.cpp)
target_link_libraries(ndacatch_bench_vision PRIVATE ndacatch_vision)
target_compile_options(ndacatch_bench_vision PRIVATE -Wall -Wextra)

