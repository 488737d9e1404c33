# Conformance: every tests/conformance/NAME.pov is rendered by povc in POV-Ray 3.7 mode and
# compared with POV-Ray's own render ref/NAME.png (made by tools/regen-references.sh).
# A new case is just a new NAME.pov plus its ref/NAME.png; see README.md.
if(NOT TARGET povc OR NOT TARGET imgcompare)
  message(WARNING "conformance tests need the povc and imgcompare targets; skipped")
  return()
endif()
find_program(CONFORMANCE_BASH bash REQUIRED)

file(GLOB conformance_scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.pov)
file(GLOB conformance_refs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ref/*.png)
foreach(scene IN LISTS conformance_scenes)
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME conformance/${name}
    COMMAND ${CONFORMANCE_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run-test.sh
            $<TARGET_FILE:povc> $<TARGET_FILE:imgcompare>
            ${scene} ${CMAKE_CURRENT_SOURCE_DIR}/ref/${name}.png
            ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(conformance/${name} PROPERTIES LABELS conformance TIMEOUT 300)
endforeach()
