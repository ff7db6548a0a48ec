find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one executable per module, labelled "unit".
function(mps_unit_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE MPS GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE MPS_TEST_TMP="${CMAKE_BINARY_DIR}/testTmp")
    gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

mps_unit_test(testDictionary unit/io/DictionaryTest.cpp)
mps_unit_test(testFieldIO unit/io/FieldIOTest.cpp unit/io/TimeTest.cpp unit/io/TimeSelectorTest.cpp)
mps_unit_test(testVTKWriter unit/io/VTKWriterTest.cpp)
target_link_libraries(testVTKWriter PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS testVTKWriter MODULES ${VTK_LIBRARIES})
mps_unit_test(testParticleGenerator unit/generation/ParticleGeneratorTest.cpp)
# surfaces and shapes as regions; VTK writes the test's STL files
mps_unit_test(testGeometry unit/generation/GeometryTest.cpp)
target_link_libraries(testGeometry PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS testGeometry MODULES ${VTK_LIBRARIES})
mps_unit_test(testMotion unit/motion/MotionFunctionTest.cpp)
mps_unit_test(testRigidBody unit/bodies/RigidBodyTest.cpp unit/bodies/BodyMotionTest.cpp)
mps_unit_test(testKernel unit/kernel/KernelTest.cpp)
mps_unit_test(testCellList unit/neighbours/CellListTest.cpp)
mps_unit_test(testVerletList unit/neighbours/VerletListTest.cpp)
mps_unit_test(testOperators unit/operators/OperatorsTest.cpp)
mps_unit_test(testOperatorModels unit/operators/GradientModelTest.cpp
                                 unit/operators/LaplacianModelTest.cpp)
mps_unit_test(testPressure unit/pressure/PressureEquationTest.cpp)
mps_unit_test(testBoomerAMG unit/pressure/BoomerAMGSolverTest.cpp)
mps_unit_test(testKhayyerGotohSources unit/pressure/KhayyerGotohSourceTest.cpp)
mps_unit_test(testNumberDensityRate unit/operators/NumberDensityRateTest.cpp)
mps_unit_test(testFreeSurface unit/freeSurface/FreeSurfaceTest.cpp)
mps_unit_test(testCollision unit/collision/CollisionTest.cpp)
mps_unit_test(testShifting unit/shifting/ShiftingTest.cpp)
mps_unit_test(testFunctionObjects unit/functionObjects/FunctionObjectsTest.cpp
                                  unit/functionObjects/ForcesTest.cpp)
mps_unit_test(testSolver unit/solver/SolverTest.cpp unit/solver/CourantWarningTest.cpp)
mps_unit_test(testBoundaries unit/boundaries/WallRepulsionTest.cpp)
mps_unit_test(testSelection unit/io/SelectionTableTest.cpp)
mps_unit_test(testWallPressure unit/boundaries/WallPressureTest.cpp)
mps_unit_test(testPressureSensor unit/functionObjects/PressureSensorTest.cpp)
mps_unit_test(testWeaklyCompressible unit/solver/WeaklyCompressibleTest.cpp)
mps_unit_test(testDecomposition unit/parallel/DecompositionTest.cpp)
mps_unit_test(testLaunchedRanks unit/parallel/LaunchedRanksTest.cpp)

# The particle exchange on two ranks: mpirun -np 2 (as root too), through runMPI.sh, which
# exits 77 (ctest: skipped, not failed) where there is no mpirun
add_executable(testParticleExchange unit/parallel/ParticleExchangeTest.cpp)
target_link_libraries(testParticleExchange PRIVATE MPS GTest::gtest)
add_test(NAME unit.parallel.particleExchange
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/parallel/runMPI.sh 2
                 $<TARGET_FILE:testParticleExchange>)
set_tests_properties(unit.parallel.particleExchange PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                     TIMEOUT 120)
# The function objects' reductions on two ranks against the serial rows, the same way
add_executable(testFunctionObjectsTwoRanks unit/functionObjects/FunctionObjectsTwoRanksTest.cpp)
target_link_libraries(testFunctionObjectsTwoRanks PRIVATE MPS GTest::gtest)
target_compile_definitions(testFunctionObjectsTwoRanks PRIVATE
                           MPS_TEST_TMP="${CMAKE_BINARY_DIR}/testTmp")
add_test(NAME unit.functionObjects.twoRanks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/parallel/runMPI.sh 2
                 $<TARGET_FILE:testFunctionObjectsTwoRanks>)
set_tests_properties(unit.functionObjects.twoRanks PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                     TIMEOUT 120)

# Regression tests: coarse tutorial runs (seconds each), labelled "regression"; the same
# cases at full resolution are labelled "validation".
add_executable(testTutorials regression/TutorialTest.cpp regression/BadInputTest.cpp
                             regression/DamBreakTest.cpp regression/EnvironmentTest.cpp
                             regression/ParaMPSTest.cpp regression/ThreeDimensionsTest.cpp
                             regression/ParallelTest.cpp regression/LongRunTest.cpp
                             regression/CiemitoFlumeTest.cpp regression/MovingWallsTest.cpp
                             regression/SloshingTest.cpp
                             regression/WavemakerTest.cpp regression/FloatingBodyTest.cpp
                             regression/FloatingCylinderTest.cpp
                             regression/FloatingBoxWavesTest.cpp
                             regression/DamBreakCubesTest.cpp
                             regression/CaseRunner.cpp regression/main.cpp)
# VTK: the parallel test reads the .pvtp pieces with VTK's reader
target_link_libraries(testTutorials PRIVATE MPS GTest::gtest ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS testTutorials MODULES ${VTK_LIBRARIES})
target_compile_definitions(testTutorials PRIVATE
    MPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MPS_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    MPS_TEST_TMP="${CMAKE_BINARY_DIR}/testTmp")
add_dependencies(testTutorials mpsFoam createParticles mpsToVTK postProcess)
# testTutorials exits with 77 where a test was skipped (GTEST_SKIP: no mpirun, no ParaView or
# Xvfb) and none failed: ctest reports the entry as skipped, not passed
function(mps_tutorial_test name filter label)
    add_test(NAME ${name} COMMAND testTutorials --gtest_filter=${filter})
    set_tests_properties(${name} PROPERTIES LABELS ${label} SKIP_RETURN_CODE 77)
endfunction()
mps_tutorial_test(regression.hydrostatic "RegressionHydrostatic.*" regression)
mps_tutorial_test(regression.restart "RegressionRestart.*" regression)
mps_tutorial_test(regression.mpsToVTK "RegressionMpsToVTK.*" regression)
mps_tutorial_test(regression.postProcess "RegressionPostProcess.*" regression)
mps_tutorial_test(regression.signals "RegressionSignals.*" regression)
mps_tutorial_test(regression.badInput "*RegressionBadInput*" regression)
mps_tutorial_test(regression.blowUp "RegressionBlowUp.*" regression)
mps_tutorial_test(regression.kill "RegressionKill.*" regression)
mps_tutorial_test(regression.damBreak "RegressionDamBreak.*" regression)
mps_tutorial_test(regression.damBreakWithObstacle "RegressionDamBreakWithObstacle.*" regression)
mps_tutorial_test(regression.ciemitoFlume "RegressionCiemitoFlume.*" regression)
mps_tutorial_test(regression.movingWalls "RegressionMovingWalls.*" regression)
mps_tutorial_test(regression.floatingBody "RegressionFloatingBody.*" regression)
mps_tutorial_test(regression.sloshing "RegressionSloshing.*" regression)
mps_tutorial_test(regression.wavemaker "RegressionWavemaker.*" regression)
mps_tutorial_test(regression.floatingCylinder "RegressionFloatingCylinder.*" regression)
mps_tutorial_test(regression.floatingBoxWaves "RegressionFloatingBoxWaves.*" regression)
mps_tutorial_test(regression.damBreakCubes "RegressionDamBreakCubes.*" regression)
# ParaView loading the state, skipped where paraview or xvfb-run is absent, in an entry of its
# own: the state-file tests beside it run everywhere
mps_tutorial_test(regression.paraMPS
                  "RegressionParaMPS.*:-RegressionParaMPS.paraviewLoadsTheStateWithoutAnError"
                  regression)
mps_tutorial_test(regression.paraMPS.paraview
                  "RegressionParaMPS.paraviewLoadsTheStateWithoutAnError" regression)
mps_tutorial_test(regression.hydrostatic3D "RegressionHydrostatic3D.*" regression)
mps_tutorial_test(regression.restart3D "RegressionRestart3D.*" regression)
mps_tutorial_test(regression.weaklyCompressible3D "RegressionWeaklyCompressible3D.*" regression)
mps_tutorial_test(regression.damBreak3D "RegressionDamBreak3D.*" regression)
mps_tutorial_test(regression.tutorialEnvironment "RegressionTutorialEnvironment.*" regression)
mps_tutorial_test(regression.setupFunctions "RegressionSetupFunctions.*" regression)
mps_tutorial_test(regression.parallel "RegressionParallel*" regression)
# The thin-sheet tests of the free-surface detectors (unit tests of testFreeSurface) are in
# the regression set too (issue 15)
add_test(NAME regression.thinSheets COMMAND testFreeSurface
         --gtest_filter=ThinSheets.*:*jitteredSheetsOnlyOuterRowsFlagged*)
set_tests_properties(regression.thinSheets PROPERTIES LABELS regression)
mps_tutorial_test(validation.damBreak "ValidationDamBreak.*" validation)
mps_tutorial_test(validation.damBreakWithObstacle "ValidationDamBreakWithObstacle.*" validation)
mps_tutorial_test(validation.hydrostatic "ValidationHydrostatic.*" validation)
mps_tutorial_test(validation.originalMPS "ValidationOriginalMPS.*" validation)
mps_tutorial_test(validation.damBreak3D "ValidationDamBreak3D.*" validation)
mps_tutorial_test(validation.sloshing "ValidationSloshing.*" validation)
mps_tutorial_test(validation.wavemaker "ValidationWavemaker.*" validation)
mps_tutorial_test(validation.floatingCylinder "ValidationFloatingCylinder.*" validation)
mps_tutorial_test(validation.floatingBoxWaves "ValidationFloatingBoxWaves.*" validation)
mps_tutorial_test(validation.damBreakCubes "ValidationDamBreakCubes.*" validation)
# every preset on every 2-D tutorial to three times its end time (tens of minutes)
foreach(tutorial hydrostatic damBreak damBreakWithObstacle)
    mps_tutorial_test(validation.longRun.${tutorial}
                      "*ValidationLongRun.*/${tutorial}_*" validation)
endforeach()
