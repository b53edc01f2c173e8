cmake_minimum_required(VERSION 3.25)
project(handover_console VERSION 0.1.0 LANGUAGES CXX)

# One build for the whole product: a library per folder, executables in build/bin.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(HANDOVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HANDOVER_WERROR "Treat warnings as errors" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
if(HANDOVER_WERROR)
  add_compile_options(-Werror)
endif()
if(HANDOVER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Multimedia Network Test LinguistTools)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d objdetect ml)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet only: mixing pkg-config's `bullet` and `bullet-float64` corrupts memory.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl opengl)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)

# Where shipped data lives; tools and tests find resources through this unless HANDOVER_RESOURCES is set.
# Defined only on the two files that read it: a global absolute-path define would make every
# object's command line differ between checkouts, so ccache could not share them.
set(HANDOVER_RESOURCE_DIR ${CMAKE_SOURCE_DIR}/resources)

# Third-party headers are not ours to fix: keep their warnings out of -Werror.
foreach(dep_target PkgConfig::BULLET PkgConfig::EGL)
  get_target_property(dep_includes ${dep_target} INTERFACE_INCLUDE_DIRECTORIES)
  if(dep_includes)
    set_target_properties(${dep_target} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${dep_includes}")
  endif()
endforeach()

enable_testing()

add_subdirectory(engine)
add_subdirectory(sim)
add_subdirectory(runner)
add_subdirectory(voice)
add_subdirectory(translations)
add_subdirectory(gui)
add_subdirectory(bench)
add_subdirectory(tests)
