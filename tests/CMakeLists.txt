find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: one GoogleTest file per module, all in one executable.
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unitTests ${UNIT_SOURCES})
target_link_libraries(unitTests PRIVATE nami GTest::gtest GTest::gtest_main)
target_compile_definitions(unitTests PRIVATE
  NAMI_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  NAMI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(unitTests DISCOVERY_TIMEOUT 60 TEST_FILTER "-RunQueueDelay.*")
# The scheduler's queueing is measured against an otherwise idle core: never beside another
# test (under ctest -j2 its "alone" share once read 0.202 against its bound 0.2).
gtest_discover_tests(unitTests DISCOVERY_TIMEOUT 60 TEST_FILTER "RunQueueDelay.*"
  PROPERTIES RUN_SERIAL TRUE)

# Broken dictionaries through the command line: exact message fragment and exit code.
add_test(NAME cli.brokenDictionaries
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/brokenDictionaries.sh $<TARGET_FILE_DIR:dictCheck>
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/data/broken)

# The particle file opened by Python's meshio (Debian python3-meshio).
add_executable(writeSampleParticles io/writeSampleParticles.cpp)
target_link_libraries(writeSampleParticles PRIVATE nami)
# Its values are compared bit for bit with numpy's (0.1 i + 1e-9 i): no fused multiply-add.
target_compile_options(writeSampleParticles PRIVATE -ffp-contract=off)
add_test(NAME io.meshioReadsParticles
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/meshio_reads_particles.py
          $<TARGET_FILE:writeSampleParticles> ${CMAKE_CURRENT_BINARY_DIR}/meshio_sample.vtu)

# Short physics runs of the tutorials at coarse resolution (seconds to ~2 min each).
file(GLOB PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp)
add_executable(physicsTests ${PHYSICS_SOURCES})
target_link_libraries(physicsTests PRIVATE nami GTest::gtest GTest::gtest_main)
target_compile_definitions(physicsTests PRIVATE NAMI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NAMI_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(physicsTests countOvertopping sampleGauges waveStats particleGen waveSPH fitWavemaker)
gtest_discover_tests(physicsTests TEST_PREFIX "physics." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 900 ENVIRONMENT "OMP_NUM_THREADS=1")

add_test(NAME cli.tutorialDictionaries
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/tutorialDictionaries.sh $<TARGET_FILE_DIR:dictCheck> ${PROJECT_SOURCE_DIR})

add_test(NAME cli.runFunctions COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/runFunctions.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli.tutorialCopies
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/tutorialCopies.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.seawallAllrun
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/seawallAllrun.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})
# bench/damBreak's DualSPHysics path against a stand-in install (issue #6).
add_test(NAME cli.benchDualSPHysics
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/benchDualSPHysics.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})

# Restart bit-identity, SIGINT/SIGTERM/writeNow stops and repeated SIGKILLs (issue #7).
add_test(NAME cli.restartAndStop
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/restartAndStop.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR} 6)
set_tests_properties(cli.restartAndStop PROPERTIES TIMEOUT 600)

# Writing time folders does not change a run's result (issue #6's memory work).
add_test(NAME cli.writesLeaveResults
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/writesLeaveResults.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})

# The broken-case corpus: one bad input per failure class, message + exit code (issue #7).
add_test(NAME cli.brokenCases
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/brokenCases.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})

# A gauge the paddle's face comes within a kernel radius of is named in a warning (issue #9).
add_test(NAME cli.gaugeNearPaddle
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/gaugeNearPaddle.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})

# A wavemaker's depth unlike the water's at the paddle, waves too short or too low for the
# particles: warnings naming file, line and keyword, the run going on.
add_test(NAME cli.wavemakerWarnings
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/wavemakerWarnings.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})

# Blow-up, escape through a wall and time-step collapse stop the run cleanly (issue #7).
add_test(NAME cli.instabilityStops
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/instabilityStops.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})

# A stray splash particle out of the density band: removed and booked with removeStraySplash,
# else the run stops naming the option; one inside the water stops it either way.
add_test(NAME cli.straySplash
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/straySplash.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})
# An averaging window past the run's end: a warning at the start, no NaN at the end.
add_test(NAME cli.overtoppingWindow
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/overtoppingWindow.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})

# The dictionary reader under libFuzzer + ASan/UBSan for 60 s, from a seed corpus of the
# repository's dictionaries (its own clang build in build/fuzz; tests/fuzz/run.sh).
add_test(NAME fuzz.dictionaryReader
  COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run.sh ${CMAKE_BINARY_DIR}/fuzz 60)
set_tests_properties(fuzz.dictionaryReader PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "^SKIP:")

# ParaView: the tutorials' view on a short coarse case, checked and rendered (issue #10).
add_test(NAME paraview.renderCase
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/renderCase.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/paraviewRender)
set_tests_properties(paraview.renderCase PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "^SKIP:")

# plotCase on a short run: every plot written, bad input named (issue #10).
add_test(NAME cli.plotCase
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plotCase.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})

# cmake --install gives a working installation whose etc/bashrc sets PATH (issue #10).
add_test(NAME cli.install
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})

# Solver header, progress lines, -quiet/-verbose; utilities' terminal-only progress (issue #10).
add_test(NAME cli.progressAndLogs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/progressAndLogs.sh $<TARGET_FILE_DIR:waveSPH> ${PROJECT_SOURCE_DIR})
