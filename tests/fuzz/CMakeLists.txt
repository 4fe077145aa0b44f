# The dictionary reader under libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer.
# A build of its own, with clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DNAMI_FUZZ=ON
#   cmake --build build-fuzz && tests/fuzz/run.sh build-fuzz 60
set(FUZZ_SOURCES
  ${PROJECT_SOURCE_DIR}/src/nami/core/InputError.cpp
  ${PROJECT_SOURCE_DIR}/src/nami/core/Suggest.cpp
  ${PROJECT_SOURCE_DIR}/src/nami/core/Version.cpp
  ${PROJECT_SOURCE_DIR}/src/nami/dictionary/Dictionary.cpp
  ${PROJECT_SOURCE_DIR}/src/nami/dictionary/DictionaryReader.cpp
  ${PROJECT_SOURCE_DIR}/src/nami/dictionary/DictionaryWriter.cpp
  ${PROJECT_SOURCE_DIR}/src/nami/dictionary/Lexer.cpp
  ${PROJECT_SOURCE_DIR}/src/nami/dictionary/Token.cpp
  ${PROJECT_SOURCE_DIR}/src/nami/dictionary/Value.cpp)
add_executable(fuzzDictionary fuzzDictionary.cpp ${FUZZ_SOURCES})
target_include_directories(fuzzDictionary PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(fuzzDictionary PRIVATE
  FUZZ_INCLUDE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/includes" NAMI_VERSION="${PROJECT_VERSION}")
set(FUZZ_FLAGS -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_compile_options(fuzzDictionary PRIVATE ${FUZZ_FLAGS})
target_link_options(fuzzDictionary PRIVATE ${FUZZ_FLAGS})
