#ifndef EODBENCH_TESTS_BUILD_PATHS_H_
#define EODBENCH_TESTS_BUILD_PATHS_H_

// Where the tests find the checkout and this build's eodbench binary. The values live in one
// file CMake writes into the build folder (tests/build_paths.cc there), not in every test
// unit as macros: so a test unit compiles to the same object from any clone, and ccache
// gives one clone's objects to another (README.md, "Building and testing").
namespace eodbench::build_paths {

const char* SourceDir();       // the checkout the build was configured from
const char* EodbenchBinary();  // the eodbench binary of the same build

}  // namespace eodbench::build_paths

#endif  // EODBENCH_TESTS_BUILD_PATHS_H_
