# exec: executors that map a batch of payloads (vectors of numbers) to results placed by
# index (docs/design.md section 16). Knows nothing of fires or UAVs: core only, TBB for the threaded
# executor and Open MPI (when found) for the master-worker one; MPI stays inside
# mpi_executor.cpp, so nothing above exec sees an MPI header.
add_library(exec executor.cpp thread_executor.cpp mpi_executor.cpp)
target_link_libraries(exec PUBLIC core PRIVATE TBB::tbb Threads::Threads)
if(FIRETRACK_HAVE_MPI)
  target_link_libraries(exec PRIVATE MPI::MPI_CXX)
  target_compile_definitions(exec PRIVATE FIRETRACK_HAVE_MPI)
endif()
