find_package(benchmark REQUIRED)
add_executable(mpsBenchmark mpsBenchmark.cpp)
target_link_libraries(mpsBenchmark PRIVATE MPS benchmark::benchmark)
target_compile_definitions(mpsBenchmark PRIVATE MPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# createParticles from an STL surface at a million particles; VTK writes the surface
add_executable(createParticlesBenchmark createParticlesBenchmark.cpp)
target_link_libraries(createParticlesBenchmark PRIVATE MPS benchmark::benchmark ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS createParticlesBenchmark MODULES ${VTK_LIBRARIES})

if(MPS_BUILD_TESTS)
    # not a timing test: it only checks that the benchmark runs
    add_test(NAME regression.benchmarkSmoke
             COMMAND mpsBenchmark --benchmark_filter=Smoke)
    set_tests_properties(regression.benchmarkSmoke PROPERTIES LABELS regression
                         ENVIRONMENT "MPS_BENCH_WARMUP=5;MPS_BENCH_STEPS=5")
endif()
