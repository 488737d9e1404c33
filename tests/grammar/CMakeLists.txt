# The grammar corpus: every cases/*.pov is a test; its expected output sits beside it.
file(GLOB grammar_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.pov)
foreach(case ${grammar_cases})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME grammar/${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:povc> ${name})
  set_tests_properties(grammar/${name} PROPERTIES LABELS grammar)
endforeach()
