# deal.II pickup tests: NAME.cc (own main, links fdas) or NAME.prm (runs fdas),
# each compared with NAME.output by numdiff.
set(TEST_LIBRARIES fdas_lib)
set(TEST_TARGET fdas)
set(TEST_TIME_LIMIT 600)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
# The mpirun=3 variants run on this 2-core machine too.
set(DEAL_II_MPIEXEC_PREFLAGS ${DEAL_II_MPIEXEC_PREFLAGS} --oversubscribe)
# numdiff compares with deal.II's -a 1e-6 -r 1e-8 unless tests/NAME.numdiff gives the
# options (and says why): printed digits that round-off can change
# (scripts/numdiff-tolerances).
set(NUMDIFF_EXECUTABLE ${CMAKE_SOURCE_DIR}/scripts/numdiff-tolerances
    CACHE FILEPATH "numdiff with the tolerances of tests/NAME.numdiff" FORCE)
deal_ii_pickup_tests()

# The parameter reference that the build writes (build/doc/parameters.md):
# both listings valid scenes, every entry documented, every registered plugin in it.
add_test(NAME parameters_doc
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/parameters_doc.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/parameters-doc-work)

# A test and its mpirun=2 and mpirun=3 variants share one executable, and deal.II's
# run_test.cmake may relink it at the start of either (its interrupt guard):
# never run the two at the same time ("Text file busy"). An mpirun=N variant also
# holds N of ctest's slots (PROCESSORS): its ranks wait for each other, and a rank
# that shares a core with another test waits for that test's time slices too.
file(GLOB _mpi_outputs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.mpirun=[23].output)
foreach(_output ${_mpi_outputs})
  string(REGEX REPLACE "\\.mpirun=([23])\\.output$" "" _name ${_output})
  string(REGEX REPLACE "^.*\\.mpirun=([23])\\.output$" "\\1" _np ${_output})
  foreach(_build release debug)
    if(TEST tests/${_name}.${_build} AND TEST tests/${_name}.mpirun=${_np}.${_build})
      set_tests_properties(tests/${_name}.${_build}
                           tests/${_name}.mpirun=${_np}.${_build}
                           PROPERTIES RESOURCE_LOCK ${_name})
    endif()
    if(TEST tests/${_name}.mpirun=${_np}.${_build})
      set_tests_properties(tests/${_name}.mpirun=${_np}.${_build}
                           PROPERTIES PROCESSORS ${_np})
    endif()
  endforeach()
endforeach()

# The Python tools of the swimmer scenes (readers, renderer, sweep queue).
add_test(NAME swimming_tools
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/swimming_tools.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/swimming-tools-work)

# The paper's 3D scenes in fluid (prm/paper/fig10_*, fig12_jellyfish_bell,
# fig15_*): their setup as written, two coarse steps, the actuation they write.
add_test(NAME paper_scenes_3d
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/paper_scenes_3d.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/paper-scenes-3d-work)

# The coarse jellyfish bell (prm/paper/fig12_jellyfish_bell.prm) swimming one
# period: <U> pinned, apex first, the COM on the axis; the same on 2 ranks, and
# there also equal to the 1-rank run (a fixture: ctest runs that first). The
# 2-rank run goes alone: two ranks sharing the cores with another test wait for
# each other's time slices.
add_test(NAME swimmer_3d_bell
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/swimmer_3d_bell.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/swimmer-3d-bell-work 1)
add_test(NAME swimmer_3d_bell.mpirun=2
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/swimmer_3d_bell.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/swimmer-3d-bell-mpirun2-work 2
          ${CMAKE_CURRENT_BINARY_DIR}/swimmer-3d-bell-work)
set_tests_properties(swimmer_3d_bell PROPERTIES FIXTURES_SETUP swimmer_3d_bell_one_rank)
set_tests_properties(swimmer_3d_bell.mpirun=2 PROPERTIES PROCESSORS 2
                     FIXTURES_REQUIRED swimmer_3d_bell_one_rank)

# The files of 'fluid visualization' (binary and ascii, slices) read back by
# scripts/fdas_output.py.
add_test(NAME fluid_visualization_output
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/fluid_visualization_output.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/fluid-visualization-output-work)

# The ParaView rendering scripts (xvfb-run -a pvpython) on a tiny 3D coupled
# run: the picture's size and colours and what it drew against the files.
add_test(NAME render_3d_swimmer
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/render_3d_swimmer.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/render-3d-swimmer-work)

# A used output directory: the earlier run's listed files go, the user's stay.
add_test(NAME output_directory_policy
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/output_directory_policy.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/output-directory-policy-work)

# doc/bad_input.md must list the bad-input cases the tests check.
add_test(NAME bad_input_doc_current
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/bad_input_table.py --check)

# Checkpoint and restart: SIGTERM at a step, --resume, bit-identical to the run
# that was not stopped (solid, fluid, coupled); SIGKILL inside a checkpoint; a
# changed scene or rank count refused. On 1 and on 2 ranks.
add_test(NAME checkpoint_restart
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/checkpoint_restart.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/checkpoint-restart-work 1)
add_test(NAME checkpoint_restart.mpirun=2
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/python/checkpoint_restart.py
          $<TARGET_FILE:fdas> ${CMAKE_CURRENT_BINARY_DIR}/checkpoint-restart-mpirun2-work 2)
set_tests_properties(checkpoint_restart.mpirun=2 PROPERTIES PROCESSORS 2)
