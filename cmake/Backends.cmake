# The backends come from kernels/simd/Targets.h (the VELOBENCH_BACKEND_NAMES line), so the
# generated translation units and the table can never list different backends.
file(STRINGS ${PROJECT_SOURCE_DIR}/kernels/simd/Targets.h velobench_names_line REGEX "^#define VELOBENCH_BACKEND_NAMES ")
string(REGEX REPLACE "^#define VELOBENCH_BACKEND_NAMES " "" velobench_names_line "${velobench_names_line}")
separate_arguments(VELOBENCH_BACKEND_NAMES UNIX_COMMAND "${velobench_names_line}")

# The scalar backend is compiled without auto-vectorisation by default so that it measures scalar
# code, as the paper's scalar backend does; the choice is recorded in every result. These are the
# only per-backend compiler flags: the instruction sets come from target regions
# (kernels/simd/TargetRegion.h), never from -m flags.
if(VELOBENCH_SCALAR_AUTOVEC)
  set(VELOBENCH_FLAGS_SCALAR "")
  set(VELOBENCH_SCALAR_AUTOVEC_ON 1)
else()
  set(VELOBENCH_FLAGS_SCALAR "-fno-tree-vectorize -fno-tree-slp-vectorize")
  set(VELOBENCH_SCALAR_AUTOVEC_ON 0)
endif()

# velobench_backend_sources(OUT body-header): one generated translation unit per backend that
# defines VELOBENCH_TARGET and includes `body-header` (kernels/backends/Backend.cpp.in).
function(velobench_backend_sources out body)
  set(sources)
  get_filename_component(stem ${body} NAME_WE)
  string(REPLACE "-inl" "" stem "${stem}")
  foreach(NAME IN LISTS VELOBENCH_BACKEND_NAMES)
    set(TEMPLATE kernels/backends/Backend.cpp.in)
    set(BODY ${body})
    set(file ${CMAKE_CURRENT_BINARY_DIR}/generated/${stem}_${NAME}.cpp)
    configure_file(${PROJECT_SOURCE_DIR}/kernels/backends/Backend.cpp.in ${file} @ONLY)
    # GCC 12's AVX-512 headers trip -Wmaybe-uninitialized on their own undefined-register idiom.
    set(flags)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      list(APPEND flags -Wno-maybe-uninitialized)
    endif()
    if(NAME STREQUAL "scalar")
      separate_arguments(scalar_flags UNIX_COMMAND "${VELOBENCH_FLAGS_SCALAR}")
      list(APPEND flags ${scalar_flags})
    endif()
    set_source_files_properties(${file} PROPERTIES COMPILE_OPTIONS "${flags}")
    list(APPEND sources ${file})
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()
