# tools/sample-scenes.sh on a made-up examples folder of its own (never the real sample scenes),
# about 10 s; skipped where POV-Ray is not installed.
add_test(NAME samples/script
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/samples_test.sh $<TARGET_FILE:povc> $<TARGET_FILE:imgcompare>)
set_tests_properties(samples/script PROPERTIES LABELS samples TIMEOUT 60 SKIP_RETURN_CODE 77)
