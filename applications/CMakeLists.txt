# Thin main()s over the nami library: one folder per executable.
function(nami_application name dir)
  add_executable(${name} ${dir}/${name}.cpp)
  target_link_libraries(${name} PRIVATE nami)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

nami_application(waveSPH solvers/waveSPH)
nami_application(particleGen utilities/preProcessing/particleGen)
nami_application(fitWavemaker utilities/preProcessing/fitWavemaker)
nami_application(dictCheck utilities/miscellaneous/dictCheck)
nami_application(damBreakErrors utilities/postProcessing/damBreakErrors)
nami_application(oscillation utilities/postProcessing/oscillation)
nami_application(waveStats utilities/postProcessing/waveStats)
nami_application(sampleGauges utilities/postProcessing/sampleGauges)
nami_application(countOvertopping utilities/postProcessing/countOvertopping)
nami_application(reflectionAnalysis utilities/postProcessing/reflectionAnalysis)

# Python utilities: copied beside the executables in the build tree, installed with them.
function(nami_python_application name dir)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/${name})
  add_custom_command(OUTPUT ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy ${src} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name}
    DEPENDS ${src})
  add_custom_target(${name} ALL DEPENDS ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${name})
  install(PROGRAMS ${src} DESTINATION bin)
endfunction()

nami_python_application(plotCase utilities/postProcessing/plotCase)
