# A user's project: finds legkit either installed (find_package) or as a
# subdirectory, and checks that legkit's own tests and their dependencies
# do not come along.
cmake_minimum_required(VERSION 3.25)
project(legkit_consumer LANGUAGES CXX)
set(LEGKIT_SOURCE_DIR "" CACHE PATH "legkit's source tree: use add_subdirectory instead of find_package")
if(LEGKIT_SOURCE_DIR)
  add_subdirectory(${LEGKIT_SOURCE_DIR} legkit)
else()
  find_package(legkit 0.1 REQUIRED)
endif()
foreach(t legkit_doctest_main legkit_bench legkit_warnings kinematics_demo)
  if(TARGET ${t})
    message(FATAL_ERROR "legkit leaked its own target ${t} into a user's build")
  endif()
endforeach()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE legkit::legkit)
