cmake_minimum_required(VERSION 3.18)
project(pbound CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(CGAL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Boost REQUIRED)
find_library(GMPXX_LIB gmpxx REQUIRED)
find_library(GMP_LIB gmp REQUIRED)
find_library(MPFR_LIB mpfr REQUIRED)  # directed-rounding rational powers (model/interval.cpp)

# Every source under src/ (except the CLI entry point) goes into one library, so that
# adding a file needs no edit here. CGAL is confined to the files that include it.
file(GLOB_RECURSE PBOUND_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/certify/*.cpp
  ${CMAKE_SOURCE_DIR}/src/model/*.cpp
  ${CMAKE_SOURCE_DIR}/src/optimize/*.cpp)
add_library(pbound_core STATIC ${PBOUND_SOURCES})
target_include_directories(pbound_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(pbound_core PRIVATE -Wall -Wextra -frounding-math)
target_link_libraries(pbound_core PUBLIC
  CGAL::CGAL Eigen3::Eigen NLopt::nlopt PkgConfig::IPOPT
  nlohmann_json::nlohmann_json fmt::fmt Boost::boost ${GMPXX_LIB} ${MPFR_LIB} ${GMP_LIB})

file(GLOB PBOUND_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(pbound ${PBOUND_CLI_SOURCES})
target_link_libraries(pbound PRIVATE pbound_core CLI11::CLI11)
target_compile_options(pbound PRIVATE -Wall -Wextra)

enable_testing()
file(GLOB PBOUND_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
add_executable(pbound_tests ${PBOUND_TEST_SOURCES})
target_link_libraries(pbound_tests PRIVATE pbound_core GTest::gtest GTest::gtest_main)
target_compile_options(pbound_tests PRIVATE -Wall -Wextra)
target_compile_definitions(pbound_tests PRIVATE
  PBOUND_BINARY="$<TARGET_FILE:pbound>"
  PBOUND_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(pbound_tests pbound)
include(GoogleTest)
gtest_discover_tests(pbound_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

file(GLOB PBOUND_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/benchmarks/*.cpp)
if(PBOUND_BENCH_SOURCES)
  add_executable(pbound_bench ${PBOUND_BENCH_SOURCES})
  target_link_libraries(pbound_bench PRIVATE pbound_core benchmark::benchmark)
  target_compile_definitions(pbound_bench PRIVATE
    PBOUND_BINARY="$<TARGET_FILE:pbound>"
    PBOUND_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(pbound_bench pbound)
endif()
