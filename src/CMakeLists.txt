# One shared library: every executable and test links it, so models register once.
file(GLOB_RECURSE NAMI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nami/*.cpp)
add_library(nami SHARED ${NAMI_SOURCES})
target_include_directories(nami PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(nami PUBLIC NAMI_VERSION="${PROJECT_VERSION}"
  PRIVATE NAMI_SOURCE_ETC="${PROJECT_SOURCE_DIR}/etc")
target_link_libraries(nami
  PUBLIC OpenMP::OpenMP_CXX Boost::program_options Boost::filesystem
  PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS nami MODULES ${VTK_LIBRARIES})
install(TARGETS nami LIBRARY DESTINATION lib)
# No errno from the math functions: a sqrt that may set errno is a call the compiler cannot
# vectorise, and nothing here reads errno (non-finite values are checked for instead).
target_compile_options(nami PRIVATE -fno-math-errno)
