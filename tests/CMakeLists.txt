# deal.II pickup tests: NAME.cc (own main, links fdas) or NAME.prm (runs fdas),
# each compared with NAME.output by numdiff.
set(TEST_LIBRARIES fdas_lib)
set(TEST_TARGET fdas)
set(TEST_TIME_LIMIT 600)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
deal_ii_pickup_tests()

# doc/parameters.md must match what the code declares.
add_test(NAME parameters_doc_current
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/generate_parameter_doc.py
          --check --fdas $<TARGET_FILE:fdas> --output ${CMAKE_SOURCE_DIR}/doc/parameters.md)
