# End-to-end tests of the command line: one ctest per case of cli_test.sh.
foreach(case help usage_errors render_default_output render_scene_alone render_default_size
        render_ppm_and_16bit scene_error_writes_nothing semantic_errors_all_reported no_clobber
        io_errors werror bad_inputs stdin_and_special_files extreme_values signals output_rules full_disk
        out_of_memory dump_expanded file_io threads pov_switches antialias ini_files)
  add_test(NAME cli/${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:povc> ${case}
                                    $<TARGET_FILE:imgcompare>)
  set_tests_properties(cli/${case} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()

# The expression cache against reading every expression from its tokens, over every scene of the
# tests, of scenes/ and of POV-Ray's sample scenes when installed (about 2 minutes).
set(POVC_EXPR_CACHE_EVERY 1 CACHE STRING "cli/expression_cache compares every N-th scene")
add_test(NAME cli/expression_cache
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expression_cache_test.sh $<TARGET_FILE:povc> ${PROJECT_SOURCE_DIR}
          ${POVC_EXPR_CACHE_EVERY})
set_tests_properties(cli/expression_cache PROPERTIES LABELS cli TIMEOUT 900)
