cmake_minimum_required(VERSION 3.25)
project(aerod VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

option(AEROD_WERROR "Treat warnings as errors" OFF)
option(AEROD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AEROD_BUILD_TESTS "Build the tests" ON)
option(AEROD_FUZZ "Build the libFuzzer targets (clang; with the sanitizers)" OFF)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)

# One warning set for every target of the project.
add_library(aerod_warnings INTERFACE)
target_compile_options(aerod_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion
  -Wstrict-prototypes -Wmissing-prototypes -Wformat=2 -Wvla -Wcast-qual
  -Wundef -Wnull-dereference)
if(AEROD_WERROR)
  target_compile_options(aerod_warnings INTERFACE -Werror)
endif()
if(AEROD_SANITIZE)
  target_compile_options(aerod_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(aerod_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(AEROD_FUZZ)
  # Coverage for the fuzzer in every object it reaches.
  target_compile_options(aerod_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

# Link-time optimisation in optimised builds: the core is one file per
# component, and the methods call the components' small functions once per
# Mach number and angle; without it none of those calls can be inlined.
include(CheckIPOSupported)
check_ipo_supported(RESULT AEROD_IPO OUTPUT AEROD_IPO_WHY LANGUAGES C)
if(AEROD_IPO AND CMAKE_BUILD_TYPE MATCHES "Release|RelWithDebInfo" AND NOT AEROD_FUZZ)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()

add_subdirectory(core)
add_subdirectory(server)
add_subdirectory(bench)

# The man page and the bash completion (bash-completion's directory for
# completions loaded on demand).
install(FILES docs/aerod.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES share/bash-completion/aerod
  DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/bash-completion/completions)
install(FILES LICENSE NOTICE CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(cmake/packaging.cmake)

if(AEROD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(AEROD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
