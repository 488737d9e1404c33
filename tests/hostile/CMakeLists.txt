# The standing hostile suite (issue 22): mutated scenes of every corpus (mutate.py) and every
# scene short of a resource (resources.py), each run of povc under limits, with a timeout;
# and the proof that the harness can fail (harness_test.sh). Deterministic: the same mutants on
# every run. HOSTILE_MUTANTS=N and HOSTILE_SEED=S in the environment vary them.
set(POVC_HOSTILE_MUTANTS 6 CACHE STRING "Mutants of each corpus scene in the hostile suite")
set(POVC_HOSTILE_EVERY 1 CACHE STRING "The hostile suite's resource cases take every N-th scene")
set(corpora ${PROJECT_SOURCE_DIR}/tests/grammar/cases ${PROJECT_SOURCE_DIR}/tests/conformance
            ${PROJECT_SOURCE_DIR}/scenes)
foreach(shard 1 2 3 4)
  add_test(NAME hostile/mutants_${shard}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mutate.py $<TARGET_FILE:povc> ${corpora}
                   --mutants ${POVC_HOSTILE_MUTANTS} --shard ${shard}/4
                   --out ${CMAKE_CURRENT_BINARY_DIR}/failures)
  add_test(NAME hostile/resources_${shard}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/resources.py $<TARGET_FILE:povc> ${corpora}
                   --shard ${shard}/4 --every ${POVC_HOSTILE_EVERY})
  set_tests_properties(hostile/mutants_${shard} hostile/resources_${shard} PROPERTIES LABELS hostile TIMEOUT 900)
endforeach()
add_test(NAME hostile/harness COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness_test.sh
                                      ${CMAKE_CURRENT_SOURCE_DIR}/mutate.py)
set_tests_properties(hostile/harness PROPERTIES LABELS hostile TIMEOUT 120)
