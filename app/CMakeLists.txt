add_executable(vesph vesph_main.cpp)
target_link_libraries(vesph PRIVATE vesph_engine CLI11::CLI11 TBB::tbb)
set_target_properties(vesph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
