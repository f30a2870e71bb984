cmake_minimum_required(VERSION 3.25)
project(relief VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RELIEF_WERROR "Treat warnings as errors" OFF)
option(RELIEF_BUILD_TESTS "Build the test suite" ON)
option(RELIEF_BUILD_VIEWER "Build the GLFW + Dear ImGui viewer" ON)
option(RELIEF_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; the fuzz preset)" OFF)
option(RELIEF_SIMD_ALL_TARGETS
       "Compile the SIMD noise for every instruction set the compiler can target (OFF: the baseline alone, for builds that never dispatch, such as the fuzzers')" ON)

# Reproducible floats on every compiler and target: no fusing of a product and a sum into one FMA (GCC
# fuses by default in C++ wherever the target has FMA, as the SIMD kernels' targets do), so the scalar
# reference, the SIMD path and the GPU shaders round the same operations the same way.
add_compile_options(-ffp-contract=off)

# Warnings apply to our targets only, through this interface library.
add_library(relief_warnings INTERFACE)
target_compile_options(relief_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion
  $<$<BOOL:${RELIEF_WERROR}>:-Werror>
  # GCC 12 at -O3 reports impossible overlaps inside std::string concatenation (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # Clang's -Wdouble-promotion also flags exact float-to-double conversions of arguments and of double{f};
  # gcc flags only promotions inside arithmetic and variadic calls, and every CI run builds with both.
  $<$<CXX_COMPILER_ID:Clang>:-Wno-double-promotion>)
# Tests and benchmarks index and mix number types freely: they keep the strict set minus conversions.
add_library(relief_test_warnings INTERFACE)
target_compile_options(relief_test_warnings INTERFACE -Wall -Wextra -Wshadow $<$<BOOL:${RELIEF_WERROR}>:-Werror>
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(hwy 1.0 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)

include(cmake/EmbedShaders.cmake)

add_subdirectory(src/relief/core)
add_subdirectory(src/relief/noise)
add_subdirectory(src/relief/terrain)
add_subdirectory(src/relief/vegetation)
add_subdirectory(src/relief/io)
add_subdirectory(src/relief/gl)
add_subdirectory(src/relief/render)
add_subdirectory(app)

if(RELIEF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
