cmake_minimum_required(VERSION 3.25)
project(vsgrasp VERSION 0.9.0 LANGUAGES CXX)

# One library target per folder (docs/design.md §2); unit tests sit beside the code in <folder>/test,
# cross-module tests and benchmarks in tests/.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# every library also goes into the shared libvsgrasp.so (the installed package) and the Python module
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# Determinism (same scenario + seed -> bit-identical trajectory) and the goldens need IEEE arithmetic:
# refuse flags that let the compiler reassociate or drop NaN/Inf handling.
foreach(flags_var CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO CMAKE_CXX_FLAGS_DEBUG)
  if("${${flags_var}}" MATCHES "(-ffast-math|-Ofast|-funsafe-math-optimizations|-ffinite-math-only|-fassociative-math)")
    message(FATAL_ERROR "${flags_var} contains '${CMAKE_MATCH_1}': vsgrasp's results must be bit-reproducible "
                        "and its tests compare against goldens; build without it")
  endif()
endforeach()

# Sanitizer build (docs/testing.md): -DVSGRASP_SANITIZE=address,undefined instruments every target; the first
# finding aborts the program. -DVSGRASP_FUZZ=ON (clang) adds libFuzzer's coverage and the fuzz targets of
# tests/fuzz. scripts/sanitize.sh configures both into build-sanitize/.
set(VSGRASP_SANITIZE "" CACHE STRING "sanitizers for every target, e.g. address,undefined (empty: none)")
option(VSGRASP_FUZZ "build the libFuzzer targets of tests/fuzz (clang only)" OFF)
option(VSGRASP_BENCHMARKS "build the benchmark programs of tests/bench" ON)
option(VSGRASP_SHARED_LIBRARY "build libvsgrasp.so (the installed package; the Python module needs it)" ON)
if(VSGRASP_SANITIZE)
  add_compile_options(-fsanitize=${VSGRASP_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${VSGRASP_SANITIZE})
endif()
if(VSGRASP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VSGRASP_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

# Debian's libopencv-*-dev module packages ship no CMake config (that is in the full libopencv-dev): link
# the modules we use directly.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs calib3d)
  find_library(OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
endforeach()
add_library(vsgrasp_opencv INTERFACE)
target_include_directories(vsgrasp_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(vsgrasp_opencv INTERFACE ${OPENCV_core_LIBRARY} ${OPENCV_imgproc_LIBRARY}
                                               ${OPENCV_imgcodecs_LIBRARY} ${OPENCV_calib3d_LIBRARY})

# Where the assets live, for tests and the CLI's defaults.
set(VSGRASP_ASSETS_DIR "${CMAKE_SOURCE_DIR}/assets")
add_compile_definitions(VSGRASP_ASSETS_DIR="${VSGRASP_ASSETS_DIR}" VSGRASP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                        VSGRASP_VERSION="${PROJECT_VERSION}")
# the source commit of the build (vsgrasp --version, manifests): rewritten at every build when it changed
set(VSGRASP_BUILD_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(build_commit BYPRODUCTS ${VSGRASP_BUILD_COMMIT_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${VSGRASP_BUILD_COMMIT_SOURCE}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_build_commit.cmake VERBATIM)

# The Python module (pybind11 and numpy from Debian; docs/api.md). Debian's interpreter, not one on PATH
# that has no pybind11.
option(VSGRASP_PYTHON "build the Python module (python/)" ON)
if(VSGRASP_PYTHON AND NOT VSGRASP_SHARED_LIBRARY)
  message(FATAL_ERROR "VSGRASP_PYTHON needs VSGRASP_SHARED_LIBRARY (the module links libvsgrasp.so)")
endif()
if(VSGRASP_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()

enable_testing()
include(GoogleTest)

# vsgrasp_add_unit_tests(NAME LIBS... SOURCES... [SLOW gtest-filter]) — one gtest executable per folder. Its
# tests are labelled `fast` (`bash scripts/test.sh --fast`, the edit–build–test loop) except those the SLOW
# filter names (`Suite.Test:Suite.*`), labelled `slow`; `bash scripts/test.sh` runs every label (CI).
function(vsgrasp_add_unit_tests name)
  cmake_parse_arguments(ARG "" "SLOW" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  if(ARG_SLOW)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                         TEST_FILTER "-${ARG_SLOW}" PROPERTIES LABELS fast)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                         TEST_FILTER "${ARG_SLOW}" PROPERTIES LABELS slow)
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS fast)
  endif()
endfunction()

# The include rules (docs/architecture.md): vsgrasp_include_rule(FOLDER ALLOWED <folders> FORBID <system
# header prefixes>). A folder may include its own headers and those of the folders it is allowed (and theirs);
# runs/ rooms get theirs from vsgrasp_room(). The include check at the end fails the build on any other.
function(vsgrasp_include_rule folder)
  cmake_parse_arguments(ARG "" "" "ALLOWED;FORBID" ${ARGN})
  string(REPLACE ";" "," allowed "${ARG_ALLOWED}")
  string(REPLACE ";" "," forbidden "${ARG_FORBID}")
  set_property(GLOBAL APPEND PROPERTY VSGRASP_INCLUDE_RULES "${folder}|${allowed}|${forbidden}")
endfunction()
set(VSGRASP_MODULES common learning perception sim control)
set(no_simulator btBullet Bullet LinearMath/ EGL/ GL/)
vsgrasp_include_rule(common FORBID ${no_simulator} opencv2/ yaml-cpp/)
vsgrasp_include_rule(learning ALLOWED common FORBID ${no_simulator} opencv2/)
vsgrasp_include_rule(perception ALLOWED common FORBID ${no_simulator})
vsgrasp_include_rule(sim ALLOWED common)
vsgrasp_include_rule(control ALLOWED common perception learning FORBID btBullet Bullet LinearMath/)
set(VSGRASP_INCLUDE_CHECK_SCRIPT ${CMAKE_SOURCE_DIR}/tests/architecture/check_includes.cmake)
set(VSGRASP_INCLUDE_CHECK ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DRULES=${CMAKE_BINARY_DIR}/include_rules.txt
    -P ${VSGRASP_INCLUDE_CHECK_SCRIPT})

# VSGRASP_SKIP_MODULES: a list of module folders to leave out (for work on one module at a time).
set(VSGRASP_SKIP_MODULES "" CACHE STRING "module folders to leave out of the build")
add_subdirectory(common)  # always: every module may use it
foreach(module learning sim perception control runs python tests)
  if(NOT module IN_LIST VSGRASP_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()

# the include check: a build step (the build fails on an include against the rules) and a test
get_property(include_rules GLOBAL PROPERTY VSGRASP_INCLUDE_RULES)
string(REPLACE ";" "\n" include_rules "${include_rules}")
file(WRITE ${CMAKE_BINARY_DIR}/include_rules.txt "${include_rules}\n")
add_custom_target(include_check ALL COMMAND ${VSGRASP_INCLUDE_CHECK} VERBATIM)

if(VSGRASP_SHARED_LIBRARY)
  include(cmake/package.cmake)  # cmake --install: libvsgrasp.so, the headers, find_package(vsgrasp)
endif()
