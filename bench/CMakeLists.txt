# The Google Benchmark programs (VESPH_BUILD_BENCHMARKS) and two measurement tools that
# need no benchmark library: the start-up Couette convergence and the held-sphere torque.
if(VESPH_BUILD_BENCHMARKS)
  add_executable(step_benchmark step_benchmark.cpp)
  target_link_libraries(step_benchmark PRIVATE vesph_engine benchmark::benchmark TBB::tbb)
  add_executable(sphere_step_benchmark sphere_step_benchmark.cpp)
  target_link_libraries(sphere_step_benchmark PRIVATE vesph_engine benchmark::benchmark TBB::tbb)
  add_executable(conformation_benchmark conformation_benchmark.cpp)
  target_link_libraries(conformation_benchmark PRIVATE vesph_engine benchmark::benchmark)
endif()

add_executable(startup_couette_convergence startup_couette_convergence.cpp)
target_link_libraries(startup_couette_convergence PRIVATE vesph_engine CLI11::CLI11)
target_include_directories(startup_couette_convergence PRIVATE ${PROJECT_SOURCE_DIR} ${HDF5_C_INCLUDE_DIRS})

add_executable(held_sphere_torque held_sphere_torque.cpp)
target_link_libraries(held_sphere_torque PRIVATE vesph_engine)
target_include_directories(held_sphere_torque PRIVATE ${PROJECT_SOURCE_DIR})

# Whole-step timing of a run decomposed into slabs over MPI ranks (VESPH_MPI builds).
if(VESPH_MPI)
  add_executable(slab_domain_timing slab_domain_timing.cpp)
  target_link_libraries(slab_domain_timing PRIVATE vesph_engine vesph_mpi_transport CLI11::CLI11 TBB::tbb)
  target_compile_definitions(slab_domain_timing PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
