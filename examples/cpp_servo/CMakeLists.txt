# An out-of-tree project on the installed vsgrasp package:
#   cmake --install build --prefix P   (in vsgrasp's tree)
#   cmake -S examples/cpp_servo -B ex -DCMAKE_PREFIX_PATH=P && cmake --build ex
#   ex/p_servo run --controller p_servo --scenario P/share/vsgrasp/assets/scenarios/paper.yaml
cmake_minimum_required(VERSION 3.25)
project(p_servo LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(vsgrasp 0.9 REQUIRED)
add_executable(p_servo p_servo.cpp)
target_link_libraries(p_servo PRIVATE vsgrasp::vsgrasp)
