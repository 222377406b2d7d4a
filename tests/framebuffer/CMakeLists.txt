candela_add_test(test_framebuffer LABEL framebuffer SOURCES framebuffer_test.cpp framebuffer_config_test.cpp
                 external_color_test.cpp)
