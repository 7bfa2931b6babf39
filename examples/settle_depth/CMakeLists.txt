# A project outside this repository's build: it finds the installed package.
#   cmake -S examples/settle_depth -B /tmp/settle -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.25)
project(settle_depth LANGUAGES CXX)

find_package(SmcDepthControl 0.1 REQUIRED)

add_executable(settle_depth main.cc)
target_link_libraries(settle_depth PRIVATE smc::design smc::steady_state smc::simulate
                      smc::models)
