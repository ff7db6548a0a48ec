# libMPS: the library behind mpsFoam and the utilities.
# Shared, so that the models' self-registration in their selection tables (io/SelectionTable.hpp)
# is linked in whether or not a program names the model.
add_library(MPS SHARED
    core/ArgList.cpp
    core/Error.cpp
    core/ProgressReporter.cpp
    io/Case.cpp
    io/Dictionary.cpp
    io/DictionaryParser.cpp
    io/SelectionTable.cpp
    io/FieldIO.cpp
    io/Time.cpp
    io/TimeDirectory.cpp
    io/TimeSelector.cpp
    io/Token.cpp
    io/VTKWriter.cpp
    io/WriteSchedule.cpp
    particles/ParticleSet.cpp
    kernel/Kernel.cpp
    kernel/KernelReference.cpp
    kernel/KernelSetup.cpp
    kernel/KoshizukaOkaWeight.cpp
    kernel/LinearWeight.cpp
    kernel/WeightFunction.cpp
    neighbours/CellList.cpp
    neighbours/VerletList.cpp
    operators/Operators.cpp
    operators/NumberDensityRate.cpp
    operators/DensityDiffusionMolteniColagrossi2009.cpp
    operators/GradientModel.cpp
    operators/GradientKoshizukaOka1996.cpp
    operators/GradientKhayyerGotoh2011.cpp
    operators/GradientAntisymmetric.cpp
    operators/LaplacianModel.cpp
    operators/LaplacianKoshizukaOka1996.cpp
    operators/LaplacianKhayyerGotoh2010.cpp
    freeSurface/ArcSurface.cpp
    freeSurface/FreeSurfaceDetector.cpp
    freeSurface/FreeSurfaceLee2011.cpp
    freeSurface/FreeSurfaceMarrone2010.cpp
    freeSurface/FreeSurfaceTsukamoto2016.cpp
    freeSurface/NumberDensitySurface.cpp
    collision/CollisionModel.cpp
    collision/CollisionWu2014.cpp
    collision/CollisionTsuruta2013.cpp
    boundaries/WallRepulsion.cpp
    boundaries/WallRepulsionMonaghan1994.cpp
    boundaries/WallPressure.cpp
    boundaries/WallPressureAdami2012.cpp
    shifting/ParticleShifting.cpp
    shifting/ShiftingLind2012.cpp
    pressure/BoomerAMGSolver.cpp
    pressure/CholmodSolver.cpp
    pressure/LinearSolver.cpp
    pressure/PCGSolver.cpp
    pressure/MixedSourceTanakaMasunaga2010.cpp
    pressure/HigherOrderSourceKhayyerGotoh2009.cpp
    pressure/ErrorCompensatingSourceKhayyerGotoh2011.cpp
    pressure/NumberDensitySource.cpp
    pressure/PressureEquation.cpp
    pressure/PressureSource.cpp
    parallel/Communicator.cpp
    parallel/Decomposition.cpp
    parallel/LaunchedRanks.cpp
    parallel/MPIEnvironment.cpp
    parallel/ParallelRun.cpp
    parallel/ParticleBuffer.cpp
    parallel/ParticleExchange.cpp
    parallel/SimpleDecomposition.cpp
    solver/Domain.cpp
    solver/FlowState.cpp
    solver/PhaseTimer.cpp
    solver/PhysicalProperties.cpp
    solver/PositionUpdate.cpp
    solver/PressureScheme.cpp
    solver/SemiImplicitScheme.cpp
    solver/WeaklyCompressibleJandaghianShakibaeinia2020.cpp
    solver/SetDeltaT.cpp
    solver/CourantWarning.cpp
    solver/Solver.cpp
    solver/StepReport.cpp
    solver/TimeStepControl.cpp
    functionObjects/FreeSurfaceStatistics.cpp
    functionObjects/FunctionObject.cpp
    functionObjects/PostProcess.cpp
    functionObjects/Probes.cpp
    functionObjects/PressureSensor.cpp
    functionObjects/SurgeFront.cpp
    functionObjects/WaterHeight.cpp
    functionObjects/Forces.cpp
    functionObjects/SixDoFRigidBodyState.cpp
)
target_include_directories(MPS PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(MPS PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_include_directories(MPS SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})
target_link_libraries(MPS
    PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
    PRIVATE ${VTK_LIBRARIES} ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY} ${HYPRE_LIBRARY}
            MPI::MPI_CXX)
# the region types of createParticlesDict: one file each, registered under their word
# (the surfaces of constant/triSurface read, cut, queried and written as drawn with VTK:
# generation/SurfaceGeometry)
target_sources(MPS PRIVATE generation/ParticleGenerator.cpp generation/Region.cpp
                           generation/Lattice.cpp generation/Transform.cpp generation/Geometry.cpp
                           generation/GeometryRegion.cpp generation/PolygonGeometry.cpp
                           generation/SurfaceGeometry.cpp generation/SurfaceWriter.cpp
                           generation/ParticleRegions.cpp
                           generation/FluidBox.cpp generation/Tank.cpp generation/SolidBox.cpp
                           generation/SurfaceRegion.cpp generation/Cylinder.cpp
                           generation/Sphere.cpp generation/Polygon.cpp)
# prescribed rigid motions (solidBodyMotionFunction words), one file each
target_sources(MPS PRIVATE motion/RigidMotion.cpp motion/MotionFunction.cpp
                           motion/LinearMotion.cpp motion/RotatingMotion.cpp
                           motion/OscillatingLinearMotion.cpp motion/OscillatingRotatingMotion.cpp
                           motion/MultiMotion.cpp motion/Tabulated6DoFMotion.cpp
                           motion/MovingWalls.cpp)
# floating bodies: rigid bodies that the water moves
target_sources(MPS PRIVATE bodies/RigidBody.cpp bodies/FloatingBody.cpp boundaries/WallLoad.cpp
                           bodies/Contact.cpp bodies/Bodies.cpp)
# what holds a body (sixDoFRigidBodyMotionConstraint words), one file each
target_sources(MPS PRIVATE bodies/constraints/Constraint.cpp
                           bodies/constraints/LineConstraint.cpp
                           bodies/constraints/PlaneConstraint.cpp
                           bodies/constraints/PointConstraint.cpp
                           bodies/constraints/AxisConstraint.cpp
                           bodies/constraints/OrientationConstraint.cpp)
# springs and dampers on a body (sixDoFRigidBodyMotionRestraint words), one file each
target_sources(MPS PRIVATE bodies/restraints/Restraint.cpp bodies/restraints/LinearSpring.cpp
                           bodies/restraints/LinearDamper.cpp
                           bodies/restraints/SphericalAngularSpring.cpp
                           bodies/restraints/AngularDamper.cpp)
vtk_module_autoinit(TARGETS MPS MODULES ${VTK_LIBRARIES})
