# Whole-program GL timing: gl_workloads.c built against Mesa's libOSMesa and against candela-gl
# from the same source (like examples/). bench/gl/run.sh runs both flavours and Mesa's two
# drivers; `make bench` calls it. Nothing here runs in `make test`.
enable_language(C)
find_path(BENCH_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(BENCH_OSMESA_LIB OSMesa)
find_library(BENCH_MATH_LIB m)
if(NOT BENCH_OSMESA_INCLUDE_DIR OR NOT BENCH_OSMESA_LIB OR NOT TARGET candela-gl)
  message(STATUS "bench/gl: Mesa's OSMesa or candela-gl missing; GL workloads not built")
  return()
endif()

function(candela_gl_workload_flavour target)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/gl_workloads.c)
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                             RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench-gl)
  target_link_libraries(${target} PRIVATE candela_warnings ${BENCH_MATH_LIB})
endfunction()

candela_gl_workload_flavour(gl_workloads_mesa)
target_include_directories(gl_workloads_mesa PRIVATE ${BENCH_OSMESA_INCLUDE_DIR})
target_link_libraries(gl_workloads_mesa PRIVATE ${BENCH_OSMESA_LIB})

candela_gl_workload_flavour(gl_workloads_candela)
target_include_directories(gl_workloads_candela BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(gl_workloads_candela PRIVATE candela-gl)
