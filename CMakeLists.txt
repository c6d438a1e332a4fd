cmake_minimum_required(VERSION 3.25)
project(windloads VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WINDLOADS_WERROR "Treat warnings as errors" ON)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(WINDLOADS_WERROR)
  add_compile_options(-Werror)
endif()

# Every dependency comes from Debian's packages (launch_scripts/setup.sh installs them).
find_package(CycloneDDS REQUIRED)   # cyclonedds-dev, cyclonedds-tools (idlc): used by the DDS layer
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Python3 COMPONENTS Interpreter)

# The physics: no DDS, no files, no YAML.
add_library(windloads_aero
  src/aero/indicial_function.cpp
  src/aero/exact_memory.cpp
  src/aero/truncated_sum.cpp
  src/aero/static_coefficients.cpp
  src/aero/section_model.cpp
  src/aero/flutter_derivatives.cpp
  src/aero/thin_airfoil.cpp)
target_include_directories(windloads_aero PUBLIC src)

# YAML -> validated parameter structs.
add_library(windloads_config
  src/config/yaml_reader.cpp
  src/config/deck_loader.cpp)
target_link_libraries(windloads_config PUBLIC windloads_aero yaml-cpp)

# Validation experiments (pure, no files).
add_library(windloads_tools src/tools/forced_oscillation.cpp)
target_link_libraries(windloads_tools PUBLIC windloads_aero Eigen3::Eigen)

add_executable(windloads-validate src/tools/validate_main.cpp src/tools/published_results.cpp)
target_link_libraries(windloads-validate PRIVATE windloads_tools windloads_config)
target_compile_definitions(windloads-validate PRIVATE
  WINDLOADS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  WINDLOADS_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/src/tools/plot_validation.py")

add_executable(windloads-bench src/tools/bench_main.cpp)
target_link_libraries(windloads-bench PRIVATE windloads_config benchmark::benchmark)
target_compile_definitions(windloads-bench PRIVATE WINDLOADS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

enable_testing()
add_subdirectory(tests)
