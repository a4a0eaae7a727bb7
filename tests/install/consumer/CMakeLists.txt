# A project of someone else's that builds on the installed Graspbox (tests/install/check_consumer.sh).
cmake_minimum_required(VERSION 3.22)
project(graspbox_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Graspbox 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE graspbox::core)
