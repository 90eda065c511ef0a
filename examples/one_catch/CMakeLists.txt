# One catch in C++ against the installed ndacatch library:
#   .venv/bin/cmake --install build/py --prefix /tmp/nda --component dev
#   .venv/bin/cmake -S examples/one_catch -B /tmp/one_catch -DCMAKE_PREFIX_PATH=/tmp/nda
#   .venv/bin/cmake --build /tmp/one_catch && /tmp/one_catch/one_catch [SEED]
cmake_minimum_required(VERSION 3.20)
project(one_catch LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ndacatch 0.1 CONFIG REQUIRED)
add_executable(one_catch one_catch.cpp)
target_link_libraries(one_catch PRIVATE ndacatch::ndacatch_parsers)
target_compile_definitions(one_catch PRIVATE NDACATCH_DATA_DIR="${NDACATCH_DATA_DIR}")
