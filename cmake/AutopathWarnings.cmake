# One INTERFACE target carries the warning flags and the sanitizer switch for every module.
add_library(autopath_warnings INTERFACE)
add_library(autopath::warnings ALIAS autopath_warnings)
target_compile_options(autopath_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Woverloaded-virtual)
# GCC 12 reports false -Wrestrict warnings on std::string concatenation at -O2/-O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(autopath_warnings INTERFACE -Wno-restrict)
endif()
if(AUTOPATH_WERROR)
  target_compile_options(autopath_warnings INTERFACE -Werror)
endif()
if(AUTOPATH_SANITIZE)
  target_compile_options(autopath_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(autopath_warnings INTERFACE -fsanitize=address,undefined)
endif()

# autopath_module(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One static library per module under src/, with the alias autopath::NAME and include root src/.
function(autopath_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(autopath_${name} STATIC ${ARG_SOURCES})
  add_library(autopath::${name} ALIAS autopath_${name})
  target_include_directories(autopath_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(autopath_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE autopath::warnings ${ARG_PRIVATE_DEPS})
endfunction()
