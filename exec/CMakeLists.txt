# exec: executors that map a batch of payloads (vectors of numbers) to results placed by
# index (DESIGN section 16). Knows nothing of fires or UAVs: core only, and TBB for the
# threaded executor.
add_library(exec executor.cpp thread_executor.cpp)
target_link_libraries(exec PUBLIC core PRIVATE TBB::tbb)
