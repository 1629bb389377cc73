add_executable(vesph vesph_main.cpp fit_commands.cpp)
target_link_libraries(vesph PRIVATE vesph_engine vesph_fitting CLI11::CLI11 TBB::tbb)
set_target_properties(vesph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(vesph PRIVATE ${PROJECT_SOURCE_DIR})
