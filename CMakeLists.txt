cmake_minimum_required(VERSION 3.25)
project(VeloBench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Build types: Release (benchmarks), Debug (plain), Asan (Debug + AddressSanitizer + UBSan).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_ASAN "-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
set(CMAKE_EXE_LINKER_FLAGS_ASAN "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "-fsanitize=address,undefined")
# Fuzz (clang only, with VELOBENCH_FUZZ=ON; scripts/fuzz): the libraries instrumented for libFuzzer,
# AddressSanitizer and UBSan with float-cast-overflow (which GCC's UBSan cannot check).
# With VELOBENCH_FUZZ_COVERAGE, source-based coverage instead of the sanitizers (scripts/fuzz-coverage).
option(VELOBENCH_FUZZ_COVERAGE "Fuzz build with clang's source-based coverage instead of the sanitizers" OFF)
if(VELOBENCH_FUZZ_COVERAGE)
  set(CMAKE_CXX_FLAGS_FUZZ "-O1 -g -fsanitize=fuzzer-no-link -fprofile-instr-generate -fcoverage-mapping")
  set(CMAKE_EXE_LINKER_FLAGS_FUZZ "-fprofile-instr-generate")
else()
  set(CMAKE_CXX_FLAGS_FUZZ "-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-sanitize-recover=all")
  set(CMAKE_EXE_LINKER_FLAGS_FUZZ "-fsanitize=address,undefined,float-cast-overflow")
endif()
# Tsan: ThreadSanitizer, for the multi-threaded run and matrix (scripts/test).
set(CMAKE_CXX_FLAGS_TSAN "-O1 -g -fno-omit-frame-pointer -fsanitize=thread")
set(CMAKE_EXE_LINKER_FLAGS_TSAN "-fsanitize=thread")

add_compile_options(-Wall -Wextra)

option(VELOBENCH_SCALAR_AUTOVEC "Let the compiler auto-vectorise the scalar backend" OFF)
option(VELOBENCH_FUZZ "Build the libFuzzer targets of fuzz/ (clang, CMAKE_BUILD_TYPE=Fuzz; scripts/fuzz)" OFF)
include(CTest)

include(cmake/Dependencies.cmake)
include(cmake/Layers.cmake)
include(cmake/Backends.cmake)

# Bottom to top: each folder's library may use only those below it (cmake/Layers.cmake).
add_subdirectory(events)
add_subdirectory(kernels)
add_subdirectory(reco)
add_subdirectory(validation)
add_subdirectory(topology)
add_subdirectory(harness)
velobench_check_layers()

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(VELOBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()
