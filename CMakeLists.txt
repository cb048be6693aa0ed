cmake_minimum_required(VERSION 3.18)
project(seamnet VERSION 0.1.0 LANGUAGES CXX)

option(SEAMNET_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SEAMNET_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SEAMNET_BUILD_APPS "Build the seamnet command-line tool" ON)
option(SEAMNET_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(SEAMNET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3.9 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)

# --- seamnet_core: everything that does not need Torch ------------------------------------------
file(GLOB SEAMNET_CORE_SOURCES CONFIGURE_DEPENDS
  src/core/*.cpp src/geometry/*.cpp src/pattern/*.cpp src/io/*.cpp src/seams/*.cpp
  src/render/*.cpp src/raster/*.cpp src/features/*.cpp src/eval/*.cpp src/reconstruct/*.cpp
  src/baseline/*.cpp)
add_library(seamnet_core ${SEAMNET_CORE_SOURCES})
target_include_directories(seamnet_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seamnet_core PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen
  ${OpenCV_LIBS} Threads::Threads)
target_include_directories(seamnet_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(seamnet_core PRIVATE -Wall -Wextra)

# --- seamnet_nn: the networks, training and inference (LibTorch) --------------------------------
find_package(Torch REQUIRED)
file(GLOB SEAMNET_NN_SOURCES CONFIGURE_DEPENDS src/nn/*.cpp src/train/*.cpp src/predict/*.cpp)
add_library(seamnet_nn ${SEAMNET_NN_SOURCES})
target_include_directories(seamnet_nn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seamnet_nn PUBLIC seamnet_core ${TORCH_LIBRARIES})
target_compile_options(seamnet_nn PRIVATE -Wall -Wextra)

if(SEAMNET_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  file(GLOB SEAMNET_APP_SOURCES CONFIGURE_DEPENDS apps/seamnet/*.cpp)
  add_executable(seamnet ${SEAMNET_APP_SOURCES})
  target_link_libraries(seamnet PRIVATE seamnet_core seamnet_nn CLI11::CLI11)
  target_compile_options(seamnet PRIVATE -Wall -Wextra)
endif()

if(SEAMNET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SEAMNET_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
