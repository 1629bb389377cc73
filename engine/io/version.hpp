#pragma once
// The commit the build was configured at (git describe), written into every run.h5 and
// study.h5. Defined in a file CMake generates (engine/io/version.cpp.in), which changes
// only when the commit does, so that a new commit recompiles that one file.
namespace vesph {

const char* vesph_version();

}  // namespace vesph
