candela_add_test(test_gl LABEL gl
  SOURCES errors_test.cpp lighting_state_test.cpp matrix_test.cpp osmesa_test.cpp
          generated_test.cpp lists_attrib_test.cpp raster_ops_test.cpp
          client_attrib_copy_test.cpp
  LIBS candela_gl)
target_compile_definitions(test_gl PRIVATE CANDELA_PYTHON="${Python3_EXECUTABLE}")
add_subdirectory(mesa)

# make install, then build and run programs against the installed prefix as a user would.
add_test(NAME gl_install_and_consume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
                 -DMESA_LINKED_EXE=$<TARGET_FILE:two_sided_mesa>
                 -DCANDELA_LINKED_EXE=$<TARGET_FILE:two_sided_candela>
                 -DCOMPARE_EXE=$<TARGET_FILE:compare_images>
                 "-DSANITIZE_FLAGS=$<$<BOOL:${CANDELA_SANITIZE}>:-fsanitize=address,undefined>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(gl_install_and_consume PROPERTIES LABELS gl TIMEOUT 300)
