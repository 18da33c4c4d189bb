#pragma once
/// \file io/atomic_file.hpp
/// Outputs are written whole or not at all.

#include <string>

namespace nspg {

/// Writes `content` to `path` atomically: into a temporary file of a unique name (mkstemp) in
/// the same folder, flushed to disk, then renamed over `path` (rename(2) is atomic within a
/// file system). Two writers racing leave one writer's file, whole; a failure removes the
/// temporary file and throws nspg::Error naming the path.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Throws nspg::Error naming `dir` unless a file can be created in it (made if missing).
void checkWritableFolder(const std::string& dir);

}  // namespace nspg
