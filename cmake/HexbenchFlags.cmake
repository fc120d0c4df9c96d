# Compiler flags shared by every hexbench target.

# Debian's Simbody is built without -DNDEBUG and one of its State classes changes layout when
# NDEBUG is defined (docs/simbody-traps.md, trap 1): a client built with -DNDEBUG crashes inside the
# State's cache bookkeeping. Strip NDEBUG from every optimised configuration for the whole build
# and keep Eigen's asserts out with EIGEN_NO_DEBUG instead. Our own asserts therefore stay on in
# Release builds; they guard internal invariants only and are cheap.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REGEX REPLACE "(^| )[-/]D *NDEBUG($| )" " " CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
  set(CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}" CACHE STRING "" FORCE)
endforeach()
add_compile_definitions(EIGEN_NO_DEBUG)

# Warnings for our own code; a warning in our code is a bug.
add_library(hexbench_warnings INTERFACE)
target_compile_options(hexbench_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough)
if(HEXBENCH_WERROR)
  target_compile_options(hexbench_warnings INTERFACE -Werror)
endif()

if(HEXBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HEXBENCH_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(HEXBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's -Warray-bounds misreads SimTK's Mat-to-Row reinterpretations (SimTKcommon/
    # internal/Row.h) once ASan instrumentation is inlined into our code; the plain build does
    # not warn. Off for the sanitizer build only.
    add_compile_options(-Wno-array-bounds)
  endif()
endif()
