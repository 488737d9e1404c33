# End-to-end tests of the command line: one ctest per case of cli_test.sh.
foreach(case help usage_errors render_default_output render_scene_alone render_default_size
        render_ppm_and_16bit scene_error_writes_nothing semantic_errors_all_reported no_clobber
        io_errors werror bad_inputs out_of_memory threads)
  add_test(NAME cli/${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:povc> ${case})
  set_tests_properties(cli/${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
