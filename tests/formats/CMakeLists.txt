candela_add_test(test_formats LABEL formats
  SOURCES half_test.cpp pixel_format_test.cpp depth_stencil_test.cpp index_plane_test.cpp
          accum_buffer_test.cpp accum_kernel_test.cpp readback_test.cpp)
