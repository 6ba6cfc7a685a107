# The dependency-direction check (docs/architecture.md#the-check).  Plain
# `cmake -P` scripts: nothing to build, so `ctest -R layering` runs at once.
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

# The tree itself obeys the layer rules.
add_test(NAME layering.tree
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${check})

# The check can fail: on the fixture tree it reports exactly the violations
# listed in fixtures/expected.txt (each rule broken at least once), and none
# of the allowed includes beside them.
add_test(NAME layering.fixture
  COMMAND ${CMAKE_COMMAND} -DROOT=${fixtures} -DEXPECT_VIOLATIONS=${fixtures}/expected.txt -P ${check})

# ... and in its ordinary mode a tree with violations makes it exit non-zero.
add_test(NAME layering.fixture_fails
  COMMAND ${CMAKE_COMMAND} -DROOT=${fixtures} -P ${check})
set_tests_properties(layering.fixture_fails PROPERTIES WILL_FAIL TRUE)
