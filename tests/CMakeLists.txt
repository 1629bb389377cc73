include(GoogleTest)

function(vesph_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vesph_engine GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

vesph_test(quintic_kernel_test engine/quintic_kernel_test.cpp)
vesph_test(newtonian_startup_couette_test engine/newtonian_startup_couette_test.cpp)
vesph_test(oldroyd_b_couette_test engine/oldroyd_b_couette_test.cpp)
