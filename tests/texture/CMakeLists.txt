candela_add_test(test_texture LABEL texture
  SOURCES texture_format_test.cpp texture_completeness_test.cpp texture_filter_test.cpp
          texture_lod_test.cpp cube_map_test.cpp texture_units_test.cpp
          fast_sampler_test.cpp texel_converter_test.cpp
          depth_texture_test.cpp # ARB_depth_texture, ARB_shadow
          texture_3d_test.cpp # 3D textures
          texture_border_test.cpp # texture borders
          lod_math_test.cpp # the LOD arithmetic every path shares
          mipmap_kernel_test.cpp # the 8-bit SIMD mipmap box
          texel_storage_test.cpp) # code words for the 8-bit formats, floats for the rest
