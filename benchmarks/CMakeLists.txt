# Benchmark drivers (not part of ctest); run by the scripts in this folder.
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(_src ${_bench_sources})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} EXCLUDE_FROM_ALL ${_src})
  deal_ii_setup_target(${_name})
  target_link_libraries(${_name} fdas_lib)
endforeach()
# assembly_cost_native: the same driver with vectorization for this CPU.
if(TARGET assembly_cost_native)
  target_compile_options(assembly_cost_native PRIVATE -O3 -march=native)
endif()
